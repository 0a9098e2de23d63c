/// @file test_sample_blocks.cpp
/// The compressed column chunks of schema 3: the codec round trip at every channel's
/// resolution (also NaN/inf readings, values beyond any integer, one-sample blocks), damage
/// found by the checksum and reported with session and time range while the other blocks stay
/// readable, reads by time range, and the migration from the row-per-sample table of schema 2
/// (every sample kept; an interrupted migration leaves the old database as it was).

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QFile>
#include <QSqlError>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <cmath>
#include <limits>
#include <random>

#include "RecordsTestSupport.h"
#include "core/SpscRing.h"
#include "ui/records/Database.h"
#include "ui/records/MigrationProgress.h"
#include "ui/records/SampleBlockCodec.h"
#include "ui/records/SampleStorage.h"
#include "ui/records/Schema.h"
#include "ui/records/SessionExport.h"
#include "ui/records/SessionRecorder.h"

namespace softcpm {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

void ensureApplication() {
    static int argc = 1;
    static char name[] = "test_sample_blocks";
    static char* argv[] = {name, nullptr};
    static QCoreApplication* app =
        QCoreApplication::instance() != nullptr ? nullptr : new QCoreApplication(argc, argv);
    (void)app;
}

/// A noisy, moving machine: what a session looks like to the codec.
std::vector<EngineSample> noisySamples(std::size_t n, std::uint64_t firstSequence = 0,
                                       unsigned seed = 5) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, 1.0);
    std::vector<EngineSample> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        EngineSample& e = out[i];
        const std::uint64_t k = firstSequence + i;
        const double t = 0.001 * static_cast<double>(k);
        e.sequence = k;
        e.state = SessionState::Running;
        e.controllerActive = true;
        ClosedLoopSample& s = e.loop;
        s.timeS = t;
        s.referenceDeg = 30.0 * std::sin(0.5 * t);
        s.angleDeg = s.referenceDeg + 0.3 + 0.01 * noise(rng);
        s.errorDeg = s.angleDeg - s.referenceDeg;
        s.pressureABar = 2.5 + 0.5 * std::sin(0.5 * t) + 0.005 * noise(rng);
        s.pressureBBar = 2.5 - 0.5 * std::sin(0.5 * t) + 0.005 * noise(rng);
        s.commandABar = 2.5 + 0.02 * noise(rng);
        s.commandBBar = 2.5 - 0.02 * noise(rng);
        s.controlBar = 0.04 * noise(rng);
        s.slidingVariable = 0.5 * noise(rng);
        s.fHat = 1500.0 + 30.0 * noise(rng);
        s.saturated = i % 97 == 0;
        e.loadTorqueNm = 0.2 * noise(rng);
    }
    return out;
}

void expectSameAtResolution(const std::vector<EngineSample>& recorded,
                            const std::vector<RecordedSample>& read) {
    ASSERT_EQ(read.size(), recorded.size());
    for (std::size_t i = 0; i < read.size(); ++i) {
        for (const SampleChannel& c : sampleChannels()) {
            const double want = c.fromEngine(recorded[i]);
            const double got = c.get(read[i]);
            if (std::isnan(want)) {
                ASSERT_TRUE(std::isnan(got)) << std::string(c.name) << " of " << i;
            } else if (std::isinf(want)) {
                ASSERT_EQ(got, want) << std::string(c.name) << " of " << i;
            } else {
                ASSERT_LE(std::abs(got - want),
                          0.5 * c.resolution * (1 + 1e-9) + 1e-12 * std::abs(want))
                    << std::string(c.name) << " of " << i << ": " << got << " vs " << want;
            }
        }
    }
}

TEST(SampleBlockCodec, RoundTripKeepsEveryChannelAtItsResolution) {
    SampleBlockEncoder encoder;
    SampleBlockDecoder decoder;
    for (const std::size_t n :
         {std::size_t{1}, std::size_t{2}, std::size_t{3}, std::size_t{100}, std::size_t{128}}) {
        const std::vector<EngineSample> recorded = noisySamples(n, 1000 * n);
        const QByteArray payload = encoder.encode(recorded);
        std::vector<RecordedSample> read;
        QString why;
        ASSERT_TRUE(decoder.decode(kSampleBlockEncodingZstdV1, payload, read, &why))
            << why.toStdString();
        expectSameAtResolution(recorded, read);
    }
}

