// The session writer (ui/records/SessionRecorder) and the session metrics: a whole lock-step
// session recorded through the writer thread and through drainOnce() stores every tick once
// with its events; a full disk and a locked database stop the writing with the driver's cause
// while both rings keep being drained, and leave an intact database.
#include <gtest/gtest.h>

#include "RecordsTestSupport.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QFile>
#include <QRandomGenerator>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QStringList>
#include <QTemporaryDir>
#include <QVariant>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

#include "core/AstfcController.h"
#include "core/CpmSession.h"
#include "core/SafetySupervisor.h"
#include "devices/ControlEngine.h"
#include "devices/MuscleLoadEstimator.h"
#include "devices/SimulatedJointDevice.h"
#include "ui/records/Database.h"
#include "ui/records/RecordStore.h"
#include "ui/records/SessionExport.h"
#include "ui/records/SessionMetrics.h"
#include "ui/records/SessionRecorder.h"

using namespace softcpm;

namespace {

constexpr double kPeriodS = 0.001;

void ensureApplication() {
    static int argc = 1;
    static char name[] = "test_recorder";
    static char* argv[] = {name, nullptr};
    static QCoreApplication* app =
        QCoreApplication::instance() != nullptr ? nullptr : new QCoreApplication(argc, argv);
    (void)app;
}

/// About 33 s of simulated session: checks, approach, 3 cycles of -15..15 deg, finishing.
CpmSessionConfig recordedSession() {
    CpmSessionConfig c;
    c.lowerDeg = -15.0;
    c.upperDeg = 15.0;
    c.speedDegPerS = 10.0;
    c.accelerationDegPerS2 = 20.0;
    c.pauseLowerS = 0.5;
    c.pauseUpperS = 0.5;
    c.cycles = 3;
    c.prescribedLowerDeg = -25.0;
    c.prescribedUpperDeg = 25.0;
    c.prescribedMaxSpeedDegPerS = 30.0;
    return c;
}

/// One simulated machine in lock-step with everything the engine borrows.
struct Rig {
    explicit Rig(const CpmSessionConfig& sessionConfig = recordedSession())
        : joint(jointConfig()),
          session(sessionConfig),
          supervisor(limitsFor(sessionConfig)),
          load(referencePlantParameters()) {
        std::string error;
        EXPECT_TRUE(joint.configure(&error) && joint.activate(&error)) << error;
        engine = std::make_unique<ControlEngine>(joint, controller, session, supervisor, load,
                                                 EngineConfig{});
    }
    static SimulatedJointConfig jointConfig() {
        SimulatedJointConfig c;
        c.initialAngleDeg = 0.0;
        c.seed = 11;
        return c;
    }
    static SupervisorLimits limitsFor(const CpmSessionConfig& c) {
        SupervisorLimits l;
        l.prescribedLowerDeg = c.prescribedLowerDeg;
        l.prescribedUpperDeg = c.prescribedUpperDeg;
        // Lock-step on a loaded shared machine: a read preempted for 10 ms is not a device
        // timeout here.
        l.deviceTimeoutS = 1.0;
        return l;
    }
    bool ended() const {
        return session.state() == SessionState::Done || session.state() == SessionState::SafeStop;
    }
    /// Runs in lock-step at most @p speedUp times real time (wall clock) until the session
    /// ended, @p maxTicks ran or @p stop() says so (checked every 50 ticks).
    template <class Stop>
    std::uint64_t runPaced(double speedUp, std::uint64_t maxTicks, Stop stop) {
        const auto t0 = std::chrono::steady_clock::now();
        std::uint64_t ran = 0;
        while (ran < maxTicks && !ended() && !stop()) {
            ran += engine->runTicks(50, true);
            const auto due = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(ran * kPeriodS / speedUp));
            std::this_thread::sleep_until(due);
        }
        return ran;
    }

    SimulatedJointDevice joint;
    AstfcController controller;
    CpmSession session;
    SafetySupervisor supervisor;
    MuscleLoadEstimator load;
    std::unique_ptr<ControlEngine> engine;
};

