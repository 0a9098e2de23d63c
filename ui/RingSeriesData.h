#pragma once
/// @file RingSeriesData.h
/// Bounded series of points for live Qwt curves: the newest N points of a time series.

#include <qwt_series_data.h>

class QwtScaleMap;

#include <QPointF>
#include <QRectF>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace softcpm {

/// The newest capacity() points of a curve, oldest first, in a fixed ring; appending when full
/// drops the oldest point. append() is O(1) and never allocates after construction, so memory
/// and per-point cost do not grow with the session's length.
///
/// A visible time range (setVisibleRange()) restricts what the curve sees through size() and
/// sample() to the points inside it plus one on either side, so a plot showing 5 s of a 60 s
/// ring draws 5 s of points. boundingRect() covers the same slice; its y range comes from
/// per-block minima and maxima (blocks of kBlockSize points, updated on append), so it costs
/// O(slice / kBlockSize + kBlockSize) instead of a scan of every point.
///
/// For drawing, decimateForPixels() reduces the visible slice further to what the canvas can
/// show: per pixel column the first, lowest, highest and last point (M4). A 1 px line through
/// these covers the same pixels as one through every point, at a few points per column instead
/// of 20-40 (a 30 s window of 1 kHz data on a 1 600 px canvas).
///
/// x must not decrease (a time axis). GUI thread only (like the QwtPlotCurve that owns it).
class RingSeriesData final : public QwtSeriesData<QPointF> {
public:
    static constexpr std::size_t kBlockSize = 64;

    /// Reserves @p capacity points (at least 1). GUI thread.
    explicit RingSeriesData(std::size_t capacity);

    /// Appends a point, dropping the oldest when full. @p x must be >= the previous point's x;
    /// NaN y values are stored (the curve shows a gap) but ignored by boundingRect(). GUI thread.
    void append(QPointF point);

    /// Removes every point (keeps the storage) and the visible range. GUI thread.
    void clear();

    /// Shows only the points with x in [@p x0, @p x1], plus the nearest one outside on each
    /// side so the line reaches the plot's edges. O(log n). GUI thread.
    void setVisibleRange(double x0, double x1);
    /// Shows every point held again. GUI thread.
    void clearVisibleRange();

    /// Until clearDecimation() or the next setVisibleRange(), size() and sample() serve the
    /// visible slice reduced per pixel column of @p xMap (x mapped and rounded to an integer
    /// the way QwtPlotCurve maps points for an unantialiased curve): each column's first,
    /// lowest, highest and last point in time order, each point at most once. A NaN y ends the
    /// column and is kept as it is. O(slice) with no allocation once the output buffer has
    /// grown to the canvas width. GUI thread.
    void decimateForPixels(const QwtScaleMap& xMap);
    /// Serves the whole visible slice again. GUI thread.
    void clearDecimation() { m_decimatedActive = false; }
    /// Whether size() and sample() serve the decimated points. GUI thread.
    bool isDecimated() const { return m_decimatedActive; }

    /// Number of points in the visible slice (all points when no range is set), or of the
    /// decimated points while decimated. GUI thread.
    std::size_t size() const override;

    /// The i-th oldest point of the visible slice (or of the decimated points), 0 <= i < size().
    /// GUI thread.
    QPointF sample(std::size_t i) const override;

    /// Smallest rectangle containing every non-NaN point of the visible slice, or an invalid
    /// QRectF(0, 0, -1, -1) when there is none. GUI thread.
    QRectF boundingRect() const override;

    /// Number of points held, 0..capacity(), whatever the visible range. GUI thread.
    std::size_t heldCount() const { return static_cast<std::size_t>(m_next - m_first); }

    /// Maximum number of points. GUI thread.
    std::size_t capacity() const { return m_points.size(); }

    /// Points appended since construction or the last clear(), including dropped ones.
    /// GUI thread.
    std::uint64_t appendedCount() const { return m_next - m_base; }

    /// y of the held point whose x is nearest to @p x; NaN when nothing is held or @p x lies
    /// more than @p tolerance outside the held x range. O(log n). GUI thread.
    double valueNear(double x, double tolerance) const;

private:
    struct Block {
        double minY;
        double maxY;
    };

    const QPointF& at(std::uint64_t sequence) const { return m_points[sequence % m_points.size()]; }
    /// First held sequence number whose x >= @p x (m_next when none).
    std::uint64_t lowerBound(double x) const;
    std::uint64_t sliceBegin() const;
    std::uint64_t sliceEnd() const;

    std::vector<QPointF> m_points;
    std::vector<Block> m_blocks;  ///< y range of each block of kBlockSize sequence numbers
    std::uint64_t m_first = 0;    ///< sequence number of the oldest point held
    std::uint64_t m_next = 0;     ///< sequence number the next point gets
    std::uint64_t m_base = 0;     ///< m_first at the last clear(), for appendedCount()
    bool m_hasRange = false;
    std::uint64_t m_rangeBegin = 0;  ///< visible slice [m_rangeBegin, m_rangeEnd) when m_hasRange
    std::uint64_t m_rangeEnd = 0;
    std::vector<QPointF> m_decimated;  ///< decimateForPixels() output; keeps its capacity
    bool m_decimatedActive = false;
};

}  // namespace softcpm
