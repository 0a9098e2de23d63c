// Archiving (issue 11, item 3): old sessions' samples move to one archive file each and back;
// the session row, metrics and events stay; a failed write, a foreign archive or a user who is
// not an administrator changes nothing.

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <cmath>
#include <csignal>
#include <memory>
#include <optional>
#include <vector>

#include "RecordsTestSupport.h"
#include "ui/records/Database.h"
#include "ui/records/RecordStore.h"
#include "ui/records/SampleStorage.h"
#include "ui/records/Schema.h"
#include "ui/records/SessionArchive.h"

namespace softcpm {
namespace {

/// A user inserted directly (the password hash is not what is tested here).
User insertUser(Database& db, const QString& login, Role role) {
    QSqlQuery q(db.sql());
    q.prepare(
        QStringLiteral("INSERT INTO users (login, full_name, role, password_hash, active, "
                       "created_at) VALUES (?, ?, ?, 'pbkdf2-sha256$1$AA==$AA==', 1, ?)"));
    q.addBindValue(login);
    q.addBindValue(login);
    q.addBindValue(roleName(role));
    q.addBindValue(toDbTimestamp(QDateTime::currentDateTimeUtc()));
    EXPECT_TRUE(q.exec()) << q.lastError().text().toStdString();
    q.finish();
    QSqlQuery id(db.sql());
    id.prepare(QStringLiteral("SELECT id FROM users WHERE login = ?"));
    id.addBindValue(login);
    EXPECT_TRUE(id.exec() && id.next());
    User u;
    u.id = id.value(0).toLongLong();
    u.login = login;
    u.fullName = login;
    u.role = role;
    u.active = true;
    return u;
}

QVariant scalar(Database& db, const QString& sql, const QVariantList& binds = {}) {
    QSqlQuery q(db.sql());
    EXPECT_TRUE(q.prepare(sql)) << q.lastError().text().toStdString();
    for (const QVariant& b : binds) q.addBindValue(b);
    EXPECT_TRUE(q.exec() && q.next())
        << sql.toStdString() << ": " << q.lastError().text().toStdString();
    return q.value(0);
}

/// Every stored block of a session, as bytes, in order.
std::vector<QByteArray> blockBytes(Database& db, qint64 sessionId) {
    QSqlQuery q(db.sql());
    q.prepare(
        QStringLiteral("SELECT payload FROM sample_blocks WHERE session_id = ? ORDER BY "
                       "first_sequence"));
    q.addBindValue(sessionId);
    EXPECT_TRUE(q.exec());
    std::vector<QByteArray> blocks;
    while (q.next()) blocks.push_back(q.value(0).toByteArray());
    return blocks;
}

class ArchiveTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        m_db = Database::open(DatabaseLocation::parse(m_dir.filePath(QStringLiteral("r.sqlite"))));
        m_admin = insertUser(*m_db, QStringLiteral("admin"), Role::Administrator);
        m_therapist = insertUser(*m_db, QStringLiteral("anna"), Role::Therapist);
        m_store = std::make_unique<RecordStore>(*m_db);
        Patient p;
        p.recordNumber = QStringLiteral("R-1");
        p.name = QStringLiteral("Test Patient");
        p.dateOfBirth = QDate(1960, 1, 2);
        p.joint = QStringLiteral("knee");
        p.side = QStringLiteral("left");
        m_patientId = m_store->addPatient(m_therapist, p);
        Prescription rx;
        rx.patientId = m_patientId;
        rx.lowerDeg = -20;
        rx.upperDeg = 30;
        rx.maxSpeedDegPerS = 10;
        rx.sessionMinutes = 20;
        rx.validFrom = QDate(2020, 1, 1);
        m_store->addPrescription(m_therapist, rx);
    }