QSqlQuery mustExec(QSqlDatabase& db, const QString& sql, const QVariantList& values = {}) {
    QSqlQuery q(db);
    EXPECT_TRUE(q.prepare(sql)) << sql.toStdString() << ": " << q.lastError().text().toStdString();
    for (int i = 0; i < values.size(); ++i) {
        q.bindValue(i, values[i]);
    }
    EXPECT_TRUE(q.exec()) << sql.toStdString() << ": " << q.lastError().text().toStdString();
    return q;
}

QVariant scalar(QSqlDatabase& db, const QString& sql, const QVariantList& values = {}) {
    QSqlQuery q = mustExec(db, sql, values);
    return q.next() ? q.value(0) : QVariant();
}

qint64 beginTestSession(Database& db) {
    return test_support::beginScratchSession(db, QStringLiteral("test"));
}

/// How many samples a session has stored, and whether their sequences run 0..count-1.
struct StoredSamples {
    std::uint64_t count = 0;
    bool contiguousFromZero = true;
};

StoredSamples storedSamples(Database& db, qint64 sessionId) {
    StoredSamples r;
    forEachSample(db, sessionId, [&](const RecordedSample& s) {
        r.contiguousFromZero = r.contiguousFromZero && s.sequence == r.count;
        ++r.count;
    });
    return r;
}

/// What a fully recorded session must look like in the database.
void expectStoredCompletely(Database& db, qint64 sessionId, std::uint64_t ticks,
                            const RecorderStats& stats) {
    const QVariantList id{sessionId};
    const std::vector<RecordedSample> samples = loadSamples(db, sessionId);
    ASSERT_EQ(samples.size(), ticks) << "every tick stored once";
    for (std::size_t i = 0; i < samples.size(); ++i) {
        ASSERT_EQ(samples[i].sequence, i) << "sequences contiguous 0..N-1";
    }
    EXPECT_EQ(stats.samplesCommitted, ticks);
    EXPECT_EQ(stats.sequenceGaps, 0u);

    QSqlQuery q = mustExec(
        db.sql(),
        QStringLiteral("SELECT sample_count, last_sample_time_s FROM sessions WHERE id = ?"), id);
    ASSERT_TRUE(q.next());
    EXPECT_EQ(q.value(0).toULongLong(), ticks);
    EXPECT_NEAR(q.value(1).toDouble(), (static_cast<double>(ticks) - 1.0) * kPeriodS, 1e-9);
    q.finish();

    // Channels in their places: error = angle - reference (each kept at its resolution), the
    // controller drives while Running.
    const double errorTolerance = 0.5 * (sampleChannel(SampleChannelId::Error).resolution +
                                         sampleChannel(SampleChannelId::Angle).resolution +
                                         sampleChannel(SampleChannelId::Reference).resolution);
    double worstError = 0.0;
    std::size_t runningPassive = 0;
    std::size_t runningDriven = 0;
    const QString running = QString::fromLatin1(sessionStateName(SessionState::Running));
    for (const RecordedSample& s : samples) {
        worstError = std::max(worstError, std::abs(s.errorDeg - (s.angleDeg - s.referenceDeg)));
        if (s.state == running) {
            ((s.flags & kSampleFlagControllerActive) != 0 ? runningDriven : runningPassive) += 1;
        }
    }
    EXPECT_LE(worstError, errorTolerance * 1.0001);
    EXPECT_EQ(runningPassive, 0u);
    EXPECT_GT(runningDriven, 20000u);

    // Events: the state machine's way through the session, in order.
    q = mustExec(db.sql(),
                 QStringLiteral("SELECT to_state FROM events WHERE session_id = ? AND kind = "
                                "'state_changed' ORDER BY time_s, id"),
                 id);
    QStringList states;
    while (q.next()) {
        states << q.value(0).toString();
    }
    q.finish();
    EXPECT_EQ(states, (QStringList{"checks", "approach", "running", "finishing", "done"}));
    EXPECT_EQ(
        scalar(db.sql(), QStringLiteral("SELECT COUNT(*) FROM events WHERE session_id = ?"), id)
            .toULongLong(),
        stats.eventsCommitted);
}

