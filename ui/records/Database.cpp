#include "ui/records/Database.h"

#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLockFile>
#include <QRegularExpression>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QStringList>
#include <QSysInfo>
#include <QUrl>
#include <QUrlQuery>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <iterator>
#include <optional>
#include <vector>

#include "ui/records/MigrationProgress.h"
#include "ui/records/PrivateFiles.h"
#include "ui/records/Schema.h"

namespace softcpm {

namespace {

const QString kPostgresForm = QStringLiteral("postgresql://USER@HOST:PORT/DATABASE");
const QString kFormatHint =
    QStringLiteral("a file path, sqlite:PATH or postgresql://USER@HOST:PORT/DATABASE");

/// Where libpq finds the password instead (the location never holds one).
QString passwordSourcesHint() {
    return QCoreApplication::translate(
        "softcpm::Records",
        "The password comes from libpq: the environment variable PGPASSWORD, a password file "
        "(~/.pgpass or the file named by PGPASSFILE, mode 0600, lines "
        "HOST:PORT:DATABASE:USER:PASSWORD) or a service file (PGSERVICEFILE or "
        "~/.pg_service.conf, chosen with postgresql://?service=NAME).");
}

/// For a refused connection that lacks or got a wrong password: where libpq looks, and a
/// password file it ignores because others may read it. Empty for other errors.
QString passwordProblemHint(const QString& error) {
    if (!error.contains(QLatin1String("password"), Qt::CaseInsensitive)) return {};
    QString hint = QStringLiteral(" ") + passwordSourcesHint();
    QString passFile = qEnvironmentVariable("PGPASSFILE");
    if (passFile.isEmpty()) passFile = QDir::home().filePath(QStringLiteral(".pgpass"));
    struct stat st {};
    if (::stat(QFile::encodeName(passFile).constData(), &st) == 0 && (st.st_mode & 077) != 0) {
        hint += QCoreApplication::translate("softcpm::Records",
                                            " The password file %1 has mode %2: libpq ignores "
                                            "it until only its owner may read it (chmod 600 %1).")
                    .arg(passFile)
                    .arg(st.st_mode & 0777, 4, 8, QLatin1Char('0'));
    }
    return hint;
}

QString passwordInLocationMessage() {
    return QCoreApplication::translate(
               "softcpm::Records",
               "The PostgreSQL location contains a password; SoftCPM refuses it there (a "
               "command line is readable by every user of this machine, and settings are "
               "kept in a file). Give %1 without the password. %2")
        .arg(kPostgresForm, passwordSourcesHint());
}

QString newConnectionName() {
    static std::atomic<quint64> counter{0};
    return QStringLiteral("softcpm-records-%1").arg(++counter);
}

/// A short-lived Qt SQL connection, removed (after its handle is released) on scope exit.
class ScopedConnection {
public:
    explicit ScopedConnection(const QString& driver) : m_name(newConnectionName()) {
        m_db = QSqlDatabase::addDatabase(driver, m_name);
    }
    ~ScopedConnection() {
        if (m_db.isOpen()) m_db.close();
        m_db = QSqlDatabase();
        QSqlDatabase::removeDatabase(m_name);
    }
    ScopedConnection(const ScopedConnection&) = delete;
    ScopedConnection& operator=(const ScopedConnection&) = delete;
    QSqlDatabase& db() { return m_db; }

private:
    QString m_name;
    QSqlDatabase m_db;
};

/// Restricts the permissions of files created while it lives (process-wide, so kept short).
class UmaskGuard {
public:
    explicit UmaskGuard(mode_t mask) : m_old(::umask(mask)) {}
    ~UmaskGuard() { ::umask(m_old); }
    UmaskGuard(const UmaskGuard&) = delete;
    UmaskGuard& operator=(const UmaskGuard&) = delete;

private:
    mode_t m_old;
};

void restrictToOwner(const QString& path) {
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
        const QByteArray file = QFile::encodeName(path + QLatin1String(suffix));
        ::chmod(file.constData(), S_IRUSR | S_IWUSR);  // absent files: nothing to do
    }
}

void requireDriver(const QString& driver) {
    if (!QSqlDatabase::isDriverAvailable(driver)) {
        throw RecordsError(
            QCoreApplication::translate(
                "softcpm::Records",
                "The Qt SQL driver %1 is not installed (Debian: libqt6sql6-sqlite for SQLite, "
                "libqt6sql6-psql for PostgreSQL).")
                .arg(driver));
    }
}

QString newerSchemaMessage(const QString& name, int version) {
    return QCoreApplication::translate(
               "softcpm::Records",
               "%1 was written by a newer SoftCPM (schema %2); this program knows schema %3. "
               "It was not changed.")
        .arg(name)
        .arg(version)
        .arg(Database::kSchemaVersion);
}

QString foreignMessage(const QString& name) {
    return QCoreApplication::translate(
               "softcpm::Records",
               "%1 is not a SoftCPM records database (it holds other data and no SoftCPM "
               "schema_info). It was not changed.")
        .arg(name);
}

/// Counts the tables, views, indexes and triggers of the connection's database (or schema).
int objectCount(QSqlDatabase& db, bool postgres) {
    QSqlQuery query =
        execSql(db,
                postgres ? QStringLiteral("SELECT count(*) FROM information_schema.tables"
                                          " WHERE table_schema = current_schema()")
                         : QStringLiteral("SELECT count(*) FROM sqlite_master"),
                QCoreApplication::translate("softcpm::Records", "reading the database's tables"));
    const int count = query.next() ? query.value(0).toInt() : 0;
    query.finish();
    return count;
}

std::atomic<qint64>& quickCheckLimit() {
    static std::atomic<qint64> limit{Database::kDefaultQuickCheckLimitBytes};
    return limit;
}

/// PRAGMA quick_check of the whole file (empty @p table) or of one table and its indexes.
QStringList quickCheck(QSqlDatabase& db, const QString& table) {
    QStringList rows;
    QSqlQuery check(db);
    QString sql = QStringLiteral("PRAGMA quick_check");
    if (!table.isEmpty()) {
        sql += QStringLiteral("(\"%1\")")
                   .arg(QString(table).replace(QLatin1Char('"'), QLatin1String("\"\"")));
    }
    if (!check.exec(sql)) {
        rows << check.lastError().text();
    } else {
        while (check.next()) rows << check.value(0).toString();
    }
    return rows;
}

/// Inspects an existing SQLite file without changing it: the header, a quick integrity check
/// and the schema_info row, on a read-only connection. Returns false when the file is empty
/// (zero bytes or an SQLite file without a single object): nothing to protect, it is created.
/// Throws RecordsError for a foreign, damaged or newer file.
bool inspectExistingSqliteFile(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        throw RecordsError(QCoreApplication::translate("softcpm::Records", "Cannot read %1: %2")
                               .arg(path, file.errorString()));
    }
    if (file.size() == 0) return false;
    const QByteArray header = file.read(16);
    file.close();
    if (header != QByteArray("SQLite format 3\0", 16)) {
        throw RecordsError(QCoreApplication::translate(
                               "softcpm::Records",
                               "%1 is not a SoftCPM records database (it is not an SQLite file). "
                               "It was not changed.")
                               .arg(path));
    }

