// Records storage: Database (open, refuse, migrate), PasswordHasher, RecordStore (roles,
// validation, audit). Every test runs on SQLite; the parameterised ones also on PostgreSQL
// when SOFTCPM_TEST_POSTGRES_URL is set (.ci/run sets it after starting a local server).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonDocument>
#include <QRandomGenerator>
#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QUuid>
#include <cmath>
#include <functional>
#include <memory>

#include "RecordsTestSupport.h"
#include "ui/records/Database.h"
#include "ui/records/PasswordHasher.h"
#include "ui/records/RecordStore.h"
#include "ui/records/RecordTypes.h"
#include "ui/records/Schema.h"
#include "ui/records/SessionExport.h"
#include "ui/records/TherapyPlan.h"

using namespace softcpm;

namespace {

void ensureApp() {
    static int argc = 1;
    static char name[] = "test_records";
    static char* argv[] = {name, nullptr};
    static QCoreApplication* app =
        QCoreApplication::instance() ? nullptr : new QCoreApplication(argc, argv);
    (void)app;
}

QByteArray fileBytes(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) return {};
    return file.readAll();
}

mode_t fileMode(const QString& path) {
    struct stat st {};
    if (::stat(QFile::encodeName(path).constData(), &st) != 0) return 0;
    return st.st_mode & 0777;
}

/// Runs @p body on a raw Qt SQL connection to an SQLite file (no SoftCPM checks).
void withRawSqlite(const QString& path, const std::function<void(QSqlDatabase&)>& body) {
    const QString name = QUuid::createUuid().toString();
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
        db.setDatabaseName(path);
        ASSERT_TRUE(db.open()) << db.lastError().text().toStdString();
        body(db);
        db.close();
    }
    QSqlDatabase::removeDatabase(name);
}

/// Runs @p body on a raw connection to the PostgreSQL test database.
void withRawPostgres(const DatabaseLocation& location,
                     const std::function<void(QSqlDatabase&)>& body) {
    const QString name = QUuid::createUuid().toString();
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), name);
        db.setHostName(location.host);
        db.setPort(location.port);
        db.setUserName(location.user);
        db.setDatabaseName(location.databaseName);  // the password: PGPASSWORD or PGPASSFILE
        ASSERT_TRUE(db.open()) << db.lastError().text().toStdString();
        body(db);
        db.close();
    }
    QSqlDatabase::removeDatabase(name);
}

bool rawExec(QSqlDatabase& db, const QString& sql, QString* error = nullptr) {
    QSqlQuery query(db);
    const bool ok = query.exec(sql);
    if (error) *error = query.lastError().text();
    return ok;
}

}  // namespace

// --- locations ----------------------------------------------------------------------------------

TEST(DatabaseLocation, ParsesPathsAndSqliteUrls) {
    ensureApp();
    auto plain = DatabaseLocation::parse(QStringLiteral("/tmp/x/records.sqlite"));
    EXPECT_EQ(plain.kind, DatabaseLocation::Kind::Sqlite);
    EXPECT_EQ(plain.sqlitePath, QStringLiteral("/tmp/x/records.sqlite"));
    auto prefixed = DatabaseLocation::parse(QStringLiteral("sqlite:/tmp/y.sqlite"));
    EXPECT_EQ(prefixed.sqlitePath, QStringLiteral("/tmp/y.sqlite"));
    auto relative = DatabaseLocation::parse(QStringLiteral("rel.sqlite"));
    EXPECT_EQ(relative.sqlitePath, QDir::current().absoluteFilePath(QStringLiteral("rel.sqlite")));
}

TEST(DatabaseLocation, ParsesPostgresUrlWithPercentDecoding) {
    auto pg = DatabaseLocation::parse(
        QStringLiteral("postgresql://clinic%20user%40ward@db.example.org:6543/cpm_records"));
    EXPECT_EQ(pg.kind, DatabaseLocation::Kind::Postgres);
    EXPECT_EQ(pg.user, QStringLiteral("clinic user@ward"));
    EXPECT_EQ(pg.host, QStringLiteral("db.example.org"));
    EXPECT_EQ(pg.port, 6543);
    EXPECT_EQ(pg.databaseName, QStringLiteral("cpm_records"));
    EXPECT_TRUE(pg.service.isEmpty());
    auto defaultPort = DatabaseLocation::parse(QStringLiteral("postgresql://u@host/db"));
    EXPECT_EQ(defaultPort.port, 5432);
    EXPECT_EQ(defaultPort.displayName(), QStringLiteral("postgresql://u@host:5432/db"));
}

TEST(DatabaseLocation, ServiceFileLocationNeedsNoHostUserOrDatabase) {
    auto service = DatabaseLocation::parse(QStringLiteral("postgresql://?service=clinic_cpm"));
    EXPECT_EQ(service.kind, DatabaseLocation::Kind::Postgres);
    EXPECT_EQ(service.service, QStringLiteral("clinic_cpm"));
    EXPECT_TRUE(service.host.isEmpty());
    EXPECT_EQ(service.port, 0);  // the service file's, or libpq's default
    EXPECT_EQ(service.displayName(), QStringLiteral("postgresql://?service=clinic_cpm"));
    auto withHost = DatabaseLocation::parse(QStringLiteral("postgresql://u@h/db?service=s1"));
    EXPECT_EQ(withHost.service, QStringLiteral("s1"));
    EXPECT_EQ(withHost.port, 0);  // with a service, only a port given in the URL is used
}

TEST(DatabaseLocation, RefusesAPasswordInTheLocationSayingHowInstead) {
    ensureApp();
    for (const char* text : {"postgresql://station:Secr3tPw@db.example.org:5432/cpm",
                             "postgres://station:Secr3tPw@db.example.org/cpm",
                             "postgresql://station:@db.example.org/cpm",
                             "postgresql://station:Secr3tPw@db.example.org:99999/cpm"}) {
        QString message = QStringLiteral("(accepted)");
        try {
            DatabaseLocation::parse(QString::fromUtf8(text));
        } catch (const InvalidRecord& e) {
            message = e.message();
        }
        EXPECT_FALSE(message.contains(QStringLiteral("Secr3tPw"))) << text;
        if (QString::fromUtf8(text).contains(QStringLiteral("99999"))) continue;  // port first
        EXPECT_TRUE(message.contains(QStringLiteral("contains a password")))
            << message.toStdString();
        EXPECT_TRUE(message.contains(QStringLiteral("PGPASSWORD"))) << message.toStdString();
        EXPECT_TRUE(message.contains(QStringLiteral(".pgpass"))) << message.toStdString();
        EXPECT_TRUE(message.contains(QStringLiteral("service"))) << message.toStdString();
    }
}

TEST(DatabaseLocation, MalformedPostgresUrlIsRefusedNeverTakenAsAPath) {
    ensureApp();
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString before = QDir::currentPath();
    ASSERT_TRUE(QDir::setCurrent(dir.path()));
    for (const char* text : {"postgresql:station:Secr3tPw@db/cpm", "postgresql:/station@db/cpm",
                             "POSTGRES:station@db/cpm"}) {
        QString message = QStringLiteral("(accepted)");
        try {
            const DatabaseLocation location = DatabaseLocation::parse(QString::fromUtf8(text));
            Database::open(location);
        } catch (const RecordsError& e) {
            message = e.message();
        }
        EXPECT_TRUE(message.contains(QStringLiteral("postgresql://"))) << message.toStdString();
        EXPECT_FALSE(message.contains(QStringLiteral("Secr3tPw"))) << text;
    }
    EXPECT_TRUE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot).isEmpty())
        << "nothing may be created for a malformed location";
    QDir::setCurrent(before);
}

TEST(DatabaseLocation, RejectsMalformedLocationsNamingTheProblem) {
    auto message = [](const char* text) {
        try {
            DatabaseLocation::parse(QString::fromUtf8(text));
        } catch (const InvalidRecord& e) {
            return e.message();
        }
        return QStringLiteral("(accepted)");
    };
    EXPECT_TRUE(message("").contains(QStringLiteral("empty")));
    EXPECT_TRUE(message("sqlite:").contains(QStringLiteral("no file path")));
    EXPECT_TRUE(message("mysql://u:p@h/db").contains(QStringLiteral("mysql")));
    EXPECT_TRUE(message("postgresql://u@:5432/db").contains(QStringLiteral("host")));
    EXPECT_TRUE(message("postgresql://h:5432/db").contains(QStringLiteral("user")));
    EXPECT_TRUE(message("postgresql://u@h:5432/").contains(QStringLiteral("database name")));
    EXPECT_TRUE(message("postgresql://u@h:99999/db").contains(QStringLiteral("port")));
    EXPECT_TRUE(message("postgresql://u@h/db?sslmode=disable").contains(QStringLiteral("service")));
    EXPECT_TRUE(message("postgresql://?service=a;b").contains(QStringLiteral("service name")));
    EXPECT_FALSE(
        message("postgresql://u:secretpw@h:99999/db").contains(QStringLiteral("secretpw")));
}

TEST(DatabaseLocation, DefaultIsUnderAppData) {
    ensureApp();
    QTemporaryDir home;
    qputenv("XDG_DATA_HOME", home.path().toUtf8());
    const auto location = DatabaseLocation::defaultLocation();
    qunsetenv("XDG_DATA_HOME");
    EXPECT_EQ(location.kind, DatabaseLocation::Kind::Sqlite);
    EXPECT_TRUE(location.sqlitePath.startsWith(home.path())) << location.sqlitePath.toStdString();
    EXPECT_TRUE(location.sqlitePath.endsWith(QStringLiteral("/softcpm.sqlite")));
    EXPECT_TRUE(QFileInfo(location.sqlitePath).absoluteDir().exists());
}

// --- SQLite files
// ---------------------------------------------------------------------------------

class SqliteFileTest : public ::testing::Test {
protected:
    void SetUp() override {
        ensureApp();
        ASSERT_TRUE(m_dir.isValid());
        m_path = m_dir.filePath(QStringLiteral("sub/records.sqlite"));
    }
    DatabaseLocation location() const {
        return DatabaseLocation::parse(QStringLiteral("sqlite:") + m_path);
    }
    /// The message of the RecordsError Database::open throws, or "(opened)".
    QString openError(const QString& path) {
        try {
            Database::open(DatabaseLocation::parse(path));
        } catch (const RecordsError& e) {
            return e.message();
        }
        return QStringLiteral("(opened)");
    }
    QTemporaryDir m_dir;
    QString m_path;
};

