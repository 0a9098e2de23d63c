// Records benchmarks (issue 5), run by hand or by scripts/run-benchmarks.sh; numbers, never
// pass/fail:
//  - BM_RecorderInsert: sustained insert rate of 1 kHz samples through SessionRecorder with the
//    production settings (WAL, synchronous=FULL, one transaction per batch), for 100-row (the
//    100 ms batch at 1 kHz) and 1000-row batches and several multi-row INSERT sizes.
//  - BM_RecordedSession30Min: a 30-minute CPM session (1 800 000 ticks) in lock-step at a
//    bounded multiple of real time with the writer thread recording concurrently: lost samples,
//    the logger ring's high-water mark, elapsed time and speed-up over real time.
// Both run on SQLite in /tmp; with SOFTCPM_TEST_POSTGRES_URL set, also on PostgreSQL.
#include <benchmark/benchmark.h>

#include "../RecordsTestSupport.h"

#include <QApplication>
#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QRandomGenerator>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <thread>
#include <vector>

#include "core/AstfcController.h"
#include "core/CpmSession.h"
#include "core/SafetySupervisor.h"
#include "devices/ControlEngine.h"
#include "devices/MuscleLoadEstimator.h"
#include "devices/SimulatedJointDevice.h"
#include "ui/SessionReport.h"
#include "ui/records/Database.h"
#include "ui/records/RecordStore.h"
#include "ui/records/SampleStorage.h"
#include "ui/records/Schema.h"
#include "ui/records/SessionExport.h"
#include "ui/records/SessionHdf5Export.h"
#include "ui/records/SessionRecorder.h"

using namespace softcpm;

namespace {

constexpr double kPeriodS = 0.001;

/// Runs one statement on the PostgreSQL server of @p server (its own short connection).
bool postgresAdmin(const DatabaseLocation& server, const QString& sql) {
    const QString connection = QStringLiteral("bench-admin");
    bool ok = false;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), connection);
        db.setHostName(server.host);
        db.setPort(server.port);
        db.setUserName(server.user);  // the password: PGPASSWORD or PGPASSFILE
        db.setDatabaseName(server.databaseName);
        QSqlQuery q(db);
        ok = db.open() && q.exec(sql);
        if (!ok) {
            std::fprintf(stderr, "%s: %s\n", qPrintable(sql),
                         qPrintable(db.isOpen() ? q.lastError().text() : db.lastError().text()));
        }
        q.finish();
        db.close();
    }
    QSqlDatabase::removeDatabase(connection);
    return ok;
}

/// A fresh records database: an SQLite file under /tmp, or a database of its own on the
/// PostgreSQL test server (created here, dropped afterwards).
struct BenchDatabase {
    explicit BenchDatabase(bool postgres)
        : dir(QStringLiteral("/tmp/softcpm-records-bench-XXXXXX")) {
        if (postgres) {
            server = *test_support::postgresTestServer();  // havePostgres() checked it is set
            scratchName = QStringLiteral("softcpm_bench_%1_%2")
                              .arg(QCoreApplication::applicationPid())
                              .arg(QRandomGenerator::global()->generate());
            postgresAdmin(server, QStringLiteral("CREATE DATABASE ") + scratchName);
            location = server;
            location.databaseName = scratchName;
        } else {
            location = DatabaseLocation::parse(dir.filePath(QStringLiteral("bench.sqlite")));
        }
        db = Database::open(location);
        if (postgres) {
            // Otherwise an autovacuum worker (which DROP DATABASE ... FORCE may not end) is
            // often still busy on the samples when the benchmark drops its database.
            QSqlQuery q(db->sql());
            q.exec(QStringLiteral("ALTER TABLE sample_blocks SET (autovacuum_enabled = false)"));
        }
    }
    ~BenchDatabase() {
        db.reset();
        if (!scratchName.isEmpty()) {
            postgresAdmin(
                server, QStringLiteral("DROP DATABASE IF EXISTS %1 WITH (FORCE)").arg(scratchName));
        }
    }
    /// A user of its own and a running session to record into.
    qint64 beginSession() {
        return test_support::beginScratchSession(*db, QStringLiteral("bench"));
    }
    QTemporaryDir dir;
    DatabaseLocation server;
    QString scratchName;
    DatabaseLocation location;
    std::unique_ptr<Database> db;
};