    /// A completed session of @p samples samples that started on @p day, with one event.
    qint64 addSession(const QDate& day, int samples) {
        SessionRecord r;
        r.patientId = m_patientId;
        r.device = QStringLiteral("SIMULATION");
        r.simulation = true;
        r.station = Database::stationName();
        r.controllerKind = QStringLiteral("ASTFC");
        r.programVersion = QStringLiteral("test");
        const qint64 id = m_store->beginSession(m_therapist, r);
        std::vector<EngineSample> s(static_cast<std::size_t>(samples));
        for (int i = 0; i < samples; ++i) {
            s[i].sequence = static_cast<std::uint64_t>(i);
            s[i].loop.timeS = i * 0.001;
            s[i].loop.referenceDeg = 20.0 * std::sin(i * 0.001);
            s[i].loop.angleDeg = s[i].loop.referenceDeg + 0.01 * std::cos(i * 0.37);
            s[i].loop.pressureABar = 2.0 + 0.1 * std::sin(i * 0.01);
        }
        {
            SqlTransaction t(m_db->sql(), false, QStringLiteral("test samples"));
            SampleBlockWriter writer(m_db->sql());
            QSqlError error;
            EXPECT_TRUE(writer.insert(id, s, &error)) << error.text().toStdString();
            QSqlQuery u(m_db->sql());
            u.prepare(QStringLiteral(
                "UPDATE sessions SET sample_count = ?, started_at = ? WHERE id = ?"));
            u.addBindValue(samples);
            u.addBindValue(toDbTimestamp(QDateTime(day, QTime(9, 30), Qt::UTC)));
            u.addBindValue(id);
            EXPECT_TRUE(u.exec()) << u.lastError().text().toStdString();
            t.commit();
        }
        m_store->addSessionNote(id, 1.5, QStringLiteral("note"), QStringLiteral("a note"));
        QJsonObject metrics;
        metrics.insert(QStringLiteral("rms_error_deg"), 0.123);
        m_store->finishSession(id, SessionStatus::Completed, metrics);
        // finishSession sets the end to now; what matters here is the start.
        return id;
    }

    int eventCount(qint64 id) {
        return scalar(*m_db, QStringLiteral("SELECT count(*) FROM events WHERE session_id = ?"),
                      {id})
            .toInt();
    }

    QTemporaryDir m_dir;
    std::unique_ptr<Database> m_db;
    std::unique_ptr<RecordStore> m_store;
    User m_admin, m_therapist;
    qint64 m_patientId = 0;
};

