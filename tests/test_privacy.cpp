// Patient data that stays private, through the softcpm-cli binary: every file and folder the
// CLI writes is owner-only whatever the umask; the PostgreSQL password is never on any
// process's command line nor in any file the program writes; a command that only reads or that
// fails creates nothing (a missing --db exits 2 naming the path); a read-only database or
// folder is reported as read-only, never as damaged; a refused file is left byte for byte as
// it was without -wal/-shm; a failed --out write keeps the previous samples.csv and names the
// OS error. As root the "read-only" cases run the CLI without the capabilities that let root
// ignore file modes.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <QCoreApplication>
#include <QDir>
#include <QDirIterator>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QUuid>
#include <optional>

#include "RecordsTestSupport.h"
#include "ui/records/Database.h"

namespace softcpm {
namespace {

QCoreApplication& app() {
    static int argc = 1;
    static char name[] = "test_privacy";
    static char* argv[] = {name, nullptr};
    static QCoreApplication instance(argc, argv);
    return instance;
}

struct CliRun {
    int exitCode = -1;
    QString out;
    QString err;
    QString all() const { return out + err; }
};

/// How a CLI run is started.
struct CliOptions {
    QProcessEnvironment env;
    /// Without the capabilities that let root read and write whatever the file modes say (so
    /// that a read-only file is read-only for this run, as it is for every clinic user).
    bool honourFileModes = false;
    /// Called every few milliseconds while the CLI runs, with its pid.
    std::function<void(qint64)> whileRunning;
};

const QString kAdminPassword = QStringLiteral("admin-secret-1");

/// An environment whose home, configuration and data folders are under @p home, so that every
/// file the program writes lands in a folder the test inspects.
QProcessEnvironment isolatedEnvironment(const QString& home) {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    for (const char* name : {"SOFTCPM_PASSWORD", "SOFTCPM_NEW_PASSWORD"}) {
        env.remove(QString::fromLatin1(name));
    }
    env.insert(QStringLiteral("HOME"), home);
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), home + QStringLiteral("/.config"));
    env.insert(QStringLiteral("XDG_DATA_HOME"), home + QStringLiteral("/.local/share"));
    env.insert(QStringLiteral("XDG_CACHE_HOME"), home + QStringLiteral("/.cache"));
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    return env;
}

CliRun runCli(const QStringList& args, const CliOptions& options) {
    QProcess process;
    process.setProcessEnvironment(options.env);
    QString program = QStringLiteral(SOFTCPM_CLI_PATH);
    QStringList arguments = args;
    if (options.honourFileModes && ::geteuid() == 0) {
        arguments.prepend(program);
        arguments.prepend(QStringLiteral("--"));
        arguments.prepend(QStringLiteral("--inh-caps=-all"));
        arguments.prepend(QStringLiteral("--bounding-set=-all"));
        program = QStringLiteral("setpriv");
    }
    process.start(program, arguments);
    CliRun run;
    if (!process.waitForStarted(10000)) {
        run.err = QStringLiteral("cannot start ") + program;
        return run;
    }
    QElapsedTimer timer;
    timer.start();
    while (!process.waitForFinished(options.whileRunning ? 2 : 1000)) {
        if (options.whileRunning) options.whileRunning(process.processId());
        if (timer.elapsed() > 180000) {
            process.kill();
            process.waitForFinished();
            run.err = QStringLiteral("timed out");
            return run;
        }
    }
    run.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    run.out = QString::fromLocal8Bit(process.readAllStandardOutput());
    run.err = QString::fromLocal8Bit(process.readAllStandardError());
    return run;
}

int modeOf(const QString& path) {
    struct stat st {};
    if (::lstat(QFile::encodeName(path).constData(), &st) != 0) return -1;
    return static_cast<int>(st.st_mode & 07777);
}

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

void writeAll(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate)) << path.toStdString();
    ASSERT_EQ(f.write(bytes), bytes.size());
}

/// Every file and folder below @p root (not @p root itself).
QStringList everythingBelow(const QString& root) {
    QStringList paths;
    QDirIterator it(root, QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot,
                    QDirIterator::Subdirectories);
    while (it.hasNext()) paths << it.next();
    paths.sort();
    return paths;
}

/// Sets the umask for one test (the CLI inherits it) and puts the old one back.
class UmaskForTest {
public:
    explicit UmaskForTest(mode_t mask) : m_old(::umask(mask)) {}
    ~UmaskForTest() { ::umask(m_old); }

private:
    mode_t m_old;
};

