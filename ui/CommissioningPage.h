#pragma once
/// @file CommissioningPage.h
/// The engineer's commissioning page (docs/commissioning.md): the machine's identified model
/// (from its device file, an identification run in the IdentificationWizard, or a model.json),
/// tuning of the ASTFC, PID and FSMC with stated margins on that model (off the GUI thread,
/// with a progress bar and Cancel), the loop's Bode plot with crossover and margins marked,
/// the tuned gains saved as named gain sets with their predicted margins, the gain sets listed
/// and used for the next session (audited), and the what-if replay (WhatIfPanel) of a recorded
/// session with a candidate set.
///
/// GUI thread only; the tuning runs on a worker thread that the page joins when it goes.

#include <QPointer>
#include <QString>
#include <QTimer>
#include <QWidget>
#include <atomic>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "core/LoopModel.h"
#include "ui/records/RecordTypes.h"

class QDoubleSpinBox;
class QEvent;
class QGroupBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTabWidget;
class QTableWidget;
class QWizard;

namespace softcpm {

class AppContext;
class BodePlot;
class WhatIfPanel;

class CommissioningPage final : public QWidget {
    Q_OBJECT

public:
    explicit CommissioningPage(AppContext& context, QWidget* parent = nullptr);
    ~CommissioningPage() override;  ///< cancels a tuning still running and waits for it

    /// Tuning targets (phase margin deg, gain margin dB, period of the motion s). GUI thread.
    void setTargets(double phaseMarginDeg, double gainMarginDb, double referencePeriodS);
    /// Starts the tuning on the context's identified model on a worker thread (returns at
    /// once). False with the reason in statusText() when it cannot start. GUI thread.
    bool startTuning();
    /// Asks a running tuning to stop; nothing is kept. GUI thread.
    void cancelTuning();
    bool isTuning() const { return m_tuneThread.joinable(); }
    /// The gains of the last finished tuning (empty before, or after a refusal or a cancel).
    const std::vector<TunedGains>& tunedGains() const { return m_tuned; }
    /// Shows the Bode plot of the tuned @p kind. GUI thread.
    void selectController(const QString& kind);
    BodePlot* bodePlot() const { return m_bode; }
    WhatIfPanel* whatIfPanel() const { return m_whatIf; }
    /// The last message (refusals, what was done). GUI thread.
    QString statusText() const;
    /// Progress of the running tuning in percent.
    int tuningProgressPercent() const;

    /// Saves the tuned gains of @p kind as gain set @p name with their predicted margins
    /// (records, audited). False with the reason in statusText(). GUI thread.
    bool saveTunedGainSet(const QString& kind, const QString& name);
    /// Uses the gain set @p name of @p kind for the next session (audited); a set without
    /// predicted margins is checked on the model first (ui/MarginWarning.h). GUI thread.
    bool useGainSet(const QString& kind, const QString& name);
    /// Rows of the gain set table. GUI thread.
    int gainSetRowCount() const;

    /// Opens the identification wizard (engineers, no session running). GUI thread.
    void openIdentificationWizard();
    /// Loads a model.json (or another device file's model) for the tuning and what-if.
    bool loadModelFile(const QString& path);

signals:
    /// A tuning ended: ok false when refused or cancelled (statusText() says which).
    void tuningFinished(bool ok);

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslateUi();
    void refreshModel();
    void refreshEnabled();
    void refreshGainSets();
    void refreshResults();
    void finishTuning(std::vector<TunedGains> gains, QString error, bool cancelled);
    void showStatus(const QString& text, bool error);
    std::optional<GainSet> findGainSet(const QString& kind, const QString& name);

    AppContext& m_context;
    std::vector<TunedGains> m_tuned;
    LoopPlant m_tunedPlant;
    TuningTargets m_tunedTargets;
    std::thread m_tuneThread;
    std::shared_ptr<std::atomic<bool>> m_cancel;
    std::shared_ptr<std::atomic<int>> m_progressPermille;
    QTimer m_progressTimer;
    QPointer<QWizard> m_wizard;

    QTabWidget* m_tabs = nullptr;
    QWidget* m_tuningTab = nullptr;
    QWidget* m_setsTab = nullptr;
    QGroupBox* m_modelBox = nullptr;
    QLabel* m_modelSummary = nullptr;
    QPushButton* m_identifyButton = nullptr;
    QPushButton* m_loadModelButton = nullptr;
    QPushButton* m_storedModelButton = nullptr;
    QGroupBox* m_tuneBox = nullptr;
    QLabel* m_phaseLabel = nullptr;
    QDoubleSpinBox* m_phaseTarget = nullptr;
    QLabel* m_gainLabel = nullptr;
    QDoubleSpinBox* m_gainTarget = nullptr;
    QLabel* m_periodLabel = nullptr;
    QDoubleSpinBox* m_period = nullptr;
    QPushButton* m_tuneButton = nullptr;
    QPushButton* m_cancelButton = nullptr;
    QProgressBar* m_progress = nullptr;
    QTableWidget* m_results = nullptr;
    QLabel* m_setNameLabel = nullptr;
    QLineEdit* m_setName = nullptr;
    QPushButton* m_saveButton = nullptr;
    BodePlot* m_bode = nullptr;
    QTableWidget* m_sets = nullptr;
    QPushButton* m_useSetButton = nullptr;
    QLabel* m_setsHint = nullptr;
    WhatIfPanel* m_whatIf = nullptr;
    QLabel* m_status = nullptr;
};

}  // namespace softcpm
