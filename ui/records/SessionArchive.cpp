#include "ui/records/SessionArchive.h"

#include <fcntl.h>
#include <unistd.h>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlError>
#include <QSqlQuery>
#include <QSqlRecord>
#include <QUuid>
#include <cerrno>
#include <cstdio>
#include <set>

#include "ui/records/PrivateFiles.h"
#include "ui/records/RecordStore.h"
#include "ui/records/Schema.h"

namespace softcpm {

namespace {

QString nowText() { return toDbTimestamp(QDateTime::currentDateTimeUtc()); }

QByteArray encoded(const QString& path) { return QFile::encodeName(path); }

/// The keys an archive file adds to schema_info.
const QString kArchiveSessionKey = QStringLiteral("archive_session_id");
const QString kArchiveSourceKey = QStringLiteral("archive_source");
const QString kArchiveTimeKey = QStringLiteral("archived_at");
const QString kArchiveUserKey = QStringLiteral("archived_by");

/// Runs @p sql with @p binds on @p db and returns the positioned-before-first query.
QSqlQuery run(QSqlDatabase& db, const QString& sql, const QVariantList& binds,
              const QString& what) {
    QSqlQuery query = prepareSql(db, sql, what);
    query.setForwardOnly(true);
    for (const QVariant& value : binds) query.addBindValue(value);
    execPrepared(query, what);
    return query;
}

/// Copies the rows @p where selects from @p table of @p from into the same table of @p to,
/// every column by name (the two databases have the same schema). @p adjust may change a
/// row before it is inserted. Returns how many rows were copied.
qint64 copyRows(QSqlDatabase& from, QSqlDatabase& to, const QString& table, const QString& where,
                const QVariantList& binds, const std::function<void(QSqlRecord&)>& adjust = {}) {
    const QString what = QCoreApplication::translate("softcpm::Records", "copying %1").arg(table);
    QSqlQuery select =
        run(from, QStringLiteral("SELECT * FROM %1 WHERE %2").arg(table, where), binds, what);
    std::optional<QSqlQuery> insert;
    qint64 copied = 0;
    while (select.next()) {
        QSqlRecord row = select.record();
        if (adjust) adjust(row);
        if (!insert) {
            QStringList columns, marks;
            for (int i = 0; i < row.count(); ++i) {
                columns << row.fieldName(i);
                marks << QStringLiteral("?");
            }
            insert = prepareSql(
                to,
                QStringLiteral("INSERT INTO %1 (%2) VALUES (%3)")
                    .arg(table, columns.join(QLatin1Char(',')), marks.join(QLatin1Char(','))),
                what);
        }
        for (int i = 0; i < row.count(); ++i) insert->bindValue(i, row.value(i));
        execPrepared(*insert, what);
        ++copied;
    }
    if (select.lastError().isValid()) {
        throw RecordsError(QCoreApplication::translate("softcpm::Records", "Error while %1: %2")
                               .arg(what, select.lastError().text()));
    }
    return copied;
}

/// The blocks of one session as stored: (first_sequence, sample_count, payload), in order.
struct StoredBlock {
    qint64 firstSequence = 0;
    qint64 sampleCount = 0;
    QByteArray payload;
    bool operator==(const StoredBlock&) const = default;
};

std::vector<StoredBlock> storedBlocks(QSqlDatabase& db, qint64 sessionId) {
    QSqlQuery query = run(
        db,
        QStringLiteral("SELECT first_sequence, sample_count, payload FROM "
                       "sample_blocks WHERE session_id = ? ORDER BY first_sequence"),
        {sessionId}, QCoreApplication::translate("softcpm::Records", "reading the sample blocks"));
    std::vector<StoredBlock> blocks;
    while (query.next()) {
        blocks.push_back({query.value(0).toLongLong(), query.value(1).toLongLong(),
                          query.value(2).toByteArray()});
    }
    return blocks;
}

qint64 sampleTotal(const std::vector<StoredBlock>& blocks) {
    qint64 total = 0;
    for (const StoredBlock& b : blocks) total += b.sampleCount;
    return total;
}

/// The archive file's own read-only connection (no migration, no WAL files beside it).
class ArchiveConnection {
public:
    explicit ArchiveConnection(const QString& path)
        : m_name(QStringLiteral("softcpm-archive-") +
                 QUuid::createUuid().toString(QUuid::WithoutBraces)) {
        if (!QFileInfo(path).isFile()) {
            throw InvalidRecord(QCoreApplication::translate("softcpm::Records",
                                                            "%1: there is no such archive file.")
                                    .arg(path));
        }
        m_db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), m_name);
        m_db.setDatabaseName(path);
        m_db.setConnectOptions(QStringLiteral("QSQLITE_OPEN_READONLY"));
        if (!m_db.open()) {
            throw InvalidRecord(QCoreApplication::translate(
                                    "softcpm::Records", "%1: cannot be opened as an archive: %2")
                                    .arg(path, m_db.lastError().text()));
        }
    }
    ~ArchiveConnection() {
        m_db.close();
        m_db = QSqlDatabase();
        QSqlDatabase::removeDatabase(m_name);
    }
    ArchiveConnection(const ArchiveConnection&) = delete;
    ArchiveConnection& operator=(const ArchiveConnection&) = delete;
    QSqlDatabase& sql() { return m_db; }

private:
    QString m_name;
    QSqlDatabase m_db;
};