void expectSaneMetrics(const SessionMetrics& m, std::uint64_t ticks) {
    const CpmSessionConfig planned = recordedSession();
    EXPECT_EQ(m.samples(), ticks);
    EXPECT_EQ(m.cyclesDone(), planned.cycles);
    EXPECT_EQ(m.endState(), SessionState::Done);
    EXPECT_TRUE(m.completedProfile());
    EXPECT_EQ(sessionStatusFor(m, planned), SessionStatus::Completed);
    const double range = planned.upperDeg - planned.lowerDeg;
    EXPECT_NEAR(m.rangeReachedDeg(), range, 1.5) << "range reached close to the configured one";
    EXPECT_GT(m.rmsErrorDeg(), 0.0);
    EXPECT_LT(m.rmsErrorDeg(), 1.5);
    EXPECT_EQ(m.faults(), 0);
    const QJsonObject j = m.toJson();
    EXPECT_EQ(j.value("samples").toDouble(), static_cast<double>(ticks));
    EXPECT_EQ(j.value("final_state").toString(), QStringLiteral("done"));
    EXPECT_NEAR(j.value("duration_s").toDouble(), (static_cast<double>(ticks) - 1) * kPeriodS,
                1e-9);
    EXPECT_GT(j.value("running_s").toDouble(), 3 * 4.0);
    EXPECT_LT(j.value("running_s").toDouble(), j.value("duration_s").toDouble());
    for (const char* key :
         {"min_angle_deg", "max_angle_deg", "rms_error_deg", "peak_load_nm", "mean_abs_load_nm"}) {
        EXPECT_TRUE(j.value(key).isDouble()) << key;
    }
}

/// Records one whole session through the writer thread, the engine at most @p speedUp times
/// real time. Returns the session id, fills @p ticks.
qint64 recordWithThread(const DatabaseLocation& location, Database& db, double speedUp,
                        std::uint64_t* ticks, RecorderStats* stats, SessionMetrics* metrics) {
    const qint64 sessionId = beginTestSession(db);
    Rig rig;
    SessionRecorder recorder(location, sessionId, rig.engine->loggerRing(),
                             rig.engine->eventRing());
    QString error;
    EXPECT_TRUE(recorder.start(&error)) << error.toStdString();
    rig.engine->post(SessionCommand::Start);
    *ticks = rig.runPaced(speedUp, 60000, [] { return false; });
    EXPECT_EQ(rig.session.state(), SessionState::Done);
    *stats = recorder.finish();
    *metrics = recorder.metrics();
    EXPECT_FALSE(recorder.failed()) << recorder.failure().toStdString();
    EXPECT_EQ(rig.engine->stats().loggerDropped, 0u);
    EXPECT_EQ(rig.engine->stats().ticks, *ticks);
    EXPECT_GT(stats->batches, 5u) << "several 100 ms batches, not one at the end";
    return sessionId;
}

class RecorderTest : public ::testing::Test {
protected:
    void SetUp() override {
        ensureApplication();
        ASSERT_TRUE(m_dir.isValid());
        m_location = DatabaseLocation::parse(m_dir.filePath(QStringLiteral("records.sqlite")));
        m_db = Database::open(m_location);
    }
    QTemporaryDir m_dir;
    DatabaseLocation m_location;
    std::unique_ptr<Database> m_db;
};

}  // namespace

// --- metrics and status, without a database ---------------------------------------------------

namespace {

/// Runs a session in lock-step straight into SessionMetrics; @p atS posts @p command once.
SessionMetrics metricsOfRun(const CpmSessionConfig& config, double atS, SessionCommand command) {
    Rig rig(config);
    SessionMetrics m;
    rig.engine->post(SessionCommand::Start);
    bool posted = false;
    EngineSample s;
    SessionEvent e;
    for (std::uint64_t k = 0; k < 80000 && !rig.ended(); k += 100) {
        if (!posted && rig.engine->timeS() >= atS) {
            rig.engine->post(command);
            posted = true;
        }
        rig.engine->runTicks(100, true);
        while (rig.engine->eventRing().tryPop(e)) {
            m.addEvent(e);
        }
        while (rig.engine->loggerRing().tryPop(s)) {
            m.add(s);
        }
    }
    return m;
}

}  // namespace