bool havePostgres() { return !qgetenv("SOFTCPM_TEST_POSTGRES_URL").isEmpty(); }

CpmSessionConfig benchSession(double durationS) {
    CpmSessionConfig c;
    c.lowerDeg = -20.0;
    c.upperDeg = 25.0;
    c.speedDegPerS = 8.0;
    c.accelerationDegPerS2 = 16.0;
    c.pauseLowerS = 2.0;
    c.pauseUpperS = 2.0;
    c.cycles = 0;
    c.durationS = durationS;
    c.prescribedLowerDeg = -30.0;
    c.prescribedUpperDeg = 30.0;
    c.prescribedMaxSpeedDegPerS = 15.0;
    return c;
}

/// The simulated machine of softcpm-cli session --device sim.
struct Rig {
    explicit Rig(const CpmSessionConfig& config)
        : joint(SimulatedJointConfig{}),
          session(config),
          supervisor(limits(config)),
          load(referencePlantParameters()) {
        std::string error;
        if (!joint.configure(&error) || !joint.activate(&error)) {
            throw std::runtime_error(error);
        }
        engine = std::make_unique<ControlEngine>(joint, controller, session, supervisor, load,
                                                 EngineConfig{});
    }
    static SupervisorLimits limits(const CpmSessionConfig& c) {
        SupervisorLimits l;
        l.prescribedLowerDeg = c.prescribedLowerDeg;
        l.prescribedUpperDeg = c.prescribedUpperDeg;
        l.maxConsecutiveOverruns = 1000000;
        // Lock-step on a loaded shared machine: a read preempted for 10 ms is not a device
        // timeout here.
        l.deviceTimeoutS = 1.0;
        return l;
    }
    SimulatedJointDevice joint;
    AstfcController controller;
    CpmSession session;
    SafetySupervisor supervisor;
    MuscleLoadEstimator load;
    std::unique_ptr<ControlEngine> engine;
};

/// Realistic samples (a running session) to replay with fresh sequence numbers.
const std::vector<EngineSample>& recordedSamples() {
    static const std::vector<EngineSample> samples = [] {
        Rig rig(benchSession(600.0));
        rig.engine->post(SessionCommand::Start);
        std::vector<EngineSample> out;
        EngineSample s;
        while (out.size() < 20000) {
            rig.engine->runTicks(1000);
            while (rig.engine->loggerRing().tryPop(s)) {
                out.push_back(s);
            }
            SessionEvent e;
            while (rig.engine->eventRing().tryPop(e)) {
            }
        }
        return out;
    }();
    return samples;
}

// --- (a) sustained insert rate ---------------------------------------------------------------