// 3 cycles of 10 deg at 10 deg/s, short pauses: about 10 s of simulated time.
// --device sim runs in lock-step, but the supervisor still times each read with the wall
// clock: under a parallel build a preempted read took 20 ms against the default 10 ms
// (device_timeout at 0.72 s, measured here); 1 s leaves a margin of 50x.
const char* const kSessionScenario = R"({
  "controller": { "type": "ASTFC" },
  "session": { "lower_deg": 0, "upper_deg": 10, "speed_deg_per_s": 10,
               "acceleration_deg_per_s2": 40, "pause_lower_s": 0.2, "pause_upper_s": 0.2,
               "cycles": 3, "rest_angle_deg": 0 },
  "prescription": { "lower_deg": -40, "upper_deg": 40, "max_speed_deg_per_s": 30 },
  "supervisor": { "device_timeout_s": 1 },
  "seed": 3
})";

const char* const kRunScenario = R"({
  "controller": { "type": "ASTFC", "parameters": {} },
  "trajectory": { "type": "sine", "amplitude_deg": 10, "frequency_hz": 0.5, "offset_deg": 0 },
  "duration_s": 2,
  "seed": 7,
  "metrics_start_s": 1
})";

/// A temporary folder for the program's files (root) and one for the test's own inputs.
class PrivacyTest : public ::testing::Test {
protected:
    void SetUp() override {
        app();
        ASSERT_TRUE(m_root.isValid());
        ASSERT_TRUE(m_inputs.isValid());
        m_options.env = isolatedEnvironment(m_root.filePath(QStringLiteral("home")));
        m_sessionScenario = m_inputs.filePath(QStringLiteral("session.json"));
        writeAll(m_sessionScenario, kSessionScenario);
        m_runScenario = m_inputs.filePath(QStringLiteral("run.json"));
        writeAll(m_runScenario, kRunScenario);
    }
    QString root(const QString& relative) const { return m_root.filePath(relative); }
    CliRun cli(const QStringList& args, const QString& password = QString(),
               const QString& newPassword = QString()) {
        CliOptions options = m_options;
        if (!password.isEmpty()) options.env.insert(QStringLiteral("SOFTCPM_PASSWORD"), password);
        if (!newPassword.isEmpty()) {
            options.env.insert(QStringLiteral("SOFTCPM_NEW_PASSWORD"), newPassword);
        }
        return runCli(args, options);
    }
    /// The first administrator of a new database at @p db (created by this command).
    void addFirstAdministrator(const QString& db) {
        const CliRun r = cli({"user", "add", "--db", db, "--login", "admin", "--name", "Ada Admin",
                              "--role", "administrator"},
                             QString(), kAdminPassword);
        ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();
    }

    QTemporaryDir m_root;
    QTemporaryDir m_inputs;
    CliOptions m_options;
    QString m_sessionScenario;
    QString m_runScenario;
};

// --- 2. private files ---------------------------------------------------------------------------

TEST_F(PrivacyTest, EveryFileAndFolderTheCliWritesIsOwnerOnlyWhateverTheUmask) {
    const UmaskForTest permissive(022);  // what a clinic's desktop usually has
    const QString db = root("records/clinic/records.sqlite");  // its folders do not exist
    addFirstAdministrator(db);
    CliRun r =
        cli({"patient",         "add",    "--db",        db,          "--as",      "admin",
             "--record-number", "K-1001", "--name",      "Karl Knee", "--born",    "1960-04-01",
             "--joint",         "knee",   "--side",      "left",      "--lower",   "-30",
             "--upper",         "30",     "--max-speed", "10",        "--minutes", "30"},
            kAdminPassword);
    ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();
    r = cli({"session", "--device", "sim", "--scenario", m_sessionScenario, "--db", db, "--user",
             "admin", "--patient", "K-1001", "--out", root("out/session")},
            kAdminPassword);
    ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();
    r = cli({"export", "--db", db, "--user", "admin", "--session", "1", "--out",
             root("out/export/session-1")},
            kAdminPassword);
    ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();
    r = cli({"run", m_runScenario, "--out", root("out/run")});
    ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();

    // An export over files of an older version (0644) leaves them owner-only too.
    const QString older = m_inputs.filePath(QStringLiteral("older-export"));
    ASSERT_TRUE(QDir().mkpath(older));
    for (const char* name : {"samples.csv", "events.csv", "session.json", "report.pdf"}) {
        writeAll(QDir(older).filePath(QString::fromLatin1(name)), "old\n");
        ASSERT_EQ(modeOf(QDir(older).filePath(QString::fromLatin1(name))), 0644);
    }
    r = cli({"export", "--db", db, "--user", "admin", "--session", "1", "--out", older},
            kAdminPassword);
    ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();
    for (const QString& path : everythingBelow(older)) {
        EXPECT_EQ(modeOf(path), 0600) << path.toStdString();
    }

    const QStringList written = everythingBelow(m_root.path());
    for (const char* expected :
         {"records/clinic/records.sqlite", "out/session/samples.csv", "out/session/events.csv",
          "out/export/session-1/samples.csv", "out/export/session-1/session.json",
          "out/export/session-1/report.pdf", "out/run/samples.csv"}) {
        EXPECT_TRUE(written.contains(root(QString::fromLatin1(expected)))) << expected;
    }
    for (const QString& path : written) {
        const QFileInfo info(path);
        EXPECT_EQ(modeOf(path), info.isDir() ? 0700 : 0600) << path.toStdString();
    }
}

