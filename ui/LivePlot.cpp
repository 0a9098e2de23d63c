#include "ui/LivePlot.h"

#include <qwt_painter.h>
#include <qwt_picker_machine.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_legenditem.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_picker.h>
#include <qwt_plot_zoomer.h>
#include <qwt_scale_div.h>
#include <qwt_scale_draw.h>
#include <qwt_scale_engine.h>
#include <qwt_scale_map.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>

#include <QEvent>
#include <QFontMetrics>
#include <QLocale>
#include <QPainter>
#include <QPen>
#include <QResizeEvent>
#include <QStringList>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ui/RingSeriesData.h"

namespace softcpm {

namespace {

/// Smallest 1-2-5 step (..., 0.5, 1, 2, 5, 10, ...) that is >= @p value (> 0).
double niceCeiling(double value) {
    const double decade = std::pow(10.0, std::floor(std::log10(value)));
    for (const double mantissa : {1.0, 2.0, 5.0, 10.0}) {
        if (mantissa * decade >= value * (1.0 - 1e-12)) {
            return mantissa * decade;
        }
    }
    return 10.0 * decade;
}

/// How far from the nearest sample the readout still shows a value (1 kHz data: a few ticks).
constexpr double kReadoutToleranceS = 0.01;

/// The cursor readout: the plot's readoutText() at the cursor's time, always on.
class ReadoutPicker final : public QwtPlotPicker {
public:
    explicit ReadoutPicker(LivePlot* plot)
        : QwtPlotPicker(QwtAxis::XBottom, QwtAxis::YLeft, QwtPicker::NoRubberBand,
                        QwtPicker::AlwaysOn, plot->canvas()),
          m_plot(plot) {
        setStateMachine(new QwtPickerTrackerMachine());
    }

protected:
    QwtText trackerTextF(const QPointF& position) const override {
        QwtText text(m_plot->readoutText(position.x()));
        text.setRenderFlags(Qt::AlignLeft | Qt::AlignVCenter);
        text.setBackgroundBrush(QColor(255, 255, 255, 235));
        text.setBorderPen(QPen(QColor(150, 150, 150)));
        text.setBorderRadius(3.0);
        return text;
    }

private:
    LivePlot* m_plot;
};

}  // namespace

LivePlot::LivePlot(const QString& title, const QString& yAxisTitle, double windowS,
                   std::size_t capacity, QWidget* parent)
    : QwtPlot(parent), m_windowS(windowS > 0.0 ? windowS : 10.0), m_capacity(capacity) {
    setAutoReplot(false);
    setCanvasBackground(Qt::white);
    setTitles(title, yAxisTitle);

    setAxisScale(QwtAxis::XBottom, 0.0, m_windowS);
    setAxisScale(QwtAxis::YLeft, m_fixedMin, m_fixedMax);
    setAxisMaxMajor(QwtAxis::YLeft, m_maxMajorY);  // stacked plots are short: few labels
    setAxisMaxMinor(QwtAxis::YLeft, 2);
    // Same left axis width whatever the labels, so stacked plots share their time axis.
    const QFontMetrics metrics(axisWidget(QwtAxis::YLeft)->font());
    axisScaleDraw(QwtAxis::YLeft)
        ->setMinimumExtent(metrics.horizontalAdvance(QStringLiteral("-000.0")) + 12);

    auto* grid = new QwtPlotGrid();
    grid->setMajorPen(QColor(210, 210, 210), 0.0, Qt::DotLine);
    grid->attach(this);  // the plot owns its items

    // Zoom and pan act only on a frozen view: a live view would scroll away under the mouse.
    m_zoomer = new QwtPlotZoomer(canvas(), false);
    m_zoomer->setTrackerMode(QwtPicker::AlwaysOff);  // the readout picker shows the cursor
    m_zoomer->setRubberBandPen(QPen(QColor(0x15, 0x65, 0xC0), 1.0, Qt::DashLine));
    m_zoomer->setEnabled(false);
    connect(m_zoomer, &QwtPlotZoomer::zoomed, this, [this](const QRectF&) { emitUserTimeRange(); });

    m_panner = new QwtPlotPanner(canvas());
    m_panner->setMouseButton(Qt::LeftButton, Qt::ShiftModifier);
    m_panner->setEnabled(false);
    connect(m_panner, &QwtPlotPanner::panned, this, [this](int, int) { emitUserTimeRange(); });

    m_readout = new ReadoutPicker(this);

    retranslateUi();
}

LivePlot::~LivePlot() = default;

void LivePlot::retranslateUi() {
    setAxisTitle(QwtAxis::XBottom, m_timeAxisTitle ? tr("Time (s)") : QString());
    axisScaleDraw(QwtAxis::XBottom)->enableComponent(QwtAbstractScaleDraw::Labels, m_timeAxisTitle);
    updateAxes();
}

void LivePlot::changeEvent(QEvent* event) {
    QwtPlot::changeEvent(event);
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
    }
}