    ScopedConnection connection(QStringLiteral("QSQLITE"));
    QSqlDatabase& db = connection.db();
    db.setDatabaseName(path);
    db.setConnectOptions(QStringLiteral("QSQLITE_OPEN_READONLY;QSQLITE_BUSY_TIMEOUT=2000"));
    if (!db.open()) {
        throw RecordsError(QCoreApplication::translate("softcpm::Records", "Cannot read %1: %2")
                               .arg(path, db.lastError().text()));
    }
    // The whole file when it is small; beyond that the samples (nearly all of the bytes: about
    // 20 MB per 30-minute session in blocks, 250 MB in schema 2's rows) are left to integrityOk()
    // so that a start does not take minutes. Everything else, the records themselves, is still
    // checked.
    const bool wholeFile = QFileInfo(path).size() <= quickCheckLimit().load();
    QStringList problems;
    if (wholeFile) {
        problems = quickCheck(db, QString());
    } else {
        QStringList tables;
        {
            QSqlQuery list(db);
            if (!list.exec(QStringLiteral(
                    "SELECT name FROM sqlite_master WHERE type = 'table'"
                    " AND name NOT IN ('samples', 'sample_blocks') ORDER BY name"))) {
                problems << list.lastError().text();
            }
            while (list.next()) tables << list.value(0).toString();
        }
        for (const QString& table : tables) {
            const QStringList result = quickCheck(db, table);
            if (result != QStringList{QStringLiteral("ok")}) {
                problems = result;
                break;
            }
        }
        if (problems.isEmpty()) problems << QStringLiteral("ok");
    }
    if (problems != QStringList{QStringLiteral("ok")}) {
        throw RecordsError(
            QCoreApplication::translate("softcpm::Records",
                                        "%1 is damaged (integrity check: %2). It was not changed.")
                .arg(path, problems.mid(0, 3).join(QLatin1String("; "))));
    }
    try {
        if (objectCount(db, false) == 0) return false;
        if (!isSoftcpmDatabase(db, false)) throw RecordsError(foreignMessage(path));
        const int version = readSchemaVersion(db, false);
        if (version > Database::kSchemaVersion) {
            throw RecordsError(newerSchemaMessage(path, version));
        }
    } catch (const RecordsError& e) {
        if (e.message().contains(QLatin1String("malformed"))) {
            throw RecordsError(QCoreApplication::translate(
                                   "softcpm::Records", "%1 is damaged (%2). It was not changed.")
                                   .arg(path, e.message()));
        }
        throw;
    }
    return true;
}