// --- 1. credentials -----------------------------------------------------------------------------

/// The test server's password: PGPASSWORD, or the matching line of the password file.
QString serverPassword(const DatabaseLocation& server) {
    if (!qEnvironmentVariableIsEmpty("PGPASSWORD")) return qEnvironmentVariable("PGPASSWORD");
    QString passFile = qEnvironmentVariable("PGPASSFILE");
    if (passFile.isEmpty()) passFile = QDir::home().filePath(QStringLiteral(".pgpass"));
    for (const QByteArray& line : readAll(passFile).split('\n')) {
        const QList<QByteArray> f = line.trimmed().split(':');
        auto matches = [](const QByteArray& field, const QString& value) {
            return field == "*" || QString::fromUtf8(field) == value;
        };
        if (f.size() == 5 && matches(f[0], server.host) &&
            matches(f[1], QString::number(server.port)) && matches(f[3], server.user)) {
            return QString::fromUtf8(f[4]);
        }
    }
    return {};
}

/// The command lines of every process this test may read, NUL separators kept.
std::vector<std::pair<qint64, QByteArray>> allCommandLines() {
    std::vector<std::pair<qint64, QByteArray>> lines;
    for (const QString& entry : QDir(QStringLiteral("/proc")).entryList(QDir::Dirs)) {
        bool isPid = false;
        const qint64 pid = entry.toLongLong(&isPid);
        if (!isPid) continue;
        QFile f(QStringLiteral("/proc/%1/cmdline").arg(entry));
        if (f.open(QIODevice::ReadOnly)) lines.emplace_back(pid, f.readAll());
    }
    return lines;
}

TEST_F(PrivacyTest, PostgresPasswordIsNeverOnACommandLineNorInAFileTheProgramWrites) {
    const std::optional<DatabaseLocation> server = test_support::postgresTestServer();
    if (!server) GTEST_SKIP() << "SOFTCPM_TEST_POSTGRES_URL is not set";
    const QString password = serverPassword(*server);
    ASSERT_FALSE(password.isEmpty()) << "no password for the test server in PGPASSWORD or the "
                                        "password file";
    test_support::PostgresScratchDatabase scratch(*server, QStringLiteral("softcpm_privacy"));
    ASSERT_TRUE(scratch.error.isEmpty()) << scratch.error.toStdString();
    const QString url = scratch.location.displayName();
    ASSERT_FALSE(url.contains(password));

    // A URL with the password is refused, saying how instead, and does not echo it.
    QUrl withPassword(url);
    withPassword.setPassword(password);
    CliRun r = cli({"sessions", "--db", withPassword.toString(), "--as", "admin"}, kAdminPassword);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QStringLiteral("PGPASSWORD"))) << r.err.toStdString();
    EXPECT_FALSE(r.all().contains(password));

    // The first administrator with PGPASSWORD; the session with a password file (mode 0600).
    m_options.env.insert(QStringLiteral("PGPASSWORD"), password);
    m_options.env.remove(QStringLiteral("PGPASSFILE"));
    r = cli({"user", "add", "--db", url, "--login", "admin", "--name", "Ada Admin", "--role",
             "administrator"},
            QString(), kAdminPassword);
    ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();
    const QString passFile = m_inputs.filePath(QStringLiteral("pgpass"));
    writeAll(passFile, QStringLiteral("%1:%2:*:%3:%4\n")
                           .arg(server->host)
                           .arg(server->port)
                           .arg(server->user, password)
                           .toUtf8());
    ASSERT_TRUE(QFile::setPermissions(passFile, QFileDevice::ReadOwner | QFileDevice::WriteOwner));
    m_options.env.remove(QStringLiteral("PGPASSWORD"));
    m_options.env.insert(QStringLiteral("PGPASSFILE"), passFile);

    int scans = 0;
    int scansThatSawTheCli = 0;
    QStringList leaks;
    CliOptions watched = m_options;
    watched.env.insert(QStringLiteral("SOFTCPM_PASSWORD"), kAdminPassword);
    watched.whileRunning = [&](qint64 cliPid) {
        ++scans;
        for (const auto& [pid, line] : allCommandLines()) {
            if (pid == cliPid && line.contains("session")) ++scansThatSawTheCli;
            if (line.contains(password.toUtf8())) {
                leaks << QStringLiteral("pid %1: %2").arg(pid).arg(QString::fromUtf8(line));
            }
        }
    };
    r = runCli({"session", "--device", "sim", "--scenario", m_sessionScenario, "--db", url,
                "--user", "admin", "--out", root("out/session")},
               watched);
    ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("recording as session"))) << r.out.toStdString();
    EXPECT_TRUE(leaks.isEmpty()) << leaks.join('\n').toStdString();
    EXPECT_GT(scansThatSawTheCli, 0) << scans << " scans of /proc, none during the session";
    EXPECT_FALSE(r.all().contains(password));

    // Nothing the program wrote holds the password (output files, settings, logs).
    const QStringList written = everythingBelow(m_root.path());
    EXPECT_TRUE(written.contains(root(QStringLiteral("out/session/samples.csv"))));
    for (const QString& path : written) {
        if (QFileInfo(path).isFile()) {
            EXPECT_FALSE(readAll(path).contains(password.toUtf8())) << path.toStdString();
        }
    }
}

