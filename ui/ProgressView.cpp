#include "ui/ProgressView.h"

#include <qwt_column_symbol.h>
#include <qwt_interval_symbol.h>
#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_barchart.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include <QEvent>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QScrollBar>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ui/AppContext.h"
#include "ui/records/RecordStore.h"

namespace softcpm {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A metric from the session's JSON, NaN when absent or null (the session never ran).
double metricValue(const QJsonObject& metrics, const char* key) {
    const QJsonValue value = metrics.value(QLatin1String(key));
    return value.isDouble() ? value.toDouble() : kNaN;
}

/// One session as plotted and listed.
struct SessionPoint {
    int number = 0;  ///< 1-based, in the patient's session order
    SessionRecord record;
    double minAngle = kNaN, maxAngle = kNaN, rms = kNaN, peakLoad = kNaN, meanLoad = kNaN;
    double reverseCount = kNaN, completedMin = kNaN;
    double prescribedLower = kNaN, prescribedUpper = kNaN, prescribedMin = kNaN;
    bool plotted() const { return std::isfinite(rms) && std::isfinite(minAngle); }
};

/// The prescription that applied on @p date: the newest valid from it or earlier.
const Prescription* prescriptionOn(const std::vector<Prescription>& newestFirst,
                                   const QDate& date) {
    for (const Prescription& p : newestFirst) {
        if (p.validFrom.isValid() && p.validFrom <= date) return &p;
    }
    return nullptr;
}

QwtSymbol* tickSymbol(const QColor& color) {
    auto* symbol = new QwtSymbol(QwtSymbol::HLine, QBrush(color), QPen(color, 2), QSize(18, 18));
    return symbol;
}

QString statusText(SessionStatus status) {
    switch (status) {
        case SessionStatus::Running:
            return ProgressView::tr("running");
        case SessionStatus::Completed:
            return ProgressView::tr("completed");
        case SessionStatus::Stopped:
            return ProgressView::tr("stopped");
        case SessionStatus::Aborted:
            return ProgressView::tr("aborted");
        case SessionStatus::Interrupted:
            return ProgressView::tr("interrupted");
    }
    return {};
}

}  // namespace

ProgressView::ProgressView(AppContext& context, QWidget* parent)
    : QWidget(parent), m_context(context) {
    buildUi();
    retranslateUi();
    connect(&m_context, &AppContext::patientChanged, this, &ProgressView::reload);
    reload();
}

QwtPlot* ProgressView::makePlot() {
    auto* plot = new QwtPlot(this);
    plot->setCanvasBackground(Qt::white);
    plot->setAutoReplot(false);
    plot->setMinimumSize(220, 160);
    auto* grid = new QwtPlotGrid;
    grid->setMajorPen(QColor(220, 220, 220), 0.0, Qt::DotLine);
    grid->attach(plot);
    plot->insertLegend(new QwtLegend, QwtPlot::BottomLegend);
    plot->setAxisMaxMinor(QwtAxis::XBottom, 0);
    return plot;
}