TEST(SessionMetrics, StatusTellsCompletedFromStoppedFromAborted) {
    CpmSessionConfig c = recordedSession();
    c.cycles = 2;
    const SessionMetrics completed = metricsOfRun(c, 1e9, SessionCommand::Stop);
    EXPECT_EQ(completed.endState(), SessionState::Done);
    EXPECT_EQ(completed.cyclesDone(), 2);
    EXPECT_EQ(sessionStatusFor(completed, c), SessionStatus::Completed);

    const SessionMetrics stopped = metricsOfRun(c, 9.0, SessionCommand::Stop);
    EXPECT_EQ(stopped.endState(), SessionState::Done);
    EXPECT_LT(stopped.cyclesDone(), 2);
    EXPECT_EQ(sessionStatusFor(stopped, c), SessionStatus::Stopped);

    const SessionMetrics aborted = metricsOfRun(c, 9.0, SessionCommand::EmergencyStop);
    EXPECT_EQ(aborted.endState(), SessionState::SafeStop);
    EXPECT_EQ(aborted.faults(), 1);
    EXPECT_EQ(sessionStatusFor(aborted, c), SessionStatus::Aborted);
    EXPECT_EQ(aborted.toJson().value("final_state").toString(), QStringLiteral("safe_stop"));

    // A timed profile: completed once the Running time reached the plan.
    CpmSessionConfig timed = c;
    timed.cycles = 0;
    timed.durationS = 6.0;
    const SessionMetrics timedRun = metricsOfRun(timed, 1e9, SessionCommand::Stop);
    EXPECT_GE(timedRun.runningS(), 6.0);
    EXPECT_EQ(sessionStatusFor(timedRun, timed), SessionStatus::Completed);
    CpmSessionConfig longer = timed;
    longer.durationS = 60.0;  // the same run judged against a longer plan
    EXPECT_EQ(sessionStatusFor(timedRun, longer), SessionStatus::Stopped);
}

// --- a whole session, SQLite -----------------------------------------------------------------

TEST_F(RecorderTest, ThreadAndDrainOnceStoreEveryTickAndEventOnce) {
    std::uint64_t threadTicks = 0;
    RecorderStats threadStats;
    SessionMetrics threadMetrics;
    const qint64 threadSession =
        recordWithThread(m_location, *m_db, 25.0, &threadTicks, &threadStats, &threadMetrics);
    expectStoredCompletely(*m_db, threadSession, threadTicks, threadStats);
    expectSaneMetrics(threadMetrics, threadTicks);
    EXPECT_GT(threadStats.ringHighWater, 0u);
    EXPECT_LT(threadStats.ringHighWater, 16384u);

    // The same session in lock-step, drained every 100 ticks like softcpm-cli does.
    const qint64 lockStepSession = beginTestSession(*m_db);
    std::uint64_t ticks = 0;
    RecorderStats stats;
    {
        Rig rig;
        SessionRecorder recorder(m_location, lockStepSession, rig.engine->loggerRing(),
                                 rig.engine->eventRing());
        rig.engine->post(SessionCommand::Start);
        while (ticks < 60000 && !rig.ended()) {
            ticks += rig.engine->runTicks(100, true);
            ASSERT_TRUE(recorder.drainOnce()) << recorder.failure().toStdString();
        }
        stats = recorder.finish();
        EXPECT_EQ(rig.engine->stats().loggerDropped, 0u);
        expectSaneMetrics(recorder.metrics(), ticks);
    }
    expectStoredCompletely(*m_db, lockStepSession, ticks, stats);
    EXPECT_LE(stats.ringHighWater, 100u);

    // The simulation is deterministic: both recordings hold the same numbers.
    EXPECT_EQ(ticks, threadTicks);
    const std::vector<RecordedSample> a = loadSamples(*m_db, threadSession);
    const std::vector<RecordedSample> b = loadSamples(*m_db, lockStepSession);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        for (const SampleChannel& c : sampleChannels()) {
            ASSERT_EQ(c.get(a[i]), c.get(b[i])) << std::string(c.name) << " of sample " << i;
        }
    }
    QString detail;
    EXPECT_TRUE(m_db->integrityOk(&detail)) << detail.toStdString();
}

// --- failures ------------------------------------------------------------------------------

