#include "ui/RingSeriesData.h"

#include <qwt_scale_map.h>

#include <QtMath>

#include <algorithm>
#include <cmath>
#include <limits>

namespace softcpm {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

RingSeriesData::RingSeriesData(std::size_t capacity)
    : m_points(std::max<std::size_t>(capacity, 1U)),
      // Enough blocks for every block that can overlap the ring, plus the one being filled.
      m_blocks(std::max<std::size_t>(capacity, 1U) / kBlockSize + 2, Block{kInfinity, -kInfinity}) {
}

void RingSeriesData::append(QPointF point) {
    if (m_next - m_first == m_points.size()) {
        ++m_first;  // drop the oldest
    }
    const std::uint64_t index = m_next++;
    m_points[index % m_points.size()] = point;
    Block& block = m_blocks[(index / kBlockSize) % m_blocks.size()];
    if (index % kBlockSize == 0) {
        block = Block{kInfinity, -kInfinity};
    }
    const double y = point.y();
    if (!std::isnan(y)) {
        block.minY = std::min(block.minY, y);
        block.maxY = std::max(block.maxY, y);
    }
}

void RingSeriesData::clear() {
    m_decimatedActive = false;
    m_first = m_next;
    m_base = m_next;
    m_hasRange = false;
}

std::uint64_t RingSeriesData::lowerBound(double x) const {
    std::uint64_t low = m_first;
    std::uint64_t high = m_next;
    while (low < high) {
        const std::uint64_t middle = low + (high - low) / 2;
        if (at(middle).x() < x) {
            low = middle + 1;
        } else {
            high = middle;
        }
    }
    return low;
}

void RingSeriesData::setVisibleRange(double x0, double x1) {
    if (x1 < x0) {
        std::swap(x0, x1);
    }
    std::uint64_t begin = lowerBound(x0);
    if (begin > m_first) {
        --begin;  // the point left of the edge, so the line enters the plot
    }
    // First point with x > x1, then one more so the line leaves the plot.
    std::uint64_t low = begin;
    std::uint64_t high = m_next;
    while (low < high) {
        const std::uint64_t middle = low + (high - low) / 2;
        if (at(middle).x() <= x1) {
            low = middle + 1;
        } else {
            high = middle;
        }
    }
    m_rangeBegin = begin;
    m_rangeEnd = std::min(low + 1, m_next);
    m_hasRange = true;
    m_decimatedActive = false;
}

void RingSeriesData::clearVisibleRange() {
    m_hasRange = false;
    m_decimatedActive = false;
}

void RingSeriesData::decimateForPixels(const QwtScaleMap& xMap) {
    m_decimatedActive = false;  // sliceBegin()/sliceEnd() and at() below read the ring
    m_decimated.clear();
    const std::uint64_t begin = sliceBegin();
    const std::uint64_t end = sliceEnd();

    // The column being collected: its pixel and the sequence numbers of its four points.
    bool open = false;
    int column = 0;
    std::uint64_t first = 0;
    std::uint64_t lowest = 0;
    std::uint64_t highest = 0;
    std::uint64_t last = 0;
    double lowestY = 0.0;
    double highestY = 0.0;
    // qRound(p) stays at column c for c - 0.5 <= p < c + 0.5 when p >= 0; on an increasing
    // map, the x of p = c + 0.5, less a margin for the inverse's rounding error, bounds the
    // points that need no mapping. Points at or past it are mapped and rounded exactly.
    double sameColumnBelow = -kInfinity;
    const bool increasing =
        xMap.p2() > xMap.p1() && xMap.s2() > xMap.s1() && xMap.transformation() == nullptr;
    auto columnEnd = [&](int pixel) {
        if (!increasing || pixel < 0) {
            return -kInfinity;  // always map exactly
        }
        const double edge = xMap.invTransform(pixel + 0.5);
        return edge - std::abs(edge) * 1e-9 - 1e-9 * std::abs(xMap.sDist());
    };
    auto flush = [&] {
        if (!open) {
            return;
        }
        m_decimated.push_back(at(first));
        const std::uint64_t earlier = std::min(lowest, highest);
        const std::uint64_t later = std::max(lowest, highest);
        if (earlier != first && earlier != last) {
            m_decimated.push_back(at(earlier));
        }
        if (later != earlier && later != first && later != last) {
            m_decimated.push_back(at(later));
        }
        if (last != first) {
            m_decimated.push_back(at(last));
        }
        open = false;
    };

    // The ring holds the slice in at most two contiguous runs; walk them without a modulo.
    const std::size_t capacity = m_points.size();
    std::uint64_t sequence = begin;
    while (sequence < end) {
        const std::size_t offset = static_cast<std::size_t>(sequence % capacity);
        const std::size_t runLength =
            static_cast<std::size_t>(std::min<std::uint64_t>(end - sequence, capacity - offset));
        const QPointF* points = m_points.data() + offset;
        for (std::size_t i = 0; i < runLength; ++i, ++sequence) {
            const double y = points[i].y();
            if (std::isnan(y)) {
                flush();
                m_decimated.push_back(points[i]);
                continue;
            }
            const double x = points[i].x();
            // Below sameColumnBelow a point surely rounds into the open column: no mapping.
            const int pixel = (open && x < sameColumnBelow) ? column : qRound(xMap.transform(x));
            if (open && pixel == column) {
                if (y < lowestY) {
                    lowest = sequence;
                    lowestY = y;
                } else if (y > highestY) {
                    highest = sequence;
                    highestY = y;
                }
                last = sequence;
                continue;
            }
            flush();
            open = true;
            column = pixel;
            first = lowest = highest = last = sequence;
            lowestY = highestY = y;
            sameColumnBelow = columnEnd(pixel);
        }
    }
    flush();
    m_decimatedActive = true;
}

std::uint64_t RingSeriesData::sliceBegin() const {
    return m_hasRange ? std::clamp(m_rangeBegin, m_first, m_next) : m_first;
}

std::uint64_t RingSeriesData::sliceEnd() const {
    return m_hasRange ? std::clamp(m_rangeEnd, sliceBegin(), m_next) : m_next;
}

std::size_t RingSeriesData::size() const {
    if (m_decimatedActive) {
        return m_decimated.size();
    }
    return static_cast<std::size_t>(sliceEnd() - sliceBegin());
}

QPointF RingSeriesData::sample(std::size_t i) const {
    return m_decimatedActive ? m_decimated[i] : at(sliceBegin() + i);
}

QRectF RingSeriesData::boundingRect() const {
    const std::uint64_t begin = sliceBegin();
    const std::uint64_t end = sliceEnd();
    if (begin == end) {
        return {0.0, 0.0, -1.0, -1.0};
    }
    double minY = kInfinity;
    double maxY = -kInfinity;
    auto scan = [&](std::uint64_t from, std::uint64_t to) {
        for (std::uint64_t i = from; i < to; ++i) {
            const double y = at(i).y();
            if (!std::isnan(y)) {
                minY = std::min(minY, y);
                maxY = std::max(maxY, y);
            }
        }
    };
    // Partial blocks at both ends point by point, whole blocks from their summaries.
    const std::uint64_t firstWhole = (begin + kBlockSize - 1) / kBlockSize * kBlockSize;
    const std::uint64_t endWhole = end / kBlockSize * kBlockSize;
    if (firstWhole >= endWhole) {
        scan(begin, end);
    } else {
        scan(begin, firstWhole);
        for (std::uint64_t b = firstWhole; b < endWhole; b += kBlockSize) {
            const Block& block = m_blocks[(b / kBlockSize) % m_blocks.size()];
            minY = std::min(minY, block.minY);
            maxY = std::max(maxY, block.maxY);
        }
        scan(endWhole, end);
    }
    if (minY > maxY) {
        return {0.0, 0.0, -1.0, -1.0};  // only NaN values
    }
    const double x0 = at(begin).x();
    const double x1 = at(end - 1).x();
    return {QPointF(x0, minY), QPointF(x1, maxY)};
}

double RingSeriesData::valueNear(double x, double tolerance) const {
    if (m_first == m_next || std::isnan(x)) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    if (x < at(m_first).x() - tolerance || x > at(m_next - 1).x() + tolerance) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    const std::uint64_t after = lowerBound(x);
    if (after == m_next) {
        return at(m_next - 1).y();
    }
    if (after == m_first) {
        return at(m_first).y();
    }
    const QPointF& right = at(after);
    const QPointF& left = at(after - 1);
    return (x - left.x() <= right.x() - x) ? left.y() : right.y();
}

}  // namespace softcpm