void ProgressView::buildUi() {
    auto* layout = new QVBoxLayout(this);
    m_title = new QLabel(this);
    m_title->setObjectName(QStringLiteral("progressTitle"));
    QFont titleFont = m_title->font();
    titleFont.setBold(true);
    m_title->setFont(titleFont);
    layout->addWidget(m_title);

    auto* splitter = new QSplitter(Qt::Vertical, this);
    layout->addWidget(splitter, 1);
    auto* plots = new QWidget(splitter);
    auto* grid = new QGridLayout(plots);
    grid->setContentsMargins(0, 0, 0, 0);

    m_rangePlot = makePlot();
    m_rangePlot->setObjectName(QStringLiteral("rangePlot"));
    m_rangeBars = new QwtPlotIntervalCurve;
    m_rangeBars->setStyle(QwtPlotIntervalCurve::NoCurve);
    auto* bar = new QwtIntervalSymbol(QwtIntervalSymbol::Box);
    bar->setWidth(14);
    bar->setBrush(QColor(70, 130, 180, 160));
    bar->setPen(QPen(QColor(70, 130, 180), 1));
    m_rangeBars->setSymbol(bar);
    m_rangeBars->attach(m_rangePlot);
    m_prescribedLower = new QwtPlotCurve;
    m_prescribedLower->setStyle(QwtPlotCurve::NoCurve);
    m_prescribedLower->setSymbol(tickSymbol(QColor(200, 80, 0)));
    m_prescribedLower->attach(m_rangePlot);
    m_prescribedUpper = new QwtPlotCurve;
    m_prescribedUpper->setStyle(QwtPlotCurve::NoCurve);
    m_prescribedUpper->setSymbol(tickSymbol(QColor(200, 80, 0)));
    m_prescribedUpper->setItemAttribute(QwtPlotItem::Legend, false);
    m_prescribedUpper->attach(m_rangePlot);
    // The plan's proposal per session: a dashed line through the planned ends.
    const QColor planned(20, 150, 60);
    for (QwtPlotCurve** curve : {&m_plannedLower, &m_plannedUpper}) {
        *curve = new QwtPlotCurve;
        (*curve)->setPen(QPen(planned, 1.5, Qt::DashLine));
        (*curve)->setSymbol(
            new QwtSymbol(QwtSymbol::XCross, QBrush(planned), QPen(planned, 2), QSize(9, 9)));
        (*curve)->attach(m_rangePlot);
    }
    m_plannedUpper->setItemAttribute(QwtPlotItem::Legend, false);
    // Speeds of a plan's sessions on the right axis: planned (proposal) and run (accepted).
    m_plannedSpeed = new QwtPlotCurve;
    m_plannedSpeed->setPen(QPen(planned, 1.0, Qt::DotLine));
    m_plannedSpeed->setSymbol(
        new QwtSymbol(QwtSymbol::Ellipse, QBrush(Qt::white), QPen(planned, 2), QSize(8, 8)));
    m_plannedSpeed->setYAxis(QwtAxis::YRight);
    m_plannedSpeed->attach(m_rangePlot);
    m_acceptedSpeed = new QwtPlotCurve;
    m_acceptedSpeed->setStyle(QwtPlotCurve::NoCurve);
    m_acceptedSpeed->setSymbol(new QwtSymbol(QwtSymbol::Diamond, QBrush(QColor(70, 130, 180)),
                                             QPen(QColor(30, 70, 120)), QSize(7, 7)));
    m_acceptedSpeed->setYAxis(QwtAxis::YRight);
    m_acceptedSpeed->attach(m_rangePlot);

    m_errorPlot = makePlot();
    m_errorPlot->setObjectName(QStringLiteral("errorPlot"));
    m_rmsCurve = new QwtPlotCurve;
    m_rmsCurve->setPen(QColor(180, 30, 30), 2);
    m_rmsCurve->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(QColor(180, 30, 30)),
                                        QPen(Qt::white), QSize(8, 8)));
    m_rmsCurve->attach(m_errorPlot);

    m_loadPlot = makePlot();
    m_loadPlot->setObjectName(QStringLiteral("loadPlot"));
    m_loadPlot->setAxisVisible(QwtAxis::YRight);
    m_peakLoadCurve = new QwtPlotCurve;
    m_peakLoadCurve->setPen(QColor(120, 60, 160), 2);
    m_peakLoadCurve->setSymbol(new QwtSymbol(QwtSymbol::Triangle, QBrush(QColor(120, 60, 160)),
                                             QPen(Qt::white), QSize(9, 9)));
    m_peakLoadCurve->attach(m_loadPlot);
    m_meanLoadCurve = new QwtPlotCurve;
    m_meanLoadCurve->setPen(QColor(30, 140, 90), 2);
    m_meanLoadCurve->setSymbol(
        new QwtSymbol(QwtSymbol::Rect, QBrush(QColor(30, 140, 90)), QPen(Qt::white), QSize(7, 7)));
    m_meanLoadCurve->attach(m_loadPlot);
    m_reverseCurve = new QwtPlotCurve;
    m_reverseCurve->setStyle(QwtPlotCurve::Sticks);
    m_reverseCurve->setPen(QColor(230, 150, 0), 3);
    m_reverseCurve->setYAxis(QwtAxis::YRight);
    m_reverseCurve->setBaseline(0.0);
    m_reverseCurve->attach(m_loadPlot);

    m_timePlot = makePlot();
    m_timePlot->setObjectName(QStringLiteral("timePlot"));
    m_completedBars = new QwtPlotBarChart;
    m_completedBars->setLayoutPolicy(QwtPlotBarChart::FixedSampleSize);
    m_completedBars->setLayoutHint(0.6);
    m_completedBars->setBaseline(0.0);
    auto* column = new QwtColumnSymbol(QwtColumnSymbol::Box);
    column->setPalette(QPalette(QColor(70, 130, 180)));
    column->setFrameStyle(QwtColumnSymbol::Plain);
    m_completedBars->setSymbol(column);
    m_completedBars->setLegendMode(QwtPlotBarChart::LegendChartTitle);
    m_completedBars->attach(m_timePlot);
    m_prescribedTime = new QwtPlotCurve;
    m_prescribedTime->setStyle(QwtPlotCurve::NoCurve);
    m_prescribedTime->setSymbol(tickSymbol(QColor(200, 80, 0)));
    m_prescribedTime->attach(m_timePlot);

    grid->addWidget(m_rangePlot, 0, 0);
    grid->addWidget(m_errorPlot, 0, 1);
    // One row of four: two rows and the table do not fit a 768-line screen.
    grid->addWidget(m_loadPlot, 0, 2);
    grid->addWidget(m_timePlot, 0, 3);

    m_table = new QTableWidget(0, ProgressView::ColumnCount, splitter);
    m_table->setObjectName(QStringLiteral("progressTable"));
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->verticalHeader()->setVisible(false);
    m_table->setAlternatingRowColors(true);
    m_table->setTabKeyNavigation(false);
    // Room for the header and four sessions: on a 768-pixel screen the splitter gave it one.
    m_table->setMinimumHeight(m_table->horizontalHeader()->sizeHint().height() +
                              m_table->verticalHeader()->defaultSectionSize() * 4 +
                              m_table->horizontalScrollBar()->sizeHint().height() + 4);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 1);
}