TEST_F(SqliteFileTest, CreatesOnFirstOpenOwnerOnlyAndReopens) {
    {
        auto db = Database::open(location());
        EXPECT_EQ(db->schemaVersion(), Database::kSchemaVersion);
        EXPECT_EQ(fileMode(m_path), 0600u);
        // EXPECT_EQ expands to an if/else: braces keep the else its own.
        if (QFile::exists(m_path + "-wal")) {
            EXPECT_EQ(fileMode(m_path + "-wal"), 0600u);
        }
        if (QFile::exists(m_path + "-shm")) {
            EXPECT_EQ(fileMode(m_path + "-shm"), 0600u);
        }
        QSqlQuery pragma(db->sql());
        ASSERT_TRUE(pragma.exec("PRAGMA journal_mode"));
        ASSERT_TRUE(pragma.next());
        EXPECT_EQ(pragma.value(0).toString(), QStringLiteral("wal"));
        ASSERT_TRUE(pragma.exec("PRAGMA synchronous"));
        ASSERT_TRUE(pragma.next());
        EXPECT_EQ(pragma.value(0).toInt(), 2);  // FULL
        ASSERT_TRUE(pragma.exec("PRAGMA foreign_keys"));
        ASSERT_TRUE(pragma.next());
        EXPECT_EQ(pragma.value(0).toInt(), 1);
        pragma.finish();
        QString detail;
        EXPECT_TRUE(db->integrityOk(&detail)) << detail.toStdString();
        RecordStore store(*db);
        store.createFirstAdministrator("admin", "Ada Admin", "correct horse");
    }
    auto again = Database::open(location());
    EXPECT_EQ(again->schemaVersion(), Database::kSchemaVersion);
    RecordStore store(*again);
    EXPECT_TRUE(store.hasUsers());
    EXPECT_EQ(fileMode(m_path), 0600u);
    auto other = again->openAnother();
    EXPECT_TRUE(RecordStore(*other).hasUsers());
}

TEST_F(SqliteFileTest, OpensAfterAWriterDiedLeavingItsWal) {
    { Database::open(location()); }
    // A child process commits a row and dies without closing: the -wal and -shm stay behind,
    // as after SIGKILL. The read-only inspection and the reopen must see the committed row.
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        int code = 1;
        {
            QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), "child");
            db.setDatabaseName(m_path);
            if (db.open() && rawExec(db, "PRAGMA synchronous=FULL") &&
                rawExec(db, "INSERT INTO schema_info (key, value) VALUES ('note', 'from child')")) {
                code = 0;
            }
        }
        ::_exit(code);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    ASSERT_TRUE(QFile::exists(m_path + "-wal"));
    auto db = Database::open(location());
    QSqlQuery q(db->sql());
    ASSERT_TRUE(q.exec("SELECT value FROM schema_info WHERE key = 'note'"));
    ASSERT_TRUE(q.next());
    EXPECT_EQ(q.value(0).toString(), QStringLiteral("from child"));
    q.finish();
    EXPECT_TRUE(db->integrityOk());
}

TEST_F(SqliteFileTest, BigFilesAreCheckedTableByTable) {
    { Database::open(location()); }
    Database::setQuickCheckLimitBytes(0);
    EXPECT_EQ(openError(m_path), QStringLiteral("(opened)"));
    Database::setQuickCheckLimitBytes(Database::kDefaultQuickCheckLimitBytes);
}

TEST_F(SqliteFileTest, RefusesRandomBytesUntouched) {
    QDir().mkpath(QFileInfo(m_path).absolutePath());
    QByteArray bytes(8192, Qt::Uninitialized);
    QRandomGenerator(42).generate(bytes.begin(), bytes.end());
    {
        QFile file(m_path);
        ASSERT_TRUE(file.open(QIODevice::WriteOnly));
        file.write(bytes);
    }
    const QString message = openError(m_path);
    EXPECT_TRUE(message.contains(QStringLiteral("not an SQLite file"))) << message.toStdString();
    EXPECT_TRUE(message.contains(m_path));
    EXPECT_EQ(fileBytes(m_path), bytes);
    EXPECT_FALSE(QFile::exists(m_path + "-wal"));
}

TEST_F(SqliteFileTest, RefusesForeignSqliteDatabaseUntouched) {
    QDir().mkpath(QFileInfo(m_path).absolutePath());
    withRawSqlite(m_path, [](QSqlDatabase& db) {
        ASSERT_TRUE(rawExec(db, "CREATE TABLE invoices (id INTEGER PRIMARY KEY, amount REAL)"));
        ASSERT_TRUE(rawExec(db, "INSERT INTO invoices (amount) VALUES (12.5)"));
    });
    const QByteArray before = fileBytes(m_path);
    ASSERT_FALSE(before.isEmpty());
    const QString message = openError(m_path);
    EXPECT_TRUE(message.contains(QStringLiteral("not a SoftCPM records database")))
        << message.toStdString();
    EXPECT_EQ(fileBytes(m_path), before);
}

TEST_F(SqliteFileTest, RefusesDamagedDatabaseUntouched) {
    {
        auto db = Database::open(location());
        RecordStore store(*db);
        auto admin = store.createFirstAdministrator("admin", "Ada Admin", "correct horse");
        for (int i = 0; i < 60; ++i) {
            Patient p;
            p.recordNumber = QStringLiteral("R%1").arg(i);
            p.name = QStringLiteral("Patient number %1 with a long enough name").arg(i);
            p.dateOfBirth = QDate(1970, 1, 1).addDays(i);
            p.joint = "knee";
            p.side = "left";
            p.notes = QString(200, QChar('n'));
            store.addPatient(admin, p);
        }
    }
    QByteArray bytes = fileBytes(m_path);
    ASSERT_GT(bytes.size(), 4096 * 4);
    // Scribble over the b-tree page headers past the first two pages: the header and page 1
    // stay valid (so it still looks like SQLite), the tables do not.
    for (qsizetype page = 2 * 4096; page + 64 <= bytes.size(); page += 4096) {
        for (int i = 0; i < 64; ++i) bytes[page + i] = static_cast<char>(0xA5);
    }
    {
        QFile file(m_path);
        ASSERT_TRUE(file.open(QIODevice::WriteOnly));
        file.write(bytes);
    }
    const QString message = openError(m_path);
    EXPECT_TRUE(message.contains(QStringLiteral("damaged"))) << message.toStdString();
    EXPECT_EQ(fileBytes(m_path), bytes);
    // A file too big for a whole-file check is checked table by table: still refused.
    Database::setQuickCheckLimitBytes(0);
    const QString perTable = openError(m_path);
    Database::setQuickCheckLimitBytes(Database::kDefaultQuickCheckLimitBytes);
    EXPECT_TRUE(perTable.contains(QStringLiteral("damaged"))) << perTable.toStdString();
    EXPECT_EQ(fileBytes(m_path), bytes);
}

TEST_F(SqliteFileTest, RefusesNewerSchemaUntouched) {
    { Database::open(location()); }
    withRawSqlite(m_path, [](QSqlDatabase& db) {
        ASSERT_TRUE(
            rawExec(db, "UPDATE schema_info SET value = '99' WHERE key = 'schema_version'"));
    });
    const QByteArray before = fileBytes(m_path);
    const QString message = openError(m_path);
    EXPECT_TRUE(message.contains(
        QStringLiteral("was written by a newer SoftCPM (schema 99); this program knows schema %1")
            .arg(Database::kSchemaVersion)))
        << message.toStdString();
    EXPECT_TRUE(message.contains(QStringLiteral("It was not changed.")));
    EXPECT_EQ(fileBytes(m_path), before);
}

TEST_F(SqliteFileTest, MigratesVersion1KeepingData) {
    QDir().mkpath(QFileInfo(m_path).absolutePath());
    withRawSqlite(m_path, [](QSqlDatabase& db) {
        migrateSchema(db, false, 0, 1);
        EXPECT_EQ(readSchemaVersion(db, false), 1);
        ASSERT_TRUE(rawExec(db,
                            "INSERT INTO users (login, full_name, role, password_hash, created_at)"
                            " VALUES ('old', 'Old Admin', 'administrator', 'x', "
                            "'2025-01-01T00:00:00.000Z')"));
        ASSERT_TRUE(rawExec(db,
                            "INSERT INTO patients (record_number, name, date_of_birth, joint,"
                            " side, created_by, created_at) VALUES ('P-1', 'Ola Nordmann',"
                            " '1960-05-04', 'knee', 'right', 1, '2025-01-01T00:00:00.000Z')"));
        QString error;
        EXPECT_FALSE(rawExec(db, "SELECT count(*) FROM cpm_presets", &error));
    });
    auto db = Database::open(location());
    EXPECT_EQ(db->schemaVersion(), Database::kSchemaVersion);
    RecordStore store(*db);
    auto patient = store.patientByRecordNumber("P-1");
    ASSERT_TRUE(patient.has_value());
    EXPECT_EQ(patient->name, QStringLiteral("Ola Nordmann"));
    EXPECT_EQ(patient->dateOfBirth, QDate(1960, 5, 4));
    // The version-2 parts work on the migrated data.
    User admin;
    admin.id = 1;
    admin.login = "old";
    admin.role = Role::Administrator;
    CpmPreset preset;
    preset.patientId = patient->id;
    preset.name = "gentle";
    preset.settings = QJsonObject{{"lower_deg", -10}, {"upper_deg", 20}};
    store.savePreset(admin, preset);
    auto presets = store.presets(patient->id);
    ASSERT_EQ(presets.size(), 1u);
    EXPECT_EQ(presets[0].settings.value("upper_deg").toInt(), 20);
    QSqlQuery query(db->sql());
    ASSERT_TRUE(query.exec("SELECT last_sample_time_s FROM sessions"));
}

// --- password hashes
// ------------------------------------------------------------------------------

TEST(PasswordHasher, SaltedSlowAndVerifiable) {
    ensureApp();
    QElapsedTimer timer;
    timer.start();
    const QString a = PasswordHasher::hash("correct horse battery");
    const qint64 hashMs = timer.elapsed();
    const QString b = PasswordHasher::hash("correct horse battery");
    RecordProperty("hash_ms", static_cast<int>(hashMs));
    std::printf("PBKDF2-HMAC-SHA256 x %d: %lld ms per hash\n", PasswordHasher::kIterations,
                static_cast<long long>(hashMs));
    EXPECT_NE(a, b);  // a fresh salt each time
    const QStringList parts = a.split('$');
    ASSERT_EQ(parts.size(), 4);
    EXPECT_EQ(parts[0], QStringLiteral("pbkdf2-sha256"));
    EXPECT_EQ(parts[1].toInt(), PasswordHasher::kIterations);
    EXPECT_EQ(QByteArray::fromBase64(parts[2].toLatin1()).size(), 16);
    EXPECT_EQ(QByteArray::fromBase64(parts[3].toLatin1()).size(), 32);
    EXPECT_TRUE(PasswordHasher::verify("correct horse battery", a));
    EXPECT_TRUE(PasswordHasher::verify("correct horse battery", b));
    EXPECT_FALSE(PasswordHasher::verify("correct horse batterY", a));
    EXPECT_FALSE(PasswordHasher::verify("", a));
    // A tampered or weakened stored hash never verifies.
    QStringList weak = parts;
    weak[1] = QStringLiteral("1000");
    EXPECT_FALSE(PasswordHasher::verify("correct horse battery", weak.join('$')));
    EXPECT_FALSE(PasswordHasher::verify("correct horse battery", "plain-text"));
    QStringList otherHash = parts;
    otherHash[3] = QString::fromLatin1(QByteArray(32, 'x').toBase64());
    EXPECT_FALSE(PasswordHasher::verify("correct horse battery", otherHash.join('$')));
}

// --- both engines -------------------------------------------------------------------------------

