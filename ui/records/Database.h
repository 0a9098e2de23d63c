#pragma once
/// @file Database.h
/// One connection to the records database (Qt SQL): an embedded SQLite file by default, or a
/// PostgreSQL server shared by several stations, with the same schema. Opening checks that the
/// database is ours, applies forward migrations in one transaction, and refuses a newer
/// schema or a foreign/damaged file with a clear message, leaving it untouched.

#include <QSqlDatabase>
#include <QString>
#include <memory>
#include <vector>

class QLockFile;

#include "ui/records/RecordTypes.h"

namespace softcpm {

/// Where the records live.
///   "PATH" or "sqlite:PATH"              an SQLite file (created 0600 on first open)
///   "postgresql://USER@HOST:PORT/DB"      a PostgreSQL database (schema created on first open)
///   "postgresql://?service=NAME"          the same, described by a PostgreSQL service file
/// A location never holds a password: libpq finds it in PGPASSWORD, a password file (~/.pgpass
/// or PGPASSFILE, mode 0600) or a service file, so that it is never on a command line or in
/// the settings.
struct DatabaseLocation {
    enum class Kind { Sqlite, Postgres };
    Kind kind = Kind::Sqlite;
    QString sqlitePath;
    QString host, user, databaseName, service;
    int port = 5432;  ///< 0: not given (the service file or libpq's default decides)

    /// Parses a location; throws InvalidRecord naming the problem (a location with a password,
    /// or "postgresql:" without "//", is refused with how to do it instead). Any thread.
    static DatabaseLocation parse(const QString& text);
    /// The default SQLite file: QStandardPaths::AppDataLocation/softcpm.sqlite. Any thread
    /// after QCoreApplication exists.
    static DatabaseLocation defaultLocation();
    /// Where defaultLocation() is, without creating its folder or throwing (empty when the
    /// system has no application data folder): for help texts. Any thread after
    /// QCoreApplication exists.
    static QString defaultSqlitePath();
    /// Printable (it never holds a secret). Any thread.
    QString displayName() const;
};

/// The SQLite file named does not exist and was not created (Database::OpenMode::OpenExisting).
class DatabaseMissing : public InvalidRecord {
public:
    using InvalidRecord::InvalidRecord;
};

/// The SQLite file, or its folder, may not be written by this process: reported as such, never
/// as damaged. Nothing was changed.
class DatabaseReadOnly : public InvalidRecord {
public:
    using InvalidRecord::InvalidRecord;
};

/// A connection, bound to the thread that opened it (Qt SQL's rule). The writer thread opens
/// its own with openAnother() on that thread.
class Database {
public:
    static constexpr int kSchemaVersion = 7;  ///< the schema this program writes

    /// Whether open() may create a missing SQLite file (and its missing folders, 0700).
    enum class OpenMode {
        CreateIfMissing,  ///< first start of the GUI, "user add" on a new path, tests
        OpenExisting,     ///< every command that works on existing records
    };

    /// Opens (creates a missing SQLite file only with CreateIfMissing), verifies and migrates (a
    /// long migration step reports through reportMigrationProgress(), MigrationProgress.h).
    /// SQLite: WAL, foreign_keys=ON, synchronous=FULL, busy_timeout; the file and its -wal/-shm
    /// are mode 0600. Throws DatabaseMissing (OpenExisting and no file), DatabaseReadOnly (the
    /// file or its folder may not be written), RecordsError: cannot open, not a SoftCPM
    /// database, damaged, schema newer than kSchemaVersion ("was written by a newer SoftCPM
    /// (schema N); this program knows M"). A refused file is left byte for byte as it was,
    /// without -wal/-shm beside it. The thread that calls it owns the connection.
    static std::unique_ptr<Database> open(const DatabaseLocation& location,
                                          OpenMode mode = OpenMode::CreateIfMissing);

    /// A new connection to the same database for the calling thread (no migration).
    std::unique_ptr<Database> openAnother() const;

    ~Database();
    Database(const Database&) = delete;
    Database& operator=(const Database&) = delete;

    QSqlDatabase& sql() { return m_db; }
    const DatabaseLocation& location() const { return m_location; }
    bool isPostgres() const { return m_location.kind == DatabaseLocation::Kind::Postgres; }
    int schemaVersion() const { return m_schemaVersion; }

    /// Marks every session of this station still "running" as "interrupted" (the program died
    /// while recording it) and sets its end to its last committed sample. Returns how many.
    /// Called once at start by the GUI and the CLI. Owner thread.
    /// Sessions that some live process on this station holds with holdRunningSession() are
    /// left alone (a CLI started while the GUI records does not close the GUI's session).
    int markInterruptedSessions();

    /// Declares that this connection's process records session @p sessionId until this
    /// Database is destroyed (or the process dies): PostgreSQL holds a session-level advisory
    /// lock on this connection, SQLite a QLockFile next to the database file. Call it on the
    /// recorder's connection after beginSession(). Throws RecordsError when another live
    /// process holds it. Owner thread.
    void holdRunningSession(qint64 sessionId);

    /// SQLite: PRAGMA integrity_check == "ok"; PostgreSQL: true. Owner thread.
    bool integrityOk(QString* detail = nullptr);

    /// Opening an existing SQLite file runs PRAGMA quick_check on the whole file up to this
    /// size; a larger file is checked table by table except the sample blocks (the bulk of it),
    /// which integrityOk() covers on demand.
    static constexpr qint64 kDefaultQuickCheckLimitBytes = 512LL * 1024 * 1024;
    /// Changes that limit (tools and tests). Any thread.
    static void setQuickCheckLimitBytes(qint64 bytes);

    /// This machine's station name (host name). Any thread.
    static QString stationName();

private:
    Database() = default;
    /// Adds and opens the Qt SQL connection (read-write, pragmas set). Throws RecordsError.
    void connect(bool creating);
    /// True when another live holder has holdRunningSession(@p sessionId).
    bool sessionIsHeldElsewhere(qint64 sessionId);
    QSqlDatabase m_db;
    QString m_connectionName;
    DatabaseLocation m_location;
    int m_schemaVersion = 0;
    bool m_holdsPostgresSessionLocks = false;
    std::vector<std::unique_ptr<QLockFile>> m_sessionLocks;  ///< SQLite: holdRunningSession()
};

}  // namespace softcpm