QString schemaInfo(QSqlDatabase& db, const QString& key) {
    QSqlQuery query = run(db, QStringLiteral("SELECT value FROM schema_info WHERE key = ?"), {key},
                          QCoreApplication::translate("softcpm::Records", "reading schema_info"));
    return query.next() ? query.value(0).toString() : QString();
}

/// fsync of a file or folder; false with errno set when it fails.
bool syncPath(const QString& path, bool folder) {
    const int fd =
        ::open(encoded(path).constData(), (folder ? O_RDONLY | O_DIRECTORY : O_RDWR) | O_CLOEXEC);
    if (fd < 0) return false;
    const int rc = ::fsync(fd);
    const int saved = errno;
    ::close(fd);
    errno = saved;
    return rc == 0 || folder;  // some file systems cannot sync folders; that is not a failure
}

void removeSqliteFiles(const QString& path) {
    for (const char* suffix : {"", "-wal", "-shm", "-journal"}) {
        QFile::remove(path + QLatin1String(suffix));
    }
}

/// Writes session @p sessionId of @p db into a new SQLite archive at @p path (which must not
/// exist). Throws RecordsError.
void writeArchive(Database& db, const User& actor, qint64 sessionId, const QString& path) {
    std::unique_ptr<Database> archive =
        Database::open(DatabaseLocation::parse(QStringLiteral("sqlite:") + path),
                       Database::OpenMode::CreateIfMissing);
    QSqlDatabase& from = db.sql();
    QSqlDatabase& to = archive->sql();
    {
        SqlTransaction transaction(
            to, false, QCoreApplication::translate("softcpm::Records", "writing the archive"));
        const QString what = QCoreApplication::translate("softcpm::Records", "writing the archive");
        const QVariantList session{sessionId};
        QSqlQuery row = run(from,
                            QStringLiteral("SELECT patient_id, user_id, started_at FROM "
                                           "sessions WHERE id = ?"),
                            session, what);
        if (!row.next())
            throw InvalidRecord(
                QCoreApplication::translate("softcpm::Records", "There is no session %1.")
                    .arg(sessionId));
        const QVariant patientId = row.value(0);
        const qint64 userId = row.value(1).toLongLong();
        const QString sessionDay = row.value(2).toString().left(10);
        row.finish();

        // The users the copied rows name, without their password hashes.
        std::set<qint64> users{userId};
        if (!patientId.isNull()) {
            QSqlQuery names = run(from,
                                  QStringLiteral("SELECT created_by FROM patients WHERE id = ? "
                                                 "UNION SELECT created_by FROM prescriptions "
                                                 "WHERE patient_id = ? AND valid_from <= ?"),
                                  {patientId, patientId, sessionDay}, what);
            while (names.next()) {
                if (!names.value(0).isNull()) users.insert(names.value(0).toLongLong());
            }
        }
        for (qint64 id : users) {
            copyRows(from, to, QStringLiteral("users"), QStringLiteral("id = ?"), {id},
                     [](QSqlRecord& r) {
                         r.setValue(QStringLiteral("password_hash"), QStringLiteral("archived"));
                         r.setValue(QStringLiteral("active"), 0);
                     });
        }
        if (!patientId.isNull()) {
            copyRows(from, to, QStringLiteral("patients"), QStringLiteral("id = ?"), {patientId});
            copyRows(from, to, QStringLiteral("prescriptions"),
                     QStringLiteral("patient_id = ? AND valid_from <= ?"), {patientId, sessionDay});
        }
        copyRows(from, to, QStringLiteral("sessions"), QStringLiteral("id = ?"), session);
        copyRows(from, to, QStringLiteral("events"), QStringLiteral("session_id = ?"), session);
        copyRows(from, to, QStringLiteral("sample_blocks"), QStringLiteral("session_id = ?"),
                 session);
        for (const auto& [key, value] :
             {std::pair{kArchiveSessionKey, QString::number(sessionId)},
              std::pair{kArchiveSourceKey, db.location().displayName()},
              std::pair{kArchiveTimeKey, nowText()}, std::pair{kArchiveUserKey, actor.login}}) {
            run(to, QStringLiteral("INSERT INTO schema_info (key, value) VALUES (?, ?)"),
                {key, value}, what);
        }
        transaction.commit();
    }
    // One self-contained file: no -wal/-shm beside it.
    execSql(to, QStringLiteral("PRAGMA journal_mode = DELETE"),
            QCoreApplication::translate("softcpm::Records", "closing the archive"));
    archive.reset();
}

}  // namespace