namespace {

const QString kPassword = QStringLiteral("s3cret-passw0rd");

/// A fresh, empty database of one engine for one test: an SQLite file in a temporary folder, or
/// a new PostgreSQL database created and dropped around the test (ctest runs tests in parallel
/// processes; a database each keeps them apart).
class BackendTest : public ::testing::TestWithParam<const char*> {
protected:
    void SetUp() override {
        ensureApp();
        if (postgres()) {
            const std::optional<DatabaseLocation> server = test_support::postgresTestServer();
            if (!server) {
                GTEST_SKIP() << "SOFTCPM_TEST_POSTGRES_URL is not set: PostgreSQL tests skipped "
                                "(.ci/run starts a local server and sets it)";
            }
            m_server = *server;
            m_location = m_server;
            m_location.databaseName =
                QStringLiteral("softcpm_t_%1_%2")
                    .arg(QCoreApplication::applicationPid())
                    .arg(QRandomGenerator::system()->generate64() % 1000000000ULL);
            QString error;
            bool created = false;
            withRawPostgres(m_server, [&](QSqlDatabase& db) {
                created = rawExec(db, "CREATE DATABASE " + m_location.databaseName, &error);
            });
            ASSERT_TRUE(created) << "CREATE DATABASE (the test role needs CREATEDB): "
                                 << error.toStdString();
            m_createdDatabase = true;
        } else {
            ASSERT_TRUE(m_dir.isValid());
            m_location = DatabaseLocation::parse("sqlite:" + m_dir.filePath("records.sqlite"));
        }
    }
    void TearDown() override {
        m_store.reset();
        m_db.reset();
        if (m_createdDatabase) {
            // Not WITH (FORCE): that fails when autovacuum happens to be connected (the test
            // role may not terminate it); a plain DROP waits up to 5 s for such visitors.
            withRawPostgres(m_server, [&](QSqlDatabase& db) {
                QString error;
                bool dropped = false;
                for (int attempt = 0; attempt < 5 && !dropped; ++attempt) {
                    dropped =
                        rawExec(db, "DROP DATABASE IF EXISTS " + m_location.databaseName, &error);
                }
                EXPECT_TRUE(dropped) << error.toStdString();
            });
        }
    }
    bool postgres() const { return std::string(GetParam()) == "postgres"; }
    void withRaw(const std::function<void(QSqlDatabase&)>& body) {
        if (postgres()) {
            withRawPostgres(m_location, body);
        } else {
            withRawSqlite(m_location.sqlitePath, body);
        }
    }
    QString openError() {
        try {
            Database::open(m_location);
        } catch (const RecordsError& e) {
            return e.message();
        }
        return QStringLiteral("(opened)");
    }
    qint64 countRows(const QString& sql) {
        QSqlQuery query(m_db->sql());
        EXPECT_TRUE(query.exec(sql)) << query.lastError().text().toStdString();
        return query.next() ? query.value(0).toLongLong() : -1;
    }

    QTemporaryDir m_dir;
    DatabaseLocation m_server, m_location;
    bool m_createdDatabase = false;
    std::unique_ptr<Database> m_db;
    std::unique_ptr<RecordStore> m_store;
};

std::string backendName(const ::testing::TestParamInfo<const char*>& info) { return info.param; }

/// An open store with an administrator, a therapist and an engineer. They share one password
/// hash, computed once per process: a slow hash per user would make the suite crawl.
class StoreTest : public BackendTest {
protected:
    void SetUp() override {
        BackendTest::SetUp();
        if (IsSkipped() || HasFatalFailure()) return;
        m_db = Database::open(m_location);
        m_store = std::make_unique<RecordStore>(*m_db);
        m_admin = addUser("admin", Role::Administrator);
        m_therapist = addUser("thea", Role::Therapist);
        m_engineer = addUser("enzo", Role::Engineer);
    }
    User addUser(const QString& login, Role role) {
        static const QString hash = PasswordHasher::hash(kPassword);
        QSqlQuery query(m_db->sql());
        EXPECT_TRUE(
            query.prepare("INSERT INTO users (login, full_name, role, password_hash, active,"
                          " created_at) VALUES (?, ?, ?, ?, 1, '2026-01-01T00:00:00.000Z')"));
        query.addBindValue(login);
        query.addBindValue(login.toUpper());
        query.addBindValue(roleName(role));
        query.addBindValue(hash);
        EXPECT_TRUE(query.exec()) << query.lastError().text().toStdString();
        query.finish();
        for (const User& u : m_store->users()) {
            if (u.login == login) return u;
        }
        ADD_FAILURE() << "user not stored";
        return {};
    }
    Patient samplePatient(const QString& recordNumber = QStringLiteral("P-100")) {
        Patient p;
        p.recordNumber = recordNumber;
        p.name = QStringLiteral("Kari Nordmann");
        p.dateOfBirth = QDate(1958, 3, 14);
        p.joint = QStringLiteral("knee");
        p.side = QStringLiteral("left");
        return p;
    }
    qint64 auditCount() { return countRows("SELECT count(*) FROM audit_log"); }

    User m_admin, m_therapist, m_engineer;
};

template <typename E, typename F>
QString thrownMessage(F&& f) {
    try {
        f();
    } catch (const E& e) {
        return e.message();
    } catch (const std::exception& e) {
        return QStringLiteral("(other exception: %1)").arg(e.what());
    }
    return QStringLiteral("(no exception)");
}

}  // namespace

TEST_P(BackendTest, CreatesThenReopensAndRefusesNewerSchemaUntouched) {
    {
        auto db = Database::open(m_location);
        EXPECT_EQ(db->schemaVersion(), Database::kSchemaVersion);
        EXPECT_TRUE(db->integrityOk());
    }
    { EXPECT_EQ(Database::open(m_location)->schemaVersion(), Database::kSchemaVersion); }
    const QString newer = QString::number(Database::kSchemaVersion + 1);
    withRaw([&](QSqlDatabase& db) {
        ASSERT_TRUE(rawExec(
            db, "UPDATE schema_info SET value = '" + newer + "' WHERE key = 'schema_version'"));
    });
    const QString message = openError();
    EXPECT_TRUE(message.contains(
        QStringLiteral("was written by a newer SoftCPM (schema %1); this program knows schema %2")
            .arg(newer)
            .arg(Database::kSchemaVersion)))
        << message.toStdString();
    withRaw([&](QSqlDatabase& db) {
        QSqlQuery q(db);
        ASSERT_TRUE(q.exec("SELECT value FROM schema_info WHERE key = 'schema_version'"));
        ASSERT_TRUE(q.next());
        EXPECT_EQ(q.value(0).toString(), newer);
        // Still version 2's tables only: nothing was migrated or dropped.
        EXPECT_TRUE(q.exec("SELECT count(*) FROM cpm_presets"));
    });
}

TEST_P(BackendTest, RefusesForeignDatabase) {
    withRaw([](QSqlDatabase& db) {
        ASSERT_TRUE(rawExec(db, "CREATE TABLE invoices (id INTEGER PRIMARY KEY, amount REAL)"));
        ASSERT_TRUE(rawExec(db, "INSERT INTO invoices (id, amount) VALUES (1, 12.5)"));
    });
    const QString message = openError();
    EXPECT_TRUE(message.contains(QStringLiteral("not a SoftCPM records database")))
        << message.toStdString();
    withRaw([](QSqlDatabase& db) {
        QSqlQuery q(db);
        ASSERT_TRUE(q.exec("SELECT amount FROM invoices"));
        ASSERT_TRUE(q.next());
        EXPECT_DOUBLE_EQ(q.value(0).toDouble(), 12.5);
        QString error;
        EXPECT_FALSE(rawExec(db, "SELECT count(*) FROM schema_info", &error));
    });
}

TEST_P(BackendTest, MigratesVersion1ToCurrentKeepingData) {
    const bool pg = postgres();
    withRaw([pg](QSqlDatabase& db) {
        migrateSchema(db, pg, 0, 1);
        EXPECT_EQ(readSchemaVersion(db, pg), 1);
        ASSERT_TRUE(rawExec(db,
                            "INSERT INTO users (login, full_name, role, password_hash, created_at)"
                            " VALUES ('old', 'Old Admin', 'administrator', 'x', "
                            "'2025-01-01T00:00:00.000Z')"));
        ASSERT_TRUE(rawExec(db,
                            "INSERT INTO patients (record_number, name, date_of_birth, joint,"
                            " side, created_by, created_at) VALUES ('P-1', 'Ola Nordmann',"
                            " '1960-05-04', 'knee', 'right', 1, '2025-01-01T00:00:00.000Z')"));
        ASSERT_TRUE(rawExec(db,
                            "INSERT INTO sessions (patient_id, user_id, device, simulation,"
                            " station, cpm_settings_json, controller_kind, gains_json,"
                            " program_version, started_at, status) VALUES (1, 1, 'SIMULATION',"
                            " 1, 'st', '{}', 'ASTFC', '{}', '0.1', '2025-01-01T00:00:00.000Z',"
                            " 'completed')"));
        // Two samples in the row table of schema <= 2 (one with a sensor fault, NULL).
        ASSERT_TRUE(rawExec(db,
                            "INSERT INTO samples (session_id, sequence, time_s, state,"
                            " reference_deg, angle_deg, error_deg, pressure_a_bar, pressure_b_bar,"
                            " command_a_bar, command_b_bar, control_bar, s_deg_per_s,"
                            " f_hat_deg_per_s2, load_nm, flags) VALUES"
                            " (1, 0, 0.0, 3, 10.0, 10.25, 0.25, 2.5, 2.75, 2.4, 2.6, -0.2, 0.5,"
                            " 1500.25, 0.125, 1),"
                            " (1, 1, 0.001, 3, 10.5, NULL, 0.125, 2.5, 2.75, 2.4, 2.6, -0.2, 0.5,"
                            " 1500.5, 0.25, 3)"));
        QString error;
        EXPECT_FALSE(rawExec(db, "SELECT count(*) FROM cpm_presets", &error));
    });
    m_db = Database::open(m_location);
    EXPECT_EQ(m_db->schemaVersion(), Database::kSchemaVersion);
    // The samples were converted into blocks (schema 3), values kept.
    const std::vector<RecordedSample> samples = loadSamples(*m_db, 1);
    ASSERT_EQ(samples.size(), 2u);
    EXPECT_EQ(samples[0].sequence, 0u);
    EXPECT_DOUBLE_EQ(samples[0].angleDeg, 10.25);
    EXPECT_DOUBLE_EQ(samples[0].fHat, 1500.25);
    EXPECT_EQ(samples[0].state, QStringLiteral("running"));
    EXPECT_TRUE(std::isnan(samples[1].angleDeg));
    EXPECT_DOUBLE_EQ(samples[1].referenceDeg, 10.5);
    EXPECT_EQ(samples[1].flags, 3u);
    RecordStore store(*m_db);
    auto patient = store.patientByRecordNumber("P-1");
    ASSERT_TRUE(patient.has_value());
    EXPECT_EQ(patient->name, QStringLiteral("Ola Nordmann"));
    EXPECT_EQ(patient->dateOfBirth, QDate(1960, 5, 4));
    ASSERT_EQ(store.sessions(patient->id).size(), 1u);
    EXPECT_EQ(countRows("SELECT count(*) FROM sessions WHERE last_sample_time_s = 0"), 1);
    User old;
    old.id = 1;
    old.login = "old";
    old.role = Role::Administrator;
    CpmPreset preset;
    preset.patientId = patient->id;
    preset.name = "gentle";
    preset.settings = QJsonObject{{"lower_deg", -10}, {"upper_deg", 20}};
    store.savePreset(old, preset);
    auto presets = store.presets(patient->id);
    ASSERT_EQ(presets.size(), 1u);
    EXPECT_EQ(presets[0].settings.value("upper_deg").toInt(), 20);
}

