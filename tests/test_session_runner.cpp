// The one session runner (ui/session/SessionRunner.h) that the GUI's SessionHost and
// softcpm-cli session both use: a recorded session on the simulated joint runs to completion
// and is closed with its metrics; a recording failure puts the session in its safe state and
// closes it aborted with the cause; a device that refuses to activate starts nothing and says
// why; a recorder that cannot start closes the record aborted with the cause. And the one
// device-spec parser that the CLI, the settings dialog and the factory share.

#include <gtest/gtest.h>

#include "RecordsTestSupport.h"

#include <QCoreApplication>
#include <QEventLoop>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QTimer>
#include <QTranslator>
#include <memory>
#include <optional>

#include "app/AppRigFactory.h"
#include "devices/JointDevice.h"
#include "ui/SettingsDialog.h"
#include "ui/records/Database.h"
#include "ui/records/RecordStore.h"
#include "ui/session/DeviceSpec.h"
#include "ui/session/SessionRunner.h"

using namespace softcpm;

namespace {

void ensureApplication() {
    static int argc = 1;
    static char name[] = "test_session_runner";
    static char* argv[] = {name, nullptr};
    static QCoreApplication* app =
        QCoreApplication::instance() != nullptr ? nullptr : new QCoreApplication(argc, argv);
    (void)app;
}

/// A device that configures but cannot be activated (a valve driver without power).
class UnpoweredDevice final : public JointDevice {
public:
    std::string name() const override { return "UNPOWERED"; }
    bool isSimulation() const noexcept override { return true; }
    bool configure(std::string*) override { return true; }
    bool activate(std::string* error) override {
        *error = "the valve driver has no power";
        return false;
    }
    bool read(JointReading&) noexcept override { return false; }
    bool write(const JointCommand&) noexcept override { return false; }
    void deactivate() noexcept override {}
};

/// The app's factory on the simulated joint; optionally hands out the unpowered device.
class TestRigFactory final : public RigFactory {
public:
    bool unpowered = false;

    QString deviceName() const override { return m_inner.deviceName(); }
    bool isSimulation() const override { return true; }
    QString deviceSpec() const override { return m_inner.deviceSpec(); }
    QString setDeviceSpec(const QString& spec) override { return m_inner.setDeviceSpec(spec); }
    QStringList controllerKinds() const override { return m_inner.controllerKinds(); }
    std::unique_ptr<Controller> makeController(const QString& kind) const override {
        return m_inner.makeController(kind);
    }
    SessionRig makeRig(const SessionRequest& request) const override {
        SessionRig rig = m_inner.makeRig(request);
        if (unpowered) {
            rig.device = std::make_unique<DeviceHandle>(std::make_unique<UnpoweredDevice>());
        }
        return rig;
    }
    std::unique_ptr<DeviceHandle> makeCalibrationDevice() const override {
        return m_inner.makeCalibrationDevice();
    }
    JointCalibration calibration() const override { return {}; }
    QString calibrationPath() const override { return {}; }
    QString saveCalibration(const JointCalibration&) override { return QStringLiteral("no"); }

private:
    AppRigFactory m_inner{QStringLiteral("sim"), QString(), AppRigFactory::ConfigFile::AsGiven};
};

SessionRequest shortRequest() {
    SessionRequest r;
    CpmSessionConfig& c = r.session;
    c.lowerDeg = -10.0;
    c.upperDeg = 10.0;
    c.speedDegPerS = 10.0;
    c.cycles = 1;
    c.restAngleDeg = 0.0;
    c.prescribedLowerDeg = -25.0;
    c.prescribedUpperDeg = 25.0;
    c.prescribedMaxSpeedDegPerS = 30.0;
    r.seed = 5;
    return r;
}

/// Lock-step as the GUI runs it on a loaded machine (a preempted read is no device timeout).
SessionRunnerOptions lockStep() {
    SessionRunnerOptions o;
    o.realTime = false;
    o.minDeviceTimeoutS = 1.0;
    return o;
}

class SessionRunnerTest : public ::testing::Test {
protected:
    void SetUp() override {
        ensureApplication();
        ASSERT_TRUE(m_dir.isValid());
        m_location = DatabaseLocation::parse(m_dir.filePath(QStringLiteral("records.sqlite")));
        m_db = Database::open(m_location);
        m_store.emplace(*m_db);
        m_user = test_support::insertScratchTherapist(*m_db, QStringLiteral("runner"));
    }

    SessionRecordsTarget target() { return {&*m_store, m_location, m_user, 0, std::nullopt}; }