void LivePlot::setTitles(const QString& title, const QString& yAxisTitle,
                         const QString& yAxisShortTitle) {
    QwtText titleText(title);
    QFont titleFont = font();
    titleFont.setPointSizeF(titleFont.pointSizeF() * 1.1);
    titleFont.setBold(true);
    titleText.setFont(titleFont);
    setTitle(titleText);
    m_yAxisTitle = yAxisTitle;
    m_yAxisShortTitle = yAxisShortTitle;
    m_yAxisTitleShort = false;
    // One line (Qwt wraps by default), so stacked plots keep equal axis widths.
    QwtText axisText(yAxisTitle);
    axisText.setRenderFlags(Qt::AlignCenter);
    setAxisTitle(QwtAxis::YLeft, axisText);
    fitAxesToHeight();
}

QString LivePlot::shownYAxisTitle() const { return axisTitle(QwtAxis::YLeft).text(); }

void LivePlot::resizeEvent(QResizeEvent* event) {
    QwtPlot::resizeEvent(event);  // lays out the canvas first: its new height is known below
    fitAxesToHeight();
}

void LivePlot::fitAxesToHeight() {
    const int height = canvas()->height();
    if (height <= 0) {
        return;
    }
    const QFontMetrics metrics(axisWidget(QwtAxis::YLeft)->font());
    // A label needs about 1.6 lines of its own, or neighbouring labels touch.
    const int maxMajor = std::clamp(static_cast<int>(height / (1.6 * metrics.height())), 1, 5);
    bool changed = false;
    if (maxMajor != m_maxMajorY) {
        m_maxMajorY = maxMajor;
        setAxisMaxMajor(QwtAxis::YLeft, maxMajor);
        changed = true;
    }
    // The rotated title runs along the axis: cut when longer than the plot is high.
    const bool useShort = !m_yAxisShortTitle.isEmpty() &&
                          metrics.horizontalAdvance(m_yAxisTitle) + metrics.height() > height;
    if (useShort != m_yAxisTitleShort) {
        m_yAxisTitleShort = useShort;
        QwtText axisText(useShort ? m_yAxisShortTitle : m_yAxisTitle);
        axisText.setRenderFlags(Qt::AlignCenter);
        setAxisTitle(QwtAxis::YLeft, axisText);
        changed = true;
    }
    if (changed) {
        updateYScale(true);
        updateAxes();
        updateLayout();
        replot();
    }
}

void LivePlot::setTimeAxisTitleVisible(bool visible) {
    m_timeAxisTitle = visible;
    retranslateUi();
}

int LivePlot::addCurve(const QString& title, const QColor& color, double width, bool dashed) {
    auto* curve = new QwtPlotCurve(title);
    QPen pen(color, width);
    if (dashed) {
        pen.setStyle(Qt::DashLine);
        // Above the solid curves, so a reference stays visible where the measurement covers it.
        curve->setZ(curve->z() + 1.0);
    }
    curve->setPen(pen);
    curve->setStyle(QwtPlotCurve::Lines);
    // Point filtering needs integer coordinates: no antialiasing for the live curves.
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, false);
    curve->setPaintAttribute(QwtPlotCurve::ClipPolygons, true);
    curve->setPaintAttribute(QwtPlotCurve::FilterPointsAggressive, true);
    curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
    curve->setLegendIconSize(QSize(32, 10));
    auto* data = new RingSeriesData(m_capacity);
    curve->setData(data);  // the curve owns its data
    curve->attach(this);
    m_curves.push_back({curve, data});
    return static_cast<int>(m_curves.size()) - 1;
}

