#pragma once
/// @file WhatIfPanel.h
/// The what-if replay in the GUI (docs/commissioning.md, devices/WhatIfReplay.h): a recorded
/// session's motion, from the records database or a samples.csv, is re-run on the identified
/// plant with a candidate gain set, and the replayed angle is plotted beside the recorded one
/// with a table of RMS, 95th-percentile and maximum error, before the engineer applies the
/// gains. The replay is a simulation only (it never touches a device) and runs on a worker
/// thread that the panel joins when it goes.
///
/// GUI thread only, except motionFromSamples().

#include <QString>
#include <QWidget>
#include <atomic>
#include <cstddef>
#include <optional>
#include <thread>
#include <vector>

#include "devices/WhatIfReplay.h"
#include "ui/records/SampleSchema.h"

class QComboBox;
class QEvent;
class QLabel;
class QPushButton;
class QTableWidget;
class QwtPlot;
class QwtPlotCurve;

namespace softcpm {

class AppContext;

class WhatIfPanel final : public QWidget {
    Q_OBJECT

public:
    explicit WhatIfPanel(AppContext& context, QWidget* parent = nullptr);
    ~WhatIfPanel() override;  ///< waits for a replay still running

    /// The running part of a session's samples at its fixed period; nullopt with the reason
    /// in @p problem (fewer than 1000 running samples, or not evenly spaced at 0.1 to 10 ms).
    /// Any thread (softcpm-cli whatif uses it too).
    static std::optional<RecordedMotion> motionFromSamples(
        const std::vector<RecordedSample>& samples, QString* problem);

    /// Takes the motion of a samples.csv (export or softcpm-cli session). GUI thread.
    bool loadSamplesFile(const QString& path);
    /// Takes the motion of recorded session @p sessionId from the records. GUI thread.
    bool loadSession(qint64 sessionId);
    /// Replays the motion with gain set @p gainSetName of @p kind on the identified plant
    /// (returns at once; replayFinished when done). False with the reason in statusText().
    bool startReplay(const QString& kind, const QString& gainSetName);
    bool isReplaying() const { return m_thread.joinable(); }
    const std::optional<WhatIfResult>& result() const { return m_result; }
    /// Points of the recorded and the replayed angle curves (tests).
    std::size_t recordedPointCount() const;
    std::size_t replayPointCount() const;
    /// The metrics table's cell (row 0 recorded, 1 replay; column 0 RMS, 1 p95, 2 max).
    QString metricText(int row, int column) const;
    QString statusText() const;

    /// Re-reads the gain sets and sessions of the records. GUI thread.
    void refreshGainSets();
    void refreshSessions();

signals:
    void replayFinished(bool ok);

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslateUi();
    void refreshEnabled();
    void setMotion(RecordedMotion motion, const QString& source);
    void finishReplay(std::optional<WhatIfResult> result, QString error);
    void showStatus(const QString& text, bool error);
    void plotMotion();

    AppContext& m_context;
    std::optional<RecordedMotion> m_motion;
    QString m_motionSource;
    std::optional<WhatIfResult> m_result;
    QString m_candidate;
    std::thread m_thread;

    QLabel* m_sessionLabel = nullptr;
    QComboBox* m_sessions = nullptr;
    QPushButton* m_loadSessionButton = nullptr;
    QPushButton* m_loadFileButton = nullptr;
    QLabel* m_motionLabel = nullptr;
    QLabel* m_setLabel = nullptr;
    QComboBox* m_sets = nullptr;
    QPushButton* m_replayButton = nullptr;
    QwtPlot* m_plot = nullptr;
    QwtPlotCurve* m_reference = nullptr;
    QwtPlotCurve* m_recorded = nullptr;
    QwtPlotCurve* m_replay = nullptr;
    QTableWidget* m_metrics = nullptr;
    QLabel* m_status = nullptr;
};

}  // namespace softcpm