TEST_F(RecorderTest, DiskFullStopsWritingKeepsDrainingAndLeavesAnIntactFile) {
    const qint64 sessionId = beginTestSession(*m_db);
    Rig rig;
    RecorderOptions options;
    std::uint64_t pagesAllowed = 0;
    options.connectionSetup = [&pagesAllowed](Database& writer) {
        // A disk with room for a few seconds of blocks (about 1.2 kB per 100 samples): SQLite
        // refuses to grow the file past this.
        QSqlQuery q(writer.sql());
        ASSERT_TRUE(q.exec(QStringLiteral("PRAGMA page_count")) && q.next());
        const std::uint64_t pages = q.value(0).toULongLong() + 20;
        q.finish();
        ASSERT_TRUE(q.exec(QStringLiteral("PRAGMA max_page_count = %1").arg(pages)) && q.next());
        pagesAllowed = q.value(0).toULongLong();
        q.finish();
        // The production settings hold on the writer's own connection.
        ASSERT_TRUE(q.exec(QStringLiteral("PRAGMA synchronous")) && q.next());
        EXPECT_EQ(q.value(0).toInt(), 2) << "synchronous=FULL";
        q.finish();
        ASSERT_TRUE(q.exec(QStringLiteral("PRAGMA journal_mode")) && q.next());
        EXPECT_EQ(q.value(0).toString(), QStringLiteral("wal"));
    };
    SessionRecorder recorder(m_location, sessionId, rig.engine->loggerRing(),
                             rig.engine->eventRing(), options);
    QString error;
    ASSERT_TRUE(recorder.start(&error)) << error.toStdString();
    EXPECT_GT(pagesAllowed, 20u);
    rig.engine->post(SessionCommand::Start);
    std::uint64_t ticks = rig.runPaced(20.0, 60000, [&] { return recorder.failed(); });
    ASSERT_TRUE(recorder.failed()) << "the tiny disk never filled";
    EXPECT_TRUE(recorder.failure().contains(QLatin1String("full")))
        << recorder.failure().toStdString();
    // What the owner does: the safe state; the engine goes on and the rings never fill.
    rig.engine->post(SessionCommand::EmergencyStop);
    const std::uint64_t failedAt = ticks;
    ticks += rig.runPaced(20.0, 3000, [] { return false; });
    rig.engine->runTicks(3000);  // after the safe stop, too
    ticks += 3000;
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // a few drains
    EXPECT_LT(rig.engine->loggerRing().size(), 3000u) << "drained after the failure";
    const RecorderStats stats = recorder.finish();
    EXPECT_EQ(rig.session.state(), SessionState::SafeStop);
    EXPECT_EQ(rig.engine->stats().loggerDropped, 0u);
    EXPECT_EQ(rig.engine->stats().eventsDropped, 0u);
    EXPECT_EQ(stats.samplesDrained, ticks);
    EXPECT_GT(stats.samplesDrained, failedAt);
    EXPECT_GT(stats.samplesCommitted, 0u);
    EXPECT_LT(stats.samplesCommitted, failedAt);
    EXPECT_EQ(recorder.metrics().samples(), ticks) << "metrics still see every sample";

    // Exactly the committed batches are there, counters included, and the file is intact.
    const QVariantList id{sessionId};
    const StoredSamples stored = storedSamples(*m_db, sessionId);
    EXPECT_EQ(stored.count, stats.samplesCommitted);
    EXPECT_TRUE(stored.contiguousFromZero);
    EXPECT_EQ(
        scalar(m_db->sql(), QStringLiteral("SELECT sample_count FROM sessions WHERE id = ?"), id)
            .toULongLong(),
        stats.samplesCommitted);
    m_db.reset();
    auto reopened = Database::open(m_location);
    QString detail;
    EXPECT_TRUE(reopened->integrityOk(&detail)) << detail.toStdString();
}