TEST_P(StoreTest, UsersAuthenticateWithSaltedHashes) {
    EXPECT_TRUE(m_store->hasUsers());
    EXPECT_TRUE(thrownMessage<PermissionDenied>([&] {
                    m_store->createFirstAdministrator("second", "Second", kPassword);
                }).contains("exists already"));
    auto ok = m_store->authenticate("admin", kPassword);
    ASSERT_TRUE(ok.has_value());
    EXPECT_EQ(ok->id, m_admin.id);
    EXPECT_EQ(ok->role, Role::Administrator);
    EXPECT_FALSE(m_store->authenticate("admin", kPassword + "x").has_value());
    EXPECT_FALSE(m_store->authenticate("nobody", kPassword).has_value());

    const User u1 =
        m_store->createUser(m_admin, "u1", "User One", Role::Therapist, "same-password");
    const User u2 = m_store->createUser(m_admin, "u2", "User Two", Role::Engineer, "same-password");
    QStringList hashes;
    QSqlQuery q(m_db->sql());
    ASSERT_TRUE(q.exec("SELECT password_hash FROM users WHERE login IN ('u1', 'u2')"));
    while (q.next()) hashes << q.value(0).toString();
    q.finish();
    ASSERT_EQ(hashes.size(), 2);
    EXPECT_NE(hashes[0], hashes[1]);
    EXPECT_FALSE(hashes[0].contains("same-password"));
    EXPECT_TRUE(m_store->authenticate("u2", "same-password").has_value());

    m_store->setUserActive(m_admin, u1.id, false);
    EXPECT_FALSE(m_store->authenticate("u1", "same-password").has_value());
    m_store->setPassword(u2, u2.id, "another-password");
    EXPECT_FALSE(m_store->authenticate("u2", "same-password").has_value());
    EXPECT_TRUE(m_store->authenticate("u2", "another-password").has_value());

    EXPECT_TRUE(thrownMessage<InvalidRecord>([&] {
                    m_store->createUser(m_admin, "u1", "Again", Role::Therapist, kPassword);
                }).contains("taken"));
    EXPECT_TRUE(thrownMessage<InvalidRecord>([&] {
                    m_store->createUser(m_admin, "bad login", "X", Role::Therapist, kPassword);
                }).contains("Login"));
    const QString shortPassword = thrownMessage<InvalidRecord>(
        [&] { m_store->createUser(m_admin, "u3", "X", Role::Therapist, "short"); });
    EXPECT_TRUE(shortPassword.contains("Password") && shortPassword.contains("8"))
        << shortPassword.toStdString();
}

TEST(PasswordHasher, DefaultIsAtLeast600000IterationsAndOnlyATestLowersIt) {
    ensureApp();
    EXPECT_GE(PasswordHasher::kIterations, 600000);
    EXPECT_EQ(PasswordHasher::iterations(), PasswordHasher::kIterations);
    {
        const PasswordHasher::TestIterations fast(1000);
        EXPECT_EQ(PasswordHasher::iterations(), 1000);
        const QString hash = PasswordHasher::hash("pw-for-tests");
        EXPECT_EQ(PasswordHasher::storedIterations(hash), 1000);
        EXPECT_TRUE(PasswordHasher::verify("pw-for-tests", hash));
    }
    EXPECT_EQ(PasswordHasher::iterations(), PasswordHasher::kIterations);
    // A stored hash at an older count verifies at that count and asks for an upgrade.
    const QString old = PasswordHasher::hash("pw-for-tests", 120000);
    EXPECT_EQ(PasswordHasher::storedIterations(old), 120000);
    EXPECT_TRUE(PasswordHasher::verify("pw-for-tests", old));
    EXPECT_TRUE(PasswordHasher::needsUpgrade(old));
    // Outside a test, a weak count is refused both ways.
    EXPECT_THROW(PasswordHasher::hash("pw-for-tests", 1000), std::invalid_argument);
}

TEST(LoginDelay, DoublesFromTheFifthFailureUpToThirtySeconds) {
    EXPECT_EQ(RecordStore::loginDelayMs(0), 0);
    EXPECT_EQ(RecordStore::loginDelayMs(4), 0);
    EXPECT_EQ(RecordStore::loginDelayMs(5), 1000);
    EXPECT_EQ(RecordStore::loginDelayMs(6), 2000);
    EXPECT_EQ(RecordStore::loginDelayMs(7), 4000);
    EXPECT_EQ(RecordStore::loginDelayMs(9), 16000);
    EXPECT_EQ(RecordStore::loginDelayMs(10), 30000);
    EXPECT_EQ(RecordStore::loginDelayMs(1000000), 30000);
}

namespace {
/// Audit rows of sign-in events (entity "login"), oldest first, as "field|login|new value".
QStringList loginAudit(QSqlDatabase& db) {
    QSqlQuery q(db);
    EXPECT_TRUE(
        q.exec("SELECT field, login, old_value, new_value, user_id FROM audit_log"
               " WHERE entity = 'login' ORDER BY id"));
    QStringList rows;
    while (q.next()) {
        rows << q.value(0).toString() + '|' + q.value(1).toString() + '|' + q.value(2).toString() +
                    '|' + q.value(3).toString();
    }
    return rows;
}
}  // namespace

TEST_P(StoreTest, FailedLoginsAreAuditedCountedAndDelayed) {
    const PasswordHasher::TestIterations fast(1000);
    const User lena =
        m_store->createUser(m_admin, "lena", "Lena", Role::Therapist, "lena-password");
    const QString station = Database::stationName();
    for (int i = 1; i <= RecordStore::kLoginFailuresBeforeDelay; ++i) {
        EXPECT_FALSE(m_store->authenticate("lena", "wrong-password").has_value());
    }
    QStringList audit = loginAudit(m_db->sql());
    ASSERT_EQ(audit.size(), 5);
    EXPECT_EQ(audit[0], "failed|lena||failure 1 in a row; station " + station);
    EXPECT_EQ(audit[4], "failed|lena||failure 5 in a row; station " + station);
    EXPECT_EQ(countRows("SELECT count(*) FROM audit_log WHERE entity = 'login' AND user_id = " +
                        QString::number(lena.id)),
              5);

    std::vector<LoginFailures> failures = m_store->loginFailures(m_admin);
    ASSERT_EQ(failures.size(), 1u);
    EXPECT_EQ(failures[0].login, "lena");
    EXPECT_EQ(failures[0].failures, 5);
    EXPECT_EQ(failures[0].station, station);
    EXPECT_LE(std::abs(failures[0].lastFailure.secsTo(QDateTime::currentDateTimeUtc())), 60);
    ASSERT_TRUE(failures[0].nextAttempt.isValid());
    const qint64 waitMs = QDateTime::currentDateTimeUtc().msecsTo(failures[0].nextAttempt);
    EXPECT_LE(waitMs, 1000);  // at most the fifth failure's 1 s; less as time goes by

    // The next attempt comes too early: refused without looking at the password, the right one
    // included, and audited; the count does not grow. The wait is first moved 20 s ahead: on a
    // loaded machine the 1 s may be over before this attempt (the longest wait, 30 s, is the
    // bound beyond which a stored time counts as another station's clock).
    QSqlQuery later(m_db->sql());
    ASSERT_TRUE(later.exec(QStringLiteral("UPDATE login_failures SET next_attempt_ms = %1")
                               .arg(QDateTime::currentMSecsSinceEpoch() + 20000)));
    later.finish();
    try {
        m_store->authenticate("lena", "lena-password");
        ADD_FAILURE() << "a throttled login was let through";
    } catch (const LoginThrottled& e) {
        EXPECT_GT(e.retryAfterMs(), 10000);
        EXPECT_LE(e.retryAfterMs(), 20000);
        EXPECT_TRUE(e.message().contains("lena")) << e.message().toStdString();
    }
    audit = loginAudit(m_db->sql());
    ASSERT_EQ(audit.size(), 6);
    EXPECT_EQ(audit[5], "refused_waiting|lena||5 failures in a row; station " + station);
    EXPECT_EQ(m_store->loginFailures(m_admin)[0].failures, 5);

    // The wait is over (moved into the past rather than slept): a sixth failure doubles it.
    QSqlQuery over(m_db->sql());
    ASSERT_TRUE(over.exec("UPDATE login_failures SET next_attempt_ms = 1"));
    over.finish();
    const QDateTime beforeSixth = QDateTime::currentDateTimeUtc();
    EXPECT_FALSE(m_store->authenticate("lena", "wrong-password").has_value());
    failures = m_store->loginFailures(m_admin);
    EXPECT_EQ(failures[0].failures, 6);
    // Scheduled 2 s after the failure (not 1 s, not 4 s), whatever time the call itself took.
    const qint64 secondWait = beforeSixth.msecsTo(failures[0].nextAttempt);
    EXPECT_GE(secondWait, 2000);
    EXPECT_LT(secondWait, 4000);

    // Other logins are not affected; an unknown login is counted under its name.
    EXPECT_TRUE(m_store->authenticate("admin", kPassword).has_value());
    EXPECT_FALSE(m_store->authenticate("ghost", "whatever-pw").has_value());
    failures = m_store->loginFailures(m_admin);
    ASSERT_EQ(failures.size(), 2u);
    EXPECT_EQ(loginAudit(m_db->sql()).last(),
              "failed|ghost||failure 1 in a row; station " + station);

    // Only an administrator sees and clears them; clearing is audited.
    EXPECT_THROW(m_store->loginFailures(m_therapist), PermissionDenied);
    EXPECT_THROW(m_store->clearLoginFailures(m_therapist, "lena"), PermissionDenied);
    m_store->clearLoginFailures(m_admin, "lena");
    EXPECT_THROW(m_store->clearLoginFailures(m_admin, "lena"), InvalidRecord);
    QSqlQuery unlocked(m_db->sql());
    ASSERT_TRUE(
        unlocked.exec("SELECT login, entity_id, old_value FROM audit_log WHERE entity ="
                      " 'login' AND field = 'unlocked'"));
    ASSERT_TRUE(unlocked.next());
    EXPECT_EQ(unlocked.value(0).toString(), "admin");
    EXPECT_EQ(unlocked.value(1).toLongLong(), lena.id);
    EXPECT_EQ(unlocked.value(2).toString(), "6 failures in a row (lena)");
    unlocked.finish();
    EXPECT_TRUE(m_store->authenticate("lena", "lena-password").has_value());
}

TEST_P(StoreTest, ASuccessfulLoginResetsTheCount) {
    const PasswordHasher::TestIterations fast(1000);
    m_store->createUser(m_admin, "lena", "Lena", Role::Therapist, "lena-password");
    for (int i = 0; i < 4; ++i) {
        EXPECT_FALSE(m_store->authenticate("lena", "wrong-password").has_value());
    }
    EXPECT_TRUE(m_store->authenticate("lena", "lena-password").has_value());
    EXPECT_TRUE(m_store->loginFailures(m_admin).empty());
    EXPECT_TRUE(
        loginAudit(m_db->sql()).last().startsWith("failures_reset|lena|4 failures in a row|"));
    // Counting starts again from zero: four more failures do not delay anything.
    for (int i = 0; i < 4; ++i) {
        EXPECT_FALSE(m_store->authenticate("lena", "wrong-password").has_value());
    }
    EXPECT_FALSE(m_store->loginFailures(m_admin)[0].nextAttempt.isValid());
    EXPECT_TRUE(m_store->authenticate("lena", "lena-password").has_value());
}

