// GUI tests of the application shell on the offscreen platform, with a lock-step simulated
// session recorded into a temporary SQLite database: the session runs and feeds the GUI,
// pause/resume, the emergency stop (button and Esc) reaches the safe state and holds the valves,
// acknowledge returns to Idle and closes the record, a recording failure stops the session
// safely with a message, role gates remove pages, the simulation is announced, log off hides
// everything, automatic log-off waits for the session's end, the login dialog, the language
// switch, and every page fitting a 1366x768 screen.

#include <qwt_scale_div.h>
#include <qwt_scale_widget.h>

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QDir>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSignalSpy>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeWidget>
#include <algorithm>
#include <iterator>
#include <memory>
#include <vector>

#include "app/AppRigFactory.h"
#include "ui/AppContext.h"
#include "ui/CalibrationWizard.h"
#include "ui/InactivityWatcher.h"
#include "ui/LanguageManager.h"
#include "ui/LivePlot.h"
#include "ui/LoginDialog.h"
#include "ui/MainWindow.h"
#include "ui/PlotPanel.h"
#include "ui/SessionHost.h"
#include "ui/SessionSetupPage.h"
#include "ui/records/Database.h"
#include "ui/records/RecordStore.h"

using namespace softcpm;

namespace {

const QString kPassword = QStringLiteral("test-password-1");

/// A short session that reaches Running within a few simulated seconds.
SessionRequest shortRequest() {
    SessionRequest r;
    CpmSessionConfig& c = r.session;
    c.lowerDeg = -5.0;
    c.upperDeg = 15.0;
    c.speedDegPerS = 10.0;
    c.pauseLowerS = 0.2;
    c.pauseUpperS = 0.2;
    c.cycles = 2;
    c.prescribedLowerDeg = -20.0;
    c.prescribedUpperDeg = 25.0;
    c.prescribedMaxSpeedDegPerS = 15.0;
    c.restAngleDeg = 0.0;
    return r;
}

}  // namespace

class TestGui : public QObject {
    Q_OBJECT

private:
    std::unique_ptr<QTemporaryDir> m_dir;
    DatabaseLocation m_location;
    std::unique_ptr<LanguageManager> m_languages;
    std::unique_ptr<AppContext> m_ctx;
    std::unique_ptr<MainWindow> m_window;
    User m_admin, m_engineer, m_therapist;
    std::vector<EngineSample> m_samples;

    SessionHost& host() { return m_ctx->session(); }

    /// Starts shortRequest() as the engineer and advances until Running.
    void startRunning() {
        m_ctx->setUser(m_engineer);
        QVERIFY(host().start(shortRequest(), m_engineer, 0));
        QTRY_COMPARE_WITH_TIMEOUT(host().phase(), HostPhase::Running, 10000);
        for (int i = 0; i < 40 && host().state() != SessionState::Running; ++i) {
            host().advance(0.5);
        }
        QCOMPARE(host().state(), SessionState::Running);
    }

    QString sessionStatusInDb(qint64 id) {
        const auto record = m_ctx->records()->session(id);
        return record ? sessionStatusName(record->status) : QStringLiteral("<none>");
    }

