#pragma once
/// @file TrainingPanel.h
/// Simulation training mode: the trainee chooses the simulated patient of the next session
/// (QSettings "training/patient", read by the setup page) and, during a run, injects events:
/// a disturbance torque pulse, sensor faults, valve faults, a pressure spike, DAQ loss and the
/// patient's stop button. Every button says what the machine should do; a log lists what was
/// injected and what the machine did (from SessionHost::eventArrived). Only on a simulated
/// device.
///
/// GUI thread only.

#include <QMap>
#include <QString>
#include <QStringList>
#include <QWidget>

#include "core/SafetyTypes.h"
#include "devices/FaultInjectingDevice.h"

class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QPlainTextEdit;
class QPushButton;
class QTimer;

namespace softcpm {

class AppContext;

/// What a trainee can inject.
enum class TrainingAction {
    TorquePulse,
    AngleStuck,
    AngleOutOfRange,
    AngleOffset,
    ValveStuck,
    ValveLeak,
    PressureSpike,
    DaqLoss,
    PatientStop,
    ClearFault,
};

class TrainingPanel final : public QWidget {
    Q_OBJECT

public:
    /// The QSettings key of the chosen patient.
    static constexpr const char* kPatientSettingsKey = "training/patient";

    explicit TrainingPanel(AppContext& context, QWidget* parent = nullptr);

    /// The simulated patient for the next session (one of kSimulatedPatients). GUI thread.
    QString patient() const;
    void setPatient(const QString& id);

    /// Injects @p action into the running simulated session. False (and a log line saying why)
    /// when nothing runs or the device is not simulated. GUI thread.
    bool inject(TrainingAction action);
    /// Torque and duration of the next pulse (N*m, s).
    void setPulse(double torqueNm, double durationS);

    /// The log, oldest first. GUI thread.
    QStringList logLines() const { return m_log; }
    /// The tooltip of an action's button: what the machine should do. GUI thread.
    QString expectedReaction(TrainingAction action) const;
    /// The translated label of patient @p id. GUI thread.
    static QString patientLabel(const QString& id);

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslateUi();
    void refreshEnabled();
    void addLog(const QString& line);
    void onEvent(const softcpm::SessionEvent& event);
    QString actionLabel(TrainingAction action) const;
    bool armFault(InjectedFault fault, double parameter);

    AppContext& m_context;
    QStringList m_log;
    InjectedFault m_armed = InjectedFault::None;
    double m_injectedAtS = -1.0;  ///< engine time of the last injection (-1: none pending)
    QTimer* m_pulseTimer = nullptr;
    QTimer* m_stopButtonTimer = nullptr;

    QLabel* m_simulationOnly = nullptr;
    QLabel* m_patientLabel = nullptr;
    QComboBox* m_patientCombo = nullptr;
    QLabel* m_patientHelp = nullptr;
    QGroupBox* m_injectBox = nullptr;
    QLabel* m_torqueLabel = nullptr;
    QDoubleSpinBox* m_torque = nullptr;
    QLabel* m_durationLabel = nullptr;
    QDoubleSpinBox* m_duration = nullptr;
    QLabel* m_offsetLabel = nullptr;
    QDoubleSpinBox* m_offset = nullptr;
    QMap<TrainingAction, QPushButton*> m_buttons;
    QLabel* m_logLabel = nullptr;
    QPlainTextEdit* m_logView = nullptr;
};

}  // namespace softcpm
