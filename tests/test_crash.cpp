// Nothing recorded is lost when the program dies: a real softcpm-cli child records a long
// real-time session into one SQLite file and is killed with SIGKILL at a random moment, again
// and again. After every kill the database opens, passes PRAGMA integrity_check, the killed
// session is marked interrupted, and its samples are exactly 0..n-1 with n == sample_count
// (every sample of every committed batch, nothing half-written).
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QDateTime>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QThread>
#include <algorithm>
#include <cstdio>
#include <random>

#include "ui/records/Database.h"
#include "ui/records/RecordStore.h"
#include "ui/records/SessionExport.h"

namespace softcpm {
namespace {

QCoreApplication& app() {
    static int argc = 1;
    static char name[] = "test_crash";
    static char* argv[] = {name, nullptr};
    static QCoreApplication instance(argc, argv);
    return instance;
}

const QString kPassword = QStringLiteral("crash-test-password");

// Long enough that no run ends by itself before it is killed.
const char* const kScenario = R"({
  "controller": { "type": "ASTFC" },
  "session": { "lower_deg": -10, "upper_deg": 10, "speed_deg_per_s": 10,
               "pause_lower_s": 0.5, "pause_upper_s": 0.5, "duration_s": 600 },
  "prescription": { "lower_deg": -30, "upper_deg": 30, "max_speed_deg_per_s": 20 },
  "supervisor": { "max_consecutive_overruns": 100000 },
  "seed": 11
})";

QProcessEnvironment environment(bool newUser) {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(
        newUser ? QStringLiteral("SOFTCPM_NEW_PASSWORD") : QStringLiteral("SOFTCPM_PASSWORD"),
        kPassword);
    return env;
}

struct SampleRange {
    qint64 count = 0;
    qint64 minSequence = -1;
    qint64 maxSequence = -1;
};

/// Decodes every stored block of the session (a damaged one would throw).
SampleRange sampleRange(Database& db, qint64 sessionId) {
    SampleRange r;
    forEachSample(db, sessionId, [&](const RecordedSample& s) {
        const auto sequence = static_cast<qint64>(s.sequence);
        if (r.count == 0) r.minSequence = sequence;
        r.maxSequence = std::max(r.maxSequence, sequence);
        ++r.count;
    });
    return r;
}

TEST(Crash, SigkillMidSessionLosesNoCommittedSampleAndMarksTheSessionInterrupted) {
    app();
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString dbPath = dir.filePath(QStringLiteral("records.sqlite"));
    const QString scenario = dir.filePath(QStringLiteral("long.json"));
    {
        QFile f(scenario);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(kScenario);
    }
    {
        QProcess add;
        add.setProcessEnvironment(environment(true));
        add.start(QStringLiteral(SOFTCPM_CLI_PATH),
                  {"user", "add", "--db", dbPath, "--login", "eng", "--name", "Engineer", "--role",
                   "administrator"});
        ASSERT_TRUE(add.waitForFinished(60000));
        ASSERT_EQ(add.exitCode(), 0) << add.readAllStandardError().toStdString();
    }

    const std::uint64_t seed =
        qEnvironmentVariableIsSet("SOFTCPM_CRASH_SEED")
            ? qEnvironmentVariable("SOFTCPM_CRASH_SEED").toULongLong()
            : static_cast<std::uint64_t>(QDateTime::currentMSecsSinceEpoch());
    std::printf("crash test seed %llu (set SOFTCPM_CRASH_SEED to repeat)\n",
                static_cast<unsigned long long>(seed));
    std::mt19937_64 random(seed);
    std::uniform_int_distribution<int> delayMs(300, 3000);

    constexpr int kKills = 12;
    QElapsedTimer total;
    total.start();
    qint64 previousSession = 0;
    int killsAfterFirstBatch = 0;
    for (int k = 0; k < kKills; ++k) {
        const int delay = delayMs(random);
        QProcess child;
        child.setProcessEnvironment(environment(false));
        child.start(QStringLiteral(SOFTCPM_CLI_PATH),
                    {"session", "--device", "sim-realtime", "--scenario", scenario, "--db", dbPath,
                     "--user", "eng"});
        ASSERT_TRUE(child.waitForStarted(10000));
        // Wait until the session is begun and recording (the child says so), then let it run.
        QByteArray out;
        QElapsedTimer wait;
        wait.start();
        while (!out.contains("recording as session") && wait.elapsed() < 20000 &&
               child.state() == QProcess::Running) {
            child.waitForReadyRead(100);
            out += child.readAllStandardOutput();
        }
        ASSERT_TRUE(out.contains("recording as session"))
            << out.toStdString() << child.readAllStandardError().toStdString();
        const auto m = QRegularExpression(QStringLiteral("recording as session (\\d+)"))
                           .match(QString::fromLatin1(out));
        const qint64 sessionId = m.captured(1).toLongLong();
        ASSERT_GT(sessionId, previousSession);
        previousSession = sessionId;
        QThread::msleep(static_cast<unsigned long>(delay));
        ASSERT_EQ(child.state(), QProcess::Running)
            << "ended before the kill: " << child.readAllStandardError().toStdString();
        child.kill();  // SIGKILL
        ASSERT_TRUE(child.waitForFinished(10000));
        ASSERT_EQ(child.exitStatus(), QProcess::CrashExit);

        // What the next start of the program does: open, mark, check.
        auto db = Database::open(DatabaseLocation::parse(dbPath));
        EXPECT_GE(db->markInterruptedSessions(), 1) << "kill " << k;
        QString detail;
        EXPECT_TRUE(db->integrityOk(&detail)) << "kill " << k << ": " << detail.toStdString();
        RecordStore store(*db);
        const std::optional<SessionRecord> session = store.session(sessionId);
        ASSERT_TRUE(session) << "kill " << k;
        EXPECT_EQ(session->status, SessionStatus::Interrupted) << "kill " << k;
        EXPECT_TRUE(session->endedAt.isValid()) << "kill " << k;
        const SampleRange r = sampleRange(*db, sessionId);
        EXPECT_EQ(r.count, session->sampleCount) << "kill " << k;
        if (r.count > 0) {
            EXPECT_EQ(r.minSequence, 0) << "kill " << k;
            EXPECT_EQ(r.maxSequence, r.count - 1) << "kill " << k << ": a gap in the samples";
        }
        // At 1 kHz with 100 ms batches, a kill a second after recording began comes long after
        // the first commit.
        if (delay >= 1000) {
            EXPECT_GT(r.count, 0) << "kill " << k << " after " << delay << " ms";
            ++killsAfterFirstBatch;
        }
        std::printf("kill %2d after %4d ms: session %lld interrupted with %lld samples (%.1f s)\n",
                    k, delay, static_cast<long long>(sessionId), static_cast<long long>(r.count),
                    r.count / 1000.0);
    }
    // Every killed session is still interrupted and the file holds all of them.
    auto db = Database::open(DatabaseLocation::parse(dbPath));
    int interrupted = 0;
    for (const SessionRecord& s : RecordStore(*db).recentSessions()) {
        interrupted += s.status == SessionStatus::Interrupted ? 1 : 0;
    }
    EXPECT_EQ(interrupted, kKills);
    std::printf("%d kills (%d after the first batch) in %.1f s\n", kKills, killsAfterFirstBatch,
                total.elapsed() / 1000.0);
}

}  // namespace
}  // namespace softcpm
