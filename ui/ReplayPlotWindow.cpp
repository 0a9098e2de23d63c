#include "ui/ReplayPlotWindow.h"

#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_magnifier.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_zoomer.h>

#include <QEvent>
#include <QFileInfo>
#include <QLabel>
#include <QLocale>
#include <QVBoxLayout>
#include <utility>

#include "ui/PlotCurves.h"
#include "ui/records/SessionExport.h"

namespace softcpm {

namespace {

QVector<QPointF> points(const ReportSeries& series) {
    QVector<QPointF> result;
    result.reserve(static_cast<qsizetype>(series.timeS.size()));
    for (std::size_t i = 0; i < series.timeS.size() && i < series.value.size(); ++i) {
        result.append({series.timeS[i], series.value[i]});
    }
    return result;
}

QwtPlot* makePlot(QWidget* parent) {
    auto* plot = new QwtPlot(parent);
    plot->setCanvasBackground(Qt::white);
    plot->setAutoReplot(false);
    auto* grid = new QwtPlotGrid;
    grid->setMajorPen(QColor(220, 220, 220), 0.0, Qt::DotLine);
    grid->attach(plot);
    plot->insertLegend(new QwtLegend, QwtPlot::RightLegend);
    // Drag a rectangle to zoom (right click: back), middle button pans, wheel zooms.
    new QwtPlotZoomer(QwtAxis::XBottom, QwtAxis::YLeft, plot->canvas());
    auto* panner = new QwtPlotPanner(plot->canvas());
    panner->setMouseButton(Qt::MiddleButton);
    new QwtPlotMagnifier(plot->canvas());
    return plot;
}

}  // namespace

ReplayData ReplayPlotWindow::load(const QString& path) {
    const std::vector<RecordedSample> samples = importSamplesCsv(path);
    ReplayData data;
    data.path = path;
    data.samples = samples.size();
    if (!samples.empty()) data.durationS = samples.back().timeS - samples.front().timeS;
    // Two points per bucket: at most kReportMaxPointsPerCurve points per curve.
    const std::uint64_t bucket = std::max<std::uint64_t>(
        1, (samples.size() * 2 + kReportMaxPointsPerCurve - 1) / kReportMaxPointsPerCurve);
    MinMaxDecimator reference(bucket), angle(bucket), error(bucket);
    const SampleChannel& referenceChannel = sampleChannel(SampleChannelId::Reference);
    const SampleChannel& angleChannel = sampleChannel(SampleChannelId::Angle);
    const SampleChannel& errorChannel = sampleChannel(SampleChannelId::Error);
    for (const RecordedSample& s : samples) {
        reference.add(s.timeS, referenceChannel.get(s));
        angle.add(s.timeS, angleChannel.get(s));
        error.add(s.timeS, errorChannel.get(s));
    }
    data.reference = reference.finish();
    data.angle = angle.finish();
    data.error = error.finish();
    return data;
}

ReplayPlotWindow::ReplayPlotWindow(ReplayData data, QWidget* parent)
    : QWidget(parent, Qt::Window), m_data(std::move(data)) {
    setAttribute(Qt::WA_DeleteOnClose);
    setObjectName(QStringLiteral("replayWindow"));
    resize(900, 600);
    auto* layout = new QVBoxLayout(this);
    m_summary = new QLabel(this);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_summary);
    m_anglePlot = makePlot(this);
    m_errorPlot = makePlot(this);
    layout->addWidget(m_anglePlot, 2);
    layout->addWidget(m_errorPlot, 1);
    m_reference = addAntialiasedCurve(m_anglePlot, QColor(120, 120, 120), 1.5, Qt::DashLine);
    m_angle = addAntialiasedCurve(m_anglePlot, QColor(20, 90, 200), 1.5, Qt::SolidLine);
    m_error = addAntialiasedCurve(m_errorPlot, QColor(190, 30, 30), 1.2, Qt::SolidLine);
    m_reference->setSamples(points(m_data.reference));
    m_angle->setSamples(points(m_data.angle));
    m_error->setSamples(points(m_data.error));
    retranslateUi();
}

std::size_t ReplayPlotWindow::plottedPoints() const { return m_angle->dataSize(); }

void ReplayPlotWindow::retranslateUi() {
    const QString file = QFileInfo(m_data.path).fileName();
    setWindowTitle(tr("Replay: %1").arg(file));
    const QLocale locale;
    m_summary->setText(tr("%1: %2 samples over %3 s (drag to zoom, right click to zoom out)")
                           .arg(m_data.path, locale.toString(qulonglong(m_data.samples)),
                                locale.toString(m_data.durationS, 'f', 1)));
    m_anglePlot->setTitle(tr("Angle and reference"));
    m_anglePlot->setAxisTitle(QwtAxis::YLeft, tr("Angle (deg)"));
    m_anglePlot->setAxisTitle(QwtAxis::XBottom, tr("Time (s)"));
    m_errorPlot->setTitle(tr("Tracking error"));
    m_errorPlot->setAxisTitle(QwtAxis::YLeft, tr("Error (deg)"));
    m_errorPlot->setAxisTitle(QwtAxis::XBottom, tr("Time (s)"));
    m_reference->setTitle(tr("Reference"));
    m_angle->setTitle(tr("Angle"));
    m_error->setTitle(tr("Error"));
    m_anglePlot->setAccessibleName(tr("Replayed angle and reference"));
    m_errorPlot->setAccessibleName(tr("Replayed tracking error"));
    m_anglePlot->replot();
    m_errorPlot->replot();
}

void ReplayPlotWindow::changeEvent(QEvent* event) {
    QWidget::changeEvent(event);
    if (event->type() == QEvent::LanguageChange) retranslateUi();
}

}  // namespace softcpm
