#include "ui/RingSeriesData.h"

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
}

void RingSeriesData::clearVisibleRange() { m_hasRange = false; }

std::uint64_t RingSeriesData::sliceBegin() const {
    return m_hasRange ? std::clamp(m_rangeBegin, m_first, m_next) : m_first;
}

std::uint64_t RingSeriesData::sliceEnd() const {
    return m_hasRange ? std::clamp(m_rangeEnd, sliceBegin(), m_next) : m_next;
}

std::size_t RingSeriesData::size() const {
    return static_cast<std::size_t>(sliceEnd() - sliceBegin());
}

QPointF RingSeriesData::sample(std::size_t i) const { return at(sliceBegin() + i); }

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