TEST_F(RecorderTest, LockedDatabaseFailsAfterTheBusyTimeoutAndKeepsDraining) {
    const qint64 sessionId = beginTestSession(*m_db);
    Rig rig;
    SessionRecorder recorder(m_location, sessionId, rig.engine->loggerRing(),
                             rig.engine->eventRing());
    QString error;
    ASSERT_TRUE(recorder.start(&error)) << error.toStdString();
    rig.engine->post(SessionCommand::Start);
    // At 4x real time the 16 s ring outlasts the 2 s busy timeout, as at 1x in the clinic.
    std::uint64_t ticks = rig.runPaced(4.0, 1000, [] { return false; });
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
    const std::uint64_t committedBefore = recorder.stats().samplesCommitted;
    EXPECT_GT(committedBefore, 0u);

    // Another station (or a stuck program) holds the write lock longer than busy_timeout.
    {
        QSqlDatabase other =
            QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("locker"));
        other.setDatabaseName(m_location.sqlitePath);
        ASSERT_TRUE(other.open());
        QSqlQuery lock(other);
        ASSERT_TRUE(lock.exec(QStringLiteral("BEGIN EXCLUSIVE")))
            << lock.lastError().text().toStdString();
        const auto lockedAt = std::chrono::steady_clock::now();
        ticks += rig.runPaced(4.0, 40000, [&] { return recorder.failed(); });
        const double waitedS =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - lockedAt).count();
        ASSERT_TRUE(recorder.failed());
        EXPECT_TRUE(recorder.failure().contains(QLatin1String("locked")))
            << recorder.failure().toStdString();
        EXPECT_GE(waitedS, 1.5) << "busy_timeout (2 s) is waited for before giving up";
        rig.engine->post(SessionCommand::EmergencyStop);
        ticks += rig.runPaced(4.0, 2000, [] { return false; });
        ASSERT_TRUE(lock.exec(QStringLiteral("ROLLBACK")));
        lock.finish();
        other.close();
    }
    QSqlDatabase::removeDatabase(QStringLiteral("locker"));
    const RecorderStats stats = recorder.finish();
    EXPECT_EQ(rig.session.state(), SessionState::SafeStop);
    EXPECT_EQ(rig.engine->stats().loggerDropped, 0u);
    EXPECT_EQ(stats.samplesDrained, ticks);
    EXPECT_EQ(stats.sequenceGaps, 0u);
    EXPECT_GE(stats.samplesCommitted, committedBefore);
    EXPECT_EQ(storedSamples(*m_db, sessionId).count, stats.samplesCommitted);
    QString detail;
    EXPECT_TRUE(m_db->integrityOk(&detail)) << detail.toStdString();
}

TEST_F(RecorderTest, ForeignFileIsRefusedAtStartAndLeftUntouched) {
    const QString path = m_dir.filePath(QStringLiteral("foreign.sqlite"));
    {
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("not a database, someone's notes\n");
    }
    Rig rig;
    SessionRecorder recorder(DatabaseLocation::parse(path), 1, rig.engine->loggerRing(),
                             rig.engine->eventRing());
    QString error;
    EXPECT_FALSE(recorder.start(&error));
    EXPECT_FALSE(error.isEmpty());
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_EQ(f.readAll(), QByteArray("not a database, someone's notes\n"));
}

// --- PostgreSQL ----------------------------------------------------------------------------

TEST(RecorderPostgres, ThreadStoresEveryTickAndEventOnce) {
    const std::optional<DatabaseLocation> server = test_support::postgresTestServer();
    if (!server) {
        GTEST_SKIP() << "SOFTCPM_TEST_POSTGRES_URL is not set";
    }
    ensureApplication();
    // 5x real time: this shared VM's PostgreSQL takes about 20 000 rows/s (docs/benchmarks.md).
    test_support::PostgresScratchDatabase scratch(*server, QStringLiteral("softcpm_recorder"));
    ASSERT_TRUE(scratch.error.isEmpty()) << scratch.error.toStdString();
    {
        auto db = Database::open(scratch.location);
        std::uint64_t ticks = 0;
        RecorderStats stats;
        SessionMetrics metrics;
        const qint64 sessionId =
            recordWithThread(scratch.location, *db, 5.0, &ticks, &stats, &metrics);
        expectStoredCompletely(*db, sessionId, ticks, stats);
        expectSaneMetrics(metrics, ticks);
    }
}

// --- live changes ------------------------------------------------------------------------------