TEST_P(StoreTest, AnOldHashIsUpgradedAtTheNextSuccessfulLogin) {
    // A database written by an older SoftCPM: a 120 000-iteration hash.
    const QString old = PasswordHasher::hash("old-password", 120000);
    QSqlQuery q(m_db->sql());
    ASSERT_TRUE(q.prepare("UPDATE users SET password_hash = ? WHERE login = 'thea'"));
    q.addBindValue(old);
    ASSERT_TRUE(q.exec());
    q.finish();
    EXPECT_FALSE(m_store->authenticate("thea", "wrong-password").has_value());
    const auto storedHash = [&] {
        QSqlQuery read(m_db->sql());
        EXPECT_TRUE(read.exec("SELECT password_hash FROM users WHERE login = 'thea'"));
        return read.next() ? read.value(0).toString() : QString();
    };
    EXPECT_EQ(storedHash(), old) << "a failed login changes nothing";
    ASSERT_TRUE(m_store->authenticate("thea", "old-password").has_value());
    const QString upgraded = storedHash();
    EXPECT_NE(upgraded, old);
    EXPECT_EQ(PasswordHasher::storedIterations(upgraded), PasswordHasher::kIterations);
    EXPECT_FALSE(upgraded.contains("old-password"));
    EXPECT_TRUE(loginAudit(m_db->sql()).contains("password_hash_iterations|thea|120000|600000"));
    EXPECT_TRUE(m_store->authenticate("thea", "old-password").has_value());
    EXPECT_FALSE(m_store->authenticate("thea", "wrong-password").has_value());
}

TEST_P(BackendTest, MigrationFromSchema4AddsTheFailedSignInsTable) {
    {
        auto db = Database::open(m_location, Database::OpenMode::CreateIfMissing);
        RecordStore(*db).createFirstAdministrator("admin", "Admin", kPassword);
    }
    withRaw([](QSqlDatabase& db) {
        ASSERT_TRUE(rawExec(db, "DROP TABLE login_failures"));
        // Schema 6's and 7's additions too (a schema-4 database has none of them).
        ASSERT_TRUE(rawExec(db, "DROP TABLE therapy_plans"));
        ASSERT_TRUE(rawExec(db, "ALTER TABLE sessions DROP COLUMN plan_json"));
        ASSERT_TRUE(rawExec(db, "DROP TABLE gain_set_margins"));
        ASSERT_TRUE(rawExec(db, "UPDATE schema_info SET value = '4' WHERE key = 'schema_version'"));
    });
    m_db = Database::open(m_location);
    EXPECT_EQ(m_db->schemaVersion(), Database::kSchemaVersion);
    RecordStore store(*m_db);
    EXPECT_FALSE(store.authenticate("admin", "wrong-password").has_value());
    const auto admin = store.authenticate("admin", kPassword);
    ASSERT_TRUE(admin.has_value());
    EXPECT_TRUE(store.loginFailures(*admin).empty());
}

// Schema 5 -> 6 (therapy plans): a database of the schema before, with a patient, a
// prescription, a finished session with metrics and events, a preset and audit rows, keeps
// every row and value; the old session has no plan step and the old prescription takes a plan.
TEST_P(BackendTest, MigrationToTherapyPlansKeepsAnOldDatabaseWhole) {
    const bool pg = postgres();
    withRaw([pg](QSqlDatabase& db) {
        migrateSchema(db, pg, 0, 5);
        EXPECT_EQ(readSchemaVersion(db, pg), 5);
        ASSERT_TRUE(rawExec(db,
                            "INSERT INTO users (login, full_name, role, password_hash, created_at)"
                            " VALUES ('old', 'Old Therapist', 'therapist', 'x', "
                            "'2025-01-01T00:00:00.000Z')"));
        ASSERT_TRUE(rawExec(db,
                            "INSERT INTO patients (record_number, name, date_of_birth, joint,"
                            " side, created_by, created_at) VALUES ('P-5', 'Ola Nordmann',"
                            " '1960-05-04', 'knee', 'right', 1, '2025-01-01T00:00:00.000Z')"));
        ASSERT_TRUE(rawExec(db,
                            "INSERT INTO prescriptions (patient_id, lower_deg, upper_deg,"
                            " max_speed_deg_per_s, session_minutes, valid_from, created_by,"
                            " created_at) VALUES (1, -25.5, 35.25, 12.5, 20, '2025-01-01', 1,"
                            " '2025-01-01T00:00:00.000Z')"));
        ASSERT_TRUE(rawExec(db,
                            "INSERT INTO sessions (patient_id, user_id, device, simulation,"
                            " station, cpm_settings_json, controller_kind, gains_json,"
                            " program_version, started_at, ended_at, status, metrics_json,"
                            " sample_count, last_sample_time_s) VALUES (1, 1, 'SIMULATION', 1,"
                            " 'st', '{\"lower_deg\":-20,\"upper_deg\":30}', 'ASTFC',"
                            " '{\"sigma\":60}', '0.5', '2025-01-02T00:00:00.000Z',"
                            " '2025-01-02T00:30:00.000Z', 'completed',"
                            " '{\"max_angle_deg\":29.5,\"min_angle_deg\":-19.75}', 1800000,"
                            " 1800.0)"));
        ASSERT_TRUE(rawExec(db,
                            "INSERT INTO events (session_id, time_s, kind, cause, detail) VALUES"
                            " (1, 12.5, 'reverse_on_load', 'load', 'resisted')"));
        ASSERT_TRUE(rawExec(db,
                            "INSERT INTO cpm_presets (patient_id, name, settings_json) VALUES"
                            " (1, 'gentle', '{\"upper_deg\":20}')"));
        ASSERT_TRUE(rawExec(db,
                            "INSERT INTO audit_log (at, user_id, login, entity, entity_id, field,"
                            " old_value, new_value) VALUES ('2025-01-01T00:00:00.000Z', 1, 'old',"
                            " 'patient', 1, 'name', '', 'Ola Nordmann')"));
        QString error;
        EXPECT_FALSE(rawExec(db, "SELECT count(*) FROM therapy_plans", &error));
    });
    m_db = Database::open(m_location);
    EXPECT_EQ(m_db->schemaVersion(), Database::kSchemaVersion);
    RecordStore store(*m_db);
    const std::optional<Patient> patient = store.patientByRecordNumber("P-5");
    ASSERT_TRUE(patient);
    EXPECT_EQ(patient->name, QStringLiteral("Ola Nordmann"));
    const std::vector<Prescription> rxs = store.prescriptions(patient->id);
    ASSERT_EQ(rxs.size(), 1u);
    EXPECT_DOUBLE_EQ(rxs[0].lowerDeg, -25.5);
    EXPECT_DOUBLE_EQ(rxs[0].upperDeg, 35.25);
    EXPECT_DOUBLE_EQ(rxs[0].maxSpeedDegPerS, 12.5);
    const std::vector<SessionRecord> sessions = store.sessions(patient->id);
    ASSERT_EQ(sessions.size(), 1u);
    EXPECT_EQ(sessions[0].status, SessionStatus::Completed);
    EXPECT_EQ(sessions[0].sampleCount, 1800000);
    EXPECT_DOUBLE_EQ(sessions[0].metrics.value("min_angle_deg").toDouble(), -19.75);
    EXPECT_EQ(sessions[0].cpmSettings.value("upper_deg").toInt(), 30);
    EXPECT_EQ(sessions[0].gains.value("sigma").toInt(), 60);
    EXPECT_FALSE(sessions[0].planStep.has_value()) << "an old session had no plan";
    EXPECT_EQ(countRows("SELECT count(*) FROM sessions WHERE plan_json = '{}'"), 1);
    EXPECT_EQ(countRows("SELECT count(*) FROM events WHERE kind = 'reverse_on_load'"), 1);
    EXPECT_EQ(store.presets(patient->id).size(), 1u);
    EXPECT_EQ(countRows("SELECT count(*) FROM audit_log"), 1);
    // The migrated prescription takes a plan; the old session is not a session of it.
    User old;
    old.id = 1;
    old.login = "old";
    old.role = Role::Therapist;
    TherapyPlan plan;
    plan.prescriptionId = rxs[0].id;
    plan.startLowerDeg = -10;
    plan.startUpperDeg = 10;
    plan.goalLowerDeg = -25;
    plan.goalUpperDeg = 35;
    plan.startSpeedDegPerS = 5;
    plan.goalSpeedDegPerS = 12;
    plan.rangeStepDeg = 5;
    plan.speedStepDegPerS = 2;
    const qint64 planId = store.setTherapyPlan(old, plan);
    const std::optional<PlanProposal> first = store.nextPlanProposal(patient->id);
    ASSERT_TRUE(first);
    EXPECT_EQ(first->planId, planId);
    EXPECT_EQ(first->basis, QStringLiteral("first"));
    EXPECT_EQ(first->step, 1);
    EXPECT_DOUBLE_EQ(first->settings.lowerDeg, -10.0);
}

TEST_P(StoreTest, ATherapyPlanOutsideThePrescriptionIsRefusedNamingFieldAndLimit) {
    const qint64 patientId = m_store->addPatient(m_therapist, samplePatient());
    Prescription rx;
    rx.patientId = patientId;
    rx.lowerDeg = -30;
    rx.upperDeg = 35;
    rx.maxSpeedDegPerS = 12;
    rx.validFrom = QDate::currentDate();
    const qint64 rxId = m_store->addPrescription(m_therapist, rx);
    TherapyPlan plan;
    plan.prescriptionId = rxId;
    plan.startLowerDeg = -10;
    plan.startUpperDeg = 10;
    plan.startSpeedDegPerS = 5;
    plan.goalLowerDeg = -30;
    plan.goalUpperDeg = 35;
    plan.goalSpeedDegPerS = 12;
    plan.rangeStepDeg = 5;
    plan.speedStepDegPerS = 1;
    const qint64 before = auditCount();
    auto refused = [&](auto change) {
        TherapyPlan bad = plan;
        change(bad);
        return thrownMessage<InvalidRecord>([&] { m_store->setTherapyPlan(m_therapist, bad); });
    };
    EXPECT_EQ(refused([](TherapyPlan& p) { p.goalLowerDeg = -35; }),
              QStringLiteral("Goal lower angle must be at least -30 °, the prescription's lower "
                             "limit (got -35 °)."));
    EXPECT_EQ(refused([](TherapyPlan& p) { p.goalUpperDeg = 38; }),
              QStringLiteral("Goal upper angle must be at most 35 °, the prescription's upper "
                             "limit (got 38 °)."));
    EXPECT_EQ(refused([](TherapyPlan& p) { p.goalSpeedDegPerS = 15; }),
              QStringLiteral("Goal speed must be at most 12 °/s, the prescription's maximum "
                             "speed (got 15 °/s)."));
    EXPECT_EQ(refused([](TherapyPlan& p) { p.startLowerDeg = -32; }),
              QStringLiteral("Start lower angle must be at least -30 °, the goal lower angle "
                             "(got -32 °)."));
    EXPECT_EQ(refused([](TherapyPlan& p) { p.startSpeedDegPerS = 13; }),
              QStringLiteral("Start speed must be at most 12 °/s, the goal speed (got 13 °/s)."));
    EXPECT_EQ(refused([](TherapyPlan& p) { p.rangeStepDeg = 25; }),
              QStringLiteral("Range step must be between 0 and 20 ° (got 25)."));
    EXPECT_TRUE(refused([](TherapyPlan& p) { p.rangeStepDeg = 0; })
                    .startsWith("Range step must "
                                "be more than 0"));
    EXPECT_TRUE(refused([](TherapyPlan& p) { p.startUpperDeg = -9; }).contains("at least 2 °"));
    TherapyPlan foreign = plan;
    foreign.prescriptionId = 98765;
    EXPECT_TRUE(thrownMessage<InvalidRecord>([&] {
                    m_store->setTherapyPlan(m_therapist, foreign);
                }).contains("no prescription with id 98765"));
    EXPECT_EQ(auditCount(), before) << "nothing refused was written";
    EXPECT_EQ(countRows("SELECT count(*) FROM therapy_plans"), 0);

    // Accepted: every field audited; set again, only the changed ones, with old and new.
    const qint64 planId = m_store->setTherapyPlan(m_therapist, plan);
    EXPECT_EQ(auditCount(), before + 12);  // prescription_id and 11 values
    TherapyPlan wider = plan;
    wider.rangeStepDeg = 3;
    wider.holdOnPatientStop = false;
    EXPECT_EQ(m_store->setTherapyPlan(m_therapist, wider), planId);
    EXPECT_EQ(auditCount(), before + 14);
    const auto audit = m_store->auditLog(m_therapist, 2);  // a therapist reads plan entries
    ASSERT_EQ(audit.size(), 2u);
    QStringList rows;
    for (const AuditEntry& e : audit) {
        EXPECT_EQ(e.entity, QStringLiteral("plan"));
        EXPECT_EQ(e.entityId, planId);
        rows << e.field + "|" + e.oldValue + "|" + e.newValue;
    }
    rows.sort();
    EXPECT_EQ(rows.join(","), QStringLiteral("hold_on_patient_stop|true|false,range_step_deg|5|3"));
    const std::optional<TherapyPlan> stored = m_store->therapyPlan(rxId);
    ASSERT_TRUE(stored);
    EXPECT_DOUBLE_EQ(stored->rangeStepDeg, 3.0);
    EXPECT_FALSE(stored->holdOnPatientStop);
    EXPECT_TRUE(stored->holdOnReverseOnLoad);
    EXPECT_EQ(stored->createdBy, m_therapist.id);
}

