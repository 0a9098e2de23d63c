#pragma once
/// @file SessionsPage.h
/// The recorded sessions: those of the context's patient (or the most recent of all), with
/// start, duration, user, device (simulations marked), controller, status (interrupted and
/// aborted coloured), range reached and RMS error. Exports a session's CSV/JSON files or its
/// PDF report, imports a samples.csv for replay, and (administrators) archives old sessions'
/// samples and restores them; that work runs on a worker thread with
/// its own database connection while a busy indicator shows, so the GUI never freezes. The
/// patient's progress across sessions is the second tab (ProgressView).

#include <QPointer>
#include <QString>
#include <QWidget>
#include <functional>
#include <thread>
#include <vector>

#include "ui/records/RecordTypes.h"

class QCheckBox;
class QDate;
class QEvent;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QTabWidget;

namespace softcpm {

class AppContext;
class ProgressView;
class ReplayPlotWindow;

/// GUI thread only.
class SessionsPage final : public QWidget {
    Q_OBJECT

public:
    explicit SessionsPage(AppContext& context, QWidget* parent = nullptr);
    ~SessionsPage() override;  ///< waits for a running export (database work only)

    /// Re-reads the list (keeps the selected session when it is still listed).
    void reload();
    int sessionCount() const;
    /// Selects @p sessionId; false when it is not listed.
    bool selectSession(qint64 sessionId);
    /// 0 when none is selected.
    qint64 selectedSessionId() const;

    /// True while an export, report or import runs on the worker.
    bool isBusy() const { return m_busy; }
    /// The line under the buttons: what runs, what was done, or why it failed.
    QString statusText() const;
    /// The bar's value in per mille while a job reports its progress, -1 while it is only busy.
    int progressPerMille() const;
    /// True when the last background job ran on a thread other than the GUI thread (tests).
    bool lastJobRanOffGuiThread() const { return m_lastJobOffGuiThread; }
    /// The replay window opened last (nullptr when closed or none).
    ReplayPlotWindow* replayWindow() const { return m_replay; }

public slots:
    /// Writes samples.csv, events.csv and session.json of the selected session into @p dir
    /// (empty: asks for a folder). Returns at once; false when nothing was started.
    bool exportSelected(const QString& dir = QString());
    /// Writes the selected session's PDF report to @p path (empty: asks). Returns at once.
    bool writeReport(const QString& path = QString());
    /// Reads @p path (empty: asks) as a samples.csv and opens a replay window; a malformed
    /// file is refused with its line and column in the status line. Returns at once.
    bool importForReplay(const QString& path = QString());
    /// Administrators: moves the samples of every ended session started before @p before into
    /// one archive file each in @p dir (invalid/empty: asks, and asks to confirm), on the
    /// worker with the progress in the bar (SessionArchive.h). Returns at once.
    bool archiveSessionsBefore(const QDate& before = QDate(), const QString& dir = QString());
    /// Administrators: puts the samples of the archive file @p file (empty: asks) back.
    bool restoreFromArchive(const QString& file = QString());

signals:
    /// A background job ended (@p ok false: statusText() says why).
    void jobFinished(bool ok);
    /// A running export reported how far it is (0..1000, per mille of its work).
    void progressChanged(int perMille);

protected:
    void changeEvent(QEvent* event) override;
    void showEvent(QShowEvent* event) override;

private:
    /// What runs on the GUI thread when the worker is done.
    using Continuation = std::function<void()>;

    void buildUi();
    void retranslateUi();
    void updateEnabled();
    /// Runs @p work on a worker thread; its returned continuation (or the error) then runs on
    /// the GUI thread. False when a job runs already.
    bool startJob(const QString& busyText, std::function<Continuation()> work);
    void finishJob(bool ok, const QString& message);
    /// Any thread (the worker): shows @p done of @p total in the bar.
    void reportProgress(qint64 done, qint64 total);
    void setStatus(const QString& text, bool error);

    AppContext& m_context;
    std::vector<SessionRecord> m_sessions;
    std::thread m_worker;
    bool m_busy = false;
    bool m_lastJobOffGuiThread = false;
    QString m_status;
    bool m_statusIsError = false;
    QPointer<ReplayPlotWindow> m_replay;

    QTabWidget* m_tabs = nullptr;
    QWidget* m_listTab = nullptr;
    QLabel* m_title = nullptr;
    QCheckBox* m_allSessions = nullptr;
    QTableWidget* m_table = nullptr;
    QPushButton* m_exportButton = nullptr;
    QPushButton* m_reportButton = nullptr;
    QPushButton* m_importButton = nullptr;
    QPushButton* m_archiveButton = nullptr;
    QPushButton* m_restoreButton = nullptr;
    QProgressBar* m_busyBar = nullptr;
    QLabel* m_statusLabel = nullptr;
    ProgressView* m_progress = nullptr;
};

}  // namespace softcpm
