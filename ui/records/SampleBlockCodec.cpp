#include "ui/records/SampleBlockCodec.h"

#include <zstd.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

namespace softcpm {

namespace {

constexpr std::uint8_t kFormat = 1;
constexpr std::uint8_t kModeRaw = 3;
constexpr std::uint8_t kModeOrderMask = 3;
constexpr std::uint8_t kModeMarks = 4;
constexpr int kZstdLevel = 3;
/// Beyond this many resolution steps a value is kept as a raw double (no integer can hold it
/// exactly enough).
constexpr double kMaxQuantised = 4.0e15;

std::uint64_t zigzag(std::int64_t v) {
    return (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63);
}
std::int64_t unzigzag(std::uint64_t u) {
    return static_cast<std::int64_t>(u >> 1) ^ -static_cast<std::int64_t>(u & 1);
}

void putVarint(std::vector<std::uint8_t>& out, std::uint64_t v) {
    while (v >= 0x80) {
        out.push_back(static_cast<std::uint8_t>(v | 0x80));
        v >>= 7;
    }
    out.push_back(static_cast<std::uint8_t>(v));
}

/// Steps per unit (1 / resolution, a whole number for every channel: 1e6, 1e3, ...). Dividing
/// by it on read gives the decimal value exactly rounded (10250 / 1000 = 10.25, where
/// 10250 * 0.001 is one ulp off).
double stepsPerUnit(const SampleChannel& c) {
    return c.resolution > 0.0 ? std::round(1.0 / c.resolution) : 1.0;
}

std::uint8_t nonFiniteClass(double v) {
    if (std::isnan(v)) return 1;
    return v > 0 ? 2 : 3;
}

double nonFiniteValue(std::uint8_t cls) {
    if (cls == 2) return std::numeric_limits<double>::infinity();
    if (cls == 3) return -std::numeric_limits<double>::infinity();
    return std::numeric_limits<double>::quiet_NaN();
}

int bitWidth(std::uint64_t largest) { return std::bit_width(largest); }

/// Reads the body; every read checks the bounds.
class BodyReader {
public:
    BodyReader(const std::uint8_t* data, std::size_t size) : m_p(data), m_end(data + size) {}
    bool byte(std::uint8_t& v) {
        if (m_p >= m_end) return false;
        v = *m_p++;
        return true;
    }
    bool varint(std::uint64_t& v) {
        v = 0;
        for (int shift = 0; shift < 64; shift += 7) {
            std::uint8_t b = 0;
            if (!byte(b)) return false;
            v |= static_cast<std::uint64_t>(b & 0x7f) << shift;
            if ((b & 0x80) == 0) return true;
        }
        return false;
    }
    bool bytes(void* to, std::size_t n) {
        if (static_cast<std::size_t>(m_end - m_p) < n) return false;
        std::memcpy(to, m_p, n);
        m_p += n;
        return true;
    }
    /// @p count values of @p width bits, LSB first.
    bool packed(std::uint64_t* to, std::size_t count, int width) {
        const std::size_t nbytes = (count * static_cast<std::size_t>(width) + 7) / 8;
        if (static_cast<std::size_t>(m_end - m_p) < nbytes) return false;
        std::uint64_t acc = 0;
        int have = 0;
        const std::uint8_t* p = m_p;
        const std::uint64_t mask = width == 64 ? ~0ull : ((1ull << width) - 1);
        for (std::size_t i = 0; i < count; ++i) {
            std::uint64_t v = 0;
            int got = 0;
            while (got < width) {
                if (have == 0) {
                    acc = *p++;
                    have = 8;
                }
                const int take = std::min(width - got, have);
                v |= (acc & ((1ull << take) - 1)) << got;
                acc >>= take;
                have -= take;
                got += take;
            }
            to[i] = v & mask;
        }
        m_p += nbytes;
        return true;
    }
    bool atEnd() const { return m_p == m_end; }

private:
    const std::uint8_t* m_p;
    const std::uint8_t* m_end;
};

/// @p values at @p width bits each, LSB first (the reader's packed()).
void putPacked(std::vector<std::uint8_t>& out, std::span<const std::uint64_t> values, int width) {
    std::uint64_t current = 0;
    int have = 0;
    for (std::uint64_t v : values) {
        for (int left = width; left > 0;) {
            const int take = std::min(8 - have, left);
            current |= (v & ((1ull << take) - 1)) << have;
            v >>= take;
            have += take;
            left -= take;
            if (have == 8) {
                out.push_back(static_cast<std::uint8_t>(current));
                current = 0;
                have = 0;
            }
        }
    }
    if (have > 0) out.push_back(static_cast<std::uint8_t>(current));
}

double channelValue(const SampleChannel& c, const EngineSample& s) { return c.fromEngine(s); }
double channelValue(const SampleChannel& c, const RecordedSample& s) { return c.get(s); }

}  // namespace

double storedValue(const SampleChannel& channel, double value) {
    if (!std::isfinite(value)) return value;
    const double scale = stepsPerUnit(channel);
    const double q = std::nearbyint(value * scale);
    // + 0.0: a value that rounds to -0 is stored as the integer 0 and reads back as +0.
    return std::abs(q) > kMaxQuantised ? value : q / scale + 0.0;
}

// --- encoder --------------------------------------------------------------------------------

SampleBlockEncoder::SampleBlockEncoder() : m_zstd(ZSTD_createCCtx()) {
    ZSTD_CCtx_setParameter(m_zstd, ZSTD_c_compressionLevel, kZstdLevel);
    ZSTD_CCtx_setParameter(m_zstd, ZSTD_c_checksumFlag, 1);
}

SampleBlockEncoder::~SampleBlockEncoder() { ZSTD_freeCCtx(m_zstd); }

QByteArray SampleBlockEncoder::encode(std::span<const EngineSample> samples) {
    return encodeSamples(samples);
}

QByteArray SampleBlockEncoder::encode(std::span<const RecordedSample> samples) {
    return encodeSamples(samples);
}

template <class Sample>
QByteArray SampleBlockEncoder::encodeSamples(std::span<const Sample> samples) {
    m_body.clear();
    m_body.push_back(kFormat);
    m_body.push_back(static_cast<std::uint8_t>(sampleChannels().size()));
    putVarint(m_body, samples.size());
    m_column.resize(samples.size());
    for (const SampleChannel& c : sampleChannels()) {
        for (std::size_t i = 0; i < samples.size(); ++i) {
            m_column[i] = channelValue(c, samples[i]);
        }
        appendColumn(c, m_column);
    }
    return compress();
}

void SampleBlockEncoder::appendColumn(const SampleChannel& channel, std::span<const double> v) {
    const std::size_t n = v.size();
    const double scale = stepsPerUnit(channel);
    m_quantised.resize(n);
    bool raw = false;
    std::size_t nonFinite = 0;
    std::int64_t last = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(v[i])) {
            ++nonFinite;
            m_quantised[i] = last;  // continues the deltas; the mark restores the value
            continue;
        }
        const double q = std::nearbyint(v[i] * scale);
        if (std::abs(q) > kMaxQuantised) {
            raw = true;
            break;
        }
        m_quantised[i] = last = static_cast<std::int64_t>(q);
    }
    if (raw) {
        m_body.push_back(kModeRaw);
        for (const double x : v) {
            // Each value as a quantised block would give it back, where it can.
            const auto bits = std::bit_cast<std::uint64_t>(storedValue(channel, x));
            for (int b = 0; b < 8; ++b)
                m_body.push_back(static_cast<std::uint8_t>(bits >> (8 * b)));
        }
        return;
    }
    // The order whose residuals need the fewest bits.
    int bestOrder = 0;
    int bestWidth = 65;
    for (int order = 0; order <= 2; ++order) {
        if (static_cast<std::size_t>(order) >= n && order > 0) break;
        std::uint64_t largest = 0;
        for (std::size_t i = static_cast<std::size_t>(order == 0 ? 1 : order); i < n; ++i) {
            std::int64_t r = 0;
            if (order == 0) {
                r = m_quantised[i] - m_quantised[0];
            } else if (order == 1) {
                r = m_quantised[i] - m_quantised[i - 1];
            } else {
                r = (m_quantised[i] - m_quantised[i - 1]) -
                    (m_quantised[i - 1] - m_quantised[i - 2]);
            }
            largest = std::max(largest, zigzag(r));
        }
        const int width = bitWidth(largest);
        if (width < bestWidth) {
            bestWidth = width;
            bestOrder = order;
        }
    }
    m_body.push_back(static_cast<std::uint8_t>(bestOrder | (nonFinite > 0 ? kModeMarks : 0)));
    if (nonFinite > 0) {
        putVarint(m_body, nonFinite);
        std::size_t previous = 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (!std::isfinite(v[i])) {
                putVarint(m_body, i - previous);
                m_body.push_back(nonFiniteClass(v[i]));
                previous = i;
            }
        }
    }
    putVarint(m_body, zigzag(m_quantised[0]));
    std::size_t first = 1;
    if (bestOrder == 2) {
        putVarint(m_body, zigzag(n > 1 ? m_quantised[1] - m_quantised[0] : 0));
        first = 2;
    }
    m_body.push_back(static_cast<std::uint8_t>(bestWidth));
    m_residuals.clear();
    for (std::size_t i = first; i < n; ++i) {
        std::int64_t r = 0;
        if (bestOrder == 0) {
            r = m_quantised[i] - m_quantised[0];
        } else if (bestOrder == 1) {
            r = m_quantised[i] - m_quantised[i - 1];
        } else {
            r = (m_quantised[i] - m_quantised[i - 1]) - (m_quantised[i - 1] - m_quantised[i - 2]);
        }
        m_residuals.push_back(zigzag(r));
    }
    putPacked(m_body, m_residuals, bestWidth);
}