    QPushButton* button(const char* name) {
        return m_window->findChild<QPushButton*>(QLatin1String(name));
    }

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("SoftCPM-test"));
        QCoreApplication::setApplicationName(QStringLiteral("test_gui"));
    }

    void init() {
        m_dir = std::make_unique<QTemporaryDir>();
        QVERIFY(m_dir->isValid());
        m_location = DatabaseLocation::parse(m_dir->filePath(QStringLiteral("records.sqlite")));
        auto db = Database::open(m_location);
        {
            RecordStore store(*db);
            m_admin = store.createFirstAdministrator(QStringLiteral("admin"),
                                                     QStringLiteral("Ada Admin"), kPassword);
            m_engineer =
                store.createUser(m_admin, QStringLiteral("erin"), QStringLiteral("Erin Engineer"),
                                 Role::Engineer, kPassword);
            m_therapist =
                store.createUser(m_admin, QStringLiteral("theo"), QStringLiteral("Theo Therapist"),
                                 Role::Therapist, kPassword);
        }
        auto factory = std::make_unique<AppRigFactory>(
            QStringLiteral("sim"), m_dir->filePath(QStringLiteral("device.json")));
        m_ctx = std::make_unique<AppContext>(std::move(db), std::move(factory), true);
        m_languages = std::make_unique<LanguageManager>();
        m_window = std::make_unique<MainWindow>(*m_ctx, *m_languages);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
        m_samples.clear();
        connect(&host(), &SessionHost::samplesArrived, this,
                [this](const std::vector<EngineSample>& s) {
                    m_samples.insert(m_samples.end(), s.begin(), s.end());
                });
    }

    void cleanup() {
        m_window.reset();
        m_ctx.reset();
        m_languages.reset();
        m_dir.reset();
    }

    void announcesSimulation() {
        QVERIFY(m_window->windowTitle().contains(QStringLiteral("SIMULATION")));
        auto* banner = m_window->findChild<QLabel*>(QStringLiteral("simulationBanner"));
        QVERIFY(banner != nullptr);
        QVERIFY(banner->isVisible());
        QVERIFY(banner->text().contains(QStringLiteral("SIMULATION")));
        auto* device = m_window->findChild<QLabel*>(QStringLiteral("deviceLabel"));
        QVERIFY(device->text().contains(QStringLiteral("SIMULATION")));
        // The emergency stop is there even before anyone logs in.
        QVERIFY(button("emergencyStopButton")->isVisible());
    }

    void sessionRunsFeedsTheGuiAndIsRecorded() {
        QSignalSpy started(&host(), &SessionHost::started);
        startRunning();
        QCOMPARE(started.count(), 1);
        QVERIFY(m_samples.size() > 1000);
        // Every tick reaches the GUI, in order.
        for (std::size_t i = 1; i < m_samples.size(); ++i) {
            QCOMPARE(m_samples[i].sequence, m_samples[i - 1].sequence + 1);
        }
        QCOMPARE(m_samples.back().sequence + 1, host().stats().ticks);
        // The live plots of the Session page got every one of them.
        auto* plots = m_window->findChild<PlotPanel*>(QStringLiteral("plotPanel"));
        QVERIFY(plots != nullptr);
        QCOMPARE(plots->plottedSampleCount(), std::uint64_t(m_samples.size()));
        QVERIFY(host().sessionId() > 0);
        QCOMPARE(sessionStatusInDb(host().sessionId()), QStringLiteral("running"));
        auto* state = m_window->findChild<QLabel*>(QStringLiteral("stateLabel"));
        QVERIFY2(state->text().contains(QStringLiteral("Running")), qPrintable(state->text()));
        auto* health = m_window->findChild<QLabel*>(QStringLiteral("healthLabel"));
        QVERIFY(health->text().contains(QStringLiteral("OK")));

        // The whole profile: two cycles, then Done closes the record as completed.
        QSignalSpy ended(&host(), &SessionHost::ended);
        for (int i = 0; i < 60 && host().phase() == HostPhase::Running; ++i) {
            host().advance(1.0);
        }
        QCOMPARE(ended.count(), 1);
        QCOMPARE(ended.at(0).at(0).value<SessionStatus>(), SessionStatus::Completed);
        QCOMPARE(host().cyclesDone(), 2);
        QVERIFY(host().rangeReachedLowDeg() < -4.0);
        QVERIFY(host().rangeReachedHighDeg() > 14.0);
        const auto record = m_ctx->records()->session(host().sessionId());
        QVERIFY(record.has_value());
        QCOMPARE(record->status, SessionStatus::Completed);
        QVERIFY(record->sampleCount > 10000);
        QCOMPARE(record->controllerKind, QStringLiteral("ASTFC"));
        QVERIFY(!record->gains.isEmpty());
        QVERIFY(record->simulation);
        QCOMPARE(record->cpmSettings.value(QStringLiteral("upper_deg")).toDouble(), 15.0);
    }

    void pauseAndResumeFromTheButtonAndF6() {
        startRunning();
        QPushButton* pause = button("pauseButton");
        QVERIFY(pause->isEnabled());
        QTest::mouseClick(pause, Qt::LeftButton);
        host().advance(0.1);
        QCOMPARE(host().state(), SessionState::Paused);
        QVERIFY(pause->text().contains(QStringLiteral("Resume")));
        // Paused brakes the reference to rest (how long depends on the speed at the click,
        // which the GUI's wall-clock refresh makes vary), then holds it: no move over a second.
        for (int i = 0; i < 50; ++i) {
            m_samples.clear();
            host().advance(0.1);
            if (!m_samples.empty() && m_samples.back().loop.referenceVelocityDegPerS == 0.0) {
                break;
            }
        }
        QVERIFY(!m_samples.empty());
        QCOMPARE(m_samples.back().loop.referenceVelocityDegPerS, 0.0);
        m_samples.clear();
        host().advance(1.0);
        QVERIFY(!m_samples.empty());
        QCOMPARE(m_samples.front().loop.referenceDeg, m_samples.back().loop.referenceDeg);
        QTest::keyClick(m_window.get(), Qt::Key_F6);
        host().advance(0.1);
        QCOMPARE(host().state(), SessionState::Running);
        QTest::keyClick(m_window.get(), Qt::Key_F6);
        host().advance(0.1);
        QCOMPARE(host().state(), SessionState::Paused);
        QTest::mouseClick(pause, Qt::LeftButton);
        host().advance(0.1);
        QCOMPARE(host().state(), SessionState::Running);
    }

    void stopWithF8FinishesInOrderAndRecordsStopped() {
        startRunning();
        QSignalSpy ended(&host(), &SessionHost::ended);
        const qint64 id = host().sessionId();
        QTest::keyClick(m_window.get(), Qt::Key_F8);
        host().advance(0.05);
        QCOMPARE(host().state(), SessionState::Finishing);
        for (int i = 0; i < 30 && ended.isEmpty(); ++i) {
            host().advance(0.5);
        }
        QCOMPARE(ended.count(), 1);
        QCOMPARE(ended.at(0).at(0).value<SessionStatus>(), SessionStatus::Stopped);
        QCOMPARE(host().state(), SessionState::Done);
        QCOMPARE(sessionStatusInDb(id), QStringLiteral("stopped"));
        QVERIFY(!button("stopButton")->isEnabled());
    }

    void emergencyStopButtonHoldsTheValvesUntilAcknowledged() {
        startRunning();
        QVERIFY(!button("acknowledgeButton")->isEnabled());
        QTest::mouseClick(button("emergencyStopButton"), Qt::LeftButton);
        host().advance(0.5);
        QCOMPARE(host().state(), SessionState::SafeStop);
        QCOMPARE(host().phase(), HostPhase::Running);  // the engine holds the valves
        // Hold: every SafeStop tick sends the commands of the last tick before it.
        auto first = std::find_if(m_samples.begin(), m_samples.end(), [](const EngineSample& s) {
            return s.state == SessionState::SafeStop;
        });
        QVERIFY(first != m_samples.end() && first != m_samples.begin());
        const ClosedLoopSample before = std::prev(first)->loop;
        int held = 0;
        for (auto it = first; it != m_samples.end(); ++it, ++held) {
            QCOMPARE(it->state, SessionState::SafeStop);
            QCOMPARE(it->loop.commandABar, before.commandABar);
            QCOMPARE(it->loop.commandBBar, before.commandBBar);
        }
        QVERIFY(held > 400);
        QVERIFY(m_window->safetyEventCount() >= 1);
        auto* events = m_window->findChild<QTreeWidget*>(QStringLiteral("safetyEvents"));
        QVERIFY(events->topLevelItem(0)->text(1).contains(QStringLiteral("Emergency")));
        QVERIFY(m_window->message().contains(QStringLiteral("EMERGENCY STOP")));

        // Acknowledge: Idle, the engine stops, the record says aborted.
        QSignalSpy ended(&host(), &SessionHost::ended);
        QVERIFY(button("acknowledgeButton")->isEnabled());
        const qint64 id = host().sessionId();
        QTest::mouseClick(button("acknowledgeButton"), Qt::LeftButton);
        host().advance(0.1);
        QCOMPARE(ended.count(), 1);
        QCOMPARE(ended.at(0).at(0).value<SessionStatus>(), SessionStatus::Aborted);
        QCOMPARE(host().state(), SessionState::Idle);
        QCOMPARE(host().phase(), HostPhase::Ended);
        QCOMPARE(sessionStatusInDb(id), QStringLiteral("aborted"));
    }

    void deviceFailuresAreNamedInWordsInTheEventList() {
        SessionEvent e;
        e.timeS = 12.5;
        e.kind = EventKind::Fault;
        e.fault = FaultKind::DeviceModbusException;
        e.detail.code = 2;
        setFaultDetailText(e.detail, "read");
        e.value = 3;
        e.limit = 3;
        emit host().eventArrived(e);
        auto* events = m_window->findChild<QTreeWidget*>(QStringLiteral("safetyEvents"));
        QVERIFY(events != nullptr && events->topLevelItemCount() >= 1);
        const QString text = events->topLevelItem(events->topLevelItemCount() - 1)->text(2);
        QVERIFY2(
            text.contains(QStringLiteral("Modbus exception")) &&
                text.contains(QStringLiteral("Modbus exception 02 (illegal data address) on read")),
            qPrintable(text));
        QVERIFY2(m_window->message().contains(QStringLiteral("Modbus exception")),
                 qPrintable(m_window->message()));
    }

    void escapeIsAnEmergencyStopFromAnyPage() {
        startRunning();
        QVERIFY(m_window->showPage(QStringLiteral("patientsPage")));
        QTest::keyClick(m_window.get(), Qt::Key_Escape);
        host().advance(0.05);
        QCOMPARE(host().state(), SessionState::SafeStop);
        host().acknowledge();
        host().advance(0.05);
        QCOMPARE(host().phase(), HostPhase::Ended);
    }

    void recordingFailureStopsSafelyAndSaysWhy() {
        startRunning();
        QSignalSpy failed(&host(), &SessionHost::recordingFailed);
        // Another program holds the write lock longer than the busy timeout.
        {
            QSqlDatabase other =
                QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("locker"));
            other.setDatabaseName(m_location.sqlitePath);
            QVERIFY(other.open());
            QSqlQuery lock(other);
            QVERIFY2(lock.exec(QStringLiteral("BEGIN EXCLUSIVE")),
                     qPrintable(lock.lastError().text()));
            for (int i = 0; i < 20 && failed.isEmpty(); ++i) {
                host().advance(0.2);
            }
            QCOMPARE(failed.count(), 1);
            host().advance(0.1);
            QCOMPARE(host().state(), SessionState::SafeStop);
            QVERIFY(lock.exec(QStringLiteral("ROLLBACK")));
            lock.finish();
            other.close();
        }
        QSqlDatabase::removeDatabase(QStringLiteral("locker"));
        QVERIFY(failed.at(0).at(0).toString().contains(QStringLiteral("locked")));
        QVERIFY2(m_window->message().contains(QStringLiteral("Recording failed")),
                 qPrintable(m_window->message()));
        host().acknowledge();
        host().advance(0.1);
        QCOMPARE(host().phase(), HostPhase::Ended);
    }

    void realTimeSessionFeedsTheGuiAndRecordsEverySample() {
        // The clinic's mode: the engine's own 1 kHz thread and the recorder's writer thread.
        SessionHost realTime(m_ctx->factory());
        realTime.setRecords(m_ctx->records(), m_location);
        std::uint64_t received = 0;
        connect(&realTime, &SessionHost::samplesArrived, this,
                [&received](const std::vector<EngineSample>& s) { received += s.size(); });
        QVERIFY(realTime.start(shortRequest(), m_engineer, 0));
        QTRY_COMPARE_WITH_TIMEOUT(realTime.phase(), HostPhase::Running, 10000);
        QTRY_VERIFY_WITH_TIMEOUT(realTime.stats().ticks > 1500, 10000);
        QVERIFY(received > 1000);
        QVERIFY(realTime.emergencyStop());
        QTRY_COMPARE_WITH_TIMEOUT(realTime.state(), SessionState::SafeStop, 3000);
        QVERIFY(realTime.acknowledge());
        QTRY_COMPARE_WITH_TIMEOUT(realTime.phase(), HostPhase::Ended, 3000);
        const std::optional<RecorderStats> stats = realTime.recorderStats();
        QVERIFY(stats.has_value());
        const auto record = m_ctx->records()->session(realTime.sessionId());
        QVERIFY(record.has_value());
        QCOMPARE(record->status, SessionStatus::Aborted);
        QCOMPARE(std::uint64_t(record->sampleCount), stats->samplesCommitted);
        QVERIFY(stats->samplesCommitted > 1500);
        QCOMPARE(stats->sequenceGaps, std::uint64_t(0));
    }

    void roleGatesRemoveAndRestorePages() {
        m_ctx->setUser(m_therapist);
        QStringList titles = m_window->pageTitles();
        QVERIFY2(titles.contains(QStringLiteral("Session")), qPrintable(titles.join(',')));
        QVERIFY(!titles.contains(QStringLiteral("Engineering")));
        QVERIFY(!titles.contains(QStringLiteral("Users")));
        QVERIFY(!titles.contains(QStringLiteral("Audit")));
        QVERIFY(titles.contains(QStringLiteral("Training")));  // simulated device
        QVERIFY(m_window->page(QStringLiteral("engineeringPage")) == nullptr);
        QVERIFY(m_window->findChild<QWidget*>(QStringLiteral("usersPage")) == nullptr);
        QVERIFY(m_window->findChild<QWidget*>(QStringLiteral("engineeringPage")) == nullptr);
        QVERIFY(m_window->calibrateAction() == nullptr);
        QVERIFY(!m_window->actions().contains(
            m_window->findChild<QAction*>(QStringLiteral("calibrateAction"))));

        m_ctx->setUser(m_engineer);
        titles = m_window->pageTitles();
        QVERIFY(titles.contains(QStringLiteral("Engineering")));
        QVERIFY(!titles.contains(QStringLiteral("Users")));
        QVERIFY(m_window->page(QStringLiteral("engineeringPage")) != nullptr);
        QVERIFY(m_window->calibrateAction() != nullptr);
        QVERIFY(m_window->findChild<QWidget*>(QStringLiteral("calibrateButton"))->isVisible());
        m_window->calibrateAction()->trigger();
        auto* wizard = m_window->findChild<CalibrationWizard*>();
        QVERIFY(wizard != nullptr);
        QTRY_VERIFY(wizard->isVisible());
        wizard->reject();

        m_ctx->setUser(m_admin);
        titles = m_window->pageTitles();
        QVERIFY(titles.contains(QStringLiteral("Engineering")));
        QVERIFY(titles.contains(QStringLiteral("Users")));
        QVERIFY(m_window->page(QStringLiteral("usersPage")) != nullptr);

        m_ctx->setUser(m_therapist);
        QVERIFY(!m_window->pageTitles().contains(QStringLiteral("Engineering")));
    }

    void logOffHidesEverythingButTheEmergencyStop() {
        m_ctx->setUser(m_engineer);
        QVERIFY(!m_window->pageTitles().isEmpty());
        QVERIFY(m_window->logOff());
        QVERIFY(!m_ctx->user().has_value());
        QVERIFY(m_window->pageTitles().isEmpty());
        QVERIFY(m_window->findChild<QWidget*>(QStringLiteral("sessionPage")) == nullptr);
        QVERIFY(m_window->findChild<QWidget*>(QStringLiteral("loggedOffPage"))->isVisible());
        QVERIFY(!button("logOffButton")->isVisible());
        QVERIFY(button("emergencyStopButton")->isVisible());

        // No log off while a session runs.
        startRunning();
        QVERIFY(!m_window->logOff());
        QVERIFY(m_ctx->user().has_value());
        QVERIFY(m_window->message().contains(QStringLiteral("stop it")));
    }

    void autoLogoffAfterInactivityButNeverDuringASession() {
        InactivityWatcher watcher(*m_ctx);
        m_ctx->settings().setValue(QStringLiteral("security/auto_logoff_minutes"), 7);
        watcher.setTimeoutOverrideMs(-1);
        QCOMPARE(watcher.timeoutMs(), 7 * 60 * 1000);
        m_ctx->settings().setValue(QStringLiteral("security/auto_logoff_minutes"), 0);
        QCOMPARE(watcher.timeoutMs(), 0);  // never
        m_ctx->settings().remove(QStringLiteral("security/auto_logoff_minutes"));
        QCOMPARE(watcher.timeoutMs(), 15 * 60 * 1000);

        watcher.setTimeoutOverrideMs(300);
        QSignalSpy loggedOff(&watcher, &InactivityWatcher::loggedOff);
        m_ctx->setUser(m_therapist);
        // Input keeps the user logged in.
        for (int i = 0; i < 6; ++i) {
            QTest::qWait(100);
            QTest::mouseMove(m_window.get(), QPoint(20 + i, 20));
        }
        QVERIFY(m_ctx->user().has_value());
        QTRY_VERIFY_WITH_TIMEOUT(!m_ctx->user().has_value(), 3000);
        QCOMPARE(loggedOff.count(), 1);
        QVERIFY(m_window->pageTitles().isEmpty());

        // During a session the log-off waits for its end.
        m_ctx->setUser(m_engineer);
        startRunning();
        QTRY_VERIFY_WITH_TIMEOUT(watcher.isLogoffPending(), 3000);
        QVERIFY(m_ctx->user().has_value());
        host().emergencyStop();
        host().advance(0.1);
        host().acknowledge();
        host().advance(0.1);
        QCOMPARE(host().phase(), HostPhase::Ended);
        QVERIFY(!m_ctx->user().has_value());
        QCOMPARE(loggedOff.count(), 2);
    }

    void loginDialogCreatesTheFirstAdministratorThenLogsIn() {
        QTemporaryDir dir;
        auto db = Database::open(DatabaseLocation::parse(dir.filePath(QStringLiteral("x.db"))));
        RecordStore store(*db);
        {
            LoginDialog first(store);
            QVERIFY(first.isFirstAdministratorForm());
            first.findChild<QLineEdit*>(QStringLiteral("loginEdit"))
                ->setText(QStringLiteral("boss"));
            first.findChild<QLineEdit*>(QStringLiteral("fullNameEdit"))
                ->setText(QStringLiteral("Big Boss"));
            first.findChild<QLineEdit*>(QStringLiteral("passwordEdit"))->setText(kPassword);
            first.findChild<QLineEdit*>(QStringLiteral("repeatPasswordEdit"))
                ->setText(QStringLiteral("different-1"));
            first.submit();
            QVERIFY(first.errorText().contains(QStringLiteral("Repeat password")));
            QVERIFY(!first.user().has_value());
            first.findChild<QLineEdit*>(QStringLiteral("repeatPasswordEdit"))->setText(kPassword);
            first.submit();
            QVERIFY(first.user().has_value());
            QCOMPARE(first.user()->role, Role::Administrator);
            QCOMPARE(first.result(), int(QDialog::Accepted));
        }
        LoginDialog login(store);
        QVERIFY(!login.isFirstAdministratorForm());
        login.findChild<QLineEdit*>(QStringLiteral("loginEdit"))->setText(QStringLiteral("boss"));
        login.findChild<QLineEdit*>(QStringLiteral("passwordEdit"))
            ->setText(QStringLiteral("wrong-password"));
        login.submit();
        QVERIFY(!login.user().has_value());
        QVERIFY(!login.errorText().isEmpty());
        login.findChild<QLineEdit*>(QStringLiteral("passwordEdit"))->setText(kPassword);
        login.submit();
        QVERIFY(login.user().has_value());
        QCOMPARE(login.user()->login, QStringLiteral("boss"));
    }

    void languageSwitchChangesVisibleText() {
        m_ctx->setUser(m_engineer);
        QPushButton* estop = button("emergencyStopButton");
        const QString english = estop->text();
        const QString englishTitle = m_window->pageTitles().join(',');
        if (!m_languages->setLanguage(QStringLiteral("de"))) {
            QSKIP("no German translation compiled in");
        }
        QCoreApplication::processEvents();
        const QString german = estop->text();
        const QString germanTitle = m_window->pageTitles().join(',');
        QVERIFY2(german != english || germanTitle != englishTitle,
                 qPrintable(german + QLatin1Char('|') + germanTitle));
        QVERIFY(m_languages->setLanguage(QStringLiteral("en")));
        QCoreApplication::processEvents();
        QCOMPARE(estop->text(), english);
    }

    /// Issue 13, item 7: at 1680x1050 the session setup page shows everything without
    /// scrolling; every page fits a 1366x768 laptop (a window of 1366x700 leaves room for a
    /// title bar and a panel) in English and in German, the longer language, with and without
    /// the engineer curves; there the four plots need no scrolling (the seven may scroll), no
    /// plot's axis title is cut and no tick labels touch.
    void everyPageFitsASmallLaptopScreen() {
        // Idle, as the therapist sets a session up: at 1680x1050 nothing on the setup page scrolls.
        m_ctx->setUser(m_engineer);
        m_window->resize(1680, 1050);
        m_window->showPage(QStringLiteral("sessionPage"));
        QCoreApplication::processEvents();
        auto* setupScroll = m_window->findChild<SessionSetupPage*>()->findChild<QScrollArea*>();
        QVERIFY(setupScroll != nullptr);
        QVERIFY2(setupScroll->verticalScrollBar()->maximum() == 0,
                 qPrintable(QStringLiteral("the setup page scrolls by %1 px in a %2 px view")
                                .arg(setupScroll->verticalScrollBar()->maximum())
                                .arg(setupScroll->viewport()->height())));

        startRunning();
        auto* plotPanel = m_window->findChild<PlotPanel*>();
        QVERIFY(plotPanel != nullptr);
        for (const QString& language : {QStringLiteral("en"), QStringLiteral("de")}) {
            QVERIFY(m_languages->setLanguage(language));
            for (const bool engineerCurves : {false, true}) {
                plotPanel->setEngineerCurvesVisible(engineerCurves);
                QCoreApplication::processEvents();
                const QSize minimum = m_window->minimumSizeHint();
                QVERIFY2(minimum.width() <= 1366 && minimum.height() <= 700,
                         qPrintable(QStringLiteral("%1, engineer curves %2: minimum %3x%4")
                                        .arg(language)
                                        .arg(engineerCurves)
                                        .arg(minimum.width())
                                        .arg(minimum.height())));
                m_window->resize(1366, 700);
                m_window->showPage(QStringLiteral("sessionPage"));
                QCoreApplication::processEvents();
                QCOMPARE(m_window->size(), QSize(1366, 700));
                // The four plots fit without scrolling; the seven may scroll, at full height each.
                if (!engineerCurves) {
                    QCOMPARE(plotPanel->findChild<QScrollArea*>(QStringLiteral("plotScroll"))
                                 ->verticalScrollBar()
                                 ->maximum(),
                             0);
                }
                for (LivePlot* plot : plotPanel->plots()) {
                    if (!plot->isVisible()) continue;
                    const QString where = language + QLatin1Char(' ') + plot->objectName();
                    const int canvasHeight = plot->canvas()->height();
                    const QFontMetrics metrics(plot->axisWidget(QwtAxis::YLeft)->font());
                    const QString title = plot->shownYAxisTitle();
                    QVERIFY2(
                        metrics.horizontalAdvance(title) <= canvasHeight,
                        qPrintable(where +
                                   QStringLiteral(": '%1' in %2 px").arg(title).arg(canvasHeight)));
                    const auto ticks =
                        plot->axisScaleDiv(QwtAxis::YLeft).ticks(QwtScaleDiv::MajorTick);
                    if (ticks.size() > 1) {
                        const double spacing =
                            canvasHeight * (ticks.back() - ticks.front()) /
                            (plot->axisScaleDiv(QwtAxis::YLeft).range() * (ticks.size() - 1));
                        QVERIFY2(spacing >= metrics.height(),
                                 qPrintable(where + QStringLiteral(": %1 labels %2 px apart")
                                                        .arg(ticks.size())
                                                        .arg(spacing)));
                    }
                }
            }
        }
        plotPanel->setEngineerCurvesVisible(false);
        QVERIFY(m_languages->setLanguage(QStringLiteral("en")));
    }

    void screenshotOfARunningSession() {
        startRunning();
        host().advance(2.0);
        m_window->resize(1400, 900);
        QCoreApplication::processEvents();
        const QImage image = m_window->grab().toImage();
        QVERIFY(!image.isNull());
        const QString out = QDir::temp().filePath(QStringLiteral("softcpm-test_gui-main.png"));
        QVERIFY(image.save(out));
        qInfo("screenshot: %s", qPrintable(out));
    }
};

QTEST_MAIN(TestGui)
#include "test_gui.moc"