/// Refuses a database that this process may not write, or whose folder it may not write
/// (SQLite creates the -wal and -shm files beside it), as read-only: never as damaged.
void requireWritable(const QString& path) {
    const QByteArray file = QFile::encodeName(path);
    if (::access(file.constData(), F_OK) == 0 && ::access(file.constData(), R_OK | W_OK) != 0) {
        const int error = errno;
        throw DatabaseReadOnly(QCoreApplication::translate(
                                   "softcpm::Records",
                                   "%1 is read-only for this user (%2); SoftCPM needs to write "
                                   "to its records database. It was not changed.")
                                   .arg(path, osErrorText(error)));
    }
    const QString folder = QFileInfo(path).absolutePath();
    if (::access(QFile::encodeName(folder).constData(), W_OK | X_OK) != 0) {
        const int error = errno;
        throw DatabaseReadOnly(
            QCoreApplication::translate(
                "softcpm::Records",
                "The folder %1 is read-only for this user (%2); SoftCPM needs to create the "
                "database's -wal and -shm files there. %3 was not changed.")
                .arg(folder, osErrorText(error), path));
    }
}

/// Removes the -wal and -shm files that opening created beside an existing database, unless
/// keep() is called (the database was accepted). A -wal that holds data is never removed.
class SidecarCleanup {
public:
    explicit SidecarCleanup(const QString& path) : m_path(path) {
        for (const char* suffix : kSidecars) {
            m_existed.push_back(QFileInfo::exists(path + QLatin1String(suffix)));
        }
    }
    ~SidecarCleanup() {
        if (m_keep) return;
        for (std::size_t i = 0; i < std::size(kSidecars); ++i) {
            const QString sidecar = m_path + QLatin1String(kSidecars[i]);
            if (m_existed[i]) continue;
            const QFileInfo info(sidecar);
            if (info.exists() && (info.size() == 0 || i == 1)) QFile::remove(sidecar);
        }
    }
    SidecarCleanup(const SidecarCleanup&) = delete;
    SidecarCleanup& operator=(const SidecarCleanup&) = delete;
    void keep() { m_keep = true; }

private:
    static constexpr const char* kSidecars[] = {"-wal", "-shm"};
    QString m_path;
    std::vector<bool> m_existed;
    bool m_keep = false;
};

/// The advisory-lock class of "this session is being recorded" (PostgreSQL two-key locks do not
/// overlap the single-key migration lock).
constexpr int kSessionLockClass = 5420322;