/// range(0): samples per transaction (100 = a 100 ms batch at 1 kHz); range(1): 1 = PostgreSQL.
void BM_RecorderInsert(benchmark::State& state) {
    const auto rowsPerBatch = static_cast<std::size_t>(state.range(0));
    const bool postgres = state.range(1) != 0;
    if (postgres && !havePostgres()) {
        state.SkipWithError("SOFTCPM_TEST_POSTGRES_URL is not set");
        return;
    }
    const std::vector<EngineSample>& source = recordedSamples();
    BenchDatabase bench(postgres);
    const qint64 sessionId = bench.beginSession();
    SpscRing<EngineSample> ring(16384);
    SpscRing<SessionEvent> events(64);
    SessionRecorder recorder(bench.location, sessionId, ring, events);
    std::uint64_t sequence = 0;
    for (auto _ : state) {
        state.PauseTiming();
        for (std::size_t i = 0; i < rowsPerBatch; ++i) {
            EngineSample s = source[sequence % source.size()];
            s.sequence = sequence;
            s.loop.timeS = static_cast<double>(sequence) * kPeriodS;
            ++sequence;
            ring.tryPush(s);
        }
        state.ResumeTiming();
        if (!recorder.drainOnce()) {
            state.SkipWithError(recorder.failure().toLocal8Bit().constData());
            break;
        }
    }
    const RecorderStats stats = recorder.finish();
    state.SetItemsProcessed(static_cast<std::int64_t>(stats.samplesCommitted));
    state.counters["rows_per_s"] = benchmark::Counter(static_cast<double>(stats.samplesCommitted),
                                                      benchmark::Counter::kIsRate);
    state.counters["x_1kHz"] = benchmark::Counter(
        static_cast<double>(stats.samplesCommitted) / 1000.0, benchmark::Counter::kIsRate);
    state.counters["max_batch_ms"] = stats.maxBatchMs;
}
BENCHMARK(BM_RecorderInsert)
    ->ArgNames({"rows_per_txn", "pg"})
    ->Args({100, 0})
    ->Args({1000, 0})
    ->Args({10000, 0})
    ->Args({100, 1})
    ->Args({1000, 1})
    ->Args({10000, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

// --- (b) a recorded 30-minute session -------------------------------------------------------

/// range(0): the engine's bound, in multiples of real time (0: as fast as the writer keeps up,
/// the engine waiting for it); range(1): 1 = PostgreSQL.
void BM_RecordedSession30Min(benchmark::State& state) {
    const double speedUp = static_cast<double>(state.range(0));
    const bool postgres = state.range(1) != 0;
    if (postgres && !havePostgres()) {
        state.SkipWithError("SOFTCPM_TEST_POSTGRES_URL is not set");
        return;
    }
    constexpr std::uint64_t kTicks = 1800000;  // 30 minutes at 1 kHz
    for (auto _ : state) {
        BenchDatabase bench(postgres);
        const qint64 sessionId = bench.beginSession();
        Rig rig(benchSession(1800.0));
        SessionRecorder recorder(bench.location, sessionId, rig.engine->loggerRing(),
                                 rig.engine->eventRing());
        QString error;
        if (!recorder.start(&error)) {
            state.SkipWithError(error.toLocal8Bit().constData());
            return;
        }
        rig.engine->post(SessionCommand::Start);
        const auto t0 = std::chrono::steady_clock::now();
        std::uint64_t ran = 0;
        constexpr std::uint64_t kChunk = 50;
        std::uint64_t waits = 0;
        SpscRing<EngineSample>& ring = rig.engine->loggerRing();
        while (ran < kTicks) {
            if (speedUp <= 0.0) {
                // As fast as the machine allows: the engine waits while the writer is more
                // than half a ring behind (counted in engine_waits), so nothing is dropped.
                while (ring.size() > ring.capacity() / 2) {
                    ++waits;
                    std::this_thread::sleep_for(std::chrono::milliseconds(1));
                }
                ran += rig.engine->runTicks(kChunk);
                continue;
            }
            ran += rig.engine->runTicks(kChunk);
            std::this_thread::sleep_until(
                t0 +
                std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                    std::chrono::duration<double>(static_cast<double>(ran) * kPeriodS / speedUp)));
        }
        const double engineS =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const RecorderStats stats = recorder.finish();
        const double totalS =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const EngineStats engine = rig.engine->stats();
        // Dropped by the engine (ring full) or drained but not committed (a failed write).
        const std::uint64_t lost = ran - stats.samplesCommitted;
        state.SetIterationTime(totalS);
        state.counters["ticks"] = static_cast<double>(ran);
        state.counters["samples_committed"] = static_cast<double>(stats.samplesCommitted);
        state.counters["lost"] = static_cast<double>(lost);
        state.counters["sequence_gaps"] = static_cast<double>(stats.sequenceGaps);
        state.counters["logger_dropped"] = static_cast<double>(engine.loggerDropped);
        state.counters["engine_waits"] = static_cast<double>(waits);
        state.counters["ring_high_water"] = static_cast<double>(stats.ringHighWater);
        state.counters["ring_capacity"] = static_cast<double>(rig.engine->loggerRing().capacity());
        state.counters["elapsed_s"] = totalS;
        state.counters["x_realtime"] = static_cast<double>(ran) * kPeriodS / totalS;
        state.counters["engine_s"] = engineS;
        state.counters["batches"] = static_cast<double>(stats.batches);
        state.counters["max_batch_ms"] = stats.maxBatchMs;
        state.counters["mean_batch_ms"] =
            stats.batches > 0 ? stats.totalBatchMs / static_cast<double>(stats.batches) : 0.0;
        state.counters["failed"] = recorder.failed() ? 1.0 : 0.0;
        if (recorder.failed()) {
            std::fprintf(stderr, "recorder failed: %s\n",
                         recorder.failure().toLocal8Bit().constData());
        }
    }
}
BENCHMARK(BM_RecordedSession30Min)
    ->ArgNames({"x_bound", "pg"})
    ->Args({50, 0})
    ->Args({100, 0})
    ->Args({0, 0})
    ->Args({0, 1})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

// --- (c) bytes per stored sample ---------------------------------------------------------------

/// Bytes the database grew by for 5 minutes of realistic samples recorded in 100-sample
/// batches (one block each), divided by the samples: SQLite the file after a checkpoint
/// (blocks, their index, free space in pages), PostgreSQL pg_total_relation_size of
/// sample_blocks (heap, index, TOAST). Also reads them all back and checks every channel
/// against what was recorded at its resolution. range(0): 1 = PostgreSQL.
void BM_StoredBytesPerSample(benchmark::State& state) {
    const bool postgres = state.range(0) != 0;
    if (postgres && !havePostgres()) {
        state.SkipWithError("SOFTCPM_TEST_POSTGRES_URL is not set");
        return;
    }
    constexpr std::uint64_t kSamples = 300000;
    const std::vector<EngineSample>& source = recordedSamples();
    for (auto _ : state) {
        BenchDatabase bench(postgres);
        auto size = [&] {
            QSqlQuery q(bench.db->sql());
            if (postgres) {
                q.exec(QStringLiteral("SELECT pg_total_relation_size('sample_blocks')"));
                return q.next() ? q.value(0).toDouble() : 0.0;
            }
            q.exec(QStringLiteral("PRAGMA wal_checkpoint(TRUNCATE)"));
            q.finish();
            return static_cast<double>(QFileInfo(bench.location.sqlitePath).size());
        };
        const double before = size();
        const qint64 sessionId = bench.beginSession();
        SpscRing<EngineSample> ring(16384);
        SpscRing<SessionEvent> events(64);
        std::vector<EngineSample> recorded;
        recorded.reserve(kSamples);
        {
            SessionRecorder recorder(bench.location, sessionId, ring, events);
            for (std::uint64_t k = 0; k < kSamples; ++k) {
                EngineSample e = source[k % source.size()];
                e.sequence = k;
                e.loop.timeS = static_cast<double>(k) * kPeriodS;
                recorded.push_back(e);
                ring.tryPush(e);
                if (k % 100 == 99 && !recorder.drainOnce()) break;
            }
            recorder.finish();
            if (recorder.failed()) {
                state.SkipWithError(recorder.failure().toLocal8Bit().constData());
                return;
            }
        }
        const double after = size();
        double worst = 0.0;  // in units of each channel's resolution
        std::uint64_t read = 0;
        forEachSample(*bench.db, sessionId, [&](const RecordedSample& r) {
            const EngineSample& e = recorded[r.sequence];
            for (const SampleChannel& c : sampleChannels()) {
                const double want = c.fromEngine(e);
                if (std::isfinite(want)) {
                    worst = std::max(worst, std::abs(c.get(r) - want) / c.resolution);
                }
            }
            ++read;
        });
        state.counters["bytes_per_sample"] = (after - before) / static_cast<double>(kSamples);
        state.counters["worst_error_in_resolutions"] = worst;
        state.counters["samples_read_back"] = static_cast<double>(read);
    }
}
BENCHMARK(BM_StoredBytesPerSample)
    ->ArgNames({"pg"})
    ->Arg(0)
    ->Arg(1)
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

// --- (d) export of a 30-minute session ----------------------------------------------------------

/// One SQLite database holding a 30-minute session (1 800 000 realistic samples in blocks),
/// made once for the export benchmarks.
struct ThirtyMinuteSession {
    ThirtyMinuteSession() : bench(false) {
        sessionId = bench.beginSession();
        const std::vector<EngineSample>& source = recordedSamples();
        constexpr std::uint64_t kSamples = 1800000;
        std::vector<EngineSample> batch;
        for (std::uint64_t k = 0; k < kSamples;) {
            SqlTransaction t(bench.db->sql(), false, QStringLiteral("bench samples"));
            SampleBlockWriter writer(bench.db->sql());
            batch.clear();
            for (std::uint64_t n = 0; n < 100000 && k < kSamples; ++n, ++k) {
                EngineSample e = source[k % source.size()];
                e.sequence = k;
                e.loop.timeS = static_cast<double>(k) * kPeriodS;
                batch.push_back(e);
            }
            QSqlError error;
            if (!writer.insert(sessionId, batch, &error)) {
                throw std::runtime_error(error.text().toStdString());
            }
            t.commit();
        }
        QSqlQuery q(bench.db->sql());
        q.prepare(QStringLiteral("UPDATE sessions SET sample_count = ? WHERE id = ?"));
        q.addBindValue(static_cast<qint64>(kSamples));
        q.addBindValue(sessionId);
        q.exec();
        RecordStore(*bench.db).finishSession(sessionId, SessionStatus::Completed, QJsonObject());
    }
    BenchDatabase bench;
    qint64 sessionId = 0;
};

/// range(0): 0 = samples.csv, events.csv and session.json; 1 = session.h5; 2 = report.pdf.
/// Wall time of one export into a fresh folder (the target: <= 5 s each).
void BM_Export30Min(benchmark::State& state) {
    static ThirtyMinuteSession session;
    const int format = static_cast<int>(state.range(0));
    for (auto _ : state) {
        QTemporaryDir out(QStringLiteral("/tmp/softcpm-export-bench-XXXXXX"));
        const auto t0 = std::chrono::steady_clock::now();
        QString error;
        bool ok = true;
        if (format == 0) {
            ok = exportSessionFiles(*session.bench.db, session.sessionId, out.path()).empty();
        } else if (format == 1) {
            ok = exportSessionHdf5(*session.bench.db, session.sessionId,
                                   QDir(out.path()).filePath(QStringLiteral("session.h5")))
                     .empty();
        } else {
            ok = writeSessionReportPdf(*session.bench.db, session.sessionId,
                                       QDir(out.path()).filePath(QStringLiteral("report.pdf")),
                                       &error);
        }
        state.SetIterationTime(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        if (!ok) {
            state.SkipWithError(error.isEmpty() ? "export failed"
                                                : error.toLocal8Bit().constData());
            return;
        }
        qint64 bytes = 0;
        for (const QFileInfo& f : QDir(out.path()).entryInfoList(QDir::Files)) bytes += f.size();
        state.counters["output_MB"] = static_cast<double>(bytes) / 1e6;
    }
}
BENCHMARK(BM_Export30Min)
    ->ArgNames({"format"})
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

}  // namespace

int main(int argc, char** argv) {
    // The PDF report renders Qwt plots (widgets): a GUI application, but no screen.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
        return 1;
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
