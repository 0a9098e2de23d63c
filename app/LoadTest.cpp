#include "app/LoadTest.h"

#include <QDateTime>
#include <QFileInfo>
#include <QSqlError>
#include <QSqlQuery>
#include <QVariant>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <thread>

#include "core/AstfcController.h"
#include "core/CpmSession.h"
#include "core/SafetySupervisor.h"
#include "core/SpscRing.h"
#include "devices/ControlEngine.h"
#include "devices/MuscleLoadEstimator.h"
#include "devices/SimulatedJointDevice.h"
#include "ui/records/RecordStore.h"
#include "ui/records/Schema.h"
#include "ui/records/SessionRecorder.h"

namespace softcpm {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPeriodS = 0.001;
constexpr std::size_t kSourceSamples = 20000;  // 20 s of a CPM session, replayed

/// 20 s of the simulated joint in a CPM session (the machine of softcpm-cli session --device
/// sim), in lock-step.
std::vector<EngineSample> simulatedSamples() {
    CpmSessionConfig c;
    c.lowerDeg = -20.0;
    c.upperDeg = 25.0;
    c.speedDegPerS = 8.0;
    c.accelerationDegPerS2 = 16.0;
    c.pauseLowerS = 2.0;
    c.pauseUpperS = 2.0;
    c.cycles = 0;  // by duration
    c.durationS = 600.0;
    c.prescribedLowerDeg = -30.0;
    c.prescribedUpperDeg = 30.0;
    c.prescribedMaxSpeedDegPerS = 15.0;
    SimulatedJointDevice joint{SimulatedJointConfig{}};
    std::string error;
    if (!joint.configure(&error) || !joint.activate(&error)) {
        throw RecordsError(
            QStringLiteral("the simulated joint: %1").arg(QString::fromStdString(error)));
    }
    AstfcController controller;
    CpmSession session(c);
    SupervisorLimits limits;
    limits.prescribedLowerDeg = c.prescribedLowerDeg;
    limits.prescribedUpperDeg = c.prescribedUpperDeg;
    limits.deviceTimeoutS = 1.0;  // lock-step on a loaded machine
    SafetySupervisor supervisor(limits);
    MuscleLoadEstimator load(referencePlantParameters());
    ControlEngine engine(joint, controller, session, supervisor, load, EngineConfig{});
    engine.post(SessionCommand::Start);
    std::vector<EngineSample> out;
    out.reserve(kSourceSamples);
    EngineSample s;
    SessionEvent e;
    while (out.size() < kSourceSamples) {
        engine.runTicks(1000);
        while (engine.loggerRing().tryPop(s)) out.push_back(s);
        while (engine.eventRing().tryPop(e)) {
        }
    }
    out.resize(kSourceSamples);
    return out;
}

qint64 scalar(Database& db, const QString& sql) {
    QSqlQuery q(db.sql());
    if (!q.exec(sql) || !q.next()) {
        throw RecordsError(QStringLiteral("%1: %2").arg(sql, q.lastError().text()));
    }
    return q.value(0).toLongLong();
}

/// Rows inserted into sample_blocks so far and its size in bytes (server statistics on
/// PostgreSQL; the block count and the file on SQLite).
std::pair<qint64, qint64> serverCounters(Database& db) {
    if (db.isPostgres()) {
        // The statistics of this backend's own view are cached per transaction: read afresh.
        QSqlQuery(db.sql()).exec(QStringLiteral("SELECT pg_stat_clear_snapshot()"));
        return {scalar(db, QStringLiteral("SELECT COALESCE(SUM(n_tup_ins), 0) FROM "
                                          "pg_stat_user_tables WHERE relname = 'sample_blocks'")),
                scalar(db, QStringLiteral("SELECT pg_total_relation_size('sample_blocks')"))};
    }
    // Called before the stations write and after they finished: the WAL is folded into the
    // file first, so the growth is the blocks' pages, not the journal's copies of them.
    QSqlQuery(db.sql()).exec(QStringLiteral("PRAGMA wal_checkpoint(TRUNCATE)"));
    return {scalar(db, QStringLiteral("SELECT COUNT(*) FROM sample_blocks")),
            QFileInfo(db.location().sqlitePath).size()};
}

/// A user for the load test's sessions that can never log in (its hash is no hash).
User loadTestUser(Database& db) {
    const QString login = QStringLiteral("loadtest-%1").arg(QDateTime::currentMSecsSinceEpoch());
    QSqlQuery q(db.sql());
    q.prepare(
        QStringLiteral(
            "INSERT INTO users (login, full_name, role, password_hash, active, created_at) VALUES "
            "(?, 'softcpm-cli loadtest', 'therapist', '!', 1, ?)") +
        returningId(db.isPostgres()));
    q.addBindValue(login);
    q.addBindValue(QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs));
    if (!q.exec()) {
        throw RecordsError(QStringLiteral("loadtest user: %1").arg(q.lastError().text()));
    }
    User u;
    u.id =
        db.isPostgres() ? (q.next() ? q.value(0).toLongLong() : 0) : q.lastInsertId().toLongLong();
    u.login = login;
    u.role = Role::Therapist;
    u.active = true;
    return u;
}