void ProgressView::retranslateUi() {
    const auto title = [](QwtPlot* plot, const QString& text, const QString& y) {
        plot->setTitle(text);
        plot->setAxisTitle(QwtAxis::XBottom, ProgressView::tr("Session"));
        plot->setAxisTitle(QwtAxis::YLeft, y);
    };
    title(m_rangePlot, tr("Range reached"), tr("Angle (deg)"));
    title(m_errorPlot, tr("Tracking error"), tr("RMS error (deg)"));
    title(m_loadPlot, tr("Resistance"), tr("Load (Nm)"));
    m_loadPlot->setAxisTitle(QwtAxis::YRight, tr("Reverse on load (count)"));
    title(m_timePlot, tr("Completed vs prescribed time"), tr("Time (min)"));
    m_rangeBars->setTitle(tr("Range reached (min to max)"));
    m_prescribedLower->setTitle(tr("Prescribed limits"));
    m_prescribedUpper->setTitle(tr("Prescribed limits"));
    m_plannedLower->setTitle(tr("Planned range (therapy plan)"));
    m_plannedUpper->setTitle(tr("Planned range (therapy plan)"));
    m_plannedSpeed->setTitle(tr("Planned speed"));
    m_acceptedSpeed->setTitle(tr("Speed run"));
    m_rangePlot->setAxisTitle(QwtAxis::YRight, tr("Speed (deg/s)"));
    m_rmsCurve->setTitle(tr("RMS tracking error"));
    m_peakLoadCurve->setTitle(tr("Peak load"));
    m_meanLoadCurve->setTitle(tr("Mean load"));
    m_reverseCurve->setTitle(tr("Reverse on load"));
    m_completedBars->setTitle(tr("Completed"));
    m_prescribedTime->setTitle(tr("Prescribed"));
    m_rangePlot->setAccessibleName(tr("Range reached per session"));
    m_errorPlot->setAccessibleName(tr("Tracking error per session"));
    m_loadPlot->setAccessibleName(tr("Resistance per session"));
    m_timePlot->setAccessibleName(tr("Completed versus prescribed time per session"));
    m_table->setHorizontalHeaderLabels(
        {tr("No."), tr("Date"), tr("Status"), tr("Plan step"), tr("Planned"), tr("Accepted"),
         tr("Range (deg)"), tr("RMS error (deg)"), tr("Peak load (Nm)"), tr("Mean load (Nm)"),
         tr("Reverse on load"), tr("Completed / prescribed (min)")});
    m_table->setAccessibleName(tr("Sessions of the patient"));
    for (QwtPlot* plot : {m_rangePlot, m_errorPlot, m_loadPlot, m_timePlot}) plot->replot();
}