QString sessionLockPath(const QString& databasePath, qint64 sessionId) {
    return databasePath + QStringLiteral(".session-%1.lock").arg(sessionId);
}

}  // namespace

// --- DatabaseLocation --------------------------------------------------------------------------

DatabaseLocation DatabaseLocation::parse(const QString& input) {
    const QString text = input.trimmed();
    if (text.isEmpty()) {
        throw InvalidRecord(QCoreApplication::translate("softcpm::Records",
                                                        "The database location is empty; give %1.")
                                .arg(kFormatHint));
    }
    DatabaseLocation location;
    static const QRegularExpression schemePattern(QStringLiteral("^([A-Za-z][A-Za-z0-9+.-]*)://"));
    const QRegularExpressionMatch scheme = schemePattern.match(text);
    if (text.startsWith(QLatin1String("sqlite:"), Qt::CaseInsensitive)) {
        QString path = text.mid(7);
        if (path.startsWith(QLatin1String("//"))) path = path.mid(2);  // sqlite:///abs/path
        if (path.isEmpty()) {
            throw InvalidRecord(QCoreApplication::translate(
                "softcpm::Records", "The database location \"sqlite:\" has no file path."));
        }
        location.kind = Kind::Sqlite;
        location.sqlitePath = QFileInfo(path).absoluteFilePath();
        return location;
    }
    static const QRegularExpression postgresWithoutSlashes(
        QStringLiteral("^postgres(ql)?:(?!//)"), QRegularExpression::CaseInsensitiveOption);
    if (postgresWithoutSlashes.match(text).hasMatch()) {
        // Never taken as a file path (that would create a folder named after the text).
        throw InvalidRecord(QCoreApplication::translate(
                                "softcpm::Records",
                                "The PostgreSQL location must start with postgresql:// (two "
                                "slashes); expected %1.")
                                .arg(kPostgresForm));
    }
    if (scheme.hasMatch()) {
        const QString name = scheme.captured(1).toLower();
        if (name != QLatin1String("postgresql") && name != QLatin1String("postgres")) {
            throw InvalidRecord(
                QCoreApplication::translate("softcpm::Records",
                                            "The database kind \"%1\" is not supported; give %2.")
                    .arg(name, kFormatHint));
        }
        // The port is checked first: QUrl only says "invalid" for an out-of-range port.
        static const QRegularExpression portPattern(QStringLiteral("^[^/?]*:(\\d+)(/|\\?|$)"));
        const QRegularExpressionMatch portMatch =
            portPattern.match(text.mid(scheme.capturedLength()));
        if (portMatch.hasMatch()) {
            bool ok = false;
            const qint64 port = portMatch.captured(1).toLongLong(&ok);
            if (!ok || port < 1 || port > 65535) {
                throw InvalidRecord(QCoreApplication::translate(
                                        "softcpm::Records",
                                        "The PostgreSQL port must be between 1 and 65535 (got %1).")
                                        .arg(portMatch.captured(1)));
            }
        }
        const QUrl url(text, QUrl::StrictMode);
        if (!url.isValid()) {
            // Never echo the text: it may hold a password.
            throw InvalidRecord(QCoreApplication::translate(
                                    "softcpm::Records",
                                    "The PostgreSQL location is not a valid URL; expected %1, "
                                    "with special characters in the user name percent-encoded "
                                    "(%40 for @, %3A for :, %2F for /).")
                                    .arg(kPostgresForm));
        }
        if (!url.password(QUrl::FullyEncoded).isEmpty() || url.authority(QUrl::FullyEncoded)
                                                               .section(QLatin1Char('@'), 0, -2)
                                                               .contains(QLatin1Char(':'))) {
            throw InvalidRecord(passwordInLocationMessage());
        }
        location.kind = Kind::Postgres;
        location.host = url.host(QUrl::FullyDecoded);
        location.user = url.userName(QUrl::FullyDecoded);
        QString path = url.path(QUrl::FullyDecoded);
        if (path.startsWith(QLatin1Char('/'))) path = path.mid(1);
        location.databaseName = path;
        if (url.hasFragment()) {
            throw InvalidRecord(QCoreApplication::translate(
                "softcpm::Records", "The PostgreSQL location must not end with \"#...\"."));
        }
        if (url.hasQuery()) {
            const QUrlQuery query(url);
            const auto items = query.queryItems(QUrl::FullyDecoded);
            if (items.size() != 1 || items.front().first != QLatin1String("service") ||
                items.front().second.isEmpty()) {
                throw InvalidRecord(QCoreApplication::translate(
                    "softcpm::Records",
                    "The PostgreSQL location takes one option, ?service=NAME (a service of "
                    "the PostgreSQL service file); nothing else after the database name."));
            }
            static const QRegularExpression serviceName(QStringLiteral("^[A-Za-z0-9_.-]{1,63}$"));
            if (!serviceName.match(items.front().second).hasMatch()) {
                throw InvalidRecord(QCoreApplication::translate(
                    "softcpm::Records",
                    "The PostgreSQL service name may hold letters, digits, '_', '.' and '-' "
                    "(1 to 63 characters)."));
            }
            location.service = items.front().second;
        }
        // With a service, the service file may give host, port, user and database.
        const bool service = !location.service.isEmpty();
        location.port = url.port(service ? 0 : 5432);
        if (location.host.isEmpty() && !service) {
            throw InvalidRecord(
                QCoreApplication::translate("softcpm::Records",
                                            "The PostgreSQL location has no host; expected %1.")
                    .arg(kPostgresForm));
        }
        if (location.user.isEmpty() && !service) {
            throw InvalidRecord(
                QCoreApplication::translate(
                    "softcpm::Records", "The PostgreSQL location has no user name; expected %1.")
                    .arg(kPostgresForm));
        }
        if ((location.databaseName.isEmpty() && !service) ||
            location.databaseName.contains(QLatin1Char('/'))) {
            throw InvalidRecord(QCoreApplication::translate(
                                    "softcpm::Records",
                                    "The PostgreSQL location needs one database name after the "
                                    "host (%1).")
                                    .arg(kPostgresForm));
        }
        return location;
    }
    location.kind = Kind::Sqlite;
    location.sqlitePath = QFileInfo(text).absoluteFilePath();
    return location;
}

