#pragma once
/// @file SessionSetupPage.h
/// The therapist's session setup: choose the patient, set the CPM range, speed, pauses, cycles
/// or duration and warm-up (or load a preset of the patient), see the planned motion, and
/// start. Every field is validated live against the machine's range and the patient's current
/// prescription by the engine's own rules (CpmSession::check()), the reason shown next to the
/// field in the page's words.

#include <QJsonObject>
#include <QMap>
#include <QString>
#include <QWidget>
#include <optional>
#include <utility>

#include "ui/records/RecordTypes.h"
#include "ui/session/RigFactory.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QEvent;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QRadioButton;
class QSpinBox;

namespace softcpm {

class AppContext;
class MotionPreview;

/// GUI thread only.
class SessionSetupPage final : public QWidget {
    Q_OBJECT

public:
    explicit SessionSetupPage(AppContext& context, QWidget* parent = nullptr);

    /// True when Start would be accepted (no problems; a session may still be running).
    bool isValid() const { return m_problems.isEmpty(); }
    /// Problems by field objectName ("upperAngle", "speed", "patientCombo", "session" for a
    /// CpmSession::check() issue no field shows, e.g. a prescription beyond this machine's
    /// range, and "user" for a missing login), in the order of the form.
    const QMap<QString, QString>& problems() const { return m_problems; }
    /// Warnings that do not block the start (planned time beyond the prescribed minutes).
    const QMap<QString, QString>& warnings() const { return m_warnings; }
    /// The first problem in form order, or empty.
    QString firstProblem() const;
    /// The request Start would send (session config incl. prescription, controller, gains,
    /// simulated patient).
    SessionRequest request() const;
    /// The CPM fields as preset JSON ({"lower_deg":..,"upper_deg":..,...}).
    QJsonObject presetSettings() const;
    /// Fills the fields from preset JSON; unknown keys are ignored, missing ones keep their value.
    void applyPresetSettings(const QJsonObject& settings);
    /// Re-reads the patient list from the records (keeps the selection when it still exists).
    void reloadPatients();
    /// Selects @p patientId (0: no patient); false when it is not in the list.
    bool selectPatient(qint64 patientId);
    qint64 selectedPatientId() const;
    /// The current prescription of the selected patient, if any.
    const std::optional<Prescription>& prescription() const { return m_prescription; }
    /// What the therapy plan of that prescription proposes for this session, if it has one
    /// (RecordStore::nextPlanProposal). Choosing the patient fills the range and speed with it;
    /// the therapist may change them, and Start records the proposal with what was accepted.
    const std::optional<PlanProposal>& planProposal() const { return m_planProposal; }
    /// True when the range and speed fields hold the proposal (false without a plan).
    bool followsPlanProposal() const;
    /// Puts the proposal's range and speed into the fields (the "Use the plan's proposal"
    /// button); false without a plan.
    bool applyPlanProposal();

public slots:
    /// Validates and starts the session through ctx.session(). False when refused.
    bool startSession();

protected:
    void changeEvent(QEvent* event) override;
    void showEvent(QShowEvent* event) override;

private:
    void buildUi();
    void retranslateUi();
    void revalidate();
    void onPatientChosen();
    void onSessionPhaseChanged();
    void setEditable(bool editable);
    void reloadPresets();
    void savePreset();
    void loadPreset();
    void deletePreset();
    void updatePatientInfo();
    void readPlanProposal();
    void updatePlanInfo();
    CpmSessionConfig config() const;
    /// The field key and the translated reason for @p issue, which CpmSession::check() found
    /// in @p config (config() of the fields as they are).
    std::pair<QString, QString> reasonOf(const CpmSessionIssue& issue,
                                         const CpmSessionConfig& config) const;
    double allowedLowerDeg() const;
    double allowedUpperDeg() const;
    double allowedMaxSpeed() const;
    bool sessionActive() const;
    void setReason(QLabel* label, const QString& text, bool warning = false);

    AppContext& m_ctx;
    std::optional<Prescription> m_prescription;
    std::optional<Patient> m_patient;
    std::optional<PlanProposal> m_planProposal;
    QString m_planError;
    QMap<QString, QString> m_problems;
    QMap<QString, QString> m_warnings;
    QString m_presetMessage;
    bool m_updating = false;

    QGroupBox* m_patientBox = nullptr;
    QLabel* m_searchLabel = nullptr;
    QLineEdit* m_search = nullptr;
    QLabel* m_patientLabel = nullptr;
    QComboBox* m_patientCombo = nullptr;
    QLabel* m_patientInfo = nullptr;
    QLabel* m_patientReason = nullptr;
    QLabel* m_sideLabel = nullptr;
    QComboBox* m_side = nullptr;

    QGroupBox* m_planBox = nullptr;
    QLabel* m_planInfo = nullptr;
    QLabel* m_planStatus = nullptr;
    QPushButton* m_planApply = nullptr;

    QGroupBox* m_motionBox = nullptr;
    QLabel* m_lowerLabel = nullptr;
    QDoubleSpinBox* m_lower = nullptr;
    QLabel* m_lowerReason = nullptr;
    QLabel* m_upperLabel = nullptr;
    QDoubleSpinBox* m_upper = nullptr;
    QLabel* m_upperReason = nullptr;
    QLabel* m_speedLabel = nullptr;
    QDoubleSpinBox* m_speed = nullptr;
    QLabel* m_speedReason = nullptr;
    QLabel* m_pauseLowerLabel = nullptr;
    QDoubleSpinBox* m_pauseLower = nullptr;
    QLabel* m_pauseLowerReason = nullptr;
    QLabel* m_pauseUpperLabel = nullptr;
    QDoubleSpinBox* m_pauseUpper = nullptr;
    QLabel* m_pauseUpperReason = nullptr;
    QRadioButton* m_byCycles = nullptr;
    QSpinBox* m_cycles = nullptr;
    QLabel* m_cyclesReason = nullptr;
    QRadioButton* m_byDuration = nullptr;
    QDoubleSpinBox* m_duration = nullptr;
    QLabel* m_durationReason = nullptr;
    QLabel* m_warmupLabel = nullptr;
    QSpinBox* m_warmup = nullptr;
    QLabel* m_warmupReason = nullptr;
    QCheckBox* m_restEnabled = nullptr;
    QDoubleSpinBox* m_rest = nullptr;
    QLabel* m_restReason = nullptr;

    QGroupBox* m_presetBox = nullptr;
    QComboBox* m_presetCombo = nullptr;
    QLineEdit* m_presetName = nullptr;
    QLabel* m_presetNameLabel = nullptr;
    QPushButton* m_presetSave = nullptr;
    QPushButton* m_presetLoad = nullptr;
    QPushButton* m_presetDelete = nullptr;
    QLabel* m_presetStatus = nullptr;

    MotionPreview* m_preview = nullptr;
    QLabel* m_summary = nullptr;
    QPushButton* m_start = nullptr;
};

}  // namespace softcpm