// The plan across three recorded sessions: each proposal comes from the last session's
// recorded results, each acceptance and change is audited with the proposal and the accepted
// values, and a session cannot claim another patient's plan.
TEST_P(StoreTest, PlanStepsAreRecordedAuditedAndFollowTheRecordedResults) {
    const qint64 patientId = m_store->addPatient(m_therapist, samplePatient());
    Prescription rx;
    rx.patientId = patientId;
    rx.lowerDeg = -30;
    rx.upperDeg = 30;
    rx.maxSpeedDegPerS = 10;
    rx.validFrom = QDate::currentDate();
    const qint64 rxId = m_store->addPrescription(m_therapist, rx);
    EXPECT_FALSE(m_store->nextPlanProposal(patientId)) << "no plan yet";
    TherapyPlan plan;
    plan.prescriptionId = rxId;
    plan.startLowerDeg = -10;
    plan.startUpperDeg = 10;
    plan.startSpeedDegPerS = 5;
    plan.goalLowerDeg = -25;
    plan.goalUpperDeg = 30;
    plan.goalSpeedDegPerS = 8;
    plan.rangeStepDeg = 5;
    plan.speedStepDegPerS = 1;
    const qint64 planId = m_store->setTherapyPlan(m_therapist, plan);

    auto run = [&](const PlanProposal& proposal, const PlanSettings& accepted, SessionStatus status,
                   const QJsonObject& metrics) {
        SessionRecord s;
        s.patientId = patientId;
        s.device = "SIMULATION";
        s.simulation = true;
        s.controllerKind = "ASTFC";
        s.planStep = SessionPlanStep{proposal, accepted};
        const qint64 id = m_store->beginSession(m_therapist, s);
        m_store->finishSession(id, status, metrics);
        return id;
    };
    const std::optional<PlanProposal> p1 = m_store->nextPlanProposal(patientId);
    ASSERT_TRUE(p1);
    EXPECT_EQ(p1->basis, QStringLiteral("first"));
    EXPECT_EQ(p1->step, 1);
    EXPECT_EQ(p1->steps, 5);  // 4 more steps of 5 deg to reach 30 from 10
    const qint64 s1 = run(*p1, p1->settings, SessionStatus::Completed,
                          QJsonObject{{"min_angle_deg", -9.8},
                                      {"max_angle_deg", 9.6},
                                      {"reverse_on_load_count", 0},
                                      {"patient_stops", 0}});
    const auto stored1 = m_store->session(s1);
    ASSERT_TRUE(stored1 && stored1->planStep);
    EXPECT_EQ(stored1->planStep->proposal.planId, planId);
    EXPECT_EQ(stored1->planStep->proposal.step, 1);
    EXPECT_FALSE(stored1->planStep->changed());

    // From the range reached (-9.8 .. 9.6), 5 deg wider at each end; speed +1.
    const std::optional<PlanProposal> p2 = m_store->nextPlanProposal(patientId);
    ASSERT_TRUE(p2);
    EXPECT_EQ(p2->basis, QStringLiteral("advance"));
    EXPECT_EQ(p2->step, 2);
    EXPECT_EQ(p2->basedOnSessionId, s1);
    EXPECT_DOUBLE_EQ(p2->settings.lowerDeg, -14.8);
    EXPECT_DOUBLE_EQ(p2->settings.upperDeg, 14.6);
    EXPECT_DOUBLE_EQ(p2->settings.speedDegPerS, 6.0);
    // The therapist narrows it; the patient stops once.
    const PlanSettings changed{-12.0, 14.6, 6.0};
    const qint64 s2 = run(*p2, changed, SessionStatus::Stopped,
                          QJsonObject{{"min_angle_deg", -11.9},
                                      {"max_angle_deg", 14.5},
                                      {"reverse_on_load_count", 0},
                                      {"patient_stops", 1}});
    const std::optional<PlanProposal> p3 = m_store->nextPlanProposal(patientId);
    ASSERT_TRUE(p3);
    EXPECT_EQ(p3->basis, QStringLiteral("hold"));
    EXPECT_EQ(p3->step, 2);
    EXPECT_EQ(p3->holdReasons, QStringList({"patient_stop", "not_completed"}));
    EXPECT_DOUBLE_EQ(p3->settings.lowerDeg, -12.0) << "the accepted settings, not the proposal";

    // The audit: one row per session, the proposal as old value, the accepted as new.
    QSqlQuery q(m_db->sql());
    ASSERT_TRUE(
        q.exec("SELECT entity_id, field, old_value, new_value, user_id FROM audit_log"
               " WHERE entity = 'plan_step' ORDER BY id"));
    ASSERT_TRUE(q.next());
    EXPECT_EQ(q.value(0).toLongLong(), s1);
    EXPECT_EQ(q.value(1).toString(), QStringLiteral("accepted"));
    EXPECT_EQ(q.value(4).toLongLong(), m_therapist.id);
    ASSERT_TRUE(q.next());
    EXPECT_EQ(q.value(0).toLongLong(), s2);
    EXPECT_EQ(q.value(1).toString(), QStringLiteral("changed"));
    const QJsonObject proposed = QJsonDocument::fromJson(q.value(2).toByteArray()).object();
    const QJsonObject accepted = QJsonDocument::fromJson(q.value(3).toByteArray()).object();
    EXPECT_EQ(proposed.value("step").toInt(), 2);
    EXPECT_DOUBLE_EQ(proposed.value("lower_deg").toDouble(), -14.8);
    EXPECT_DOUBLE_EQ(accepted.value("lower_deg").toDouble(), -12.0);
    EXPECT_FALSE(q.next());
    q.finish();

    // Another patient's session cannot claim this plan: refused, nothing written.
    const qint64 other = m_store->addPatient(m_therapist, samplePatient("P-200"));
    SessionRecord foreign;
    foreign.patientId = other;
    foreign.device = "SIMULATION";
    foreign.simulation = true;
    foreign.controllerKind = "ASTFC";
    foreign.planStep = SessionPlanStep{*p3, p3->settings};
    const qint64 sessionsBefore = countRows("SELECT count(*) FROM sessions");
    EXPECT_TRUE(thrownMessage<InvalidRecord>([&] {
                    m_store->beginSession(m_therapist, foreign);
                }).contains("not a plan of this session's patient"));
    EXPECT_EQ(countRows("SELECT count(*) FROM sessions"), sessionsBefore);
}

TEST_P(BackendTest, MigrationFromSchema6AddsTheGainSetMarginsTableKeepingTheSets) {
    {
        auto db = Database::open(m_location, Database::OpenMode::CreateIfMissing);
        RecordStore store(*db);
        const User admin = store.createFirstAdministrator("admin", "Admin", kPassword);
        const User engineer = store.createUser(admin, "eve", "Eve", Role::Engineer, kPassword);
        GainSet set;
        set.name = "hand";
        set.controllerKind = "PID";
        set.parameters = QJsonObject{{"kp_bar_per_deg", 0.5}};
        store.saveGainSet(engineer, set);
    }
    withRaw([](QSqlDatabase& db) {
        ASSERT_TRUE(rawExec(db, "DROP TABLE gain_set_margins"));
        ASSERT_TRUE(rawExec(db, "UPDATE schema_info SET value = '6' WHERE key = 'schema_version'"));
    });
    m_db = Database::open(m_location);
    EXPECT_EQ(m_db->schemaVersion(), 7);
    RecordStore store(*m_db);
    const auto engineer = store.authenticate("eve", kPassword);
    ASSERT_TRUE(engineer.has_value());
    std::vector<GainSet> sets = store.gainSets("PID");
    ASSERT_EQ(sets.size(), 1u);
    EXPECT_EQ(sets[0].name, QStringLiteral("hand"));
    EXPECT_FALSE(sets[0].margins.has_value());
    // A tuned save stores the margins; saving the set by hand again drops them, both audited.
    GainSet tuned = sets[0];
    GainSetMargins margins;
    margins.phaseMarginDeg = 35.9;
    margins.gainMarginDb = 16.7;
    margins.crossoverHz = 5.13;
    margins.plant = QJsonObject{{"b_deg_per_s2_per_bar", 3285.0}};
    tuned.margins = margins;
    store.saveGainSet(*engineer, tuned);
    sets = store.gainSets("PID");
    ASSERT_TRUE(sets[0].margins.has_value());
    EXPECT_DOUBLE_EQ(sets[0].margins->phaseMarginDeg, 35.9);
    EXPECT_DOUBLE_EQ(sets[0].margins->gainMarginDb, 16.7);
    EXPECT_DOUBLE_EQ(sets[0].margins->crossoverHz, 5.13);
    EXPECT_DOUBLE_EQ(sets[0].margins->targetPhaseMarginDeg, 35.0);
    EXPECT_DOUBLE_EQ(sets[0].margins->plant.value("b_deg_per_s2_per_bar").toDouble(), 3285.0);
    EXPECT_TRUE(sets[0].margins->tunedAt.isValid());
    GainSet byHand = sets[0];
    byHand.margins.reset();
    store.saveGainSet(*engineer, byHand);
    EXPECT_FALSE(store.gainSets("PID")[0].margins.has_value());
    int marginRows = 0;
    const auto admin = store.authenticate("admin", kPassword);
    ASSERT_TRUE(admin.has_value());
    for (const AuditEntry& e : store.auditLog(*admin)) {
        if (e.entity == "gain_set" && e.field == "predicted_margins") {
            ++marginRows;
            EXPECT_EQ(e.login, QStringLiteral("eve"));
        }
    }
    EXPECT_EQ(marginRows, 2);
    // The commissioning audit: engineers only, known entities only.
    store.recordCommissioning(*engineer, "gain_set", sets[0].id, "used for the next session", "",
                              "PID hand");
    EXPECT_THROW(store.recordCommissioning(*engineer, "patient", 1, "x", "", ""), InvalidRecord);
    const User therapist = store.createUser(*admin, "tom", "Tom", Role::Therapist, kPassword);
    EXPECT_THROW(store.recordCommissioning(therapist, "gains", 0, "x", "", ""), PermissionDenied);
}

