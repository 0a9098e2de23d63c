#pragma once
/// @file SampleBlockCodec.h
/// A block of consecutive samples (about 100 ms) as one compressed column chunk: the storage
/// unit of the sample_blocks table (schema 3). Each channel of the sample schema
/// (SampleSchema.h) is quantised at its resolution, delta-coded (order 0, 1 or 2, whichever
/// needs the fewest bits in this block), bit-packed at the width its largest residual needs,
/// and the whole block is compressed with zstd with a content checksum, so a damaged block is
/// found on read and reported instead of decoded into wrong numbers.
///
/// Body layout before zstd (little-endian, varints are LEB128, signed ones zigzag):
///   u8 format (1), u8 channel count, varint sample count n,
///   per channel: u8 mode (bits 0-1: delta order 0/1/2, 3 = raw float64; bit 2: non-finite
///   marks follow), [marks: varint k, k x (varint index step, u8 class 1 NaN 2 +inf 3 -inf)],
///   raw: n x f64; else: svarint q0, [order 2: svarint d0], u8 width, packed residuals.
/// A block written with fewer channels than the schema has now decodes with the missing
/// channels NaN (channels are only ever added at the end of the table).
///
/// Thread: an encoder or decoder belongs to one thread (it keeps reusable buffers).

#include <QByteArray>
#include <QString>
#include <cstdint>
#include <span>
#include <vector>

#include "ui/records/SampleSchema.h"

struct ZSTD_CCtx_s;
struct ZSTD_DCtx_s;

namespace softcpm {

/// @p value as a stored block gives it back: rounded to @p channel's resolution (NaN, the
/// infinities and values beyond 4e15 steps unchanged). toRecordedSample() applies it too, so a
/// sample written straight from the engine (softcpm-cli session --out) and the same sample
/// read from the database are the same numbers. Any thread.
double storedValue(const SampleChannel& channel, double value);

/// The encoding column of sample_blocks: what the payload is.
constexpr int kSampleBlockEncodingZstdV1 = 1;

class SampleBlockEncoder {
public:
    SampleBlockEncoder();
    ~SampleBlockEncoder();
    SampleBlockEncoder(const SampleBlockEncoder&) = delete;
    SampleBlockEncoder& operator=(const SampleBlockEncoder&) = delete;

    /// The compressed block of @p samples (at least one). Owner thread.
    QByteArray encode(std::span<const EngineSample> samples);
    QByteArray encode(std::span<const RecordedSample> samples);

private:
    template <class Sample>
    QByteArray encodeSamples(std::span<const Sample> samples);
    void appendColumn(const SampleChannel& channel, std::span<const double> values);
    QByteArray compress();

    ZSTD_CCtx_s* m_zstd = nullptr;
    std::vector<double> m_column;
    std::vector<std::int64_t> m_quantised;
    std::vector<std::uint64_t> m_residuals;
    std::vector<std::uint8_t> m_body;
};

class SampleBlockDecoder {
public:
    SampleBlockDecoder();
    ~SampleBlockDecoder();
    SampleBlockDecoder(const SampleBlockDecoder&) = delete;
    SampleBlockDecoder& operator=(const SampleBlockDecoder&) = delete;

    /// Decodes @p payload (of encoding @p encoding) into @p out (replaced). False with @p why
    /// ("checksum mismatch", "truncated channel 4", ...) when the block is damaged; @p out is
    /// then empty. Owner thread.
    bool decode(int encoding, const QByteArray& payload, std::vector<RecordedSample>& out,
                QString* why);

private:
    ZSTD_DCtx_s* m_zstd = nullptr;
    std::vector<std::uint8_t> m_body;
    std::vector<double> m_column;
};

}  // namespace softcpm
