#pragma once
/// @file IdentificationWizard.h
/// The engineer's identification of the machine (docs/commissioning.md): asks that no patient
/// is attached, refuses on a device that is not calibrated, outside the machine's range, while
/// a session runs or for anyone but an engineer (naming why), runs the identification through
/// the RigFactory (a ControlEngine under the SafetySupervisor, devices/IdentificationRun.h)
/// on a worker thread with a progress bar and Cancel (a cancel or any fault ends in the safe
/// state), shows each estimate with its uncertainty and fit quality (VAF on held-out data)
/// and the measured-against-model plots, refuses a fit below quality with the reason and
/// stores nothing, and on acceptance stores the model in the machine's device file and
/// writes an audit row.
///
/// The wizard never reads or writes the device: it sends the run (configuration, cancel flag)
/// to the factory on its worker thread and reads back progress and the outcome.
///
/// GUI thread only.

#include <QString>
#include <QTimer>
#include <QWizard>
#include <atomic>
#include <memory>
#include <optional>
#include <thread>

#include "devices/IdentificationRun.h"

class QCheckBox;
class QEvent;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QWizardPage;
class QwtPlot;
class QwtPlotCurve;
class QwtPlotMarker;

namespace softcpm {

class AppContext;

class IdentificationWizard final : public QWizard {
    Q_OBJECT

public:
    enum PageId { SafetyPageId, RunPageId, ResultPageId };

    explicit IdentificationWizard(AppContext& context, QWidget* parent = nullptr);
    ~IdentificationWizard() override;  ///< cancels a run still going and waits for its end

    /// Why the identification cannot start now (role, session, calibration, range, no
    /// patient not confirmed); empty when it can. GUI thread.
    QString refusal() const;
    void setNoPatientAttached(bool confirmed);
    /// Holding angles, comma-separated, in deg (default the plan's -15, 0, 15).
    void setAnglesText(const QString& text);

    /// Starts the run (the Run page does on entry); false with the reason in statusText().
    bool startRun();
    /// Ends a running identification through the session's stop (the safe state); nothing is
    /// stored. GUI thread.
    void cancelRun();
    bool isRunning() const { return m_thread.joinable(); }
    int progressPercent() const;
    /// The outcome of the finished run (nullopt before, or when the device failed to start).
    const std::optional<IdentificationRunOutcome>& outcome() const { return m_outcome; }
    QString statusText() const;

    /// Stores the accepted model in the device file and audits it (Finish does). False with
    /// the reason in statusText() (refused fit, nothing run, write failed). GUI thread.
    bool storeModel();
    /// Points of the measured pressure curve in the valve plot (tests).
    std::size_t valvePlotPoints() const;
    /// The fit table's text, row by row (tests, screenshots).
    QString fitTableText() const;

    bool validateCurrentPage() override;
    int nextId() const override;

signals:
    /// A run ended (with an outcome, or with a start failure).
    void runFinished();

protected:
    void changeEvent(QEvent* event) override;
    void done(int result) override;

private:
    void retranslateUi();
    void refreshRefusal();
    void finishRun(std::optional<IdentificationRunOutcome> outcome, QString error);
    void showResult();
    IdentificationRunConfig configFromPage(QString* problem) const;

    AppContext& m_context;
    std::thread m_thread;
    std::shared_ptr<std::atomic<bool>> m_cancel;
    std::shared_ptr<std::atomic<int>> m_progressPermille;
    QTimer m_progressTimer;
    std::optional<IdentificationRunOutcome> m_outcome;
    QString m_refusal;
    QString m_status;
    bool m_closeWhenStopped = false;
    bool m_stored = false;

    QWizardPage* m_safetyPage = nullptr;
    QLabel* m_safetyText = nullptr;
    QLabel* m_anglesLabel = nullptr;
    QLineEdit* m_angles = nullptr;
    QCheckBox* m_noPatient = nullptr;
    QLabel* m_refusalLabel = nullptr;
    QWizardPage* m_runPage = nullptr;
    QLabel* m_runText = nullptr;
    QProgressBar* m_progress = nullptr;
    QPushButton* m_cancelButton = nullptr;
    QLabel* m_runStatus = nullptr;
    QWizardPage* m_resultPage = nullptr;
    QLabel* m_verdict = nullptr;
    QTableWidget* m_fits = nullptr;
    QwtPlot* m_valvePlot = nullptr;
    QwtPlotCurve* m_valveMeasured = nullptr;
    QwtPlotCurve* m_valveModel = nullptr;
    QwtPlotMarker* m_valveHeldOut = nullptr;
    QwtPlot* m_accelerationPlot = nullptr;
    QwtPlotCurve* m_accelerationMeasured = nullptr;
    QwtPlotCurve* m_accelerationModel = nullptr;
    QwtPlotMarker* m_accelerationHeldOut = nullptr;
};

}  // namespace softcpm
