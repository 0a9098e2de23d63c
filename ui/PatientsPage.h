#pragma once
/// @file PatientsPage.h
/// The therapist's patient records: search and list the patients, add or edit one (validated
/// by the RecordStore; its message is shown next to the form), and see and add the patient's
/// prescriptions (newest first). Selecting a patient makes it the context's patient.

#include <QString>
#include <QWidget>
#include <vector>

#include "ui/records/RecordTypes.h"

class QComboBox;
class QDateEdit;
class QDoubleSpinBox;
class QEvent;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;
class QTableWidget;

namespace softcpm {

class AppContext;

/// GUI thread only.
class PatientsPage final : public QWidget {
    Q_OBJECT

public:
    /// Joint ids the records accept, in the order of the form's list.
    static const QStringList& jointIds();

    explicit PatientsPage(AppContext& context, QWidget* parent = nullptr);

    /// Re-reads the list with the current search text (keeps the selection when it is still
    /// listed). GUI thread.
    void reload();
    /// Selects @p patientId in the list and shows it in the form; false when not listed.
    bool selectPatient(qint64 patientId);
    /// The patient shown in the form (0: a new one is being entered).
    qint64 editedPatientId() const { return m_editedId; }
    /// Number of patients listed.
    int patientCount() const;
    /// The message next to the patient form (empty when the last save succeeded).
    QString patientError() const;
    /// The message next to the prescription form.
    QString prescriptionError() const;

public slots:
    /// Clears the form for a new patient.
    void newPatient();
    /// Adds or updates the patient in the form; false (and the reason shown) when refused.
    bool savePatient();
    /// Adds the prescription in the form to the edited patient; false when refused.
    bool addPrescription();
    /// Opens the therapy plan dialog (TherapyPlanDialog) for the prescription chosen in the
    /// list, or the newest one; it is a child of the page, found by findChild(). False when the
    /// patient has no prescription.
    bool editPlan();

protected:
    void changeEvent(QEvent* event) override;

private:
    void buildUi();
    void retranslateUi();
    void updateEnabled();
    void onSelectionChanged();
    void showPatient(const Patient& patient);
    void reloadPrescriptions();
    void showError(QLabel* label, const QString& message);
    QString jointLabel(const QString& joint) const;
    QString sideLabel(const QString& side) const;

    AppContext& m_context;
    qint64 m_editedId = 0;
    std::vector<Patient> m_patients;
    bool m_reloading = false;

    QLabel* m_searchLabel = nullptr;
    QLineEdit* m_search = nullptr;
    QTableWidget* m_list = nullptr;
    QPushButton* m_newButton = nullptr;

    QGroupBox* m_patientBox = nullptr;
    QLabel* m_recordNumberLabel = nullptr;
    QLineEdit* m_recordNumber = nullptr;
    QLabel* m_nameLabel = nullptr;
    QLineEdit* m_name = nullptr;
    QLabel* m_bornLabel = nullptr;
    QDateEdit* m_born = nullptr;
    QLabel* m_jointLabel = nullptr;
    QComboBox* m_joint = nullptr;
    QLabel* m_sideLabel = nullptr;
    QComboBox* m_side = nullptr;
    QLabel* m_notesLabel = nullptr;
    QPlainTextEdit* m_notes = nullptr;
    QLabel* m_patientError = nullptr;
    QPushButton* m_saveButton = nullptr;

    QGroupBox* m_prescriptionBox = nullptr;
    QTableWidget* m_prescriptions = nullptr;
    QLabel* m_lowerLabel = nullptr;
    QDoubleSpinBox* m_lower = nullptr;
    QLabel* m_upperLabel = nullptr;
    QDoubleSpinBox* m_upper = nullptr;
    QLabel* m_speedLabel = nullptr;
    QDoubleSpinBox* m_speed = nullptr;
    QLabel* m_minutesLabel = nullptr;
    QDoubleSpinBox* m_minutes = nullptr;
    QLabel* m_validFromLabel = nullptr;
    QDateEdit* m_validFrom = nullptr;
    QLabel* m_prescriptionNotesLabel = nullptr;
    QLineEdit* m_prescriptionNotes = nullptr;
    QLabel* m_prescriptionError = nullptr;
    QPushButton* m_addPrescriptionButton = nullptr;
    QPushButton* m_planButton = nullptr;
};

}  // namespace softcpm
