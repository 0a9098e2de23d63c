/// @file test_sample_schema.cpp
/// Every consumer of the recorded sample against the one table of channels (SampleSchema.h):
/// the CSV header, writer and importer, the sample blocks (recorder and database read, every
/// channel at its resolution), the flag bits and the plot groups. A channel added to the table but
/// not to a consumer (or the other way round) fails here.

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "RecordsTestSupport.h"
#include "core/SpscRing.h"
#include "ui/records/Database.h"
#include "ui/records/SampleSchema.h"
#include "ui/records/SessionExport.h"
#include "ui/records/SessionRecorder.h"

namespace softcpm {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A sample whose every channel has its own value (from @p i), off the resolution grid.
EngineSample distinctSample(std::uint64_t i) {
    EngineSample e;
    e.sequence = i;
    e.state = static_cast<SessionState>(i % (static_cast<int>(SessionState::SafeStop) + 1));
    e.controllerActive = i % 2 == 0;
    e.loadTorqueNm = -1.234567891 + 0.01 * static_cast<double>(i);
    ClosedLoopSample& s = e.loop;
    s.timeS = 0.001 * static_cast<double>(i) + 1.3e-7;
    s.referenceDeg = 10.123456789 + static_cast<double>(i);
    s.angleDeg = 10.223456789 - static_cast<double>(i);
    s.errorDeg = 0.0987654321 * static_cast<double>(i);
    s.pressureABar = 2.123456789;
    s.pressureBBar = 2.223456789 + 0.001 * static_cast<double>(i);
    s.commandABar = 3.123456789;
    s.commandBBar = 3.223456789;
    s.controlBar = -0.5432198765;
    s.slidingVariable = 123.456789 * static_cast<double>(i + 1);
    s.fHat = -98765.4321 / static_cast<double>(i + 1);
    s.saturated = i % 3 == 0;
    return e;
}

/// How far a read-back value may be from the recorded one for channel @p c.
double tolerance(const SampleChannel& c, double recorded, bool throughCsv) {
    if (throughCsv && c.csvDecimals >= 0) return 0.5 * std::pow(10.0, -c.csvDecimals) * 1.0001;
    if (throughCsv) return std::abs(recorded) * 5e-6;  // 6 significant digits
    return 0.5 * c.resolution * 1.0001;
}

void expectChannelsMatch(const EngineSample& recorded, const RecordedSample& read,
                         bool throughCsv) {
    for (const SampleChannel& c : sampleChannels()) {
        const double want = c.fromEngine(recorded);
        const double got = c.get(read);
        EXPECT_NEAR(got, want, tolerance(c, want, throughCsv))
            << std::string(c.name) << " of sample " << recorded.sequence;
    }
}

TEST(SampleSchema, ChannelsAreUniqueAndComplete) {
    std::set<std::string_view> names, csv, db;
    for (const SampleChannel& c : sampleChannels()) {
        EXPECT_TRUE(names.insert(c.name).second) << std::string(c.name);
        EXPECT_TRUE(csv.insert(c.csvColumn).second) << std::string(c.csvColumn);
        EXPECT_TRUE(db.insert(c.dbColumn).second) << std::string(c.dbColumn);
        EXPECT_NE(c.fromEngine, nullptr);
        EXPECT_NE(c.get, nullptr);
        EXPECT_NE(c.set, nullptr);
        EXPECT_GT(c.resolution, 0.0);
        // A whole number of steps per unit: blocks store value * (1 / resolution) as integers.
        EXPECT_NEAR(1.0 / c.resolution, std::round(1.0 / c.resolution), 1e-6)
            << std::string(c.name);
        if (c.type == SampleValueType::Real && c.csvDecimals >= 0) {
            // The CSV keeps at least the stored resolution.
            EXPECT_LE(std::pow(10.0, -c.csvDecimals), c.resolution * 1.0001) << std::string(c.name);
        }
    }
    EXPECT_EQ(sampleChannels().size(), static_cast<std::size_t>(SampleChannelId::Count));
    EXPECT_EQ(sampleChannel(SampleChannelId::Angle).csvColumn, "angle_deg");
    EXPECT_EQ(sampleChannel(SampleChannelId::Flags).type, SampleValueType::Flags);
    EXPECT_EQ(sampleChannel(SampleChannelId::Sequence).type, SampleValueType::Sequence);
    EXPECT_EQ(sampleChannel(SampleChannelId::Time).type, SampleValueType::Time);
}

TEST(SampleSchema, FlagBitsAreNamedOnceAndDistinct) {
    std::uint32_t seen = 0;
    for (const SampleFlagBit& f : kSampleFlagBits) {
        EXPECT_EQ(f.bit & (f.bit - 1), 0u) << "one bit each: " << std::string(f.name);
        EXPECT_EQ(seen & f.bit, 0u) << std::string(f.name);
        seen |= f.bit;
    }
    EXPECT_EQ(seen, sampleFlagsMask());
    EngineSample e;
    e.controllerActive = true;
    EXPECT_EQ(sampleFlagsOf(e), kSampleFlagControllerActive);
    e.loop.saturated = true;
    EXPECT_EQ(sampleFlagsOf(e), kSampleFlagControllerActive | kSampleFlagSaturated);
}

TEST(SampleSchema, PlotSlotsNumberEachGroupsCurvesFromZero) {
    for (const SamplePlotGroup g :
         {SamplePlotGroup::Angle, SamplePlotGroup::Error, SamplePlotGroup::Pressure,
          SamplePlotGroup::Control, SamplePlotGroup::Sliding, SamplePlotGroup::FHat}) {
        std::set<int> curveSlots;
        for (const SampleChannel& c : sampleChannels()) {
            if (c.plotGroup == g) curveSlots.insert(c.plotSlot);
        }
        ASSERT_FALSE(curveSlots.empty()) << "every plot shows at least one channel";
        EXPECT_EQ(*curveSlots.begin(), 0);
        EXPECT_EQ(*curveSlots.rbegin(), static_cast<int>(curveSlots.size()) - 1);
        EXPECT_EQ(samplePlotGroupSize(g), static_cast<int>(curveSlots.size()));
    }
}

TEST(SampleSchema, CsvHeaderIsTheChannelsCsvColumns) {
    QByteArray expected;
    for (const SampleChannel& c : sampleChannels()) {
        expected +=
            (expected.isEmpty() ? "" : ",") + QByteArray(c.csvColumn.data(), c.csvColumn.size());
    }
    EXPECT_EQ(samplesCsvHeader(), expected);
}

TEST(SampleSchema, CsvWriterAndImporterKeepEveryChannelAtItsCsvPrecision) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    QByteArray csv = samplesCsvHeader() + '\n';
    std::vector<EngineSample> recorded;
    for (std::uint64_t i = 0; i < 40; ++i) {
        recorded.push_back(distinctSample(i));
        appendSamplesCsvRow(csv, toRecordedSample(recorded.back()));
    }
    const QString path = dir.filePath(QStringLiteral("samples.csv"));
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(csv);
    file.close();
    const std::vector<RecordedSample> read = importSamplesCsv(path);
    ASSERT_EQ(read.size(), recorded.size());
    for (std::size_t i = 0; i < read.size(); ++i) {
        expectChannelsMatch(recorded[i], read[i], true);
        EXPECT_EQ(read[i].state, QString::fromLatin1(sessionStateName(recorded[i].state)));
    }
}