TEST(SampleBlockCodec, NonFiniteAndHugeValuesComeBackAsRecorded) {
    std::vector<EngineSample> recorded = noisySamples(100);
    recorded[0].loop.angleDeg = kNaN;  // a sensor fault on the first sample
    recorded[50].loop.pressureABar = kInf;
    recorded[51].loop.pressureABar = -kInf;
    recorded[99].loop.fHat = kNaN;              // and on the last
    recorded[10].loop.slidingVariable = 1e300;  // beyond any integer at its resolution
    SampleBlockEncoder encoder;
    SampleBlockDecoder decoder;
    std::vector<RecordedSample> read;
    QString why;
    ASSERT_TRUE(decoder.decode(kSampleBlockEncodingZstdV1, encoder.encode(recorded), read, &why))
        << why.toStdString();
    expectSameAtResolution(recorded, read);
    EXPECT_EQ(read[10].slidingVariable, 1e300);
}

TEST(SampleBlockCodec, ANoisySessionNeedsFarLessThanSixteenBytesPerSample) {
    const std::vector<EngineSample> recorded = noisySamples(100);
    SampleBlockEncoder encoder;
    const QByteArray payload = encoder.encode(recorded);
    const double bytesPerSample = static_cast<double>(payload.size()) / 100.0;
    std::printf("payload: %.2f bytes per sample (15 channels, noisy)\n", bytesPerSample);
    EXPECT_LT(bytesPerSample, 14.0);
}

TEST(SampleBlockCodec, EveryDamagedByteIsFoundNotDecodedIntoWrongNumbers) {
    const std::vector<EngineSample> recorded = noisySamples(100);
    SampleBlockEncoder encoder;
    const QByteArray payload = encoder.encode(recorded);
    SampleBlockDecoder decoder;
    std::vector<RecordedSample> read;
    for (qsizetype i = 0; i < payload.size(); ++i) {
        QByteArray damaged = payload;
        damaged[i] = static_cast<char>(damaged[i] ^ 0x5a);
        QString why;
        EXPECT_FALSE(decoder.decode(kSampleBlockEncodingZstdV1, damaged, read, &why)) << i;
        EXPECT_FALSE(why.isEmpty());
        EXPECT_TRUE(read.empty());
    }
    QString why;
    EXPECT_FALSE(
        decoder.decode(kSampleBlockEncodingZstdV1, payload.left(payload.size() / 2), read, &why));
    EXPECT_FALSE(decoder.decode(7, payload, read, &why));
    EXPECT_EQ(why, QStringLiteral("unknown encoding 7"));
}

// --- in the database --------------------------------------------------------------------------

/// Records @p samples into a new session of @p db through the recorder; returns the session.
qint64 record(Database& db, const std::vector<EngineSample>& samples) {
    const qint64 session = test_support::beginScratchSession(db, QStringLiteral("blocks-test"));
    SpscRing<EngineSample> ring(1 << 14);
    SpscRing<SessionEvent> events(16);
    SessionRecorder recorder(db.location(), session, ring, events);
    for (std::size_t i = 0; i < samples.size(); ++i) {
        EXPECT_TRUE(ring.tryPush(samples[i]));
        if (i % 100 == 99) {
            EXPECT_TRUE(recorder.drainOnce()) << recorder.failure().toStdString();
        }
    }
    recorder.finish();
    EXPECT_FALSE(recorder.failed()) << recorder.failure().toStdString();
    return session;
}

class Blocks : public ::testing::Test {
protected:
    void SetUp() override {
        ensureApplication();
        ASSERT_TRUE(m_dir.isValid());
        m_location = DatabaseLocation::parse(m_dir.filePath(QStringLiteral("b.sqlite")));
        m_db = Database::open(m_location);
    }
    QTemporaryDir m_dir;
    DatabaseLocation m_location;
    std::unique_ptr<Database> m_db;
};

TEST_F(Blocks, OneBlockPerBatchAndReadsByTimeRangeDecodeOnlyWhatTheyNeed) {
    const std::vector<EngineSample> recorded = noisySamples(2000);
    const qint64 session = record(*m_db, recorded);
    QSqlQuery q(m_db->sql());
    ASSERT_TRUE(q.exec(QStringLiteral("SELECT COUNT(*), SUM(sample_count), MAX(sample_count) "
                                      "FROM sample_blocks WHERE session_id = %1")
                           .arg(session)));
    ASSERT_TRUE(q.next());
    EXPECT_EQ(q.value(0).toInt(), 20);  // one block per drained batch of 100
    EXPECT_EQ(q.value(1).toInt(), 2000);
    EXPECT_LE(q.value(2).toUInt(), kMaxSamplesPerBlock);
    q.finish();
    expectSameAtResolution(recorded, loadSamples(*m_db, session));

    std::vector<RecordedSample> part;
    forEachStoredSample(
        *m_db, session, {0.4995, 0.7005}, [&](const RecordedSample& s) { part.push_back(s); },
        nullptr);
    ASSERT_EQ(part.size(), 201u);  // 0.500 .. 0.700 s
    EXPECT_EQ(part.front().sequence, 500u);
    EXPECT_EQ(part.back().sequence, 700u);
}

