#pragma once
/// @file LivePlot.h
/// A Qwt plot of live 1 kHz data that scrolls over a selectable time window, can be frozen for
/// inspection (zoom, pan) while data keeps arriving, and shows a cursor readout, limit lines
/// and event markers.

#include <qwt_plot.h>

#include <QColor>
#include <QString>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <initializer_list>
#include <span>
#include <vector>

class QwtPlotCurve;
class QwtPlotMarker;
class QwtPlotPanner;
class QwtPlotPicker;
class QwtPlotZoomer;

namespace softcpm {

class RingSeriesData;

/// A horizontal line across the plot, e.g. a prescribed range limit.
struct LimitLine {
    double value = 0.0;
    QString label;
    QColor color = Qt::darkRed;
    Qt::PenStyle style = Qt::DashLine;
    /// Where the label sits on the line; two lines at the same value need different corners.
    Qt::Alignment labelAlignment = Qt::AlignLeft | Qt::AlignTop;
};

/// Scrolling time plot. The x axis shows the newest windowS() seconds (0..windowS() until that
/// much data has arrived); every curve keeps its newest capacity() points in a RingSeriesData
/// and draws only the points inside the visible time range, reduced to the first, lowest,
/// highest and last point of each pixel column (RingSeriesData::decimateForPixels()), then
/// filtered with QwtPlotCurve::FilterPointsAggressive. All curves share the time stamps:
/// append() takes one value per curve.
///
/// Frozen (setFrozen()), the x range stops moving while append() keeps filling the rings; the
/// rubber band zooms (left drag; right click back to the frozen view) and Shift + left drag
/// pans. Unfreezing jumps to the newest data. Points older than capacity() leave the ring even
/// while frozen, so a frozen view keeps its data for capacity / rate - windowS() seconds.
///
/// The y axis is fixed (setFixedYRange()) or symmetric about zero in 1-2-5 steps
/// (setSymmetricAutoYRange()); setAutoscale(true) overrides both with the visible data's range.
///
/// Vertical event markers (addEventMarker()) are bounded: beyond maxEventMarkers() the oldest
/// is removed, so nothing grows with the session's length.
///
/// GUI thread only.
class LivePlot final : public QwtPlot {
    Q_OBJECT

public:
    static constexpr std::size_t kMaxEventMarkers = 200;

    /// A plot titled @p title with @p yAxisTitle on the left axis, showing the newest
    /// @p windowS seconds; each curve holds at most @p capacity points (choose at least the
    /// longest window times the sample rate). GUI thread.
    LivePlot(const QString& title, const QString& yAxisTitle, double windowS, std::size_t capacity,
             QWidget* parent = nullptr);
    ~LivePlot() override;

    /// Adds a curve and returns its index (0, 1, ...); add all curves before the first append().
    /// Dashed curves are drawn above solid ones. Keep @p width at 1 for dense live data: Qt
    /// strokes wider pens as filled paths, about 15x slower on 1 kHz curves. GUI thread.
    int addCurve(const QString& title, const QColor& color, double width = 1.5,
                 bool dashed = false);
    /// Renames curve @p index (language change). GUI thread.
    void setCurveTitle(int index, const QString& title);
    int curveCount() const { return static_cast<int>(m_curves.size()); }
    /// The ring of curve @p index (tests, benchmarks). GUI thread.
    const RingSeriesData& curveData(int index) const { return *m_curves.at(index).data; }

    /// Sets the plot and y axis titles (language change). @p yAxisShortTitle (the unit, say)
    /// takes the place of @p yAxisTitle while the plot is too short to show it uncut. GUI thread.
    void setTitles(const QString& title, const QString& yAxisTitle,
                   const QString& yAxisShortTitle = QString());
    /// The y axis title on show: the full one, or the short one on a short plot. GUI thread.
    QString shownYAxisTitle() const;
    /// Shows the x axis title ("Time (s)") and tick labels; stacked plots show them on the
    /// bottom one only. GUI thread.
    void setTimeAxisTitleVisible(bool visible);
    /// Unit appended to values in the cursor readout, e.g. "°" or " bar". GUI thread.
    void setValueUnit(const QString& unit) { m_valueUnit = unit; }

    /// Shows a legend with line samples inside the canvas at @p alignment (top right unless a
    /// limit line's label sits there). GUI thread.
    void showLegend(Qt::Alignment alignment = Qt::AlignTop | Qt::AlignRight);

    /// Fixes the y axis to [@p minimum, @p maximum] with major ticks every @p step (0: Qwt
    /// chooses), when autoscale is off. GUI thread.
    void setFixedYRange(double minimum, double maximum, double step = 0.0);

    /// Makes the y axis [-h, h] with h the smallest 1-2-5 step >= max(|y|) over the visible
    /// data, and at least @p minimumHalfSpan (when autoscale is off). GUI thread.
    void setSymmetricAutoYRange(double minimumHalfSpan);

    /// On: the y axis follows the visible data's minimum and maximum (nice bounds); off: the
    /// fixed or symmetric range set before. GUI thread.
    void setAutoscale(bool on);
    bool autoscale() const { return m_autoscale; }

    /// Appends one time step: time @p tS (not decreasing) and one value per curve, in the
    /// order of addCurve(); missing values are not plotted, extra ones ignored. GUI thread.
    void append(double tS, std::initializer_list<double> values);
    /// The same for a run of values (curve i gets values[i]). GUI thread.
    void append(double tS, std::span<const double> values);