TEST_F(ArchiveTest, OldSessionsMoveToPrivateFilesAndComeBackByteForByte) {
    const qint64 old1 = addSession(QDate(2024, 3, 1), 2500);
    const qint64 old2 = addSession(QDate(2024, 5, 7), 700);
    const qint64 recent = addSession(QDate::currentDate(), 300);
    const auto before1 = blockBytes(*m_db, old1), before2 = blockBytes(*m_db, old2);
    ASSERT_FALSE(before1.empty());

    const auto planned = sessionsToArchive(*m_db, *m_store, QDate(2025, 1, 1));
    ASSERT_EQ(planned.size(), 2u);
    const QString archiveDir = m_dir.filePath(QStringLiteral("archive/2024"));
    std::vector<int> progress;
    const auto done = archiveSessions(*m_db, *m_store, m_admin, QDate(2025, 1, 1), archiveDir,
                                      [&](int n, int, qint64) { progress.push_back(n); });
    ASSERT_EQ(done.size(), 2u);
    EXPECT_EQ(progress, (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(done[0].sessionId, old1);
    EXPECT_EQ(done[0].sampleCount, 2500);
    EXPECT_TRUE(
        done[0].file.endsWith(QStringLiteral("session-%1-20240301.softcpm-archive").arg(old1)))
        << done[0].file.toStdString();

    // Owner-only file and folder; no partial or WAL files left beside them.
    struct stat st {};
    ASSERT_EQ(::stat(QFile::encodeName(done[0].file).constData(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0600u);
    ASSERT_EQ(::stat(QFile::encodeName(archiveDir).constData(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0700u);
    EXPECT_EQ(QDir(archiveDir).entryList(QDir::Files | QDir::Hidden).size(), 2)
        << QDir(archiveDir).entryList(QDir::Files | QDir::Hidden).join(' ').toStdString();

    // The database keeps the session rows, metrics and events, not the samples.
    EXPECT_TRUE(blockBytes(*m_db, old1).empty());
    EXPECT_TRUE(blockBytes(*m_db, old2).empty());
    EXPECT_FALSE(blockBytes(*m_db, recent).empty());
    const auto row = m_store->session(old1);
    ASSERT_TRUE(row);
    EXPECT_EQ(row->sampleCount, 2500);
    EXPECT_DOUBLE_EQ(row->metrics.value(QStringLiteral("rms_error_deg")).toDouble(), 0.123);
    EXPECT_EQ(eventCount(old1), 1);
    ASSERT_TRUE(sessionArchiveEntry(*m_db, old1));
    EXPECT_EQ(sessionArchiveEntry(*m_db, old1)->file, done[0].file);
    EXPECT_FALSE(sessionArchiveEntry(*m_db, recent));
    // Readers are told where the samples went instead of seeing an empty session.
    try {
        forEachStoredSample(
            *m_db, old1, {}, [](const RecordedSample&) {}, nullptr);
        ADD_FAILURE() << "an archived session's samples were read";
    } catch (const SamplesArchived& e) {
        EXPECT_TRUE(e.message().contains(done[0].file)) << e.message().toStdString();
    }
    EXPECT_EQ(scalar(*m_db, QStringLiteral("SELECT count(*) FROM audit_log WHERE field = "
                                           "'samples archived'"))
                  .toInt(),
              2);
    EXPECT_TRUE(sessionsToArchive(*m_db, *m_store, QDate(2025, 1, 1)).empty())
        << "archived sessions are not archived again";

    // The archive is a records database on its own: the session, its events, its patient and
    // prescription, the users those name without a password hash.
    {
        auto archive =
            Database::open(DatabaseLocation::parse(done[0].file), Database::OpenMode::OpenExisting);
        RecordStore archived(*archive);
        const auto s = archived.session(old1);
        ASSERT_TRUE(s);
        EXPECT_EQ(s->sampleCount, 2500);
        EXPECT_EQ(blockBytes(*archive, old1), before1);
        EXPECT_EQ(scalar(*archive, QStringLiteral("SELECT count(*) FROM events")).toInt(), 1);
        EXPECT_EQ(scalar(*archive, QStringLiteral("SELECT name FROM patients")).toString(),
                  QStringLiteral("Test Patient"));
        EXPECT_EQ(scalar(*archive, QStringLiteral("SELECT count(*) FROM prescriptions")).toInt(),
                  1);
        EXPECT_EQ(scalar(*archive, QStringLiteral("SELECT count(*) FROM users WHERE "
                                                  "password_hash LIKE 'pbkdf2%'"))
                      .toInt(),
                  0);
        EXPECT_EQ(scalar(*archive, QStringLiteral("SELECT count(*) FROM sessions")).toInt(), 1);
    }

    EXPECT_EQ(restoreSession(*m_db, *m_store, m_admin, done[1].file), old2);
    EXPECT_EQ(restoreSession(*m_db, *m_store, m_admin, done[0].file), old1);
    EXPECT_EQ(blockBytes(*m_db, old1), before1);
    EXPECT_EQ(blockBytes(*m_db, old2), before2);
    EXPECT_FALSE(sessionArchiveEntry(*m_db, old1));
    std::uint64_t read = 0;
    forEachStoredSample(
        *m_db, old1, {}, [&](const RecordedSample&) { ++read; }, nullptr);
    EXPECT_EQ(read, 2500u);
    EXPECT_EQ(scalar(*m_db, QStringLiteral("SELECT count(*) FROM audit_log WHERE field = "
                                           "'samples restored'"))
                  .toInt(),
              2);
    // A second restore of the same file is refused: the samples are there already.
    EXPECT_THROW(restoreSession(*m_db, *m_store, m_admin, done[0].file), InvalidRecord);
    EXPECT_EQ(blockBytes(*m_db, old1), before1);
    QString detail;
    EXPECT_TRUE(m_db->integrityOk(&detail)) << detail.toStdString();
}

TEST_F(ArchiveTest, OnlyAnAdministratorArchivesOrRestores) {
    const qint64 id = addSession(QDate(2024, 3, 1), 400);
    const QString dir = m_dir.filePath(QStringLiteral("a"));
    EXPECT_THROW(archiveSessions(*m_db, *m_store, m_therapist, QDate(2025, 1, 1), dir),
                 PermissionDenied);
    EXPECT_THROW(archiveSession(*m_db, *m_store, m_therapist, id, dir), PermissionDenied);
    EXPECT_FALSE(QFileInfo::exists(dir)) << "nothing written for a refused request";
    const auto entry = archiveSession(*m_db, *m_store, m_admin, id, dir);
    EXPECT_THROW(restoreSession(*m_db, *m_store, m_therapist, entry.file), PermissionDenied);
    EXPECT_TRUE(blockBytes(*m_db, id).empty());
    EXPECT_THROW(archiveSession(*m_db, *m_store, m_admin, id, dir), InvalidRecord)
        << "already archived";
}

TEST_F(ArchiveTest, AFullDiskLeavesTheDatabaseAsItWas) {
    const qint64 id = addSession(QDate(2024, 3, 1), 30000);  // blocks of a few hundred kB
    const auto before = blockBytes(*m_db, id);
    const QString dir = m_dir.filePath(QStringLiteral("full"));
    ASSERT_TRUE(QDir().mkpath(dir));
    // A disk that takes 64 kB per file: writes past it fail with EFBIG, which SQLite reports
    // as a full disk. The records database is only read until the archive is complete.
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit old{};
    ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
    rlimit small = old;
    small.rlim_cur = 64 * 1024;
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
    bool threw = false;
    QString message;
    try {
        archiveSession(*m_db, *m_store, m_admin, id, dir);
    } catch (const RecordsError& e) {
        threw = true;
        message = e.message();
    }
    ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &old), 0);
    ASSERT_TRUE(threw) << "the archive fitted into 64 kB";
    EXPECT_TRUE(message.contains(QStringLiteral("left in the database")) && message.contains(dir))
        << message.toStdString();
    EXPECT_EQ(blockBytes(*m_db, id), before);
    EXPECT_FALSE(sessionArchiveEntry(*m_db, id));
    EXPECT_TRUE(QDir(dir).entryList(QDir::Files | QDir::Hidden).isEmpty())
        << "the partial archive is removed: "
        << QDir(dir).entryList(QDir::Files | QDir::Hidden).join(' ').toStdString();
    EXPECT_EQ(scalar(*m_db, QStringLiteral("SELECT count(*) FROM audit_log WHERE field = "
                                           "'samples archived'"))
                  .toInt(),
              0);
    // With room on the disk it works.
    EXPECT_NO_THROW(archiveSession(*m_db, *m_store, m_admin, id, dir));
}

TEST_F(ArchiveTest, AnArchiveOfAnotherDatabaseOrAnyOtherFileIsRefused) {
    const qint64 id = addSession(QDate(2024, 3, 1), 400);
    const auto before = blockBytes(*m_db, id);
    const auto mine = archiveSession(*m_db, *m_store, m_admin, id, m_dir.filePath("a"));

    // Another clinic's database with a session of the same id, archived too.
    QTemporaryDir otherDir;
    {
        auto other = Database::open(DatabaseLocation::parse(otherDir.filePath("o.sqlite")));
        const User admin = insertUser(*other, QStringLiteral("root"), Role::Administrator);
        RecordStore store(*other);
        const qint64 otherId = test_support::beginScratchSession(*other, QStringLiteral("other"));
        ASSERT_EQ(otherId, id);
        std::vector<EngineSample> s(200);
        for (std::size_t i = 0; i < s.size(); ++i) s[i].sequence = i;
        SqlTransaction t(other->sql(), false, QStringLiteral("test"));
        SampleBlockWriter writer(other->sql());
        QSqlError error;
        ASSERT_TRUE(writer.insert(otherId, s, &error));
        QSqlQuery u(other->sql());
        ASSERT_TRUE(
            u.exec(QStringLiteral("UPDATE sessions SET sample_count = 200, status = "
                                  "'completed', started_at = '2023-01-01T10:00:00.000Z'")));
        t.commit();
        const auto theirs = archiveSession(*other, store, admin, otherId, otherDir.filePath("a"));
        try {
            restoreSession(*m_db, *m_store, m_admin, theirs.file);
            ADD_FAILURE() << "another database's archive was restored";
        } catch (const InvalidRecord& e) {
            EXPECT_TRUE(e.message().contains(QStringLiteral("not a session of this database")))
                << e.message().toStdString();
        }
    }
    // Not an archive at all: a text file, a records database that is no archive.
    QFile text(m_dir.filePath("notes.txt"));
    ASSERT_TRUE(text.open(QIODevice::WriteOnly));
    text.write("hello\n");
    text.close();
    EXPECT_THROW(restoreSession(*m_db, *m_store, m_admin, text.fileName()), InvalidRecord);
    EXPECT_THROW(restoreSession(*m_db, *m_store, m_admin, m_dir.filePath("missing")),
                 InvalidRecord);
    { auto plain = Database::open(DatabaseLocation::parse(m_dir.filePath("plain.sqlite"))); }
    EXPECT_THROW(restoreSession(*m_db, *m_store, m_admin, m_dir.filePath("plain.sqlite")),
                 InvalidRecord);
    EXPECT_TRUE(blockBytes(*m_db, id).empty()) << "nothing restored by a refused file";
    EXPECT_TRUE(sessionArchiveEntry(*m_db, id));
    EXPECT_EQ(restoreSession(*m_db, *m_store, m_admin, mine.file), id);
    EXPECT_EQ(blockBytes(*m_db, id), before);
}

TEST(ArchivePostgres, RoundTripOnTheSharedServer) {
    const auto server = test_support::postgresTestServer();
    if (!server) GTEST_SKIP() << "SOFTCPM_TEST_POSTGRES_URL is not set";
    test_support::PostgresScratchDatabase scratch(*server, QStringLiteral("archive"));
    ASSERT_TRUE(scratch.error.isEmpty()) << scratch.error.toStdString();
    QTemporaryDir dir;
    auto db = Database::open(scratch.location);
    const User admin = insertUser(*db, QStringLiteral("pgadmin"), Role::Administrator);
    RecordStore store(*db);
    const qint64 id = test_support::beginScratchSession(*db, QStringLiteral("pg"));
    std::vector<EngineSample> s(1000);
    for (std::size_t i = 0; i < s.size(); ++i) {
        s[i].sequence = i;
        s[i].loop.timeS = i * 0.001;
        s[i].loop.angleDeg = 0.01 * static_cast<double>(i);
    }
    {
        SqlTransaction t(db->sql(), true, QStringLiteral("test"));
        SampleBlockWriter writer(db->sql());
        QSqlError error;
        ASSERT_TRUE(writer.insert(id, s, &error)) << error.text().toStdString();
        QSqlQuery u(db->sql());
        ASSERT_TRUE(
            u.exec(QStringLiteral("UPDATE sessions SET sample_count = 1000, status = "
                                  "'completed', started_at = '2023-01-01T10:00:00.000Z'")));
        t.commit();
    }
    const auto before = blockBytes(*db, id);
    const auto done = archiveSessions(*db, store, admin, QDate(2024, 1, 1), dir.path());
    ASSERT_EQ(done.size(), 1u);
    EXPECT_TRUE(blockBytes(*db, id).empty());
    EXPECT_EQ(restoreSession(*db, store, admin, done[0].file), id);
    EXPECT_EQ(blockBytes(*db, id), before);
}

}  // namespace
}  // namespace softcpm