TEST_F(Blocks, ADamagedBlockIsReportedWithSessionAndTimeAndTheRestStaysReadable) {
    const std::vector<EngineSample> recorded = noisySamples(1000);
    const qint64 session = record(*m_db, recorded);
    {
        QSqlQuery q(m_db->sql());
        ASSERT_TRUE(q.exec(QStringLiteral("UPDATE sample_blocks SET payload = "
                                          "substr(payload, 1, 20) || X'00' || substr(payload, 22) "
                                          "WHERE session_id = %1 AND first_sequence = 300")
                               .arg(session)))
            << q.lastError().text().toStdString();
        ASSERT_EQ(q.numRowsAffected(), 1);
    }
    std::vector<DamagedSampleBlock> damaged;
    std::vector<RecordedSample> read;
    forEachStoredSample(
        *m_db, session, {}, [&](const RecordedSample& s) { read.push_back(s); }, &damaged);
    ASSERT_EQ(damaged.size(), 1u);
    EXPECT_EQ(damaged[0].sessionId, session);
    EXPECT_EQ(damaged[0].firstSequence, 300u);
    EXPECT_EQ(damaged[0].sampleCount, 100u);
    const QString text = damaged[0].describe();
    EXPECT_TRUE(text.startsWith(QStringLiteral("session %1, 0.300-0.399 s (samples 300-399): "
                                               "damaged block: ")
                                    .arg(session)))
        << text.toStdString();
    ASSERT_EQ(read.size(), 900u);
    EXPECT_EQ(read[299].sequence, 299u);
    EXPECT_EQ(read[300].sequence, 400u);
    // Without a list to report into, the read says which block.
    try {
        loadSamples(*m_db, session);
        ADD_FAILURE() << "a damaged block must not pass unnoticed";
    } catch (const RecordsError& e) {
        EXPECT_TRUE(e.message().contains(QStringLiteral("0.300-0.399 s")))
            << e.message().toStdString();
    }
    EXPECT_EQ(damagedSampleBlocks(*m_db, session).size(), 1u);
}

// --- migration 2 -> 3 --------------------------------------------------------------------------

/// A schema-2 database with @p sessions sessions of @p perSession row samples each.
void buildVersion2(const DatabaseLocation& location, int sessions, int perSession,
                   std::vector<std::vector<EngineSample>>* recorded) {
    const QString name = QStringLiteral("v2-builder");
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
        db.setDatabaseName(location.sqlitePath);
        ASSERT_TRUE(db.open());
        migrateSchema(db, false, 0, 2);
        for (int s = 0; s < sessions; ++s) {
            QSqlQuery q(db);
            if (s == 0) {
                ASSERT_TRUE(q.exec(QStringLiteral(
                    "INSERT INTO users (login, full_name, role, password_hash, created_at) "
                    "VALUES ('u', 'U', 'therapist', 'x', '2026-01-01T00:00:00.000Z')")));
            }
            ASSERT_TRUE(q.exec(QStringLiteral(
                "INSERT INTO sessions (user_id, device, simulation, station, cpm_settings_json, "
                "controller_kind, gains_json, program_version, started_at, status) VALUES "
                "(1, 'SIMULATION', 1, 'here', '{}', 'ASTFC', '{}', 'v', "
                "'2026-01-01T00:00:00.000Z', 'completed')")));
            const qint64 id = q.lastInsertId().toLongLong();
            recorded->push_back(noisySamples(static_cast<std::size_t>(perSession), 0, 7 + s));
            recorded->back()[5].loop.angleDeg = kNaN;  // stored as NULL in schema 2
            ASSERT_TRUE(db.transaction());
            QSqlQuery insert(db);
            ASSERT_TRUE(insert.prepare(QStringLiteral(
                "INSERT INTO samples (session_id, sequence, time_s, state, reference_deg, "
                "angle_deg, error_deg, pressure_a_bar, pressure_b_bar, command_a_bar, "
                "command_b_bar, control_bar, s_deg_per_s, f_hat_deg_per_s2, load_nm, flags) "
                "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")));
            for (const EngineSample& e : recorded->back()) {
                insert.bindValue(0, id);
                int p = 1;
                for (const SampleChannel& c : sampleChannels()) {
                    const double v = c.fromEngine(e);
                    insert.bindValue(p++, std::isfinite(v)
                                              ? QVariant(v)
                                              : QVariant(QMetaType(QMetaType::Double)));
                }
                ASSERT_TRUE(insert.exec()) << insert.lastError().text().toStdString();
            }
            ASSERT_TRUE(db.commit());
        }
        db.close();
    }
    QSqlDatabase::removeDatabase(name);
}