std::optional<SessionArchiveEntry> sessionArchiveEntry(Database& db, qint64 sessionId) {
    QSqlQuery query =
        run(db.sql(),
            QStringLiteral("SELECT archived_at, archive_file, sample_count, "
                           "block_count FROM session_archives WHERE session_id = ?"),
            {sessionId},
            QCoreApplication::translate("softcpm::Records", "reading the session archives"));
    if (!query.next()) return std::nullopt;
    SessionArchiveEntry entry;
    entry.sessionId = sessionId;
    entry.archivedAt = fromDbTimestamp(query.value(0).toString());
    entry.file = query.value(1).toString();
    entry.sampleCount = query.value(2).toLongLong();
    entry.blockCount = query.value(3).toLongLong();
    return entry;
}

void requireSamplesInDatabase(Database& db, qint64 sessionId) {
    if (const auto entry = sessionArchiveEntry(db, sessionId)) {
        throw SamplesArchived(QCoreApplication::translate(
                                  "softcpm::Records",
                                  "The samples of session %1 were archived on %2 to %3; restore "
                                  "them first (softcpm-cli restore, or Restore on the "
                                  "Sessions page).")
                                  .arg(sessionId)
                                  .arg(entry->archivedAt.toString(Qt::ISODate), entry->file));
    }
}

std::vector<SessionRecord> sessionsToArchive(Database& db, RecordStore& store,
                                             const QDate& before) {
    if (!before.isValid())
        throw InvalidRecord(QCoreApplication::translate(
            "softcpm::Records", "--before: not a valid date (YYYY-MM-DD)."));
    const QDateTime limit(before, QTime(0, 0), Qt::UTC);
    QSqlQuery query =
        run(db.sql(),
            QStringLiteral("SELECT id, started_at FROM sessions WHERE status <> "
                           "'running' AND sample_count > 0 AND id NOT IN (SELECT "
                           "session_id FROM session_archives) ORDER BY id"),
            {}, QCoreApplication::translate("softcpm::Records", "finding sessions to archive"));
    std::vector<qint64> ids;
    while (query.next()) {
        if (fromDbTimestamp(query.value(1).toString()) < limit)
            ids.push_back(query.value(0).toLongLong());
    }
    query.finish();
    std::vector<SessionRecord> sessions;
    for (qint64 id : ids) {
        if (auto s = store.session(id)) sessions.push_back(*s);
    }
    return sessions;
}