struct Station {
    explicit Station(const DatabaseLocation& location, qint64 session)
        : ring(16384), events(64), recorder(location, session, ring, events) {}
    SpscRing<EngineSample> ring;
    SpscRing<SessionEvent> events;
    SessionRecorder recorder;
    std::atomic<std::uint64_t> produced{0};
    std::atomic<std::uint64_t> ringFull{0};
};

}  // namespace

LoadTestResult runLoadTest(const LoadTestConfig& config,
                           const std::function<void(double, const LoadTestResult&)>& progress) {
    auto db = Database::open(config.location);
    if (scalar(*db, QStringLiteral("SELECT COUNT(*) FROM patients")) > 0) {
        throw InvalidRecord(QStringLiteral("%1 holds patient records: run the load test against "
                                           "a scratch database")
                                .arg(config.location.displayName()));
    }
    std::vector<EngineSample> source;
    try {
        source = simulatedSamples();
    } catch (const std::exception& e) {  // a configuration the session or engine refuses
        throw RecordsError(
            QStringLiteral("the simulated session: %1").arg(QString::fromLocal8Bit(e.what())));
    }
    const User user = loadTestUser(*db);
    RecordStore store(*db);
    std::vector<std::unique_ptr<Station>> stations;
    LoadTestResult result;
    for (int i = 0; i < config.stations; ++i) {
        SessionRecord r;
        r.device = QStringLiteral("LOADTEST");
        r.simulation = true;
        r.station = QStringLiteral("%1-loadtest-%2").arg(Database::stationName()).arg(i + 1);
        r.controllerKind = QStringLiteral("ASTFC");
        r.programVersion = QStringLiteral("loadtest");
        const qint64 session = store.beginSession(user, r);
        stations.push_back(std::make_unique<Station>(config.location, session));
        QString error;
        if (!stations.back()->recorder.start(&error)) {
            throw RecordsError(QStringLiteral("station %1 of %2 cannot record: %3")
                                   .arg(i + 1)
                                   .arg(config.stations)
                                   .arg(error));
        }
        result.stations.push_back({});
        result.stations.back().sessionId = session;
    }
    const auto [rows0, bytes0] = serverCounters(*db);

    // The feeder: every millisecond of real time is one sample for every station, pushed in
    // steps of 5 ms (what the engine's 1 kHz thread would have pushed by then).
    const auto t0 = Clock::now();
    const auto duration = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(config.minutes * 60.0));
    std::atomic<bool> stop{false};
    std::thread feeder([&] {
        std::uint64_t next = 0;
        while (!stop.load(std::memory_order_relaxed)) {
            const auto now = Clock::now();
            const auto due = static_cast<std::uint64_t>(
                std::chrono::duration<double>(std::min(now - t0, duration)).count() / kPeriodS);
            for (; next < due; ++next) {
                for (std::unique_ptr<Station>& st : stations) {
                    EngineSample s = source[next % source.size()];
                    s.sequence = next;
                    s.loop.timeS = static_cast<double>(next) * kPeriodS;
                    if (!st->ring.tryPush(s)) st->ringFull.fetch_add(1, std::memory_order_relaxed);
                    st->produced.store(next + 1, std::memory_order_relaxed);
                }
            }
            if (now - t0 >= duration) break;
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
    });

    auto sample = [&](bool measureLag) {
        const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
        for (std::size_t i = 0; i < stations.size(); ++i) {
            LoadTestStation& r = result.stations[i];
            const RecorderStats stats = stations[i]->recorder.stats();
            r.produced = stations[i]->produced.load(std::memory_order_relaxed);
            r.ringFull = stations[i]->ringFull.load(std::memory_order_relaxed);
            r.committed = stats.samplesCommitted;
            if (measureLag) {
                // Sample k is due at k ms; the last committed one was due at committed ms.
                r.maxLagS =
                    std::max(r.maxLagS, elapsed - static_cast<double>(r.committed) * kPeriodS);
            }
        }
        result.seconds = elapsed;
    };
    auto nextReport = t0;
    while (Clock::now() - t0 < duration) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        sample(true);
        if (progress && Clock::now() >= nextReport) {
            progress(result.seconds, result);
            nextReport += std::chrono::seconds(1);
        }
    }
    stop.store(true);
    feeder.join();
    sample(true);
    const double measured = std::chrono::duration<double>(Clock::now() - t0).count();
    for (std::size_t i = 0; i < stations.size(); ++i) {
        const RecorderStats stats = stations[i]->recorder.finish();
        LoadTestStation& r = result.stations[i];
        r.produced = stations[i]->produced.load();
        r.ringFull = stations[i]->ringFull.load();
        r.committed = stats.samplesCommitted;
        r.failure = stations[i]->recorder.failure();
        store.finishSession(r.sessionId,
                            r.failure.isEmpty() ? SessionStatus::Completed : SessionStatus::Aborted,
                            stations[i]->recorder.metrics().toJson());
    }
    const auto [rows1, bytes1] = serverCounters(*db);
    result.seconds = measured;
    result.serverRows = rows1 - rows0;
    result.serverBytes = bytes1 - bytes0;
    return result;
}

}  // namespace softcpm
