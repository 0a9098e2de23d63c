// softcpm-cli loadtest end to end: a few stations at 1 kHz for a few seconds into SQLite and,
// with SOFTCPM_TEST_POSTGRES_URL, into a scratch PostgreSQL database; every station must
// commit every sample it was fed, and the report must say so in numbers. Bad input exits 2.
// (The long measurement, the largest N on this machine, is in docs/benchmarks.md.)
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QDir>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QUrl>
#include <algorithm>

#include "RecordsTestSupport.h"
#include "ui/records/Database.h"

namespace softcpm {
namespace {

QCoreApplication& app() {
    static int argc = 1;
    static char name[] = "test_loadtest";
    static char* argv[] = {name, nullptr};
    static QCoreApplication instance(argc, argv);
    return instance;
}

struct CliRun {
    int exitCode = -1;
    QString out, err;
};

CliRun loadtest(const QStringList& args) {
    QProcess p;
    p.start(QStringLiteral(SOFTCPM_CLI_PATH), QStringList{QStringLiteral("loadtest")} + args);
    CliRun r;
    if (!p.waitForFinished(180000)) {
        p.kill();
        p.waitForFinished();
    }
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = QString::fromLocal8Bit(p.readAllStandardOutput());
    r.err = QString::fromLocal8Bit(p.readAllStandardError());
    return r;
}

/// Each station row of the report: produced == committed, lost 0, ring_full 0. The lag is
/// real time on a shared, loaded machine: PASS (exit 0) needs it <= 1 s everywhere; a LIMIT
/// (exit 1) is accepted only with every sample committed and a lag above 1 s named, and the
/// lag must stay below 10 s (a recorder that stalls for good fails).
void expectEveryStationComplete(const CliRun& r, int stations) {
    ASSERT_TRUE(r.exitCode == 0 || r.exitCode == 1) << r.out.toStdString() << r.err.toStdString();
    const QRegularExpression row(
        QStringLiteral(
            "^\\s*(\\d+)\\s+(\\d+)\\s+(\\d+)\\s+(\\d+)\\s+(\\d+)\\s+(\\d+)\\s+([0-9.]+)$"),
        QRegularExpression::MultilineOption);
    int seen = 0;
    double worstLag = 0.0;
    for (auto it = row.globalMatch(r.out); it.hasNext();) {
        const auto m = it.next();
        ++seen;
        const qint64 produced = m.captured(3).toLongLong();
        EXPECT_GT(produced, 4000) << "about 1 000 samples per second for 6 s";
        EXPECT_EQ(m.captured(4).toLongLong(), produced) << m.captured(0).toStdString();
        EXPECT_EQ(m.captured(5).toLongLong(), 0);
        EXPECT_EQ(m.captured(6).toLongLong(), 0);
        worstLag = std::max(worstLag, m.captured(7).toDouble());
    }
    EXPECT_EQ(seen, stations) << r.out.toStdString();
    EXPECT_LT(worstLag, 10.0);
    if (r.exitCode == 0) {
        EXPECT_TRUE(r.out.contains(QStringLiteral("PASS: no sample lost")));
        EXPECT_LE(worstLag, 1.0);
    } else {
        EXPECT_TRUE(r.out.contains(QStringLiteral("LIMIT:")));
        EXPECT_GT(worstLag, 1.0) << "exit 1 without loss must be the lag";
    }
    EXPECT_TRUE(r.out.contains(QStringLiteral("bytes per sample")));
}

TEST(LoadTest, ThreeStationsIntoSqliteLoseNothing) {
    app();
    QTemporaryDir dir;
    const CliRun r = loadtest({"--db", dir.filePath(QStringLiteral("load.sqlite")), "--stations",
                               "3", "--minutes", "0.1"});
    expectEveryStationComplete(r, 3);
}

TEST(LoadTest, FourStationsIntoPostgresLoseNothing) {
    app();
    const QByteArray url = qgetenv("SOFTCPM_TEST_POSTGRES_URL");
    if (url.isEmpty()) GTEST_SKIP() << "SOFTCPM_TEST_POSTGRES_URL is not set";
    test_support::PostgresScratchDatabase scratch(DatabaseLocation::parse(QString::fromUtf8(url)));
    const DatabaseLocation& l = scratch.location;
    // The password goes in PGPASSWORD, not on the command line.
    qputenv("PGPASSWORD", l.password.toUtf8());
    const QString target = QStringLiteral("postgresql://%1@%2:%3/%4")
                               .arg(QString::fromUtf8(QUrl::toPercentEncoding(l.user)), l.host)
                               .arg(l.port)
                               .arg(l.databaseName);
    const CliRun r = loadtest({"--db", target, "--stations", "4", "--minutes", "0.1"});
    qunsetenv("PGPASSWORD");
    expectEveryStationComplete(r, 4);
}

TEST(LoadTest, BadInputExitsTwoNamingTheOption) {
    app();
    QTemporaryDir dir;
    const QString db = dir.filePath(QStringLiteral("load.sqlite"));
    CliRun r = loadtest({"--db", db, "--stations", "0", "--minutes", "1"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QStringLiteral("--stations"))) << r.err.toStdString();
    r = loadtest({"--db", db, "--stations", "2.5", "--minutes", "1"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QStringLiteral("whole number"))) << r.err.toStdString();
    r = loadtest({"--db", db, "--stations", "2"});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QStringLiteral("--minutes"))) << r.err.toStdString();
}

}  // namespace
}  // namespace softcpm