TEST_F(RecorderTest, LiveGainChangeIsAuditedOnTheRecorderThreadWithTheValuesTheEngineApplied) {
    const qint64 sessionId = beginTestSession(*m_db);
    // An engineer, inserted directly (the password hash is slow and not what this is about).
    mustExec(m_db->sql(),
             QStringLiteral("INSERT INTO users (login, full_name, role, password_hash, active, "
                            "created_at) VALUES ('eve-recorder', 'Eve', 'engineer', "
                            "'pbkdf2-sha256$1$AA==$AA==', 1, '2026-01-01T00:00:00Z')"));
    User eve;
    eve.id = scalar(m_db->sql(), QStringLiteral("SELECT id FROM users WHERE login = ?"),
                    {QStringLiteral("eve-recorder")})
                 .toLongLong();
    eve.login = QStringLiteral("eve-recorder");
    eve.role = Role::Engineer;
    Rig rig;
    SessionRecorder recorder(m_location, sessionId, rig.engine->loggerRing(),
                             rig.engine->eventRing());
    QString error;
    ASSERT_TRUE(recorder.start(&error)) << error.toStdString();
    rig.engine->post(SessionCommand::Start);
    // Checks and the approach take about 4 s of session time: well past them.
    rig.runPaced(50.0, 6000, [] { return false; });
    ASSERT_EQ(rig.session.state(), SessionState::Running);

    // The GUI's side: queue the change and hand the audit to the recorder, while another
    // connection holds the database's write lock. Nothing here waits for the database.
    mustExec(m_db->sql(), QStringLiteral("BEGIN IMMEDIATE"));
    const double before = rig.controller.parameter("slope_per_s");
    ASSERT_EQ(rig.engine->requestParameterChange("slope_per_s", 45.0), "");
    const std::vector<ParameterSpec>& specs = rig.controller.parameterSpecs();
    LiveGainChange change;
    change.actor = eve;
    change.controllerKind = QStringLiteral("ASTFC");
    change.parameter = QStringLiteral("slope_per_s");
    change.channel = static_cast<std::uint8_t>(
        std::find_if(specs.begin(), specs.end(),
                     [](const ParameterSpec& s) { return s.name == "slope_per_s"; }) -
        specs.begin());
    const auto t0 = std::chrono::steady_clock::now();
    recorder.auditLiveGainChange(change);
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(100))
        << "handing over an audit must not wait for the database";
    rig.runPaced(50.0, 200, [] { return false; });  // the change takes effect, its event leaves
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // < the 2 s busy timeout
    EXPECT_EQ(recorder.stats().gainAudits, 0u);                   // still locked out
    mustExec(m_db->sql(), QStringLiteral("COMMIT"));

    for (int i = 0; i < 200 && recorder.stats().gainAudits == 0; ++i) {
        rig.runPaced(50.0, 50, [] { return false; });
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_EQ(recorder.stats().gainAudits, 1u) << recorder.auditFailure().toStdString();
    rig.engine->post(SessionCommand::EmergencyStop);
    rig.engine->runTicks(2);
    recorder.finish();
    EXPECT_TRUE(recorder.auditFailure().isEmpty()) << recorder.auditFailure().toStdString();

    QSqlQuery q =
        mustExec(m_db->sql(),
                 QStringLiteral("SELECT field, old_value, new_value, login FROM audit_log "
                                "WHERE entity = 'gains' AND entity_id = ?"),
                 {sessionId});
    ASSERT_TRUE(q.next());
    EXPECT_EQ(q.value(0).toString(), QStringLiteral("ASTFC.slope_per_s (live)"));
    EXPECT_EQ(q.value(1).toDouble(), before);
    EXPECT_EQ(q.value(2).toDouble(), 45.0);
    EXPECT_EQ(q.value(3).toString(), QStringLiteral("eve-recorder"));
    EXPECT_FALSE(q.next());
    q.finish();
    EXPECT_EQ(scalar(m_db->sql(),
                     QStringLiteral("SELECT COUNT(*) FROM events WHERE session_id = ? AND kind = "
                                    "'parameter_changed' AND detail LIKE 'parameter slope_per_s%'"),
                     {sessionId})
                  .toInt(),
              1);
}