/// The columns of @p table on this connection, in order.
QStringList tableColumns(Database& db, const QString& table) {
    QSqlQuery q(db.sql());
    if (db.isPostgres()) {
        q.prepare(
            QStringLiteral("SELECT column_name FROM information_schema.columns WHERE "
                           "table_schema = current_schema() AND table_name = ? "
                           "ORDER BY ordinal_position"));
    } else {
        q.prepare(QStringLiteral("SELECT name FROM pragma_table_info(?) ORDER BY cid"));
    }
    q.addBindValue(table);
    q.exec();
    QStringList columns;
    while (q.next()) columns << q.value(0).toString();
    return columns;
}

void ensureApplication() {
    static int argc = 1;
    static char name[] = "test_sample_schema";
    static char* argv[] = {name, nullptr};
    static QCoreApplication* app =
        QCoreApplication::instance() != nullptr ? nullptr : new QCoreApplication(argc, argv);
    (void)app;
}

void checkDatabaseAgainstTheTable(const DatabaseLocation& location) {
    ensureApplication();
    auto db = Database::open(location);
    // Schema 3 keeps the channels inside each block's payload, in table order (the block says
    // how many it has); the row table of schema 2, whose columns were the channels' dbColumns,
    // is converted by the migration and gone.
    EXPECT_EQ(tableColumns(*db, QStringLiteral("sample_blocks")),
              (QStringList{"session_id", "first_sequence", "sample_count", "first_time_s",
                           "last_time_s", "encoding", "payload"}));
    EXPECT_TRUE(tableColumns(*db, QStringLiteral("samples")).isEmpty());

    const qint64 session = test_support::beginScratchSession(*db, QStringLiteral("schema-test"));
    SpscRing<EngineSample> samples(1024);
    SpscRing<SessionEvent> events(16);
    std::vector<EngineSample> recorded;
    for (std::uint64_t i = 0; i < 300; ++i) {
        recorded.push_back(distinctSample(i));
        if (i == 7) recorded.back().loop.angleDeg = kNaN;  // a sensor fault's reading
        ASSERT_TRUE(samples.tryPush(recorded.back()));
    }
    SessionRecorder recorder(location, session, samples, events);
    ASSERT_TRUE(recorder.drainOnce()) << recorder.failure().toStdString();
    recorder.finish();
    const std::vector<RecordedSample> read = loadSamples(*db, session);
    ASSERT_EQ(read.size(), recorded.size());
    for (std::size_t i = 0; i < read.size(); ++i) {
        if (i == 7) {
            EXPECT_TRUE(std::isnan(read[i].angleDeg));
            continue;
        }
        expectChannelsMatch(recorded[i], read[i], false);
    }
}

TEST(SampleSchema, SqliteRecorderAndReaderKeepEveryChannelAtItsResolution) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    checkDatabaseAgainstTheTable(DatabaseLocation::parse(dir.filePath(QStringLiteral("s.sqlite"))));
}

TEST(SampleSchema, PostgresRecorderAndReaderKeepEveryChannelAtItsResolution) {
    const QByteArray url = qgetenv("SOFTCPM_TEST_POSTGRES_URL");
    if (url.isEmpty()) GTEST_SKIP() << "SOFTCPM_TEST_POSTGRES_URL is not set";
    test_support::PostgresScratchDatabase scratch(DatabaseLocation::parse(QString::fromUtf8(url)));
    checkDatabaseAgainstTheTable(scratch.location);
}

}  // namespace
}  // namespace softcpm