SessionArchiveEntry archiveSession(Database& db, RecordStore& store, const User& actor,
                                   qint64 sessionId, const QString& dir) {
    const User admin =
        store.verifiedUser(actor, Role::Administrator,
                           QCoreApplication::translate("softcpm::Records", "archiving sessions"));
    const std::optional<SessionRecord> session = store.session(sessionId);
    if (!session)
        throw InvalidRecord(
            QCoreApplication::translate("softcpm::Records", "There is no session %1.")
                .arg(sessionId));
    if (session->status == SessionStatus::Running) {
        throw InvalidRecord(
            QCoreApplication::translate("softcpm::Records",
                                        "Session %1 is still running; it cannot be archived.")
                .arg(sessionId));
    }
    if (const auto entry = sessionArchiveEntry(db, sessionId)) {
        throw InvalidRecord(
            QCoreApplication::translate("softcpm::Records", "Session %1 is already archived (%2).")
                .arg(sessionId)
                .arg(entry->file));
    }
    const std::vector<StoredBlock> blocks = storedBlocks(db.sql(), sessionId);
    if (blocks.empty())
        throw InvalidRecord(
            QCoreApplication::translate("softcpm::Records", "Session %1 has no samples to archive.")
                .arg(sessionId));

    QString error;
    if (!makePrivateDirectory(dir, &error)) throw RecordsError(error);
    const QString folder = QDir::cleanPath(QFileInfo(dir).absoluteFilePath());
    const QString file =
        QStringLiteral("%1/session-%2-%3%4")
            .arg(folder)
            .arg(sessionId)
            .arg(session->startedAt.toUTC().date().toString(QStringLiteral("yyyyMMdd")),
                 QLatin1String(kArchiveFileSuffix));
    const QString partial = QStringLiteral("%1/.session-%2.partial").arg(folder).arg(sessionId);
    removeSqliteFiles(partial);
    try {
        try {
            writeArchive(db, admin, sessionId, partial);
        } catch (const InvalidRecord&) {
            throw;
        } catch (const RecordsError& e) {
            throw RecordsError(QCoreApplication::translate(
                                   "softcpm::Records",
                                   "Writing the archive %1 failed (%2); the samples were left in "
                                   "the database.")
                                   .arg(partial, e.message()));
        }
        if (!syncPath(partial, false)) {
            throw RecordsError(
                QCoreApplication::translate("softcpm::Records", "%1: cannot be synced: %2")
                    .arg(partial, osErrorText(errno)));
        }
        if (::rename(encoded(partial).constData(), encoded(file).constData()) != 0) {
            throw RecordsError(
                QCoreApplication::translate("softcpm::Records", "%1: cannot be renamed to %2: %3")
                    .arg(partial, file, osErrorText(errno)));
        }
    } catch (...) {
        removeSqliteFiles(partial);
        throw;
    }
    syncPath(folder, true);
    makeOwnerOnly(file);

    // Read it back: every block must be there, byte for byte, before the database lets go.
    {
        ArchiveConnection archive(file);
        if (storedBlocks(archive.sql(), sessionId) != blocks) {
            throw RecordsError(QCoreApplication::translate(
                                   "softcpm::Records",
                                   "%1: the archive read back differs from the database; the "
                                   "samples were left in the database.")
                                   .arg(file));
        }
    }

    SessionArchiveEntry entry;
    entry.sessionId = sessionId;
    entry.archivedAt = QDateTime::currentDateTimeUtc();
    entry.file = file;
    entry.sampleCount = sampleTotal(blocks);
    entry.blockCount = static_cast<qint64>(blocks.size());
    const bool postgres = db.isPostgres();
    SqlTransaction transaction(
        db.sql(), postgres,
        QCoreApplication::translate("softcpm::Records", "archiving session samples"));
    const QString what =
        QCoreApplication::translate("softcpm::Records", "archiving session samples");
    // Under the write lock: nothing may have changed since the blocks were read.
    if (storedBlocks(db.sql(), sessionId).size() != blocks.size()) {
        throw RecordsError(QCoreApplication::translate(
                               "softcpm::Records",
                               "Session %1's samples changed while it was archived; nothing was "
                               "removed.")
                               .arg(sessionId));
    }
    run(db.sql(),
        QStringLiteral("INSERT INTO session_archives (session_id, archived_at, archive_file, "
                       "sample_count, block_count) VALUES (?, ?, ?, ?, ?)"),
        {sessionId, toDbTimestamp(entry.archivedAt), file, entry.sampleCount, entry.blockCount},
        what);
    run(db.sql(), QStringLiteral("DELETE FROM sample_blocks WHERE session_id = ?"), {sessionId},
        what);
    store.recordAudit(admin, QStringLiteral("session"), sessionId,
                      QStringLiteral("samples archived"), QString(),
                      QStringLiteral("%1 (%2 samples)").arg(file).arg(entry.sampleCount));
    transaction.commit();
    return entry;
}

std::vector<SessionArchiveEntry> archiveSessions(Database& db, RecordStore& store,
                                                 const User& actor, const QDate& before,
                                                 const QString& dir,
                                                 const ArchiveProgress& progress) {
    store.verifiedUser(actor, Role::Administrator,
                       QCoreApplication::translate("softcpm::Records", "archiving sessions"));
    const std::vector<SessionRecord> sessions = sessionsToArchive(db, store, before);
    std::vector<SessionArchiveEntry> done;
    const int total = static_cast<int>(sessions.size());
    for (const SessionRecord& s : sessions) {
        if (progress) progress(static_cast<int>(done.size()), total, s.id);
        done.push_back(archiveSession(db, store, actor, s.id, dir));
    }
    if (progress) progress(total, total, 0);
    return done;
}