// --- 3. nothing created by a command that reads or fails
// ------------------------------------------

TEST_F(PrivacyTest, AMissingDatabaseExits2NamingThePathAndNothingIsCreated) {
    const QString db = root("typo/records.sqlite");
    const QList<QStringList> commands = {
        {"sessions", "--db", db, "--as", "admin"},
        {"export", "--db", db, "--user", "admin", "--session", "1", "--out", root("export")},
        {"patient",         "add",  "--db",        db,     "--as",      "admin",
         "--record-number", "K-1",  "--name",      "K",    "--born",    "1960-01-01",
         "--joint",         "knee", "--side",      "left", "--lower",   "-30",
         "--upper",         "30",   "--max-speed", "10",   "--minutes", "30"},
        {"session", "--device", "sim", "--scenario", m_sessionScenario, "--db", db, "--user",
         "admin", "--out", root("out")},
        // user add on a new path creates only when it succeeds: a therapist cannot be first.
        {"user", "add", "--db", db, "--login", "tina", "--name", "Tina", "--role", "therapist"},
    };
    for (const QStringList& command : commands) {
        const CliRun r = cli(command, kAdminPassword, QStringLiteral("tina-password-1"));
        EXPECT_EQ(r.exitCode, 2) << command.join(' ').toStdString() << "\n"
                                 << r.all().toStdString();
        if (command.front() != QLatin1String("user")) {
            EXPECT_TRUE(r.err.contains(db)) << r.err.toStdString();
            EXPECT_TRUE(r.err.contains(QStringLiteral("does not exist"))) << r.err.toStdString();
        }
        EXPECT_FALSE(r.err.contains(QStringLiteral("wrong login"))) << r.err.toStdString();
    }
    // A password that is too short: refused after the file was made, and removed again.
    const CliRun shortPassword = cli(
        {"user", "add", "--db", db, "--login", "admin", "--name", "Ada", "--role", "administrator"},
        QString(), QStringLiteral("short"));
    EXPECT_EQ(shortPassword.exitCode, 2) << shortPassword.all().toStdString();
    const QStringList left = everythingBelow(m_root.path());
    for (const QString& path : left) {
        EXPECT_TRUE(path.startsWith(root(QStringLiteral("home"))))
            << "created: " << path.toStdString();
    }
}