void ProgressView::changeEvent(QEvent* event) {
    QWidget::changeEvent(event);
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
        reload();  // status texts and the title
    }
}

void ProgressView::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    reload();  // sessions may have been recorded since
}

void ProgressView::reload() {
    const qint64 patientId = m_context.patientId();
    RecordStore* store = m_context.records();
    std::vector<SessionPoint> points;
    QString patientName;
    if (store && patientId != 0) {
        try {
            if (const auto patient = store->patient(patientId)) {
                patientName = tr("%1 (%2)").arg(patient->name, patient->recordNumber);
            }
            const std::vector<Prescription> prescriptions = store->prescriptions(patientId);
            int number = 0;
            for (SessionRecord& record : store->sessions(patientId)) {
                SessionPoint point;
                point.number = ++number;
                const QJsonObject& m = record.metrics;
                point.minAngle = metricValue(m, "min_angle_deg");
                point.maxAngle = metricValue(m, "max_angle_deg");
                point.rms = metricValue(m, "rms_error_deg");
                point.peakLoad = metricValue(m, "peak_load_nm");
                point.meanLoad = metricValue(m, "mean_abs_load_nm");
                point.reverseCount = metricValue(m, "reverse_on_load_count");
                const double runningS = metricValue(m, "running_s");
                point.completedMin = std::isfinite(runningS) ? runningS / 60.0 : kNaN;
                if (const Prescription* p =
                        prescriptionOn(prescriptions, record.startedAt.toLocalTime().date())) {
                    point.prescribedLower = p->lowerDeg;
                    point.prescribedUpper = p->upperDeg;
                    point.prescribedMin = p->sessionMinutes;
                }
                point.record = std::move(record);
                points.push_back(std::move(point));
            }
        } catch (const RecordsError& error) {
            patientName = error.message();
        }
    }
    m_title->setText(patientId == 0 ? tr("Progress: choose a patient on the Patients page")
                                    : tr("Progress of %1").arg(patientName));

    QVector<QwtIntervalSample> ranges;
    QVector<QPointF> lower, upper, rms, peak, mean, reverse, completed, prescribed;
    QVector<QPointF> plannedLower, plannedUpper, plannedSpeed, acceptedSpeed;
    for (const SessionPoint& p : points) {
        if (p.record.planStep) {  // planned, whether or not the session ran
            const double x = p.number;
            const PlanSettings& planned = p.record.planStep->proposal.settings;
            plannedLower.append({x, planned.lowerDeg});
            plannedUpper.append({x, planned.upperDeg});
            plannedSpeed.append({x, planned.speedDegPerS});
            acceptedSpeed.append({x, p.record.planStep->accepted.speedDegPerS});
        }
        if (!p.plotted()) continue;
        const double x = p.number;
        ranges.append(QwtIntervalSample(x, p.minAngle, p.maxAngle));
        rms.append({x, p.rms});
        if (std::isfinite(p.prescribedLower)) {
            lower.append({x, p.prescribedLower});
            upper.append({x, p.prescribedUpper});
        }
        if (std::isfinite(p.peakLoad)) peak.append({x, p.peakLoad});
        if (std::isfinite(p.meanLoad)) mean.append({x, p.meanLoad});
        if (std::isfinite(p.reverseCount)) reverse.append({x, p.reverseCount});
        if (std::isfinite(p.completedMin)) completed.append({x, p.completedMin});
        if (std::isfinite(p.prescribedMin)) prescribed.append({x, p.prescribedMin});
    }
    m_rangeBars->setSamples(ranges);
    m_prescribedLower->setSamples(lower);
    m_prescribedUpper->setSamples(upper);
    m_plannedLower->setSamples(plannedLower);
    m_plannedUpper->setSamples(plannedUpper);
    m_plannedSpeed->setSamples(plannedSpeed);
    m_acceptedSpeed->setSamples(acceptedSpeed);
    // The speed axis only when the patient has sessions of a plan.
    const bool planned = !plannedSpeed.isEmpty();
    m_rangePlot->setAxisVisible(QwtAxis::YRight, planned);
    for (QwtPlotCurve* curve : {m_plannedSpeed, m_acceptedSpeed}) {
        curve->setItemAttribute(QwtPlotItem::Legend, planned);
    }
    m_rmsCurve->setSamples(rms);
    m_peakLoadCurve->setSamples(peak);
    m_meanLoadCurve->setSamples(mean);
    m_reverseCurve->setSamples(reverse);
    m_completedBars->setSamples(completed);
    m_prescribedTime->setSamples(prescribed);

    const int count = std::max<int>(1, static_cast<int>(points.size()));
    const double step = std::max(1.0, std::ceil(count / 10.0));
    for (QwtPlot* plot : {m_rangePlot, m_errorPlot, m_loadPlot, m_timePlot}) {
        plot->setAxisScale(QwtAxis::XBottom, 0.5, count + 0.5, step);
    }
    // Errors, loads, counts and minutes from zero: the bars' heights compare truthfully.
    const auto largest = [](std::initializer_list<const QVector<QPointF>*> series) {
        double top = 0.0;
        for (const QVector<QPointF>* s : series) {
            for (const QPointF& p : *s) top = std::max(top, p.y());
        }
        return top;
    };
    const auto fromZero = [](QwtPlot* plot, QwtAxisId axis, double top, double minimumTop) {
        plot->setAxisScale(axis, 0.0, std::max(minimumTop, top * 1.1));
    };
    fromZero(m_errorPlot, QwtAxis::YLeft, largest({&rms}), 0.5);
    fromZero(m_loadPlot, QwtAxis::YLeft, largest({&peak, &mean}), 1.0);
    fromZero(m_loadPlot, QwtAxis::YRight, std::ceil(largest({&reverse})), 4.0);
    fromZero(m_timePlot, QwtAxis::YLeft, largest({&completed, &prescribed}), 5.0);
    fromZero(m_rangePlot, QwtAxis::YRight, largest({&plannedSpeed, &acceptedSpeed}), 10.0);
    for (QwtPlot* plot : {m_rangePlot, m_errorPlot, m_loadPlot, m_timePlot}) plot->replot();

    const QLocale locale;
    const auto number = [&](double value, int decimals) {
        auto* item = new QTableWidgetItem(
            std::isfinite(value) ? locale.toString(value, 'f', decimals) : QStringLiteral("–"));
        item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
        return item;
    };
    m_table->clearContents();
    m_table->setRowCount(static_cast<int>(points.size()));
    for (int row = 0; row < static_cast<int>(points.size()); ++row) {
        const SessionPoint& p = points[static_cast<std::size_t>(row)];
        m_table->setItem(row, ProgressView::NumberColumn, number(p.number, 0));
        m_table->setItem(row, ProgressView::DateColumn,
                         new QTableWidgetItem(locale.toString(p.record.startedAt.toLocalTime(),
                                                              QLocale::ShortFormat)));
        m_table->setItem(row, ProgressView::StatusColumn,
                         new QTableWidgetItem(statusText(p.record.status)));
        const auto settingsText = [&](const PlanSettings& s) {
            return tr("%1 to %2, %3 deg/s")
                .arg(locale.toString(s.lowerDeg, 'f', 1), locale.toString(s.upperDeg, 'f', 1),
                     locale.toString(s.speedDegPerS, 'f', 1));
        };
        if (const auto& step = p.record.planStep) {
            m_table->setItem(
                row, PlanStepColumn,
                new QTableWidgetItem(
                    tr("%1 of %2").arg(step->proposal.step).arg(step->proposal.steps)));
            m_table->setItem(row, PlannedColumn,
                             new QTableWidgetItem(settingsText(step->proposal.settings)));
            m_table->setItem(row, AcceptedColumn,
                             new QTableWidgetItem(step->changed() ? settingsText(step->accepted)
                                                                  : tr("as planned")));
        } else {
            for (int column : {PlanStepColumn, PlannedColumn, AcceptedColumn}) {
                m_table->setItem(row, column, new QTableWidgetItem(QStringLiteral("–")));
            }
        }
        m_table->setItem(row, ProgressView::RangeColumn,
                         new QTableWidgetItem(std::isfinite(p.minAngle)
                                                  ? tr("%1 to %2")
                                                        .arg(locale.toString(p.minAngle, 'f', 1),
                                                             locale.toString(p.maxAngle, 'f', 1))
                                                  : QStringLiteral("–")));
        m_table->setItem(row, ProgressView::RmsColumn, number(p.rms, 2));
        m_table->setItem(row, ProgressView::PeakLoadColumn, number(p.peakLoad, 2));
        m_table->setItem(row, ProgressView::MeanLoadColumn, number(p.meanLoad, 2));
        m_table->setItem(row, ProgressView::ReverseColumn, number(p.reverseCount, 0));
        m_table->setItem(
            row, ProgressView::TimeColumn,
            new QTableWidgetItem(tr("%1 / %2").arg(
                std::isfinite(p.completedMin) ? locale.toString(p.completedMin, 'f', 1)
                                              : QStringLiteral("–"),
                std::isfinite(p.prescribedMin) ? locale.toString(p.prescribedMin, 'f', 0)
                                               : QStringLiteral("–"))));
    }
    m_table->resizeColumnsToContents();
}