void LivePlot::setCurveTitle(int index, const QString& title) {
    m_curves.at(static_cast<std::size_t>(index)).curve->setTitle(title);
}

void LivePlot::showLegend(Qt::Alignment alignment) {
    auto* legend = new QwtPlotLegendItem();
    legend->setAlignmentInCanvas(alignment);
    legend->setMaxColumns(0);  // one row
    legend->setBackgroundMode(QwtPlotLegendItem::LegendBackground);
    legend->setBackgroundBrush(QColor(255, 255, 255, 230));
    legend->setBorderPen(QPen(QColor(190, 190, 190)));
    legend->setBorderRadius(3.0);
    legend->setMargin(4);
    legend->setItemMargin(2);
    legend->setZ(100.0);  // above the curves
    legend->attach(this);
}

void LivePlot::drawCanvas(QPainter* painter) {
    // The curves see only the visible time range (plus one point each side), reduced to a few
    // points per pixel column of this canvas; the reduction holds for this drawing only, so a
    // renderer drawing the plot at another size later gets every point.
    const QwtScaleDiv& x = axisScaleDiv(QwtAxis::XBottom);
    const QwtScaleMap xMap = canvasMap(QwtAxis::XBottom);
    for (Curve& c : m_curves) {
        c.data->setVisibleRange(x.lowerBound(), x.upperBound());
        if (m_decimation && c.curve->isVisible()) {
            c.data->decimateForPixels(xMap);
        }
    }
    const bool splitting = QwtPainter::polylineSplitting();
    QwtPainter::setPolylineSplitting(false);
    QwtPlot::drawCanvas(painter);
    QwtPainter::setPolylineSplitting(splitting);
    for (Curve& c : m_curves) {
        c.data->clearDecimation();
    }
}

void LivePlot::setFixedYRange(double minimum, double maximum, double step) {
    m_symmetricY = false;
    m_fixedMin = minimum;
    m_fixedMax = maximum;
    m_fixedStep = step;
    if (!m_autoscale) {
        setAxisScale(QwtAxis::YLeft, minimum, maximum, step);
    }
}

void LivePlot::setSymmetricAutoYRange(double minimumHalfSpan) {
    m_symmetricY = true;
    m_minimumHalfSpan = minimumHalfSpan > 0.0 ? minimumHalfSpan : 1.0;
    updateYScale();
}

void LivePlot::setAutoscale(bool on) {
    m_autoscale = on;
    if (!m_frozen) {
        updateYScale();
        replot();
    }
}

void LivePlot::append(double tS, std::initializer_list<double> values) {
    append(tS, std::span<const double>(values.begin(), values.size()));
}

void LivePlot::append(double tS, std::span<const double> values) {
    auto value = values.begin();
    for (std::size_t i = 0; i < m_curves.size() && value != values.end(); ++i, ++value) {
        m_curves[i].data->append(QPointF(tS, *value));
    }
    m_latestTimeS = std::max(m_latestTimeS, tS);
    ++m_appended;
}

void LivePlot::clear() {
    for (Curve& c : m_curves) {
        c.data->clear();
    }
    for (EventMarker& m : m_eventMarkers) {
        m.marker->detach();
        delete m.marker;
    }
    m_eventMarkers.clear();
    m_appended = 0;
    m_latestTimeS = 0.0;
    setFrozen(false);  // also refreshes
}

void LivePlot::applyLiveTimeRange() {
    const double right = std::max(m_latestTimeS, m_windowS);
    const double left = right - m_windowS;
    setAxisScale(QwtAxis::XBottom, left, right);
    for (Curve& c : m_curves) {
        c.data->setVisibleRange(left, right);
    }
}

