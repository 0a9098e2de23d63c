#pragma once
/// @file SampleStorage.h
/// A session's 1 kHz samples in the database (schema 3): one sample_blocks row per block of
/// consecutive samples (at most kMaxSamplesPerBlock; the recorder writes one block per ~100 ms
/// batch), its payload a compressed column chunk (SampleBlockCodec.h). Each row also keeps the
/// block's first sequence, sample count and first and last time, so a read by time range
/// decodes only the blocks it needs, and a damaged block is reported with its session and time
/// range while the others stay readable.
///
/// Thread: the thread that owns the Database.

#include <QSqlError>
#include <QSqlQuery>
#include <QString>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "ui/records/Database.h"
#include "ui/records/SampleBlockCodec.h"
#include "ui/records/SampleSchema.h"

namespace softcpm {

/// The most samples one block holds (a batch of more is split).
constexpr std::size_t kMaxSamplesPerBlock = 128;

/// A closed time interval [fromS, toS] of session time; the default is all of it.
struct SampleTimeRange {
    double fromS = -std::numeric_limits<double>::infinity();
    double toS = std::numeric_limits<double>::infinity();
    bool contains(double timeS) const { return timeS >= fromS && timeS <= toS; }
};

/// A block that could not be decoded.
struct DamagedSampleBlock {
    qint64 sessionId = 0;
    std::uint64_t firstSequence = 0;
    std::uint32_t sampleCount = 0;
    double firstTimeS = 0.0, lastTimeS = 0.0;
    QString why;
    /// "session 3, 12.300-12.427 s (samples 12300-12427): zstd: checksum mismatch".
    QString describe() const;
};

/// Inserts blocks through a statement prepared once on @p db's connection. Owner thread.
class SampleBlockWriter {
public:
    explicit SampleBlockWriter(QSqlDatabase& db) : m_db(db) {}
    /// Encodes @p samples (in sequence order) into blocks of at most kMaxSamplesPerBlock and
    /// inserts them into session @p sessionId, inside the caller's transaction. False with
    /// @p error when the database refuses.
    bool insert(qint64 sessionId, std::span<const EngineSample> samples, QSqlError* error);
    bool insert(qint64 sessionId, std::span<const RecordedSample> samples, QSqlError* error);
    /// Compressed payload bytes inserted so far.
    std::uint64_t payloadBytes() const { return m_payloadBytes; }

private:
    template <class Sample>
    bool insertBlocks(qint64 sessionId, std::span<const Sample> samples, QSqlError* error);
    QSqlDatabase& m_db;
    std::optional<QSqlQuery> m_insert;
    SampleBlockEncoder m_encoder;
    std::uint64_t m_payloadBytes = 0;
};

/// Visits the samples of session @p sessionId whose time lies in @p range, in sequence order,
/// decoding only the blocks that overlap it. A damaged block is skipped and added to
/// @p damaged; with @p damaged null the first damaged block throws RecordsError naming it.
/// Throws RecordsError when the database cannot be read.
void forEachStoredSample(Database& db, qint64 sessionId, const SampleTimeRange& range,
                         const std::function<void(const RecordedSample&)>& visit,
                         std::vector<DamagedSampleBlock>* damaged);

/// Every damaged block of session @p sessionId (decodes all of them). Throws RecordsError
/// when the database cannot be read.
std::vector<DamagedSampleBlock> damagedSampleBlocks(Database& db, qint64 sessionId);

/// The step of migration 2 -> 3: converts every row of the row-per-sample table of schema 2
/// into blocks and drops that table, inside the caller's transaction. Reports progress in
/// samples through reportMigrationProgress(). Throws RecordsError (the caller rolls back).
void convertSampleRowsToBlocks(QSqlDatabase& db, bool postgres);

}  // namespace softcpm