QString DatabaseLocation::defaultSqlitePath() {
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    return dir.isEmpty() ? QString() : QDir(dir).filePath(QStringLiteral("softcpm.sqlite"));
}

DatabaseLocation DatabaseLocation::defaultLocation() {
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    if (dir.isEmpty()) {
        throw RecordsError(QCoreApplication::translate(
            "softcpm::Records", "This system has no folder for application data."));
    }
    QString error;
    if (!makePrivateDirectory(dir, &error)) {
        throw RecordsError(QCoreApplication::translate(
                               "softcpm::Records", "Cannot create the folder for the records: %1")
                               .arg(error));
    }
    DatabaseLocation location;
    location.kind = Kind::Sqlite;
    location.sqlitePath = QDir(dir).filePath(QStringLiteral("softcpm.sqlite"));
    return location;
}

QString DatabaseLocation::displayName() const {
    if (kind == Kind::Sqlite) return sqlitePath;
    QString text = QStringLiteral("postgresql://");
    if (!user.isEmpty()) text += user + QLatin1Char('@');
    text += host.contains(QLatin1Char(':')) ? QStringLiteral("[%1]").arg(host) : host;
    if (port != 0) text += QLatin1Char(':') + QString::number(port);
    if (!databaseName.isEmpty()) text += QLatin1Char('/') + databaseName;
    if (!service.isEmpty()) text += QStringLiteral("?service=") + service;
    return text;
}

// --- Database ----------------------------------------------------------------------------------