    /// Steps the engine in lock-step, as the shells do, until the session ended or @p stop.
    template <class Stop>
    void runUntilEnded(SessionRunner& runner, double maxS, Stop stop) {
        EngineSample sample;
        while (runner.engine().timeS() < maxS && !stop()) {
            const SessionState s = runner.session().state();
            if (s == SessionState::Done || s == SessionState::SafeStop) {
                break;
            }
            runner.advanceLockStep(100);
            while (runner.engine().guiRing().tryPop(sample)) {
            }
        }
    }

    QVariant scalar(const QString& sql, qint64 sessionId) {
        QSqlQuery q(m_db->sql());
        EXPECT_TRUE(q.prepare(sql));
        q.addBindValue(sessionId);
        EXPECT_TRUE(q.exec());
        return q.next() ? q.value(0) : QVariant();
    }

    QTemporaryDir m_dir;
    DatabaseLocation m_location;
    std::unique_ptr<Database> m_db;
    std::optional<RecordStore> m_store;
    User m_user;
    TestRigFactory m_factory;
};

}  // namespace

TEST_F(SessionRunnerTest, ARecordedSimulatedSessionRunsToCompletionAndIsClosedWithItsMetrics) {
    SessionRunner runner(m_factory, lockStep());
    ASSERT_TRUE(runner.prepare(shortRequest())) << runner.error().toStdString();
    EXPECT_EQ(runner.device().lifecycle(), DeviceLifecycle::Active);
    ASSERT_TRUE(runner.start(target())) << runner.error().toStdString();
    const qint64 id = runner.sessionId();
    ASSERT_GT(id, 0);
    EXPECT_EQ(scalar(QStringLiteral("SELECT status FROM sessions WHERE id = ?"), id).toString(),
              QStringLiteral("running"));

    runUntilEnded(runner, 120.0, [&] { return runner.watchRecorder(); });
    ASSERT_EQ(runner.session().state(), SessionState::Done);
    const SessionOutcome outcome = runner.finish();

    EXPECT_TRUE(outcome.recorded);
    EXPECT_TRUE(outcome.closeError.isEmpty()) << outcome.closeError.toStdString();
    EXPECT_EQ(outcome.status, SessionStatus::Completed);
    EXPECT_EQ(outcome.metrics.cyclesDone(), 1);
    EXPECT_FALSE(runner.recordingHasFailed());
    EXPECT_EQ(runner.device().lifecycle(), DeviceLifecycle::Configured) << "deactivated";
    const std::uint64_t ticks = runner.engine().stats().ticks;
    EXPECT_EQ(outcome.recorderStats.samplesCommitted, ticks) << "every tick recorded";
    const std::optional<SessionRecord> record = m_store->session(id);
    ASSERT_TRUE(record.has_value());
    EXPECT_EQ(record->status, SessionStatus::Completed);
    EXPECT_EQ(std::uint64_t(record->sampleCount), ticks);
    EXPECT_EQ(record->device, QStringLiteral("SIMULATION"));
    EXPECT_EQ(record->controllerKind, QStringLiteral("ASTFC"));
    EXPECT_EQ(record->metrics.value(QStringLiteral("final_state")).toString(),
              QStringLiteral("done"));
}

TEST_F(SessionRunnerTest, ARecordingFailureEmergencyStopsAndClosesTheSessionAbortedWithTheCause) {
    SessionRunnerOptions options = lockStep();
    options.recorder.connectionSetup = [](Database& writer) {
        // A disk with room for about two seconds of blocks: SQLite refuses to grow the file
        // on the recorder's connection; the runner's own connection can still add the note.
        QSqlQuery q(writer.sql());
        ASSERT_TRUE(q.exec(QStringLiteral("PRAGMA page_count")) && q.next());
        const qint64 pages = q.value(0).toLongLong() + 4;
        q.finish();
        ASSERT_TRUE(q.exec(QStringLiteral("PRAGMA max_page_count = %1").arg(pages)));
    };
    SessionRunner runner(m_factory, options);
    QString signalled;
    QObject::connect(&runner, &SessionRunner::recordingFailed,
                     [&signalled](const QString& cause) { signalled = cause; });
    ASSERT_TRUE(runner.prepare(shortRequest())) << runner.error().toStdString();
    ASSERT_TRUE(runner.start(target())) << runner.error().toStdString();
    const qint64 id = runner.sessionId();

    bool failed = false;
    runUntilEnded(runner, 120.0, [&] { return failed = failed || runner.watchRecorder(); });
    ASSERT_TRUE(failed) << "the tiny disk never filled";
    EXPECT_NE(runner.session().state(), SessionState::Done) << "failed mid-session";
    EXPECT_TRUE(runner.recordingFailure().contains(QLatin1String("full")))
        << runner.recordingFailure().toStdString();
    EXPECT_EQ(signalled, runner.recordingFailure());
    EXPECT_FALSE(runner.watchRecorder()) << "reported once";
    runner.advanceLockStep(2);  // the emergency stop the runner posted acts at the next tick
    EXPECT_EQ(runner.session().state(), SessionState::SafeStop);

    const SessionOutcome outcome = runner.finish();
    EXPECT_EQ(outcome.status, SessionStatus::Aborted);
    EXPECT_TRUE(outcome.closeError.isEmpty()) << outcome.closeError.toStdString();
    EXPECT_EQ(m_store->session(id)->status, SessionStatus::Aborted);
    EXPECT_EQ(scalar(QStringLiteral("SELECT detail FROM events WHERE session_id = ? AND kind = "
                                    "'recording_failed'"),
                     id)
                  .toString(),
              runner.recordingFailure());
    EXPECT_EQ(runner.device().lifecycle(), DeviceLifecycle::Configured) << "deactivated";
}

