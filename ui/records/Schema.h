#pragma once
/// @file Schema.h
/// The records schema as a list of forward migrations (version N -> N+1), each applied in one
/// transaction together with the schema_version update, plus the small SQL helpers the
/// records code shares (checked execution, transactions). SQLite and PostgreSQL differ only
/// in column types and in how the audit log refuses updates and deletes.
///
/// Thread: the thread that owns the QSqlDatabase passed in.

#include <QSqlDatabase>
#include <QSqlQuery>
#include <QString>
#include <QVariant>
#include <functional>
#include <vector>

namespace softcpm {

/// One forward migration: brings a database at @c fromVersion to @c fromVersion + 1. Runs
/// inside a transaction opened by the caller; throws RecordsError on failure.
struct Migration {
    int fromVersion = 0;
    QString description;
    std::function<void(QSqlDatabase& db, bool postgres)> apply;
};

/// Every migration, in order: [0->1, 1->2, ...]. The last one ends at Database::kSchemaVersion.
const std::vector<Migration>& schemaMigrations();

/// The version recorded in schema_info, or 0 when the table does not exist. Throws
/// RecordsError when the table exists but the row is missing or malformed.
int readSchemaVersion(QSqlDatabase& db, bool postgres);

/// True when schema_info says application=softcpm.
bool isSoftcpmDatabase(QSqlDatabase& db, bool postgres);

/// Applies the migrations from @p fromVersion up to @p toVersion, one transaction each (the
/// schema_version row is updated in the same transaction). Used by Database::open and by tests
/// that build an old database. Throws RecordsError; a failed step is rolled back entirely.
void migrateSchema(QSqlDatabase& db, bool postgres, int fromVersion, int toVersion);

/// Executes a statement without parameters (DDL, pragmas); throws RecordsError naming
/// @p what with the driver's message.
QSqlQuery execSql(QSqlDatabase& db, const QString& sql, const QString& what);
/// Prepares a statement for bindValue(); throws RecordsError naming @p what.
QSqlQuery prepareSql(QSqlDatabase& db, const QString& sql, const QString& what);
/// Executes a prepared statement; throws RecordsError naming @p what.
void execPrepared(QSqlQuery& query, const QString& what);
/// Executes a prepared INSERT and returns the new row's id (SQLite: last insert rowid;
/// PostgreSQL: the statement must end with "RETURNING id", see returningId()).
qint64 execInsert(QSqlQuery& query, bool postgres, const QString& what);
/// " RETURNING id" on PostgreSQL, empty on SQLite: append it to an INSERT for execInsert().
QString returningId(bool postgres);
/// A typed SQL NULL for bindValue().
QVariant sqlNull(QMetaType::Type type = QMetaType::LongLong);

/// A write transaction: BEGIN IMMEDIATE on SQLite (takes the write lock up front so two
/// connections never deadlock upgrading read locks), BEGIN on PostgreSQL. Rolled back by the
/// destructor unless commit() succeeded.
class SqlTransaction {
public:
    /// Throws RecordsError when the transaction cannot start (e.g. locked beyond busy_timeout).
    SqlTransaction(QSqlDatabase& db, bool postgres, const QString& what);
    ~SqlTransaction();
    SqlTransaction(const SqlTransaction&) = delete;
    SqlTransaction& operator=(const SqlTransaction&) = delete;
    /// Throws RecordsError when the commit fails (the transaction is then rolled back).
    void commit();

private:
    QSqlDatabase& m_db;
    QString m_what;
    bool m_open = false;
};

}  // namespace softcpm
