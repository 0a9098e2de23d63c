#include "ui/records/SampleStorage.h"

#include "ui/records/SessionArchive.h"

#include <QCoreApplication>
#include <QStringList>
#include <QVariant>
#include <algorithm>
#include <cmath>

#include "ui/records/MigrationProgress.h"
#include "ui/records/RecordTypes.h"
#include "ui/records/Schema.h"

namespace softcpm {

namespace {

const char* const kBlockInsert =
    "INSERT INTO sample_blocks (session_id, first_sequence, sample_count, first_time_s, "
    "last_time_s, encoding, payload) VALUES (?, ?, ?, ?, ?, ?, ?)";

std::uint64_t sequenceOf(const EngineSample& s) { return s.sequence; }
std::uint64_t sequenceOf(const RecordedSample& s) { return s.sequence; }
double timeOf(const EngineSample& s) { return s.loop.timeS; }
double timeOf(const RecordedSample& s) { return s.timeS; }

QString readError(qint64 sessionId, const QSqlQuery& query) {
    return QCoreApplication::translate("softcpm::Records",
                                       "Error while reading the samples of session %1: %2")
        .arg(sessionId)
        .arg(query.lastError().text());
}

}  // namespace

QString DamagedSampleBlock::describe() const {
    return QCoreApplication::translate("softcpm::Records",
                                       "session %1, %2-%3 s (samples %4-%5): damaged block: %6")
        .arg(sessionId)
        .arg(firstTimeS, 0, 'f', 3)
        .arg(lastTimeS, 0, 'f', 3)
        .arg(firstSequence)
        .arg(firstSequence + (sampleCount > 0 ? sampleCount - 1 : 0))
        .arg(why);
}

bool SampleBlockWriter::insert(qint64 sessionId, std::span<const EngineSample> samples,
                               QSqlError* error) {
    return insertBlocks(sessionId, samples, error);
}

bool SampleBlockWriter::insert(qint64 sessionId, std::span<const RecordedSample> samples,
                               QSqlError* error) {
    return insertBlocks(sessionId, samples, error);
}

template <class Sample>
bool SampleBlockWriter::insertBlocks(qint64 sessionId, std::span<const Sample> samples,
                                     QSqlError* error) {
    if (!m_insert) {
        m_insert.emplace(m_db);
        if (!m_insert->prepare(QString::fromLatin1(kBlockInsert))) {
            *error = m_insert->lastError();
            m_insert.reset();
            return false;
        }
    }
    for (std::size_t first = 0; first < samples.size(); first += kMaxSamplesPerBlock) {
        const std::span<const Sample> block =
            samples.subspan(first, std::min(kMaxSamplesPerBlock, samples.size() - first));
        const QByteArray payload = m_encoder.encode(block);
        m_insert->bindValue(0, sessionId);
        m_insert->bindValue(1, static_cast<qint64>(sequenceOf(block.front())));
        m_insert->bindValue(2, static_cast<qint64>(block.size()));
        // Non-finite times never occur (the engine's clock); 0 keeps the column NOT NULL.
        m_insert->bindValue(3, std::isfinite(timeOf(block.front())) ? timeOf(block.front()) : 0.0);
        m_insert->bindValue(4, std::isfinite(timeOf(block.back())) ? timeOf(block.back()) : 0.0);
        m_insert->bindValue(5, kSampleBlockEncodingZstdV1);
        m_insert->bindValue(6, payload);
        if (!m_insert->exec()) {
            *error = m_insert->lastError();
            return false;
        }
        m_payloadBytes += static_cast<std::uint64_t>(payload.size());
    }
    return true;
}

void forEachStoredSample(Database& db, qint64 sessionId, const SampleTimeRange& range,
                         const std::function<void(const RecordedSample&)>& visit,
                         std::vector<DamagedSampleBlock>* damaged) {
    requireSamplesInDatabase(db, sessionId);
    QSqlQuery query(db.sql());
    query.setForwardOnly(true);  // streamed: the driver need not keep every block
    if (!query.prepare(QStringLiteral(
            "SELECT first_sequence, sample_count, first_time_s, last_time_s, encoding, payload "
            "FROM sample_blocks WHERE session_id = ? AND last_time_s >= ? AND first_time_s <= ? "
            "ORDER BY first_sequence"))) {
        throw RecordsError(readError(sessionId, query));
    }
    // SQL has no infinity on SQLite: the largest doubles stand for the open ends.
    query.addBindValue(sessionId);
    query.addBindValue(std::max(range.fromS, -std::numeric_limits<double>::max()));
    query.addBindValue(std::min(range.toS, std::numeric_limits<double>::max()));
    if (!query.exec()) throw RecordsError(readError(sessionId, query));
    SampleBlockDecoder decoder;
    std::vector<RecordedSample> samples;
    while (query.next()) {
        DamagedSampleBlock block;
        block.sessionId = sessionId;
        block.firstSequence = query.value(0).toULongLong();
        block.sampleCount = query.value(1).toUInt();
        block.firstTimeS = query.value(2).toDouble();
        block.lastTimeS = query.value(3).toDouble();
        bool ok = decoder.decode(query.value(4).toInt(), query.value(5).toByteArray(), samples,
                                 &block.why);
        if (ok && (samples.size() != block.sampleCount ||
                   samples.front().sequence != block.firstSequence)) {
            ok = false;
            block.why = QCoreApplication::translate(
                            "softcpm::Records",
                            "the block holds %1 samples from %2, its row says %3 from %4")
                            .arg(samples.size())
                            .arg(samples.empty() ? 0 : samples.front().sequence)
                            .arg(block.sampleCount)
                            .arg(block.firstSequence);
        }
        if (!ok) {
            if (damaged == nullptr) throw RecordsError(block.describe());
            damaged->push_back(block);
            continue;
        }
        for (const RecordedSample& s : samples) {
            if (range.contains(s.timeS)) visit(s);
        }
    }
    if (query.lastError().isValid()) throw RecordsError(readError(sessionId, query));
}

std::vector<DamagedSampleBlock> damagedSampleBlocks(Database& db, qint64 sessionId) {
    std::vector<DamagedSampleBlock> damaged;
    forEachStoredSample(
        db, sessionId, {}, [](const RecordedSample&) {}, &damaged);
    return damaged;
}

// --- migration 2 -> 3 -----------------------------------------------------------------------

namespace {

/// How many rows of the old table one page of the conversion reads.
constexpr int kConversionPageRows = 50 * static_cast<int>(kMaxSamplesPerBlock);

QString legacySelect() {
    QStringList columns;
    for (const SampleChannel& c : sampleChannels()) {
        columns << QString::fromLatin1(c.dbColumn.data(),
                                       static_cast<qsizetype>(c.dbColumn.size()));
    }
    return QStringLiteral(
               "SELECT %1 FROM samples WHERE session_id = ? AND sequence >= ? ORDER BY sequence "
               "LIMIT %2")
        .arg(columns.join(QStringLiteral(", ")))
        .arg(kConversionPageRows);
}

}  // namespace

void convertSampleRowsToBlocks(QSqlDatabase& db, bool postgres) {
    Q_UNUSED(postgres);
    const QString what =
        QCoreApplication::translate("softcpm::Records", "converting the samples to blocks");
    qint64 total = 0;
    {
        QSqlQuery count = execSql(db, QStringLiteral("SELECT COUNT(*) FROM samples"), what);
        if (count.next()) total = count.value(0).toLongLong();
    }
    std::vector<qint64> sessions;
    {
        QSqlQuery ids =
            execSql(db, QStringLiteral("SELECT DISTINCT session_id FROM samples ORDER BY 1"), what);
        while (ids.next()) sessions.push_back(ids.value(0).toLongLong());
    }
    // Nothing to convert (a new database, or no session yet): nothing to report either.
    const auto report = [&](qint64 done) {
        if (total > 0) reportMigrationProgress({what, done, total});
    };
    report(0);
    SampleBlockWriter writer(db);
    QSqlQuery page = prepareSql(db, legacySelect(), what);
    const std::span<const SampleChannel> channels = sampleChannels();
    std::vector<RecordedSample> rows;
    rows.reserve(static_cast<std::size_t>(kConversionPageRows));
    qint64 done = 0;
    for (const qint64 session : sessions) {
        qint64 from = 0;
        for (;;) {
            page.bindValue(0, session);
            page.bindValue(1, from);
            execPrepared(page, what);
            rows.clear();
            while (page.next()) {
                RecordedSample s;
                for (std::size_t i = 0; i < channels.size(); ++i) {
                    const QVariant v = page.value(static_cast<int>(i));
                    // NULL was how the row table kept a non-finite reading.
                    channels[i].set(
                        s, v.isNull() ? std::numeric_limits<double>::quiet_NaN() : v.toDouble());
                }
                rows.push_back(std::move(s));
            }
            page.finish();
            if (rows.empty()) break;
            QSqlError error;
            if (!writer.insert(session, rows, &error)) {
                throw RecordsError(
                    QCoreApplication::translate("softcpm::Records", "Error while %1: %2")
                        .arg(what, error.text()));
            }
            done += static_cast<qint64>(rows.size());
            from = static_cast<qint64>(rows.back().sequence) + 1;
            report(done);
        }
    }
    QSqlQuery check = execSql(
        db, QStringLiteral("SELECT COALESCE(SUM(sample_count), 0) FROM sample_blocks"), what);
    const qint64 stored = check.next() ? check.value(0).toLongLong() : -1;
    check.finish();
    if (stored != total || done != total) {
        throw RecordsError(QCoreApplication::translate(
                               "softcpm::Records",
                               "Converting the samples to blocks stored %1 of %2 samples; the "
                               "database was not changed.")
                               .arg(stored)
                               .arg(total));
    }
    execSql(db, QStringLiteral("DROP TABLE samples"), what);
}

}  // namespace softcpm