TEST_F(SessionRunnerTest, ADeviceThatFailsToActivateStartsNothingAndSaysWhy) {
    m_factory.unpowered = true;
    SessionRunner runner(m_factory, lockStep());
    std::optional<QString> reported;
    QEventLoop loop;
    QObject::connect(&runner, &SessionRunner::prepared, [&](const QString& error) {
        reported = error;
        loop.quit();
    });
    QTimer::singleShot(30000, &loop, &QEventLoop::quit);  // a generous bound, not a timing
    runner.prepareInBackground(shortRequest());           // as the GUI prepares, off its thread
    loop.exec();
    ASSERT_TRUE(reported.has_value()) << "prepared() never came";
    EXPECT_TRUE(reported->contains(QLatin1String("Device activation failed")))
        << reported->toStdString();
    EXPECT_TRUE(reported->contains(QLatin1String("the valve driver has no power")))
        << reported->toStdString();
    EXPECT_EQ(runner.deviceError(), "the valve driver has no power");
    EXPECT_FALSE(runner.isPrepared());
    EXPECT_FALSE(runner.start(target())) << "nothing to start";
    EXPECT_FALSE(runner.isRunning());
    EXPECT_EQ(m_store->recentSessions().size(), 0u) << "no record begun";
}

TEST_F(SessionRunnerTest, ARecorderThatCannotStartClosesTheRecordAbortedWithTheCause) {
    SessionRunnerOptions options;  // real time: the recorder's own thread opens the database
    SessionRunner runner(m_factory, options);
    ASSERT_TRUE(runner.prepare(shortRequest())) << runner.error().toStdString();
    SessionRecordsTarget records = target();
    records.location = DatabaseLocation::parse(m_dir.filePath(QStringLiteral("missing.sqlite")));
    ASSERT_FALSE(runner.start(records));
    EXPECT_TRUE(runner.error().contains(QLatin1String("cannot be recorded")))
        << runner.error().toStdString();
    EXPECT_FALSE(runner.isRunning());
    EXPECT_FALSE(runner.engine().isRunning()) << "the loop never started";
    EXPECT_EQ(runner.device().lifecycle(), DeviceLifecycle::Configured) << "deactivated";
    const qint64 id = runner.sessionId();
    ASSERT_GT(id, 0);
    EXPECT_EQ(m_store->session(id)->status, SessionStatus::Aborted);
    EXPECT_EQ(scalar(QStringLiteral("SELECT detail FROM events WHERE session_id = ? AND kind = "
                                    "'start_failed'"),
                     id)
                  .toString(),
              runner.error());
}

// --- the one device-spec parser ---------------------------------------------------------------

TEST(DeviceSpec, ItsMessagesFollowTheLanguage) {
    // Every message from the one context lupdate files them under (a free tr() had put the
    // forms message under "softcpm", so it stayed English in a German GUI).
    ensureApplication();
    QTranslator german;
    ASSERT_TRUE(german.load(QStringLiteral(":/i18n/softcpm_de.qm")));
    QCoreApplication::installTranslator(&german);
    QString forms;
    QString port;
    const bool parsedForms = DeviceSpec::parse(QStringLiteral("bogus"), &forms).has_value();
    const bool parsedPort = DeviceSpec::parse(QStringLiteral("modbus://h:0"), &port).has_value();
    QCoreApplication::removeTranslator(&german);
    EXPECT_FALSE(parsedForms);
    EXPECT_FALSE(parsedPort);
    EXPECT_TRUE(forms.startsWith(QString::fromUtf8("Gerät \"bogus\": verwenden Sie sim")))
        << forms.toStdString();
    EXPECT_TRUE(port.contains(QStringLiteral("zwischen 1 und 65535"))) << port.toStdString();
}

