#include "ui/records/Schema.h"

#include <QCoreApplication>
#include <QSqlError>
#include <QStringList>
#include <mutex>

#include "ui/records/Database.h"
#include "ui/records/MigrationProgress.h"
#include "ui/records/RecordTypes.h"
#include "ui/records/SampleStorage.h"

namespace softcpm {

namespace {

/// The dialect tokens of the DDL below: {ID} the surrogate key, {REAL} a double,
/// {BLOB} bytes, {WITHOUT_ROWID} SQLite's clustered primary key table.
QString dialect(QString sql, bool postgres) {
    sql.replace(QLatin1String("{ID}"), postgres ? QLatin1String("BIGSERIAL PRIMARY KEY")
                                                : QLatin1String("INTEGER PRIMARY KEY"));
    sql.replace(QLatin1String("{REAL}"),
                postgres ? QLatin1String("DOUBLE PRECISION") : QLatin1String("REAL"));
    sql.replace(QLatin1String("{BLOB}"), postgres ? QLatin1String("BYTEA") : QLatin1String("BLOB"));
    sql.replace(QLatin1String("{WITHOUT_ROWID}"),
                postgres ? QLatin1String("") : QLatin1String(" WITHOUT ROWID"));
    return sql;
}

void runAll(QSqlDatabase& db, bool postgres, const QStringList& statements, const QString& what) {
    for (const QString& statement : statements) execSql(db, dialect(statement, postgres), what);
}

/// Version 1: everything except the CPM presets and sessions.last_sample_time_s.
void migrationCreateSchema(QSqlDatabase& db, bool postgres) {
    const QString what =
        QCoreApplication::translate("softcpm::Records", "creating the records schema");
    runAll(db, postgres,
           {
               "CREATE TABLE schema_info (key TEXT PRIMARY KEY, value TEXT NOT NULL)",
               "INSERT INTO schema_info (key, value) VALUES ('application', 'softcpm')",
               "INSERT INTO schema_info (key, value) VALUES ('schema_version', '0')",
               "CREATE TABLE users (id {ID}, login TEXT UNIQUE NOT NULL, full_name TEXT NOT NULL,"
               " role TEXT NOT NULL CHECK (role IN ('therapist','engineer','administrator')),"
               " password_hash TEXT NOT NULL, active INTEGER NOT NULL DEFAULT 1,"
               " created_at TEXT NOT NULL)",
               "CREATE TABLE patients (id {ID}, record_number TEXT UNIQUE NOT NULL,"
               " name TEXT NOT NULL, date_of_birth TEXT NOT NULL, joint TEXT NOT NULL,"
               " side TEXT NOT NULL CHECK (side IN ('left','right')),"
               " notes TEXT NOT NULL DEFAULT '', created_by BIGINT REFERENCES users(id),"
               " created_at TEXT NOT NULL)",
               "CREATE TABLE prescriptions (id {ID},"
               " patient_id BIGINT NOT NULL REFERENCES patients(id), lower_deg {REAL} NOT NULL,"
               " upper_deg {REAL} NOT NULL, max_speed_deg_per_s {REAL} NOT NULL,"
               " session_minutes {REAL} NOT NULL, valid_from TEXT NOT NULL,"
               " notes TEXT NOT NULL DEFAULT '', created_by BIGINT REFERENCES users(id),"
               " created_at TEXT NOT NULL)",
               "CREATE TABLE gain_sets (id {ID}, name TEXT NOT NULL, controller_kind TEXT NOT NULL,"
               " parameters_json TEXT NOT NULL, created_by BIGINT REFERENCES users(id),"
               " created_at TEXT NOT NULL, UNIQUE (controller_kind, name))",
               "CREATE TABLE sessions (id {ID}, patient_id BIGINT NULL REFERENCES patients(id),"
               " user_id BIGINT NOT NULL REFERENCES users(id), device TEXT NOT NULL,"
               " simulation INTEGER NOT NULL, station TEXT NOT NULL,"
               " cpm_settings_json TEXT NOT NULL, controller_kind TEXT NOT NULL,"
               " gains_json TEXT NOT NULL, gain_set_name TEXT NOT NULL DEFAULT '',"
               " calibration_json TEXT NOT NULL DEFAULT '{}', program_version TEXT NOT NULL,"
               " started_at TEXT NOT NULL, ended_at TEXT NULL, status TEXT NOT NULL CHECK"
               " (status IN ('running','completed','stopped','aborted','interrupted')),"
               " metrics_json TEXT NOT NULL DEFAULT '{}',"
               " sample_count BIGINT NOT NULL DEFAULT 0)",
               "CREATE TABLE samples (session_id BIGINT NOT NULL REFERENCES sessions(id),"
               " sequence BIGINT NOT NULL, time_s {REAL} NOT NULL, state SMALLINT NOT NULL,"
               " reference_deg {REAL}, angle_deg {REAL}, error_deg {REAL},"
               " pressure_a_bar {REAL}, pressure_b_bar {REAL}, command_a_bar {REAL},"
               " command_b_bar {REAL}, control_bar {REAL}, s_deg_per_s {REAL},"
               " f_hat_deg_per_s2 {REAL}, load_nm {REAL}, flags INTEGER NOT NULL,"
               " PRIMARY KEY (session_id, sequence)){WITHOUT_ROWID}",
               "CREATE TABLE events (id {ID}, session_id BIGINT NOT NULL REFERENCES sessions(id),"
               " time_s {REAL} NOT NULL, kind TEXT NOT NULL, cause TEXT NOT NULL DEFAULT '',"
               " from_state TEXT NOT NULL DEFAULT '', to_state TEXT NOT NULL DEFAULT '',"
               " value {REAL} NULL, limit_value {REAL} NULL, channel INTEGER NOT NULL DEFAULT 0,"
               " detail TEXT NOT NULL DEFAULT '')",
               "CREATE TABLE audit_log (id {ID}, at TEXT NOT NULL,"
               " user_id BIGINT NULL REFERENCES users(id), login TEXT NOT NULL,"
               " entity TEXT NOT NULL, entity_id BIGINT NOT NULL, field TEXT NOT NULL,"
               " old_value TEXT NOT NULL DEFAULT '', new_value TEXT NOT NULL DEFAULT '')",
               "CREATE INDEX events_session ON events (session_id)",
               "CREATE INDEX sessions_patient ON sessions (patient_id)",
               "CREATE INDEX prescriptions_patient ON prescriptions (patient_id)",
               "CREATE INDEX audit_log_at ON audit_log (at)",
           },
           what);
    if (postgres) {
        runAll(db, postgres,
               {
                   "CREATE OR REPLACE FUNCTION softcpm_audit_log_append_only() RETURNS trigger"
                   " LANGUAGE plpgsql AS $$ BEGIN"
                   " RAISE EXCEPTION 'audit_log is append-only'; END $$",
                   "CREATE TRIGGER audit_log_no_update_delete BEFORE UPDATE OR DELETE ON audit_log"
                   " FOR EACH ROW EXECUTE FUNCTION softcpm_audit_log_append_only()",
                   "CREATE TRIGGER audit_log_no_truncate BEFORE TRUNCATE ON audit_log"
                   " FOR EACH STATEMENT EXECUTE FUNCTION softcpm_audit_log_append_only()",
               },
               what);
    } else {
        runAll(db, postgres,
               {
                   "CREATE TRIGGER audit_log_no_update BEFORE UPDATE ON audit_log"
                   " BEGIN SELECT RAISE(ABORT, 'audit_log is append-only'); END",
                   "CREATE TRIGGER audit_log_no_delete BEFORE DELETE ON audit_log"
                   " BEGIN SELECT RAISE(ABORT, 'audit_log is append-only'); END",
               },
               what);
    }
}

/// Version 2: named CPM presets per patient, and the time of a session's last committed
/// sample (so an interrupted session gets a meaningful end).
void migrationPresetsAndLastSample(QSqlDatabase& db, bool postgres) {
    runAll(db, postgres,
           {
               "CREATE TABLE cpm_presets (id {ID},"
               " patient_id BIGINT NOT NULL REFERENCES patients(id), name TEXT NOT NULL,"
               " settings_json TEXT NOT NULL, UNIQUE (patient_id, name))",
               "ALTER TABLE sessions ADD COLUMN last_sample_time_s {REAL} NOT NULL DEFAULT 0",
           },
           QCoreApplication::translate("softcpm::Records",
                                       "adding CPM presets to the records schema"));
}

/// Version 3: the samples as compressed column chunks, one row per block of about 100 ms
/// (SampleStorage.h); every row of the old table is converted, checked and the table dropped,
/// in this one transaction.
void migrationSampleBlocks(QSqlDatabase& db, bool postgres) {
    runAll(db, postgres,
           {
               "CREATE TABLE sample_blocks (session_id BIGINT NOT NULL REFERENCES sessions(id),"
               " first_sequence BIGINT NOT NULL, sample_count INTEGER NOT NULL,"
               " first_time_s {REAL} NOT NULL, last_time_s {REAL} NOT NULL,"
               " encoding SMALLINT NOT NULL, payload {BLOB} NOT NULL,"
               " PRIMARY KEY (session_id, first_sequence))",
           },
           QCoreApplication::translate("softcpm::Records", "adding the sample blocks table"));
    convertSampleRowsToBlocks(db, postgres);
}

/// Version 4: where archived sessions' samples went (SessionArchive.h); the session row, its
/// metrics and events stay in their tables.
void migrationSessionArchives(QSqlDatabase& db, bool postgres) {
    runAll(db, postgres,
           {
               "CREATE TABLE session_archives (session_id BIGINT PRIMARY KEY"
               " REFERENCES sessions(id), archived_at TEXT NOT NULL, archive_file TEXT NOT NULL,"
               " sample_count BIGINT NOT NULL, block_count BIGINT NOT NULL)",
           },
           QCoreApplication::translate("softcpm::Records", "adding the session archives table"));
}

/// Version 5: failed sign-ins in a row per login name (RecordStore::authenticate), shared by
/// every process and station on the database, so that no one can skip the wait.
void migrationLoginFailures(QSqlDatabase& db, bool postgres) {
    runAll(db, postgres,
           {
               "CREATE TABLE login_failures (login TEXT PRIMARY KEY,"
               " failures INTEGER NOT NULL, last_failure_at TEXT NOT NULL,"
               " station TEXT NOT NULL, next_attempt_ms BIGINT NOT NULL DEFAULT 0)",
           },
           QCoreApplication::translate("softcpm::Records", "adding the failed sign-ins table"));
}

/// Version 6: therapy plans (one per prescription, TherapyPlan.h) and the plan step each
/// session was (sessions.plan_json: the proposal and what was accepted; '{}' without a plan).
void migrationTherapyPlans(QSqlDatabase& db, bool postgres) {
    runAll(db, postgres,
           {
               "CREATE TABLE therapy_plans (id {ID},"
               " prescription_id BIGINT UNIQUE NOT NULL REFERENCES prescriptions(id),"
               " start_lower_deg {REAL} NOT NULL, start_upper_deg {REAL} NOT NULL,"
               " start_speed_deg_per_s {REAL} NOT NULL, goal_lower_deg {REAL} NOT NULL,"
               " goal_upper_deg {REAL} NOT NULL, goal_speed_deg_per_s {REAL} NOT NULL,"
               " range_step_deg {REAL} NOT NULL, speed_step_deg_per_s {REAL} NOT NULL,"
               " hold_on_reverse_on_load INTEGER NOT NULL, hold_on_patient_stop INTEGER NOT NULL,"
               " hold_on_incomplete INTEGER NOT NULL, created_by BIGINT REFERENCES users(id),"
               " created_at TEXT NOT NULL)",
               "ALTER TABLE sessions ADD COLUMN plan_json TEXT NOT NULL DEFAULT '{}'",
           },
           QCoreApplication::translate("softcpm::Records", "adding therapy plans"));
}

/// Version 7: the margins a tuned gain set was computed for (docs/commissioning.md): the
/// phase and gain margin and crossover the loop model predicted, the targets and the loop
/// plant (identified model) they were computed on. One row per gain set that came from the
/// tuning; a set saved by hand has none.
void migrationGainSetMargins(QSqlDatabase& db, bool postgres) {
    runAll(db, postgres,
           {
               "CREATE TABLE gain_set_margins (gain_set_id BIGINT PRIMARY KEY"
               " REFERENCES gain_sets(id), phase_margin_deg {REAL} NOT NULL,"
               " gain_margin_db {REAL} NOT NULL, crossover_hz {REAL} NOT NULL,"
               " target_phase_margin_deg {REAL} NOT NULL, target_gain_margin_db {REAL} NOT NULL,"
               " plant_json TEXT NOT NULL DEFAULT '{}', tuned_at TEXT NOT NULL)",
           },
           QCoreApplication::translate("softcpm::Records", "adding the gain set margins table"));
}

bool tableExists(QSqlDatabase& db, bool postgres, const QString& table) {
    QSqlQuery query = prepareSql(
        db,
        postgres ? QStringLiteral("SELECT 1 FROM information_schema.tables"
                                  " WHERE table_schema = current_schema() AND table_name = ?")
                 : QStringLiteral("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?"),
        QCoreApplication::translate("softcpm::Records", "reading the database's tables"));
    query.addBindValue(table);
    execPrepared(query,
                 QCoreApplication::translate("softcpm::Records", "reading the database's tables"));
    const bool found = query.next();
    query.finish();
    return found;
}

QString schemaInfoValue(QSqlDatabase& db, const QString& key) {
    QSqlQuery query =
        prepareSql(db, QStringLiteral("SELECT value FROM schema_info WHERE key = ?"),
                   QCoreApplication::translate("softcpm::Records", "reading schema_info"));
    query.addBindValue(key);
    execPrepared(query, QCoreApplication::translate("softcpm::Records", "reading schema_info"));
    QString value;
    if (query.next()) value = query.value(0).toString();
    query.finish();
    return value;
}

}  // namespace

const std::vector<Migration>& schemaMigrations() {
    static const std::vector<Migration> migrations{
        {0, QStringLiteral("create the schema"), migrationCreateSchema},
        {1, QStringLiteral("CPM presets, sessions.last_sample_time_s"),
         migrationPresetsAndLastSample},
        {2, QStringLiteral("samples as compressed blocks"), migrationSampleBlocks},
        {3, QStringLiteral("session archives"), migrationSessionArchives},
        {4, QStringLiteral("failed sign-ins per login"), migrationLoginFailures},
        {5, QStringLiteral("therapy plans, sessions.plan_json"), migrationTherapyPlans},
        {6, QStringLiteral("predicted margins of tuned gain sets"), migrationGainSetMargins},
    };
    return migrations;
}

namespace {
std::mutex g_progressMutex;
MigrationProgressHandler g_progressHandler;
}  // namespace

MigrationProgressHandler setMigrationProgressHandler(MigrationProgressHandler handler) {
    std::lock_guard lock(g_progressMutex);
    std::swap(g_progressHandler, handler);
    return handler;
}

void reportMigrationProgress(const MigrationProgress& progress) {
    MigrationProgressHandler handler;
    {
        std::lock_guard lock(g_progressMutex);
        handler = g_progressHandler;
    }
    if (handler) handler(progress);
}

int readSchemaVersion(QSqlDatabase& db, bool postgres) {
    if (!tableExists(db, postgres, QStringLiteral("schema_info"))) return 0;
    const QString text = schemaInfoValue(db, QStringLiteral("schema_version"));
    bool ok = false;
    const int version = text.toInt(&ok);
    if (!ok || version < 0) {
        throw RecordsError(
            QCoreApplication::translate(
                "softcpm::Records", "The records database has no valid schema version (\"%1\").")
                .arg(text));
    }
    return version;
}

bool isSoftcpmDatabase(QSqlDatabase& db, bool postgres) {
    if (!tableExists(db, postgres, QStringLiteral("schema_info"))) return false;
    return schemaInfoValue(db, QStringLiteral("application")) == QLatin1String("softcpm");
}

void migrateSchema(QSqlDatabase& db, bool postgres, int fromVersion, int toVersion) {
    const auto& migrations = schemaMigrations();
    int expected = fromVersion;
    for (;;) {
        SqlTransaction transaction(
            db, postgres,
            QCoreApplication::translate("softcpm::Records", "migrating the records schema"));
        // Another station or process may be migrating the same database at this moment: take
        // the lock first, then read the version it left (SQLite: BEGIN IMMEDIATE is the lock).
        if (postgres) {
            execSql(db, QStringLiteral("SELECT pg_advisory_xact_lock(5420321)"),
                    QCoreApplication::translate("softcpm::Records", "locking the records schema"));
        }
        const int version = readSchemaVersion(db, postgres);
        if (version >= toVersion) {
            transaction.commit();
            return;
        }
        if (version < expected) {
            throw RecordsError(QCoreApplication::translate(
                                   "softcpm::Records",
                                   "The records schema went back from version %1 to %2 while it "
                                   "was being migrated.")
                                   .arg(expected)
                                   .arg(version));
        }
        if (version >= static_cast<int>(migrations.size())) {
            throw RecordsError(
                QCoreApplication::translate("softcpm::Records", "No migration from schema %1.")
                    .arg(version));
        }
        migrations[static_cast<std::size_t>(version)].apply(db, postgres);
        QSqlQuery update = prepareSql(
            db, QStringLiteral("UPDATE schema_info SET value = ? WHERE key = 'schema_version'"),
            QCoreApplication::translate("softcpm::Records", "recording the schema version"));
        update.addBindValue(QString::number(version + 1));
        execPrepared(update, QCoreApplication::translate("softcpm::Records",
                                                         "recording the schema version"));
        update.finish();
        transaction.commit();
        expected = version + 1;
    }
}

QSqlQuery execSql(QSqlDatabase& db, const QString& sql, const QString& what) {
    QSqlQuery query(db);
    if (!query.exec(sql)) {
        throw RecordsError(QCoreApplication::translate("softcpm::Records", "Error while %1: %2")
                               .arg(what, query.lastError().text()));
    }
    return query;
}

QSqlQuery prepareSql(QSqlDatabase& db, const QString& sql, const QString& what) {
    QSqlQuery query(db);
    if (!query.prepare(sql)) {
        throw RecordsError(QCoreApplication::translate("softcpm::Records", "Error while %1: %2")
                               .arg(what, query.lastError().text()));
    }
    return query;
}

void execPrepared(QSqlQuery& query, const QString& what) {
    if (!query.exec()) {
        throw RecordsError(QCoreApplication::translate("softcpm::Records", "Error while %1: %2")
                               .arg(what, query.lastError().text()));
    }
}

qint64 execInsert(QSqlQuery& query, bool postgres, const QString& what) {
    execPrepared(query, what);
    qint64 id = 0;
    if (postgres) {
        if (query.next()) id = query.value(0).toLongLong();
    } else {
        id = query.lastInsertId().toLongLong();
    }
    query.finish();
    if (id <= 0)
        throw RecordsError(
            QCoreApplication::translate("softcpm::Records", "Error while %1: no id was returned.")
                .arg(what));
    return id;
}

QString returningId(bool postgres) {
    return postgres ? QStringLiteral(" RETURNING id") : QString();
}

QVariant sqlNull(QMetaType::Type type) { return QVariant(QMetaType(type)); }

SqlTransaction::SqlTransaction(QSqlDatabase& db, bool postgres, const QString& what)
    : m_db(db), m_what(what) {
    execSql(m_db, postgres ? QStringLiteral("BEGIN") : QStringLiteral("BEGIN IMMEDIATE"), what);
    m_open = true;
}

SqlTransaction::~SqlTransaction() {
    if (m_open) {
        QSqlQuery rollback(m_db);
        rollback.exec(QStringLiteral("ROLLBACK"));
    }
}

void SqlTransaction::commit() {
    QSqlQuery query(m_db);
    if (!query.exec(QStringLiteral("COMMIT"))) {
        const QString error = query.lastError().text();
        query.exec(QStringLiteral("ROLLBACK"));
        m_open = false;
        throw RecordsError(QCoreApplication::translate("softcpm::Records", "Error while %1: %2")
                               .arg(m_what, error));
    }
    m_open = false;
}

}  // namespace softcpm