QByteArray SampleBlockEncoder::compress() {
    QByteArray out;
    out.resize(static_cast<qsizetype>(ZSTD_compressBound(m_body.size())));
    const std::size_t size = ZSTD_compress2(
        m_zstd, out.data(), static_cast<std::size_t>(out.size()), m_body.data(), m_body.size());
    if (ZSTD_isError(size)) {
        // Only an allocation failure gets here; the caller's batch fails like a full disk.
        throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(size));
    }
    out.resize(static_cast<qsizetype>(size));
    return out;
}

// --- decoder --------------------------------------------------------------------------------

SampleBlockDecoder::SampleBlockDecoder() : m_zstd(ZSTD_createDCtx()) {}

SampleBlockDecoder::~SampleBlockDecoder() { ZSTD_freeDCtx(m_zstd); }

bool SampleBlockDecoder::decode(int encoding, const QByteArray& payload,
                                std::vector<RecordedSample>& out, QString* why) {
    out.clear();
    auto damaged = [&](const QString& text) {
        out.clear();
        if (why != nullptr) *why = text;
        return false;
    };
    if (encoding != kSampleBlockEncodingZstdV1) {
        return damaged(QStringLiteral("unknown encoding %1").arg(encoding));
    }
    const unsigned long long expected =
        ZSTD_getFrameContentSize(payload.constData(), static_cast<std::size_t>(payload.size()));
    if (expected == ZSTD_CONTENTSIZE_ERROR || expected == ZSTD_CONTENTSIZE_UNKNOWN ||
        expected > (64u << 20)) {
        return damaged(QStringLiteral("not a zstd frame"));
    }
    m_body.resize(static_cast<std::size_t>(expected));
    const std::size_t size =
        ZSTD_decompressDCtx(m_zstd, m_body.data(), m_body.size(), payload.constData(),
                            static_cast<std::size_t>(payload.size()));
    if (ZSTD_isError(size) || size != expected) {
        return damaged(QStringLiteral("zstd: %1")
                           .arg(QString::fromLatin1(ZSTD_isError(size) ? ZSTD_getErrorName(size)
                                                                       : "size mismatch")));
    }
    BodyReader r(m_body.data(), m_body.size());
    std::uint8_t format = 0;
    std::uint8_t channelCount = 0;
    std::uint64_t n = 0;
    if (!r.byte(format) || format != kFormat)
        return damaged(QStringLiteral("unknown block format"));
    if (!r.byte(channelCount) || !r.varint(n) || n == 0 || n > (1u << 20)) {
        return damaged(QStringLiteral("bad block header"));
    }
    const std::span<const SampleChannel> channels = sampleChannels();
    if (channelCount > channels.size()) {
        return damaged(QStringLiteral("block has %1 channels, this program knows %2")
                           .arg(channelCount)
                           .arg(channels.size()));
    }
    out.resize(static_cast<std::size_t>(n));
    std::vector<std::uint64_t> residuals(static_cast<std::size_t>(n));
    std::vector<std::int64_t> q(static_cast<std::size_t>(n));
    for (std::size_t ci = 0; ci < channels.size(); ++ci) {
        const SampleChannel& c = channels[ci];
        // A channel the block does not have (written before it was added): NaN, or 0 for the
        // whole-number channels.
        m_column.assign(static_cast<std::size_t>(n), c.type == SampleValueType::Real
                                                         ? std::numeric_limits<double>::quiet_NaN()
                                                         : 0.0);
        if (ci < channelCount) {
            const QString where =
                QStringLiteral("channel %1 (%2)")
                    .arg(ci)
                    .arg(QString::fromLatin1(c.name.data(), static_cast<qsizetype>(c.name.size())));
            std::uint8_t mode = 0;
            if (!r.byte(mode)) return damaged(QStringLiteral("truncated at ") + where);
            if (mode == kModeRaw) {
                for (std::size_t i = 0; i < n; ++i) {
                    std::uint8_t bytes[8];
                    if (!r.bytes(bytes, 8)) return damaged(QStringLiteral("truncated ") + where);
                    std::uint64_t bits = 0;
                    for (int b = 0; b < 8; ++b)
                        bits |= static_cast<std::uint64_t>(bytes[b]) << (8 * b);
                    m_column[i] = std::bit_cast<double>(bits);
                }
            } else {
                const int order = mode & kModeOrderMask;
                std::vector<std::pair<std::size_t, std::uint8_t>> marks;
                if ((mode & kModeMarks) != 0) {
                    std::uint64_t k = 0;
                    if (!r.varint(k) || k > n)
                        return damaged(QStringLiteral("bad marks in ") + where);
                    std::size_t index = 0;
                    for (std::uint64_t m = 0; m < k; ++m) {
                        std::uint64_t stepIndex = 0;
                        std::uint8_t cls = 0;
                        if (!r.varint(stepIndex) || !r.byte(cls) || index + stepIndex >= n) {
                            return damaged(QStringLiteral("bad marks in ") + where);
                        }
                        index += static_cast<std::size_t>(stepIndex);
                        marks.emplace_back(index, cls);
                    }
                }
                std::uint64_t q0 = 0;
                std::uint64_t d0 = 0;
                std::uint8_t width = 0;
                if (!r.varint(q0) || (order == 2 && !r.varint(d0)) || !r.byte(width) ||
                    width > 64) {
                    return damaged(QStringLiteral("truncated ") + where);
                }
                const std::size_t first = order == 2 ? std::min<std::size_t>(2, n) : 1;
                const std::size_t count = n - std::min<std::size_t>(first, n);
                if (width == 0) {
                    std::fill(residuals.begin(), residuals.end(), 0);
                } else if (!r.packed(residuals.data(), count, width)) {
                    return damaged(QStringLiteral("truncated ") + where);
                }
                q[0] = unzigzag(q0);
                if (order == 2 && n > 1) q[1] = q[0] + unzigzag(d0);
                for (std::size_t i = first, j = 0; i < n; ++i, ++j) {
                    const std::int64_t res = unzigzag(residuals[j]);
                    if (order == 0) {
                        q[i] = q[0] + res;
                    } else if (order == 1) {
                        q[i] = q[i - 1] + res;
                    } else {
                        q[i] = 2 * q[i - 1] - q[i - 2] + res;
                    }
                }
                const double scale = stepsPerUnit(c);
                for (std::size_t i = 0; i < n; ++i) m_column[i] = static_cast<double>(q[i]) / scale;
                for (const auto& [index, cls] : marks) m_column[index] = nonFiniteValue(cls);
            }
        }
        for (std::size_t i = 0; i < n; ++i) c.set(out[i], m_column[i]);
    }
    if (!r.atEnd()) return damaged(QStringLiteral("trailing bytes after the last channel"));
    return true;
}

}  // namespace softcpm