std::unique_ptr<Database> Database::open(const DatabaseLocation& location, OpenMode mode) {
    // Declared first, so that it runs after the connection below is closed.
    std::optional<SidecarCleanup> sidecars;
    std::unique_ptr<Database> db(new Database);
    db->m_location = location;
    const bool postgres = location.kind == DatabaseLocation::Kind::Postgres;
    const QString name = location.displayName();

    bool creating = false;
    if (!postgres) {
        requireDriver(QStringLiteral("QSQLITE"));
        if (location.sqlitePath.isEmpty()) {
            throw InvalidRecord(QCoreApplication::translate(
                "softcpm::Records", "The database location has no file path."));
        }
        const QFileInfo info(location.sqlitePath);
        if (info.exists()) {
            if (!info.isFile()) {
                throw RecordsError(QCoreApplication::translate(
                                       "softcpm::Records", "%1 is not a file. It was not changed.")
                                       .arg(name));
            }
            requireWritable(location.sqlitePath);
            // A file refused below keeps no -wal/-shm of ours beside it.
            sidecars.emplace(location.sqlitePath);
            creating = !inspectExistingSqliteFile(location.sqlitePath);
        } else {
            if (mode == OpenMode::OpenExisting) {
                throw DatabaseMissing(QCoreApplication::translate(
                                          "softcpm::Records",
                                          "%1 does not exist; nothing was created (a new records "
                                          "database is created by \"softcpm-cli user add\" or "
                                          "on request).")
                                          .arg(name));
            }
            QString error;
            if (!makePrivateDirectory(info.absolutePath(), &error)) {
                throw RecordsError(
                    QCoreApplication::translate("softcpm::Records",
                                                "Cannot create the folder for the records: %1")
                        .arg(error));
            }
            requireWritable(location.sqlitePath);
            creating = true;
        }
    } else {
        requireDriver(QStringLiteral("QPSQL"));
    }

    db->connect(creating);
    QSqlDatabase& sql = db->m_db;
    int version = readSchemaVersion(sql, postgres);
    if (version == 0) {
        // No schema_info: only an empty database (or schema) may become ours.
        if (objectCount(sql, postgres) > 0) throw RecordsError(foreignMessage(name));
    } else if (!isSoftcpmDatabase(sql, postgres)) {
        throw RecordsError(foreignMessage(name));
    }
    if (version > kSchemaVersion) throw RecordsError(newerSchemaMessage(name, version));
    if (version < kSchemaVersion) {
        migrateSchema(sql, postgres, version, kSchemaVersion);
        if (!postgres && version >= 1 && version < 3) {
            // The sample rows became blocks: give the freed pages back to the disk. Best
            // effort (VACUUM needs free space of the file's size); the migration is complete.
            reportMigrationProgress(
                {QCoreApplication::translate("softcpm::Records", "compacting the records file"), 0,
                 1});
            QSqlQuery vacuum(sql);
            if (!vacuum.exec(QStringLiteral("VACUUM"))) {
                qWarning("VACUUM after the migration to sample blocks failed: %s",
                         qPrintable(vacuum.lastError().text()));
            }
            reportMigrationProgress(
                {QCoreApplication::translate("softcpm::Records", "compacting the records file"), 1,
                 1});
        }
    }
    db->m_schemaVersion = readSchemaVersion(sql, postgres);
    if (db->m_schemaVersion > kSchemaVersion) {
        throw RecordsError(newerSchemaMessage(name, db->m_schemaVersion));
    }
    if (creating) restrictToOwner(location.sqlitePath);
    if (sidecars) sidecars->keep();
    return db;
}

std::unique_ptr<Database> Database::openAnother() const {
    std::unique_ptr<Database> db(new Database);
    db->m_location = m_location;
    db->connect(false);
    db->m_schemaVersion = readSchemaVersion(db->m_db, db->isPostgres());
    return db;
}

