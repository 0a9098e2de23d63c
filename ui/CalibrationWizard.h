#pragma once
/// @file CalibrationWizard.h
/// Two-point calibration of one analog input (angle, pressure a or pressure b): the engineer
/// brings the channel to a known value, types it and captures the averaged raw volts (about
/// 0.5 s of readings, on a timer), does the same at a second value, sees the new gain and
/// offset beside the old ones and saves them into the device config file; the change is
/// audited. Refuses to run while a session runs.
///
/// The wizard never reads or writes the device itself: it puts the factory's calibration
/// device under a ControlEngine with a SafetySupervisor (machine range, pressure limits,
/// device errors and timeouts, the GUI heartbeat) and runs a CalibrationMode on it. Holding
/// the valves is a ModeRequest through the engine's command channel; the raw volts come back
/// through the mode's ring. On hardware the engine runs its real-time thread and this wizard
/// sends the heartbeat; a lock-step simulator is stepped by the wizard's timer (10 ticks of
/// 1 ms per 10 ms). A fault ends the calibration in the safe state with its cause shown.
///
/// GUI thread only.

#include <QWizard>
#include <memory>
#include <optional>

#include "devices/Calibration.h"
#include "devices/JointDevice.h"

class QButtonGroup;
class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QRadioButton;
class QTimer;
class QWizardPage;

namespace softcpm {

class AppContext;

/// The analog inputs the wizard calibrates.
enum class CalibrationChannel { Angle = 0, PressureA = 1, PressureB = 2 };

class CalibrationWizard final : public QWizard {
    Q_OBJECT

public:
    enum PageId { ChannelPageId, FirstPointPageId, SecondPointPageId, ResultPageId };
    /// Readings averaged per capture (one every kCapturePeriodMs: 0.5 s).
    static constexpr int kCaptureSamples = 50;
    static constexpr int kCapturePeriodMs = 10;
    /// Points closer than this in raw volts give a line dominated by noise and quantisation
    /// (0.2 V: 7 deg of the default angle line, 0.2 bar of a pressure).
    static constexpr double kMinRawSeparationV = 0.2;

    explicit CalibrationWizard(AppContext& context, QWidget* parent = nullptr);
    ~CalibrationWizard() override;

    /// Why the wizard cannot calibrate now (session running, no engineer, device failed);
    /// empty when it can. GUI thread.
    QString refusal() const { return m_refusal; }

    CalibrationChannel channel() const { return m_channel; }
    void setChannel(CalibrationChannel channel);
    /// "angle", "pressure_a", "pressure_b" (audit log and device file keys). Any thread.
    static QString channelKey(CalibrationChannel channel);

    /// The known physical value of point 1 or 2 (deg or bar). GUI thread.
    void setKnownValue(int point, double value);
    double knownValue(int point) const;
    /// Starts averaging raw readings for point 1 or 2 (returns at once). GUI thread.
    void startCapture(int point);
    bool isCapturing() const { return m_capturePoint != 0; }
    /// The averaged raw volts of point 1 or 2, once captured.
    std::optional<double> capturedRaw(int point) const;

    /// Training/commissioning aid: the engine holds both valve commands (bar, kept within the
    /// supply) so the joint moves to a new angle or a muscle to a known pressure; false holds
    /// the pressures the valves have then. GUI thread.
    void setValveDrive(bool enabled, double pressureABar, double pressureBBar);

    /// The calibration in use for the chosen channel and the one the two points give (nullopt
    /// with resultProblem() when the points cannot give one). GUI thread.
    LinearCalibration oldCalibration() const;
    std::optional<LinearCalibration> newCalibration() const;
    QString resultProblem() const { return m_resultProblem; }

    /// Stores the new calibration (device config file and audit log). False with the reason
    /// in lastError(). Finish calls it. GUI thread.
    bool save();
    QString lastError() const { return m_lastError; }

    bool validateCurrentPage() override;

signals:
    /// A capture finished (ok false: the device gave no raw reading; see lastError()).
    void captureFinished(int point, bool ok);

protected:
    void changeEvent(QEvent* event) override;
    void done(int result) override;

private:
    struct PointWidgets {
        QWizardPage* page = nullptr;
        QLabel* instructions = nullptr;
        QLabel* valueLabel = nullptr;
        QDoubleSpinBox* value = nullptr;
        QPushButton* capture = nullptr;
        QProgressBar* progress = nullptr;
        QLabel* result = nullptr;
        std::optional<double> raw;
    };

    void retranslateUi();
    void openDevice();
    void closeDevice();
    void refuse(const QString& reason);
    void onTimer();
    /// Drains the engine's rings; false (and the wizard refused) when the supervisor stopped.
    bool followEngine(bool* freshRaw);
    void finishCapture(bool ok);
    void updateChannelTexts();
    void updateResult();
    void updateLive();
    double rawOf(const JointRawReading& raw) const;
    QString unit() const;
    /// fromTwoPoints plus the wizard's minimum separation; empty when @p out was set.
    QString computeCalibration(LinearCalibration& out) const;
    PointWidgets& point(int index) { return index == 1 ? m_first : m_second; }
    const PointWidgets& point(int index) const { return index == 1 ? m_first : m_second; }

    AppContext& m_context;
    struct Rig;  // the device under the engine and its calibration mode
    std::unique_ptr<Rig> m_rig;
    bool m_active = false;
    JointRawReading m_latestRaw;  ///< the newest raw volts the engine published
    QString m_refusal;
    QString m_lastError;
    QString m_resultProblem;
    CalibrationChannel m_channel = CalibrationChannel::Angle;
    JointCalibration m_oldCalibration;
    QTimer* m_timer = nullptr;
    int m_tick = 0;

    int m_capturePoint = 0;  ///< 0: not capturing
    int m_captureCount = 0;
    double m_captureSum = 0.0;
    double m_captureSumSquares = 0.0;

    bool m_driving = false;

    // Channel page.
    QWizardPage* m_channelPage = nullptr;
    QLabel* m_channelIntro = nullptr;
    QLabel* m_refusalLabel = nullptr;
    QButtonGroup* m_channelGroup = nullptr;
    QRadioButton* m_angleButton = nullptr;
    QRadioButton* m_pressureAButton = nullptr;
    QRadioButton* m_pressureBButton = nullptr;
    QLabel* m_currentCalibration = nullptr;
    // Points.
    PointWidgets m_first;
    PointWidgets m_second;
    // Result page.
    QWizardPage* m_resultPage = nullptr;
    QLabel* m_resultLabel = nullptr;
    // Side widget: live raw value and the valve drive.
    QLabel* m_liveLabel = nullptr;
    QCheckBox* m_driveCheck = nullptr;
    QLabel* m_driveALabel = nullptr;
    QDoubleSpinBox* m_driveA = nullptr;
    QLabel* m_driveBLabel = nullptr;
    QDoubleSpinBox* m_driveB = nullptr;
};

}  // namespace softcpm