int ProgressView::plottedSessionCount() const { return static_cast<int>(m_rmsCurve->dataSize()); }

int ProgressView::tableRowCount() const { return m_table->rowCount(); }

std::vector<std::array<double, 3>> ProgressView::planSpeeds() const {
    std::vector<std::array<double, 3>> speeds;
    for (size_t i = 0; i < m_plannedSpeed->dataSize(); ++i) {
        const QPointF planned = m_plannedSpeed->sample(i);
        speeds.push_back({planned.x(), planned.y(), m_acceptedSpeed->sample(i).y()});
    }
    return speeds;
}

std::vector<std::array<double, 3>> ProgressView::plannedRanges() const {
    std::vector<std::array<double, 3>> ranges;
    for (size_t i = 0; i < m_plannedLower->dataSize(); ++i) {
        const QPointF lower = m_plannedLower->sample(i);
        ranges.push_back({lower.x(), lower.y(), m_plannedUpper->sample(i).y()});
    }
    return ranges;
}

QString ProgressView::cellText(int row, int column) const {
    const QTableWidgetItem* item = m_table->item(row, column);
    return item ? item->text() : QString();
}

std::vector<double> ProgressView::rmsErrors() const {
    std::vector<double> values;
    for (size_t i = 0; i < m_rmsCurve->dataSize(); ++i) values.push_back(m_rmsCurve->sample(i).y());
    return values;
}

}  // namespace softcpm