TEST_F(PrivacyTest, AReadOnlyDatabaseOrFolderIsReportedReadOnlyNeverDamagedAndLeftAsItWas) {
    const QString db = root("clinic/records.sqlite");
    addFirstAdministrator(db);
    const QByteArray before = readAll(db);
    ASSERT_FALSE(before.isEmpty());
    ASSERT_FALSE(QFile::exists(db + "-wal"));
    CliOptions readOnly = m_options;
    readOnly.honourFileModes = true;
    readOnly.env.insert(QStringLiteral("SOFTCPM_PASSWORD"), kAdminPassword);
    // The database in a folder that may not be written (SQLite needs its -wal and -shm there).
    ASSERT_EQ(::chmod(QFile::encodeName(root("clinic")).constData(), 0555), 0);
    CliRun r = runCli({"sessions", "--db", db, "--as", "admin"}, readOnly);
    ::chmod(QFile::encodeName(root("clinic")).constData(), 0700);
    EXPECT_EQ(r.exitCode, 2) << r.all().toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("read-only"))) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("Permission denied"))) << r.err.toStdString();
    EXPECT_FALSE(r.err.contains(QStringLiteral("damaged"))) << r.err.toStdString();
    // The file itself read-only, in a writable folder.
    ASSERT_EQ(::chmod(QFile::encodeName(db).constData(), 0400), 0);
    r = runCli({"sessions", "--db", db, "--as", "admin"}, readOnly);
    ::chmod(QFile::encodeName(db).constData(), 0600);
    EXPECT_EQ(r.exitCode, 2) << r.all().toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("read-only"))) << r.err.toStdString();
    EXPECT_FALSE(r.err.contains(QStringLiteral("damaged"))) << r.err.toStdString();
    EXPECT_EQ(readAll(db), before);
    for (const char* sidecar : {"-wal", "-shm"}) {
        EXPECT_FALSE(QFile::exists(db + QLatin1String(sidecar))) << sidecar;
    }
}

/// Runs @p body on a raw Qt SQL connection to an SQLite file (no SoftCPM checks).
void withRawSqlite(const QString& path, const std::function<void(QSqlDatabase&)>& body) {
    const QString name = QUuid::createUuid().toString();
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
        db.setDatabaseName(path);
        ASSERT_TRUE(db.open());
        body(db);
        db.close();
    }
    QSqlDatabase::removeDatabase(name);
}

TEST_F(PrivacyTest, ARefusedDatabaseFileIsLeftByteForByteWithoutWalOrShm) {
    // A foreign SQLite file in WAL mode, and a SoftCPM file of a newer schema.
    const QString foreign = root("foreign.sqlite");
    withRawSqlite(foreign, [](QSqlDatabase& db) {
        QSqlQuery q(db);
        q.exec(QStringLiteral("PRAGMA journal_mode=WAL"));
        q.exec(QStringLiteral("CREATE TABLE notes (id INTEGER PRIMARY KEY, text TEXT)"));
        q.exec(QStringLiteral("INSERT INTO notes (text) VALUES ('not SoftCPM')"));
    });
    const QString newer = root("newer.sqlite");
    addFirstAdministrator(newer);
    withRawSqlite(newer, [](QSqlDatabase& db) {
        QSqlQuery q(db);
        ASSERT_TRUE(q.exec(
            QStringLiteral("UPDATE schema_info SET value = '99' WHERE key = 'schema_version'")));
    });
    for (const QString& path : {foreign, newer}) {
        for (const char* sidecar : {"-wal", "-shm"}) {
            ASSERT_FALSE(QFile::exists(path + QLatin1String(sidecar))) << path.toStdString();
        }
        const QByteArray before = readAll(path);
        const CliRun r = cli({"sessions", "--db", path, "--as", "admin"}, kAdminPassword);
        EXPECT_NE(r.exitCode, 0) << r.all().toStdString();
        EXPECT_TRUE(r.err.contains(QStringLiteral("not changed"))) << r.err.toStdString();
        EXPECT_EQ(readAll(path), before) << path.toStdString();
        for (const char* sidecar : {"-wal", "-shm"}) {
            EXPECT_FALSE(QFile::exists(path + QLatin1String(sidecar)))
                << path.toStdString() << sidecar;
        }
    }
}

TEST_F(PrivacyTest, AFailedOutWriteKeepsThePreviousSamplesAndNamesTheOsError) {
    const QString out = root("out");
    const QStringList command = {"session",         "--device", "sim", "--scenario",
                                 m_sessionScenario, "--out",    out};
    CliRun r = cli(command);
    ASSERT_EQ(r.exitCode, 0) << r.all().toStdString();
    const QByteArray samples = readAll(QDir(out).filePath(QStringLiteral("samples.csv")));
    ASSERT_GT(samples.count('\n'), 1000);
    ASSERT_EQ(::chmod(QFile::encodeName(out).constData(), 0500), 0);
    CliOptions readOnly = m_options;
    readOnly.honourFileModes = true;
    r = runCli(command, readOnly);
    ::chmod(QFile::encodeName(out).constData(), 0700);
    EXPECT_EQ(r.exitCode, 1) << r.all().toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("Permission denied"))) << r.err.toStdString();
    EXPECT_FALSE(r.err.contains(QStringLiteral("Unknown error"))) << r.err.toStdString();
    EXPECT_EQ(readAll(QDir(out).filePath(QStringLiteral("samples.csv"))), samples);
}

}  // namespace
}  // namespace softcpm