void Database::connect(bool creating) {
    const bool postgres = isPostgres();
    m_connectionName = newConnectionName();
    m_db = QSqlDatabase::addDatabase(postgres ? QStringLiteral("QPSQL") : QStringLiteral("QSQLITE"),
                                     m_connectionName);
    const QString name = m_location.displayName();
    if (postgres) {
        // No password here: libpq reads PGPASSWORD, the password file or the service file.
        m_db.setHostName(m_location.host);
        if (m_location.port != 0) m_db.setPort(m_location.port);
        m_db.setUserName(m_location.user);
        m_db.setDatabaseName(m_location.databaseName);
        QString options = QStringLiteral("connect_timeout=10");
        if (!m_location.service.isEmpty()) {
            options += QStringLiteral(";service=") + m_location.service;  // parse() checked it
        }
        m_db.setConnectOptions(options);
        if (!m_db.open()) {
            throw RecordsError(
                QCoreApplication::translate("softcpm::Records", "Cannot connect to %1: %2%3")
                    .arg(name, m_db.lastError().text().trimmed(),
                         passwordProblemHint(m_db.lastError().text())));
        }
        execSql(m_db, QStringLiteral("SET client_min_messages TO warning"),
                QCoreApplication::translate("softcpm::Records", "setting up the connection"));
        return;
    }

    m_db.setDatabaseName(m_location.sqlitePath);
    m_db.setConnectOptions(QStringLiteral("QSQLITE_BUSY_TIMEOUT=2000"));
    {
        // The file and the -wal/-shm SQLite creates next to it: owner only from the first byte.
        std::optional<UmaskGuard> umaskGuard;
        if (creating) umaskGuard.emplace(077);
        if (!m_db.open()) {
            throw RecordsError(QCoreApplication::translate("softcpm::Records", "Cannot open %1: %2")
                                   .arg(name, m_db.lastError().text()));
        }
        const QString what =
            QCoreApplication::translate("softcpm::Records", "setting up %1").arg(name);
        QSqlQuery mode = execSql(m_db, QStringLiteral("PRAGMA journal_mode=WAL"), what);
        const QString journal = mode.next() ? mode.value(0).toString() : QString();
        mode.finish();
        if (journal.compare(QLatin1String("wal"), Qt::CaseInsensitive) != 0) {
            throw RecordsError(
                QCoreApplication::translate(
                    "softcpm::Records",
                    "Cannot switch %1 to write-ahead logging (journal mode is \"%2\").")
                    .arg(name, journal));
        }
        execSql(m_db, QStringLiteral("PRAGMA synchronous=FULL"), what);
        execSql(m_db, QStringLiteral("PRAGMA foreign_keys=ON"), what);
        execSql(m_db, QStringLiteral("PRAGMA busy_timeout=2000"), what);
    }
    if (creating) restrictToOwner(m_location.sqlitePath);
}

Database::~Database() {
    m_sessionLocks.clear();  // unlocks and removes the lock files
    if (m_connectionName.isEmpty()) return;
    if (m_holdsPostgresSessionLocks && m_db.isOpen()) {
        // The server would drop them with the connection, but only once its backend has
        // noticed; a start right after must find the sessions free.
        QSqlQuery unlock(m_db);
        unlock.exec(QStringLiteral("SELECT pg_advisory_unlock_all()"));
    }
    if (m_db.isOpen()) m_db.close();
    m_db = QSqlDatabase();
    QSqlDatabase::removeDatabase(m_connectionName);
}

int Database::markInterruptedSessions() {
    const bool postgres = isPostgres();
    const QString what =
        QCoreApplication::translate("softcpm::Records", "closing interrupted sessions");
    SqlTransaction transaction(m_db, postgres, what);
    struct Open {
        qint64 id;
        QDateTime end;
    };
    std::vector<Open> open;
    {
        QSqlQuery query = prepareSql(m_db,
                                     QStringLiteral("SELECT id, started_at, last_sample_time_s"
                                                    " FROM sessions"
                                                    " WHERE station = ? AND status = 'running'"),
                                     what);
        query.addBindValue(stationName());
        execPrepared(query, what);
        while (query.next()) {
            QDateTime started = fromDbTimestamp(query.value(1).toString());
            const double lastS = std::max(0.0, query.value(2).toDouble());
            if (!started.isValid()) started = QDateTime::currentDateTimeUtc();
            open.push_back({query.value(0).toLongLong(),
                            started.addMSecs(static_cast<qint64>(std::llround(lastS * 1000.0)))});
        }
        query.finish();
    }
    // Skip what a live process still records (see holdRunningSession()).
    std::erase_if(open, [&](const Open& session) { return sessionIsHeldElsewhere(session.id); });
    QSqlQuery update =
        prepareSql(m_db,
                   QStringLiteral("UPDATE sessions SET status = 'interrupted', ended_at = ?"
                                  " WHERE id = ? AND status = 'running'"),
                   what);
    for (const Open& session : open) {
        update.bindValue(0, toDbTimestamp(session.end));
        update.bindValue(1, session.id);
        execPrepared(update, what);
    }
    update.finish();
    transaction.commit();
    return static_cast<int>(open.size());
}