qint64 restoreSession(Database& db, RecordStore& store, const User& actor, const QString& file) {
    const User admin =
        store.verifiedUser(actor, Role::Administrator,
                           QCoreApplication::translate("softcpm::Records", "restoring sessions"));
    ArchiveConnection archive(file);
    QSqlDatabase& from = archive.sql();
    const QString notArchive =
        QCoreApplication::translate("softcpm::Records", "%1 is not a SoftCPM session archive.")
            .arg(file);
    qint64 sessionId = 0;
    int version = 0;
    try {
        QSqlQuery tables =
            run(from,
                QStringLiteral("SELECT count(*) FROM sqlite_master WHERE type = "
                               "'table' AND name IN ('schema_info', 'sessions', "
                               "'sample_blocks')"),
                {}, QCoreApplication::translate("softcpm::Records", "reading the archive"));
        if (!tables.next() || tables.value(0).toInt() != 3) throw InvalidRecord(notArchive);
        tables.finish();
        if (schemaInfo(from, QStringLiteral("application")) != QLatin1String("softcpm")) {
            throw InvalidRecord(notArchive);
        }
        bool ok = false;
        sessionId = schemaInfo(from, kArchiveSessionKey).toLongLong(&ok);
        if (!ok || sessionId <= 0) throw InvalidRecord(notArchive);
        version = schemaInfo(from, QStringLiteral("schema_version")).toInt();
    } catch (const InvalidRecord&) {
        throw;
    } catch (const RecordsError& e) {
        throw InvalidRecord(QStringLiteral("%1 (%2)").arg(notArchive, e.message()));
    }
    if (version > Database::kSchemaVersion) {
        throw InvalidRecord(QCoreApplication::translate(
                                "softcpm::Records",
                                "%1 was written by a newer SoftCPM (schema %2); this program "
                                "knows %3.")
                                .arg(file)
                                .arg(version)
                                .arg(Database::kSchemaVersion));
    }

    const std::optional<SessionRecord> here = store.session(sessionId);
    const std::optional<SessionArchiveEntry> entry = sessionArchiveEntry(db, sessionId);
    QSqlQuery archived =
        run(from,
            QStringLiteral("SELECT started_at, station, sample_count FROM "
                           "sessions WHERE id = ?"),
            {sessionId}, QCoreApplication::translate("softcpm::Records", "reading the archive"));
    if (!archived.next()) throw InvalidRecord(notArchive);
    const QDateTime startedAt = fromDbTimestamp(archived.value(0).toString());
    const QString station = archived.value(1).toString();
    const qint64 sampleCount = archived.value(2).toLongLong();
    archived.finish();
    if (!here || here->startedAt != startedAt || here->station != station ||
        here->sampleCount != sampleCount) {
        throw InvalidRecord(QCoreApplication::translate(
                                "softcpm::Records",
                                "%1 holds session %2 of %3 (started %4 on %5), which is not a "
                                "session of this database; nothing was restored.")
                                .arg(file)
                                .arg(sessionId)
                                .arg(schemaInfo(from, kArchiveSourceKey),
                                     startedAt.toString(Qt::ISODate), station));
    }
    if (!entry) {
        throw InvalidRecord(QCoreApplication::translate(
                                "softcpm::Records",
                                "The samples of session %1 are in the database already; nothing "
                                "was restored.")
                                .arg(sessionId));
    }
    const std::vector<StoredBlock> blocks = storedBlocks(from, sessionId);
    if (static_cast<qint64>(blocks.size()) != entry->blockCount ||
        sampleTotal(blocks) != entry->sampleCount) {
        throw InvalidRecord(QCoreApplication::translate(
                                "softcpm::Records",
                                "%1 holds %2 samples in %3 blocks of session %4; the database "
                                "archived %5 in %6. Nothing was restored.")
                                .arg(file)
                                .arg(sampleTotal(blocks))
                                .arg(blocks.size())
                                .arg(sessionId)
                                .arg(entry->sampleCount)
                                .arg(entry->blockCount));
    }

    const bool postgres = db.isPostgres();
    const QString what =
        QCoreApplication::translate("softcpm::Records", "restoring session samples");
    SqlTransaction transaction(db.sql(), postgres, what);
    copyRows(from, db.sql(), QStringLiteral("sample_blocks"), QStringLiteral("session_id = ?"),
             {sessionId});
    run(db.sql(), QStringLiteral("DELETE FROM session_archives WHERE session_id = ?"), {sessionId},
        what);
    store.recordAudit(admin, QStringLiteral("session"), sessionId,
                      QStringLiteral("samples restored"), entry->file,
                      QStringLiteral("%1 (%2 samples)").arg(file).arg(entry->sampleCount));
    transaction.commit();
    return sessionId;
}

}  // namespace softcpm