void LivePlot::refresh() {
    if (m_frozen) {
        return;  // the rings fill; the view stays where the user froze it
    }
    applyLiveTimeRange();
    updateYScale();
    replot();
}

void LivePlot::setWindowS(double windowS) {
    if (!(windowS > 0.0)) {
        return;
    }
    m_windowS = windowS;
    if (m_frozen) {
        const double right = visibleTimeTo();
        setAxisScale(QwtAxis::XBottom, right - windowS, right);
        replot();
        m_zoomer->setZoomBase(false);
    } else {
        refresh();
    }
}

void LivePlot::setFrozen(bool frozen) {
    if (frozen == m_frozen) {
        if (!frozen) {
            refresh();
        }
        return;
    }
    m_frozen = frozen;
    if (frozen) {
        m_zoomer->setZoomBase(false);  // right click returns to the view as frozen
        m_zoomer->setEnabled(true);
        m_panner->setEnabled(true);
    } else {
        m_zoomer->setEnabled(false);
        m_panner->setEnabled(false);
        if (!m_symmetricY && !m_autoscale) {
            setAxisScale(QwtAxis::YLeft, m_fixedMin, m_fixedMax, m_fixedStep);  // undo a y zoom
        }
        refresh();  // jump to now
    }
}

void LivePlot::showTimeRange(double t0, double t1) {
    if (!m_frozen || !(t1 > t0)) {
        return;
    }
    setAxisScale(QwtAxis::XBottom, t0, t1);
    replot();
}

double LivePlot::visibleTimeFrom() const { return axisScaleDiv(QwtAxis::XBottom).lowerBound(); }

double LivePlot::visibleTimeTo() const { return axisScaleDiv(QwtAxis::XBottom).upperBound(); }

void LivePlot::emitUserTimeRange() {
    emit timeRangeChangedByUser(visibleTimeFrom(), visibleTimeTo());
}

void LivePlot::updateYScale(bool force) {
    const QwtScaleDiv& current = axisScaleDiv(QwtAxis::YLeft);
    double low = 0.0;
    double high = 0.0;
    if (m_autoscale) {
        double minY = std::numeric_limits<double>::infinity();
        double maxY = -std::numeric_limits<double>::infinity();
        for (const Curve& c : m_curves) {
            if (!c.curve->isVisible()) {
                continue;
            }
            const QRectF r = c.data->boundingRect();
            if (r.width() >= 0.0 && r.height() >= 0.0) {
                minY = std::min(minY, r.top());
                maxY = std::max(maxY, r.bottom());
            }
        }
        for (const QwtPlotMarker* line : m_limitLines) {
            minY = std::min(minY, line->yValue());
            maxY = std::max(maxY, line->yValue());
        }
        if (!(minY <= maxY)) {
            minY = -1.0;
            maxY = 1.0;
        }
        const double margin = std::max((maxY - minY) * 0.05, 1e-3);
        low = minY - margin;
        high = maxY + margin;
        double step = 0.0;
        QwtLinearScaleEngine engine;
        engine.autoScale(8, low, high, step);  // nice bounds: they change in steps, not jitter
    } else if (m_symmetricY) {
        double extent = m_minimumHalfSpan;
        for (const Curve& c : m_curves) {
            if (!c.curve->isVisible()) {
                continue;
            }
            const QRectF r = c.data->boundingRect();
            if (r.width() >= 0.0 && r.height() >= 0.0) {
                extent = std::max({extent, std::abs(r.top()), std::abs(r.bottom())});
            }
        }
        high = niceCeiling(extent);
        low = -high;
    } else {
        low = m_fixedMin;
        high = m_fixedMax;
    }
    double step = m_autoscale || m_symmetricY ? 0.0 : m_fixedStep;
    if (step > 0.0 && high > low && canvas()->height() > 0) {
        // Too many labels for this height: the first multiple of the step that leaves room.
        const double need = 1.3 * QFontMetrics(axisWidget(QwtAxis::YLeft)->font()).height();
        for (const double factor : {1.0, 1.5, 2.0, 3.0, 5.0, 10.0}) {
            if (canvas()->height() * step * factor / (high - low) >= need || factor == 10.0) {
                step *= factor;
                break;
            }
        }
    }
    if (force || low != current.lowerBound() || high != current.upperBound()) {
        setAxisScale(QwtAxis::YLeft, low, high, step);
    }
}

