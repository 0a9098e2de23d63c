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
///   "postgresql://USER:PASS@HOST:PORT/DB" a PostgreSQL database (schema created on first open)
struct DatabaseLocation {
    enum class Kind { Sqlite, Postgres };
    Kind kind = Kind::Sqlite;
    QString sqlitePath;
    QString host, user, password, databaseName;
    int port = 5432;

    /// Parses a location; throws InvalidRecord naming the problem. Any thread.
    static DatabaseLocation parse(const QString& text);
    /// The default SQLite file: QStandardPaths::AppDataLocation/softcpm.sqlite. Any thread
    /// after QCoreApplication exists.
    static DatabaseLocation defaultLocation();
    /// Printable, without the password. Any thread.
    QString displayName() const;
};

/// A connection, bound to the thread that opened it (Qt SQL's rule). The writer thread opens
/// its own with openAnother() on that thread.
class Database {
public:
    static constexpr int kSchemaVersion = 3;  ///< the schema this program writes

    /// Opens (creates on first use), verifies and migrates (a long migration step reports
    /// through reportMigrationProgress(), MigrationProgress.h). SQLite: WAL, foreign_keys=ON,
    /// synchronous=FULL, busy_timeout; the file and its -wal/-shm are mode 0600.
    /// Throws RecordsError: cannot open, not a SoftCPM database, damaged, schema newer than
    /// kSchemaVersion ("was written by a newer SoftCPM (schema N); this program knows M").
    /// The thread that calls it owns the connection.
    static std::unique_ptr<Database> open(const DatabaseLocation& location);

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