    /// Forgets all points and event markers and unfreezes (a new session starts at t = 0).
    /// Limit lines stay. GUI thread.
    void clear();

    /// Moves the time window to the newest data, rescales y and replots; does nothing while
    /// frozen. Call once per GUI frame after appending. GUI thread.
    void refresh();

    /// Changes the visible time span. Live: the window ends at the newest data; frozen: it ends
    /// where the frozen view ends. GUI thread.
    void setWindowS(double windowS);
    /// Length of the visible time window in seconds. GUI thread.
    double windowS() const { return m_windowS; }

    /// Freezes or unfreezes the view (see the class comment). GUI thread.
    void setFrozen(bool frozen);
    bool isFrozen() const { return m_frozen; }

    /// Shows [@p t0, @p t1] on the time axis while frozen (stacked plots follow each other's
    /// zoom and pan through this); ignored when live. GUI thread.
    void showTimeRange(double t0, double t1);
    /// The time range on the x axis now. GUI thread.
    double visibleTimeFrom() const;
    double visibleTimeTo() const;

    /// Replaces the horizontal lines. GUI thread.
    void setLimitLines(const std::vector<LimitLine>& lines);
    /// y of each horizontal line, in the order given. GUI thread.
    std::vector<double> limitLineValues() const;

    /// A vertical line at @p tS with @p label (drawn when event labels are on) and @p tag (the
    /// caller's code for the kind of event, used by relabelEventMarkers()). Removes the oldest
    /// marker beyond maxEventMarkers(). GUI thread.
    void addEventMarker(double tS, const QString& label, const QColor& color, int tag = 0);
    /// Gives each marker the label @p labelForTag(tag) (language change). GUI thread.
    void relabelEventMarkers(const std::function<QString(int)>& labelForTag);
    /// Draws the markers' labels (on the top plot of a stack). GUI thread.
    void setEventLabelsVisible(bool visible);
    std::size_t maxEventMarkers() const { return kMaxEventMarkers; }
    std::size_t eventMarkerCount() const { return m_eventMarkers.size(); }
    /// Time of each marker, oldest first. GUI thread.
    std::vector<double> eventMarkerTimes() const;

    /// The cursor readout at time @p tS: "t = 12.35 s" and, per visible curve, its title and
    /// the value of the sample nearest to @p tS ("—" where there is none). GUI thread.
    QString readoutText(double tS) const;

    /// Time steps appended since construction or the last clear(). GUI thread.
    std::uint64_t plottedSampleCount() const { return m_appended; }
    /// Newest time appended. GUI thread.
    double latestTimeS() const { return m_latestTimeS; }

    /// Per-pixel-column decimation of the curves when drawing the canvas (on by default; off
    /// draws every visible point, for comparisons in tests and benchmarks). GUI thread.
    void setDecimation(bool on) { m_decimation = on; }
    bool decimation() const { return m_decimation; }

    /// Draws the canvas with Qwt's polyline splitting off, so dashed curves stay dashed (Qwt
    /// splits wide polylines into 6-point pieces that would each restart the dash pattern on
    /// 1 kHz data), after restricting each ring to the visible time range and decimating it for
    /// this canvas's pixel columns. GUI thread.
    void drawCanvas(QPainter* painter) override;

signals:
    /// The user zoomed or panned this plot to [@p t0, @p t1] (frozen only).
    void timeRangeChangedByUser(double t0, double t1);

protected:
    void changeEvent(QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    void retranslateUi();
    /// Fewer y labels and the short y title on a short plot, so that neither overlaps nor is cut.
    void fitAxesToHeight();
    void updateYScale(bool force = false);
    void applyLiveTimeRange();
    void emitUserTimeRange();

    struct Curve {
        QwtPlotCurve* curve = nullptr;   ///< owned by the plot
        RingSeriesData* data = nullptr;  ///< owned by the curve
    };
    struct EventMarker {
        QwtPlotMarker* marker = nullptr;  ///< owned by the plot while attached
        QString label;
        int tag = 0;
    };

    double m_windowS;
    std::size_t m_capacity;
    std::vector<Curve> m_curves;
    std::vector<QwtPlotMarker*> m_limitLines;
    std::deque<EventMarker> m_eventMarkers;
    bool m_eventLabels = true;
    bool m_timeAxisTitle = true;
    QString m_yAxisTitle;
    QString m_yAxisShortTitle;
    bool m_yAxisTitleShort = false;
    int m_maxMajorY = 5;
    QString m_valueUnit;
    std::uint64_t m_appended = 0;
    double m_latestTimeS = 0.0;
    bool m_symmetricY = false;
    bool m_autoscale = false;
    double m_fixedMin = -1.0;
    double m_fixedMax = 1.0;
    double m_fixedStep = 0.0;
    double m_minimumHalfSpan = 1.0;
    bool m_frozen = false;
    bool m_decimation = true;
    QwtPlotZoomer* m_zoomer = nullptr;   ///< owned by the canvas
    QwtPlotPanner* m_panner = nullptr;   ///< owned by the canvas
    QwtPlotPicker* m_readout = nullptr;  ///< owned by the canvas
};

}  // namespace softcpm