TEST(DeviceSpec, ReadsEveryFormIncludingIpv6Literals) {
    std::optional<DeviceSpec> d = DeviceSpec::parse(QStringLiteral("sim"));
    ASSERT_TRUE(d);
    EXPECT_TRUE(d->isSimulation());
    EXPECT_FALSE(d->realTimeSimulation);
    d = DeviceSpec::parse(QStringLiteral(" sim-realtime "));
    ASSERT_TRUE(d);
    EXPECT_TRUE(d->isSimulation() && d->realTimeSimulation);

    d = DeviceSpec::parse(QStringLiteral("modbus://10.0.0.5:502"));
    ASSERT_TRUE(d);
    EXPECT_EQ(d->kind, DeviceSpec::Kind::Modbus);
    EXPECT_EQ(d->host, QStringLiteral("10.0.0.5"));
    EXPECT_EQ(d->port, 502);
    EXPECT_EQ(d->displayName(), QStringLiteral("Modbus 10.0.0.5:502"));

    for (const QString& text :
         {QStringLiteral("modbus://[::1]:1502"), QStringLiteral("modbus:[::1]:1502")}) {
        d = DeviceSpec::parse(text);
        ASSERT_TRUE(d) << text.toStdString();
        EXPECT_EQ(d->host, QStringLiteral("::1"));
        EXPECT_EQ(d->port, 1502);
        EXPECT_EQ(d->displayName(), QStringLiteral("Modbus [::1]:1502"));
    }
    d = DeviceSpec::parse(QStringLiteral("modbus://[fe80::1:2]:65535"));
    ASSERT_TRUE(d);
    EXPECT_EQ(d->host, QStringLiteral("fe80::1:2"));

    d = DeviceSpec::parse(QStringLiteral("comedi:/dev/comedi3"));
    ASSERT_TRUE(d);
    EXPECT_EQ(d->kind, DeviceSpec::Kind::Comedi);
    EXPECT_EQ(d->comediDevice, QStringLiteral("/dev/comedi3"));
    EXPECT_EQ(d->displayName(), QStringLiteral("Comedi /dev/comedi3"));
}

TEST(DeviceSpec, RefusesWhatIsNoDeviceNamingTheProblem) {
    QString error;
    EXPECT_FALSE(DeviceSpec::parse(QStringLiteral("modbus://10.0.0.5:70000"), &error));
    EXPECT_TRUE(error.contains(QLatin1String("65535"))) << error.toStdString();
    EXPECT_FALSE(DeviceSpec::parse(QStringLiteral("modbus://10.0.0.5:0"), &error));
    EXPECT_TRUE(error.contains(QLatin1String("(got 0)"))) << error.toStdString();
    EXPECT_FALSE(DeviceSpec::parse(QStringLiteral("modbus://[1.2.3.4]:502"), &error));
    EXPECT_TRUE(error.contains(QLatin1String("not an IPv6 address"))) << error.toStdString();
    EXPECT_FALSE(DeviceSpec::parse(QStringLiteral("modbus://::1:502"), &error))
        << "an IPv6 address needs its brackets";
    for (const char* bad : {"serial:/dev/ttyS0", "", "simulation", "comedi:/dev/sda",
                            "modbus://host", "modbus://[::1]"}) {
        error.clear();
        EXPECT_FALSE(DeviceSpec::parse(QString::fromLatin1(bad), &error)) << bad;
        EXPECT_TRUE(error.startsWith(QLatin1String("Device"))) << error.toStdString();
        EXPECT_TRUE(error.contains(QLatin1String("modbus://HOST:PORT"))) << error.toStdString();
    }
}

TEST(DeviceSpec, TheFactoryAndTheSettingsDialogAcceptWhatTheParserAccepts) {
    ensureApplication();
    for (const QString& spec :
         {QStringLiteral("sim"), QStringLiteral("sim-realtime"),
          QStringLiteral("modbus://[::1]:1502"), QStringLiteral("modbus:[::1]:1502"),
          QStringLiteral("modbus://127.0.0.1:1502"), QStringLiteral("comedi:/dev/comedi0"),
          QStringLiteral("modbus://[::1]:0"), QStringLiteral("serial:/dev/ttyS0")}) {
        QString parserError;
        DeviceSpec::parse(spec, &parserError);
        EXPECT_EQ(AppRigFactory::checkDeviceSpec(spec), parserError) << spec.toStdString();
        EXPECT_EQ(SettingsDialog::checkDeviceSpec(spec), parserError) << spec.toStdString();
    }
    AppRigFactory factory(QStringLiteral("modbus://[::1]:1502"));
    EXPECT_EQ(factory.deviceName(), QStringLiteral("Modbus [::1]:1502"));
    EXPECT_FALSE(factory.isSimulation());
    EXPECT_TRUE(factory.needsRealTime());
    EXPECT_TRUE(factory.setDeviceSpec(QStringLiteral("modbus://[::1]:99999")).contains("65535"));
    EXPECT_EQ(factory.deviceSpec(), QStringLiteral("modbus://[::1]:1502")) << "unchanged";
}