TEST_P(StoreTest, RolesAreEnforcedInEveryMutatingMethod) {
    const qint64 patientId = m_store->addPatient(m_therapist, samplePatient());
    const qint64 before = auditCount();
    auto denied = [](auto&& f) { return thrownMessage<PermissionDenied>(f); };
    // Users: administrator only.
    EXPECT_TRUE(denied([&] {
                    m_store->createUser(m_engineer, "x1", "X", Role::Therapist, kPassword);
                }).contains("administrator"));
    EXPECT_TRUE(denied([&] {
                    m_store->setUserRole(m_therapist, m_therapist.id, Role::Administrator);
                }).contains("administrator"));
    EXPECT_TRUE(denied([&] {
                    m_store->setUserActive(m_engineer, m_therapist.id, false);
                }).contains("administrator"));
    EXPECT_TRUE(denied([&] {
                    m_store->setPassword(m_engineer, m_therapist.id, "new-password");
                }).contains("administrator"));
    // Engineering: engineer and up.
    GainSet gains;
    gains.name = "soft";
    gains.controllerKind = "ASTFC";
    gains.parameters = QJsonObject{{"sigma", 60}};
    EXPECT_TRUE(denied([&] { m_store->saveGainSet(m_therapist, gains); }).contains("engineer"));
    EXPECT_TRUE(denied([&] {
                    m_store->recordGainChange(m_therapist, 0, "ASTFC", "sigma", 60, 80, true);
                }).contains("engineer"));
    EXPECT_TRUE(denied([&] {
                    m_store->recordCalibrationChange(m_therapist, "angle", {}, {{"gain", 1.0}});
                }).contains("engineer"));
    // A forged User value does not help: the stored role counts.
    User forged = m_therapist;
    forged.role = Role::Administrator;
    EXPECT_TRUE(denied([&] {
                    m_store->createUser(forged, "x2", "X", Role::Administrator, kPassword);
                }).contains("administrator"));
    User unknown;
    unknown.id = 999;
    unknown.login = "ghost";
    unknown.role = Role::Administrator;
    EXPECT_FALSE(denied([&] {
                     m_store->addPatient(unknown, samplePatient("P-X"));
                 }).startsWith("(no exception"));
    EXPECT_EQ(auditCount(), before);  // nothing refused was written
    EXPECT_TRUE(m_store->gainSets().empty());

    // Patients, prescriptions, presets, sessions: a deactivated therapist can do none of them.
    m_store->setUserActive(m_admin, m_therapist.id, false);
    const qint64 afterDeactivation = auditCount();
    Prescription rx;
    rx.patientId = patientId;
    rx.validFrom = QDate::currentDate();
    CpmPreset preset;
    preset.patientId = patientId;
    preset.name = "p";
    preset.settings = QJsonObject{{"lower_deg", 0}};
    SessionRecord session;
    session.patientId = patientId;
    session.device = "SIMULATION";
    session.simulation = true;
    session.controllerKind = "ASTFC";
    Patient changed = samplePatient();
    changed.id = patientId;
    changed.name = "Changed";
    EXPECT_TRUE(
        denied([&] { m_store->addPatient(m_therapist, samplePatient("P-2")); }).contains("active"));
    EXPECT_TRUE(denied([&] { m_store->updatePatient(m_therapist, changed); }).contains("active"));
    EXPECT_TRUE(denied([&] { m_store->addPrescription(m_therapist, rx); }).contains("active"));
    EXPECT_TRUE(denied([&] { m_store->savePreset(m_therapist, preset); }).contains("active"));
    EXPECT_TRUE(denied([&] { m_store->beginSession(m_therapist, session); }).contains("active"));
    EXPECT_TRUE(denied([&] { m_store->auditLog(m_therapist); }).contains("active"));
    EXPECT_EQ(auditCount(), afterDeactivation);
    // ...while the engineer (therapist and up) can.
    EXPECT_GT(m_store->addPrescription(m_engineer, rx), 0);
    EXPECT_GT(m_store->savePreset(m_engineer, preset), 0);
    EXPECT_GT(m_store->beginSession(m_engineer, session), 0);
    EXPECT_GT(m_store->saveGainSet(m_engineer, gains), 0);
}

TEST_P(StoreTest, LastActiveAdministratorIsProtected) {
    auto refused = [](auto&& f) { return thrownMessage<PermissionDenied>(f); };
    EXPECT_TRUE(refused([&] {
                    m_store->setUserRole(m_admin, m_admin.id, Role::Engineer);
                }).contains("last active administrator"));
    EXPECT_TRUE(refused([&] {
                    m_store->setUserActive(m_admin, m_admin.id, false);
                }).contains("last active administrator"));
    EXPECT_EQ(m_store->user(m_admin.id)->role, Role::Administrator);
    m_store->setUserRole(m_admin, m_engineer.id, Role::Administrator);
    m_store->setUserRole(m_admin, m_admin.id, Role::Engineer);  // now allowed
    EXPECT_EQ(m_store->user(m_admin.id)->role, Role::Engineer);
    const User newAdmin = *m_store->user(m_engineer.id);
    EXPECT_TRUE(refused([&] {
                    m_store->setUserActive(newAdmin, newAdmin.id, false);
                }).contains("last active administrator"));
}

TEST_P(StoreTest, PatientAndPrescriptionValidationNamesFieldAndRange) {
    auto invalid = [&](const Patient& p) {
        return thrownMessage<InvalidRecord>([&] { m_store->addPatient(m_therapist, p); });
    };
    Patient p = samplePatient();
    p.recordNumber = "";
    EXPECT_TRUE(invalid(p).contains("Record number") && invalid(p).contains("1 to 64"));
    p = samplePatient();
    p.name = QString(201, 'a');
    EXPECT_TRUE(invalid(p).contains("Name") && invalid(p).contains("200"));
    p = samplePatient();
    p.dateOfBirth = QDate::currentDate().addDays(1);
    EXPECT_TRUE(invalid(p).contains("Date of birth"));
    p = samplePatient();
    p.joint = "nose";
    EXPECT_TRUE(invalid(p).contains("Joint") && invalid(p).contains("knee"));
    p = samplePatient();
    p.side = "middle";
    EXPECT_TRUE(invalid(p).contains("Side"));
    m_store->addPatient(m_therapist, samplePatient());
    EXPECT_TRUE(invalid(samplePatient()).contains("P-100"));

    const qint64 patientId = m_store->patientByRecordNumber("P-100")->id;
    auto rxError = [&](const Prescription& rx) {
        return thrownMessage<InvalidRecord>([&] { m_store->addPrescription(m_therapist, rx); });
    };
    Prescription rx;
    rx.patientId = patientId;
    rx.validFrom = QDate::currentDate();
    rx.lowerDeg = -45;
    EXPECT_TRUE(rxError(rx).contains("Lower limit") && rxError(rx).contains("-40"));
    rx.lowerDeg = 10;
    rx.upperDeg = 12;
    EXPECT_TRUE(rxError(rx).contains("at least 5"));
    rx.upperDeg = 30;
    rx.maxSpeedDegPerS = 100;
    EXPECT_TRUE(rxError(rx).contains("Maximum speed") && rxError(rx).contains("60"));
    rx.maxSpeedDegPerS = std::nan("");
    EXPECT_TRUE(rxError(rx).contains("Maximum speed"));
    rx.maxSpeedDegPerS = 5;
    rx.sessionMinutes = 0.5;
    EXPECT_TRUE(rxError(rx).contains("Session time"));
    rx.sessionMinutes = 20;
    rx.patientId = 424242;
    EXPECT_TRUE(rxError(rx).contains("no patient"));
    EXPECT_TRUE(m_store->prescriptions(patientId).empty());

    // The newest prescription whose date has come applies.
    rx.patientId = patientId;
    rx.validFrom = QDate::currentDate().addDays(-10);
    rx.upperDeg = 20;
    m_store->addPrescription(m_therapist, rx);
    rx.validFrom = QDate::currentDate().addDays(-2);
    rx.upperDeg = 25;
    m_store->addPrescription(m_therapist, rx);
    rx.validFrom = QDate::currentDate().addDays(5);
    rx.upperDeg = 35;
    m_store->addPrescription(m_therapist, rx);
    auto current = m_store->currentPrescription(patientId);
    ASSERT_TRUE(current.has_value());
    EXPECT_DOUBLE_EQ(current->upperDeg, 25.0);
    EXPECT_EQ(current->createdBy, m_therapist.id);
    EXPECT_EQ(m_store->prescriptions(patientId).size(), 3u);
    EXPECT_DOUBLE_EQ(m_store->prescriptions(patientId).front().upperDeg, 35.0);
}

TEST_P(StoreTest, AuditLogIsAppendOnly) {
    m_store->addPatient(m_therapist, samplePatient());
    const qint64 rows = auditCount();
    ASSERT_GT(rows, 0);
    QString error;
    EXPECT_FALSE(rawExec(m_db->sql(), "UPDATE audit_log SET new_value = 'forged'", &error));
    EXPECT_TRUE(error.contains("append-only")) << error.toStdString();
    EXPECT_FALSE(rawExec(m_db->sql(), "DELETE FROM audit_log", &error));
    EXPECT_TRUE(error.contains("append-only")) << error.toStdString();
    if (postgres()) {
        EXPECT_FALSE(rawExec(m_db->sql(), "TRUNCATE audit_log", &error));
        EXPECT_TRUE(error.contains("append-only")) << error.toStdString();
    }
    EXPECT_EQ(auditCount(), rows);
    EXPECT_EQ(countRows("SELECT count(*) FROM audit_log WHERE new_value = 'forged'"), 0);
}

TEST_P(StoreTest, PatientUpdateIsAuditedWithOldAndNewValues) {
    const qint64 id = m_store->addPatient(m_therapist, samplePatient());
    Patient changed = *m_store->patient(id);
    changed.name = "Kari Hansen";
    changed.side = "right";
    m_store->updatePatient(m_engineer, changed);
    EXPECT_EQ(m_store->patient(id)->name, QStringLiteral("Kari Hansen"));
    const auto log = m_store->auditLog(m_admin);
    std::vector<AuditEntry> updates;
    for (const AuditEntry& e : log) {
        if (e.entity == "patient" && e.entityId == id && !e.oldValue.isEmpty())
            updates.push_back(e);
    }
    ASSERT_EQ(updates.size(), 2u);  // only the changed fields
    for (const AuditEntry& e : updates) {
        EXPECT_EQ(e.login, QStringLiteral("enzo"));
        EXPECT_EQ(e.userId, m_engineer.id);
        EXPECT_LT(std::abs(e.at.secsTo(QDateTime::currentDateTimeUtc())), 60);
        if (e.field == "name") {
            EXPECT_EQ(e.oldValue, QStringLiteral("Kari Nordmann"));
            EXPECT_EQ(e.newValue, QStringLiteral("Kari Hansen"));
        } else {
            EXPECT_EQ(e.field, QStringLiteral("side"));
            EXPECT_EQ(e.oldValue, QStringLiteral("left"));
            EXPECT_EQ(e.newValue, QStringLiteral("right"));
        }
    }
    // The creation is audited too (who created it, the values, no old value).
    bool created = false;
    for (const AuditEntry& e : log) {
        if (e.entity == "patient" && e.field == "record_number" && e.oldValue.isEmpty()) {
            created = e.newValue == "P-100" && e.login == "thea";
        }
    }
    EXPECT_TRUE(created);
}

