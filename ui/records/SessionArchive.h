#pragma once
/// @file SessionArchive.h
/// Archiving: an administrator moves the samples of old sessions out of the records database
/// into archive files, one per session, and can put them back.
///
/// An archive file is an SQLite database of the records schema that holds one session with
/// everything needed to read it without the clinic's database: the session row (settings,
/// gains, calibration, metrics), its events and sample blocks (byte for byte, still
/// compressed), its patient and the patient's prescriptions up to the session's day, and the
/// users those rows name (with no password hash). Archiving writes the file beside its final
/// name, syncs it, renames it into place, reads it back and compares every block with the
/// database, and only then removes the session's samples from the database in one transaction
/// that also records where they went (table session_archives) and writes the audit log. The
/// session row, its metrics and its events stay. A failure at any step (full disk, a refused
/// write, a failed read-back) leaves the database as it was; the archive file, if complete,
/// stays too.
///
/// Restore reads an archive file, checks that it holds the archived session of this database
/// (id, start, station and sample count must match, so an archive of another clinic's database
/// is refused), and inserts its blocks back in one audited transaction. The file is kept.
///
/// Thread: the thread that owns the Database.

#include <QDate>
#include <QDateTime>
#include <QString>
#include <functional>
#include <optional>
#include <vector>

#include "ui/records/Database.h"
#include "ui/records/RecordTypes.h"

namespace softcpm {

class RecordStore;

/// The samples asked for are in an archive file, not in the database. The message names the
/// session, the file and how to restore it.
class SamplesArchived : public InvalidRecord {
public:
    using InvalidRecord::InvalidRecord;
};

/// Where an archived session's samples went.
struct SessionArchiveEntry {
    qint64 sessionId = 0;
    QDateTime archivedAt;  ///< UTC
    QString file;          ///< absolute path of the archive file when it was written
    qint64 sampleCount = 0;
    qint64 blockCount = 0;
};

/// Progress of a run over several sessions: @p done of @p total, the session being worked on.
using ArchiveProgress = std::function<void(int done, int total, qint64 sessionId)>;

/// The suffix of archive files.
inline constexpr const char* kArchiveFileSuffix = ".softcpm-archive";

/// The archive entry of session @p sessionId, or nullopt when its samples are in the database.
/// Throws RecordsError when the database cannot be read. Owner thread.
std::optional<SessionArchiveEntry> sessionArchiveEntry(Database& db, qint64 sessionId);

/// Throws SamplesArchived when session @p sessionId's samples are archived. Owner thread.
void requireSamplesInDatabase(Database& db, qint64 sessionId);

/// Sessions that archiveSessions(@p before) would move: ended (not running), started before
/// the start of @p before (UTC), with samples in the database, oldest first. Owner thread.
std::vector<SessionRecord> sessionsToArchive(Database& db, RecordStore& store, const QDate& before);

/// Moves the samples of session @p sessionId into DIR/session-ID-YYYYMMDD.softcpm-archive
/// (DIR is created 0700 if missing, the file is 0600). Administrator only (PermissionDenied).
/// Throws InvalidRecord (no such session, still running, already archived, no samples) or
/// RecordsError (the file could not be written or read back: the OS error is named); in every
/// failure the database is unchanged. Owner thread.
SessionArchiveEntry archiveSession(Database& db, RecordStore& store, const User& actor,
                                   qint64 sessionId, const QString& dir);

/// archiveSession() for every session of sessionsToArchive(@p before), in order; stops at the
/// first failure (the sessions before it stay archived) and rethrows it. Owner thread.
std::vector<SessionArchiveEntry> archiveSessions(Database& db, RecordStore& store,
                                                 const User& actor, const QDate& before,
                                                 const QString& dir,
                                                 const ArchiveProgress& progress = {});

/// Puts the samples of the archive file @p file back into the database and returns the
/// session's id. Administrator only. Refused (InvalidRecord, nothing changed) when the file is
/// not a SoftCPM archive, was written by a newer SoftCPM, holds a session this database does
/// not have or has not archived, or differs from the archived session (another database's
/// archive). Owner thread.
qint64 restoreSession(Database& db, RecordStore& store, const User& actor, const QString& file);

}  // namespace softcpm