TEST_F(Blocks, MigrationFromRowsKeepsEverySampleAndReportsProgress) {
    m_db.reset();
    QFile::remove(m_location.sqlitePath);
    std::vector<std::vector<EngineSample>> recorded;
    buildVersion2(m_location, 3, 7000, &recorded);
    std::vector<MigrationProgress> reports;
    const MigrationProgressHandler previous =
        setMigrationProgressHandler([&](const MigrationProgress& p) { reports.push_back(p); });
    m_db = Database::open(m_location);
    setMigrationProgressHandler(previous);
    EXPECT_EQ(m_db->schemaVersion(), Database::kSchemaVersion);
    for (std::size_t s = 0; s < recorded.size(); ++s) {
        expectSameAtResolution(recorded[s], loadSamples(*m_db, static_cast<qint64>(s + 1)));
    }
    // The conversion's reports (then the SQLite file's compaction, 0 and 1 of 1).
    std::vector<MigrationProgress> conversion;
    for (const MigrationProgress& p : reports) {
        if (p.what.contains(QLatin1String("blocks"))) conversion.push_back(p);
    }
    ASSERT_GE(conversion.size(), 3u);
    EXPECT_EQ(conversion.front().done, 0);
    EXPECT_EQ(conversion.back().done, 21000);
    EXPECT_EQ(conversion.back().total, 21000);
    EXPECT_EQ(reports.back().what, QStringLiteral("compacting the records file"));
    EXPECT_EQ(reports.back().done, 1);
    QSqlQuery q(m_db->sql());
    ASSERT_TRUE(
        q.exec(QStringLiteral("SELECT COUNT(*) FROM sqlite_master WHERE name = 'samples'")));
    ASSERT_TRUE(q.next());
    EXPECT_EQ(q.value(0).toInt(), 0) << "the row table is gone";
}

TEST_F(Blocks, AnInterruptedMigrationLeavesTheOldDatabaseUsable) {
    m_db.reset();
    QFile::remove(m_location.sqlitePath);
    std::vector<std::vector<EngineSample>> recorded;
    buildVersion2(m_location, 2, 7000, &recorded);
    const MigrationProgressHandler previous =
        setMigrationProgressHandler([&](const MigrationProgress& p) {
            if (p.done > 7000) throw RecordsError(QStringLiteral("interrupted by the test"));
        });
    EXPECT_THROW(Database::open(m_location), RecordsError);
    setMigrationProgressHandler(previous);
    // Still schema 2 with every row: an older program (or the next try) finds it as it was.
    {
        const QString name = QStringLiteral("v2-check");
        {
            QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
            db.setDatabaseName(m_location.sqlitePath);
            ASSERT_TRUE(db.open());
            EXPECT_EQ(readSchemaVersion(db, false), 2);
            QSqlQuery q(db);
            ASSERT_TRUE(q.exec(QStringLiteral("SELECT COUNT(*) FROM samples")));
            ASSERT_TRUE(q.next());
            EXPECT_EQ(q.value(0).toInt(), 14000);
            q.finish();
            ASSERT_TRUE(q.exec(
                QStringLiteral("SELECT COUNT(*) FROM sqlite_master WHERE name = 'sample_blocks'")));
            ASSERT_TRUE(q.next());
            EXPECT_EQ(q.value(0).toInt(), 0);
            q.finish();
            db.close();
        }
        QSqlDatabase::removeDatabase(name);
    }
    m_db = Database::open(m_location);  // the next try completes it
    expectSameAtResolution(recorded[1], loadSamples(*m_db, 2));
}

}  // namespace
}  // namespace softcpm