TEST_P(StoreTest, InjectionLookingStringsAreStoredLiterally) {
    Patient p = samplePatient("R'; DROP TABLE patients; --");
    p.name = "Robert'); DELETE FROM users; -- %_\\ \"quoted\"";
    p.notes = "1' OR '1'='1";
    const qint64 id = m_store->addPatient(m_therapist, p);
    auto stored = m_store->patient(id);
    ASSERT_TRUE(stored.has_value());
    EXPECT_EQ(stored->recordNumber, p.recordNumber);
    EXPECT_EQ(stored->name, p.name);
    EXPECT_EQ(stored->notes, p.notes);
    EXPECT_TRUE(m_store->patientByRecordNumber("R'; DROP TABLE patients; --").has_value());
    EXPECT_FALSE(m_store->patientByRecordNumber("' OR '1'='1").has_value());
    EXPECT_EQ(m_store->users().size(), 3u);
    m_store->addPatient(m_therapist, samplePatient("P-200"));
    EXPECT_EQ(m_store->patients("%_").size(), 1u);  // literal, not a LIKE pattern
    EXPECT_EQ(m_store->patients("robert'").size(), 1u);
    EXPECT_EQ(m_store->patients("NORDMANN").size(), 1u);
    EXPECT_EQ(m_store->patients().size(), 2u);
    EXPECT_FALSE(m_store->authenticate("admin' --", "x").has_value());
}

TEST_P(StoreTest, PresetsReplaceByNameAndAreAudited) {
    const qint64 patientId = m_store->addPatient(m_therapist, samplePatient());
    CpmPreset preset;
    preset.patientId = patientId;
    preset.name = "warm-up";
    preset.settings = QJsonObject{{"lower_deg", -10}, {"upper_deg", 10}};
    const qint64 id = m_store->savePreset(m_therapist, preset);
    preset.settings["upper_deg"] = 15;
    EXPECT_EQ(m_store->savePreset(m_therapist, preset), id);  // same name: replaced
    auto presets = m_store->presets(patientId);
    ASSERT_EQ(presets.size(), 1u);
    EXPECT_EQ(presets[0].settings.value("upper_deg").toInt(), 15);
    bool auditedChange = false;
    for (const AuditEntry& e : m_store->auditLog(m_therapist)) {
        if (e.entity == "preset" && e.field == "settings" && e.oldValue.contains("10") &&
            e.newValue.contains("15")) {
            auditedChange = true;
        }
    }
    EXPECT_TRUE(auditedChange);
    m_store->deletePreset(m_therapist, id);
    EXPECT_TRUE(m_store->presets(patientId).empty());
    EXPECT_TRUE(thrownMessage<InvalidRecord>([&] {
                    m_store->deletePreset(m_therapist, id);
                }).contains("no preset"));
    preset.name = "";
    EXPECT_TRUE(thrownMessage<InvalidRecord>([&] {
                    m_store->savePreset(m_therapist, preset);
                }).contains("Preset name"));
}

TEST_P(StoreTest, GainsAndCalibrationAreAuditedPerParameter) {
    GainSet gains;
    gains.name = "soft";
    gains.controllerKind = "ASTFC";
    gains.parameters = QJsonObject{{"sigma", 60}, {"eta", 800}};
    const qint64 id = m_store->saveGainSet(m_engineer, gains);
    gains.parameters["sigma"] = 80;
    EXPECT_EQ(m_store->saveGainSet(m_engineer, gains), id);
    ASSERT_EQ(m_store->gainSets("ASTFC").size(), 1u);
    EXPECT_EQ(m_store->gainSets("ASTFC")[0].parameters.value("sigma").toInt(), 80);
    EXPECT_TRUE(m_store->gainSets("PID").empty());
    gains.controllerKind = "LQR";
    EXPECT_TRUE(thrownMessage<InvalidRecord>([&] {
                    m_store->saveGainSet(m_engineer, gains);
                }).contains("Controller"));

    m_store->recordGainChange(m_engineer, 0, "ASTFC", "eta", 800, 650.5, true);
    m_store->recordCalibrationChange(m_engineer, "angle", {{"gain", 1.0}, {"offset", 0.0}},
                                     {{"gain", 1.02}, {"offset", -0.5}});
    const auto log = m_store->auditLog(m_engineer);
    int sigmaChanges = 0;
    bool eta = false, calibration = false;
    for (const AuditEntry& e : log) {
        if (e.entity == "gain_set" && e.entityId == id && e.field == "sigma" &&
            e.oldValue == "60" && e.newValue == "80")
            ++sigmaChanges;
        if (e.entity == "gain_set" && e.field == "eta" && !e.oldValue.isEmpty())
            ADD_FAILURE() << "unchanged parameter audited";
        if (e.entity == "gains" && e.field == "ASTFC.eta (live)" && e.oldValue == "800" &&
            e.newValue == "650.5")
            eta = true;
        if (e.entity == "calibration" && e.field == "angle" && e.oldValue.contains("\"gain\":1") &&
            e.newValue.contains("1.02"))
            calibration = true;
    }
    EXPECT_EQ(sigmaChanges, 1);
    EXPECT_TRUE(eta);
    EXPECT_TRUE(calibration);
    // A therapist sees the patient side of the log only.
    m_store->addPatient(m_therapist, samplePatient());
    for (const AuditEntry& e : m_store->auditLog(m_therapist)) {
        EXPECT_TRUE(e.entity == "patient" || e.entity == "prescription" || e.entity == "preset")
            << e.entity.toStdString();
    }
    EXPECT_FALSE(m_store->auditLog(m_therapist).empty());
}

TEST_P(StoreTest, SessionsAndInterruptedSessions) {
    const qint64 patientId = m_store->addPatient(m_therapist, samplePatient());
    SessionRecord s;
    s.device = "COMEDI /dev/comedi0";
    s.simulation = false;
    s.controllerKind = "ASTFC";
    s.cpmSettings = QJsonObject{{"lower_deg", -20}, {"upper_deg", 30}};
    s.gains = QJsonObject{{"sigma", 60}};
    EXPECT_TRUE(thrownMessage<InvalidRecord>([&] {
                    m_store->beginSession(m_therapist, s);
                }).contains("needs a patient"));
    s.patientId = patientId;
    const qint64 real = m_store->beginSession(m_therapist, s);
    SessionRecord training = s;
    training.patientId = 0;
    training.simulation = true;
    training.device = "SIMULATION";
    const qint64 sim = m_store->beginSession(m_engineer, training);
    SessionRecord elsewhere = s;
    elsewhere.station = "other-station";
    const qint64 remote = m_store->beginSession(m_therapist, elsewhere);
    const qint64 done = m_store->beginSession(m_therapist, s);
    m_store->finishSession(done, SessionStatus::Completed, QJsonObject{{"rms_error_deg", 0.4}});
    m_store->addSessionNote(real, 1.5, "gain_change", "sigma 60 -> 80 by enzo");
    EXPECT_EQ(countRows("SELECT count(*) FROM events WHERE kind = 'gain_change'"), 1);

    auto stored = m_store->session(real);
    ASSERT_TRUE(stored.has_value());
    EXPECT_EQ(stored->status, SessionStatus::Running);
    EXPECT_EQ(stored->userId, m_therapist.id);
    EXPECT_EQ(stored->station, Database::stationName());
    EXPECT_EQ(stored->cpmSettings.value("upper_deg").toInt(), 30);
    EXPECT_FALSE(stored->endedAt.isValid());
    ASSERT_EQ(m_store->sessions(0).size(), 1u);
    EXPECT_EQ(m_store->sessions(0)[0].id, sim);
    EXPECT_EQ(m_store->sessions(patientId).size(), 3u);
    EXPECT_EQ(m_store->recentSessions(2).size(), 2u);
    EXPECT_EQ(m_store->session(done)->metrics.value("rms_error_deg").toDouble(), 0.4);

    QSqlQuery q(m_db->sql());
    ASSERT_TRUE(
        q.prepare("UPDATE sessions SET last_sample_time_s = ?, sample_count = ? WHERE id = ?"));
    q.addBindValue(12.5);
    q.addBindValue(12500);
    q.addBindValue(real);
    ASSERT_TRUE(q.exec());
    q.finish();
    EXPECT_EQ(m_db->markInterruptedSessions(), 2);  // real and sim; not the other station's
    EXPECT_EQ(m_db->markInterruptedSessions(), 0);
    stored = m_store->session(real);
    EXPECT_EQ(stored->status, SessionStatus::Interrupted);
    EXPECT_EQ(stored->sampleCount, 12500);
    EXPECT_EQ(stored->startedAt.msecsTo(stored->endedAt), 12500);
    EXPECT_EQ(m_store->session(sim)->status, SessionStatus::Interrupted);
    EXPECT_EQ(m_store->session(remote)->status, SessionStatus::Running);
    EXPECT_EQ(m_store->session(done)->status, SessionStatus::Completed);
    EXPECT_TRUE(thrownMessage<InvalidRecord>([&] {
                    m_store->finishSession(987654, SessionStatus::Stopped, {});
                }).contains("no session"));
}

TEST_P(StoreTest, SessionsHeldByALiveRecorderAreNotInterrupted) {
    SessionRecord s;
    s.device = "SIMULATION";
    s.simulation = true;
    s.controllerKind = "ASTFC";
    const qint64 live = m_store->beginSession(m_therapist, s);
    const qint64 dead = m_store->beginSession(m_therapist, s);
    auto recorder = Database::open(m_location);  // the recorder's own connection
    recorder->holdRunningSession(live);
    {
        auto other = Database::open(m_location);  // e.g. the CLI started meanwhile
        EXPECT_TRUE(thrownMessage<RecordsError>([&] {
                        other->holdRunningSession(live);
                    }).contains("recorded elsewhere"));
        EXPECT_EQ(other->markInterruptedSessions(), 1);
    }
    EXPECT_EQ(m_store->session(live)->status, SessionStatus::Running);
    EXPECT_EQ(m_store->session(dead)->status, SessionStatus::Interrupted);
    recorder.reset();  // the recorder is gone: now the session is an interrupted one
    EXPECT_EQ(m_db->markInterruptedSessions(), 1);
    EXPECT_EQ(m_store->session(live)->status, SessionStatus::Interrupted);
}

INSTANTIATE_TEST_SUITE_P(Engines, BackendTest, ::testing::Values("sqlite", "postgres"),
                         backendName);
INSTANTIATE_TEST_SUITE_P(Engines, StoreTest, ::testing::Values("sqlite", "postgres"), backendName);