void LivePlot::setLimitLines(const std::vector<LimitLine>& lines) {
    for (QwtPlotMarker* line : m_limitLines) {
        line->detach();
        delete line;
    }
    m_limitLines.clear();
    for (const LimitLine& spec : lines) {
        auto* line = new QwtPlotMarker(spec.label);
        line->setLineStyle(QwtPlotMarker::HLine);
        line->setLinePen(spec.color, 1.5, spec.style);
        line->setYValue(spec.value);
        QwtText label(spec.label);
        label.setColor(spec.color);
        QFont labelFont = font();
        labelFont.setPointSizeF(labelFont.pointSizeF() * 0.85);
        label.setFont(labelFont);
        line->setLabel(label);
        line->setLabelAlignment(spec.labelAlignment);
        line->setZ(50.0);
        line->attach(this);
        m_limitLines.push_back(line);
    }
    if (!m_frozen) {
        refresh();
    }
}

std::vector<double> LivePlot::limitLineValues() const {
    std::vector<double> values;
    values.reserve(m_limitLines.size());
    for (const QwtPlotMarker* line : m_limitLines) {
        values.push_back(line->yValue());
    }
    return values;
}

void LivePlot::addEventMarker(double tS, const QString& label, const QColor& color, int tag) {
    while (m_eventMarkers.size() >= kMaxEventMarkers) {
        m_eventMarkers.front().marker->detach();
        delete m_eventMarkers.front().marker;
        m_eventMarkers.pop_front();
    }
    auto* marker = new QwtPlotMarker(label);
    marker->setLineStyle(QwtPlotMarker::VLine);
    marker->setLinePen(color, 1.5, Qt::SolidLine);
    marker->setXValue(tS);
    marker->setLabelOrientation(Qt::Vertical);
    marker->setLabelAlignment(Qt::AlignRight | Qt::AlignTop);
    marker->setZ(60.0);
    marker->attach(this);
    m_eventMarkers.push_back({marker, label, tag});
    if (m_eventLabels) {
        QwtText text(label);
        text.setColor(color.darker(130));
        QFont labelFont = font();
        labelFont.setPointSizeF(labelFont.pointSizeF() * 0.85);
        labelFont.setBold(true);
        text.setFont(labelFont);
        marker->setLabel(text);
    }
}

void LivePlot::relabelEventMarkers(const std::function<QString(int)>& labelForTag) {
    for (EventMarker& m : m_eventMarkers) {
        m.label = labelForTag(m.tag);
        m.marker->setTitle(m.label);
        if (m_eventLabels) {
            QwtText text = m.marker->label();
            text.setText(m.label);
            m.marker->setLabel(text);
        }
    }
}

void LivePlot::setEventLabelsVisible(bool visible) { m_eventLabels = visible; }

std::vector<double> LivePlot::eventMarkerTimes() const {
    std::vector<double> times;
    times.reserve(m_eventMarkers.size());
    for (const EventMarker& m : m_eventMarkers) {
        times.push_back(m.marker->xValue());
    }
    return times;
}

QString LivePlot::readoutText(double tS) const {
    const QLocale locale;
    QStringList lines;
    lines << tr("t = %1 s").arg(locale.toString(tS, 'f', 3));
    for (const Curve& c : m_curves) {
        if (!c.curve->isVisible()) {
            continue;
        }
        const double value = c.data->valueNear(tS, kReadoutToleranceS);
        const QString shown = std::isfinite(value) ? locale.toString(value, 'f', 2) + m_valueUnit
                                                   : QStringLiteral("—");
        lines << tr("%1: %2").arg(c.curve->title().text(), shown);
    }
    return lines.join(QLatin1Char('\n'));
}

}  // namespace softcpm