bool Database::sessionIsHeldElsewhere(qint64 sessionId) {
    if (isPostgres()) {
        QSqlQuery lock = prepareSql(
            m_db, QStringLiteral("SELECT pg_try_advisory_lock(?, ?)"),
            QCoreApplication::translate("softcpm::Records", "checking running sessions"));
        lock.addBindValue(kSessionLockClass);
        lock.addBindValue(static_cast<int>(sessionId));
        execPrepared(lock,
                     QCoreApplication::translate("softcpm::Records", "checking running sessions"));
        const bool free = lock.next() && lock.value(0).toBool();
        lock.finish();
        if (free) {
            QSqlQuery unlock(m_db);
            unlock.prepare(QStringLiteral("SELECT pg_advisory_unlock(?, ?)"));
            unlock.addBindValue(kSessionLockClass);
            unlock.addBindValue(static_cast<int>(sessionId));
            unlock.exec();
            unlock.finish();
        }
        return !free;
    }
    for (const auto& held : m_sessionLocks) {
        if (held->fileName() == sessionLockPath(m_location.sqlitePath, sessionId)) return true;
    }
    QLockFile probe(sessionLockPath(m_location.sqlitePath, sessionId));
    probe.setStaleLockTime(0);  // stale only when its process is gone, never by age
    if (probe.tryLock(0)) {
        probe.unlock();
        return false;
    }
    return probe.error() == QLockFile::LockFailedError;
}

void Database::holdRunningSession(qint64 sessionId) {
    const QString what =
        QCoreApplication::translate("softcpm::Records", "marking session %1 as being recorded")
            .arg(sessionId);
    if (isPostgres()) {
        QSqlQuery lock =
            prepareSql(m_db, QStringLiteral("SELECT pg_try_advisory_lock(?, ?)"), what);
        lock.addBindValue(kSessionLockClass);
        lock.addBindValue(static_cast<int>(sessionId));
        execPrepared(lock, what);
        const bool locked = lock.next() && lock.value(0).toBool();
        lock.finish();
        if (!locked) {
            throw RecordsError(QCoreApplication::translate(
                                   "softcpm::Records", "Session %1 is being recorded elsewhere.")
                                   .arg(sessionId));
        }
        m_holdsPostgresSessionLocks = true;
        return;
    }
    auto lock = std::make_unique<QLockFile>(sessionLockPath(m_location.sqlitePath, sessionId));
    lock->setStaleLockTime(0);
    const UmaskGuard umaskGuard(077);
    if (!lock->tryLock(0)) {
        throw RecordsError(
            lock->error() == QLockFile::LockFailedError
                ? QCoreApplication::translate("softcpm::Records",
                                              "Session %1 is being recorded elsewhere.")
                      .arg(sessionId)
                : QCoreApplication::translate("softcpm::Records",
                                              "Cannot create the lock file %1 of session %2.")
                      .arg(lock->fileName())
                      .arg(sessionId));
    }
    m_sessionLocks.push_back(std::move(lock));
}

bool Database::integrityOk(QString* detail) {
    if (isPostgres()) {
        if (detail) *detail = QStringLiteral("ok");
        return true;
    }
    QStringList rows;
    {
        QSqlQuery query(m_db);
        if (!query.exec(QStringLiteral("PRAGMA integrity_check"))) {
            rows << query.lastError().text();
        } else {
            while (query.next()) rows << query.value(0).toString();
        }
    }
    if (detail) *detail = rows.join(QLatin1String("; "));
    return rows == QStringList{QStringLiteral("ok")};
}

void Database::setQuickCheckLimitBytes(qint64 bytes) { quickCheckLimit().store(bytes); }

QString Database::stationName() {
    const QString host = QSysInfo::machineHostName();
    return host.isEmpty() ? QStringLiteral("unknown-station") : host;
}

}  // namespace softcpm
