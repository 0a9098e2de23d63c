#include "ui/BodePlot.h"

#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_marker.h>
#include <qwt_scale_engine.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include <QEvent>
#include <QLabel>
#include <QVBoxLayout>
#include <QVector>
#include <cmath>

namespace softcpm {

namespace {

constexpr double kFromHz = 0.05;
constexpr double kToHz = 200.0;

QwtPlot* makePlot(QWidget* parent) {
    auto* plot = new QwtPlot(parent);
    plot->setCanvasBackground(Qt::white);
    plot->setAxisScaleEngine(QwtAxis::XBottom, new QwtLogScaleEngine);
    plot->setAxisScale(QwtAxis::XBottom, kFromHz, kToHz);
    auto* grid = new QwtPlotGrid;
    grid->enableXMin(true);
    grid->setMajorPen(QColor(200, 200, 200), 0.0, Qt::SolidLine);
    grid->setMinorPen(QColor(235, 235, 235), 0.0, Qt::DotLine);
    grid->attach(plot);
    plot->setMinimumHeight(110);
    return plot;
}

QwtPlotMarker* makeLine(QwtPlot* plot, QwtPlotMarker::LineStyle style, const QColor& color,
                        Qt::PenStyle pen) {
    auto* marker = new QwtPlotMarker;
    marker->setLineStyle(style);
    marker->setLinePen(color, 1.2, pen);
    marker->attach(plot);
    return marker;
}

}  // namespace

BodePlot::BodePlot(QWidget* parent) : QWidget(parent) {
    m_magnitudePlot = makePlot(this);
    m_magnitudePlot->setObjectName(QStringLiteral("bodeMagnitude"));
    m_phasePlot = makePlot(this);
    m_phasePlot->setObjectName(QStringLiteral("bodePhase"));
    m_magnitude = new QwtPlotCurve;
    m_magnitude->setPen(QColor(31, 119, 180), 2.0);
    m_magnitude->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    m_magnitude->attach(m_magnitudePlot);
    m_phase = new QwtPlotCurve;
    m_phase->setPen(QColor(214, 39, 40), 2.0);
    m_phase->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    m_phase->attach(m_phasePlot);
    m_zeroDb = makeLine(m_magnitudePlot, QwtPlotMarker::HLine, Qt::black, Qt::DashLine);
    m_zeroDb->setYValue(0.0);
    m_minus180 = makeLine(m_phasePlot, QwtPlotMarker::HLine, Qt::black, Qt::DashLine);
    m_minus180->setYValue(-180.0);
    const QColor crossover(44, 160, 44);
    const QColor phaseCrossover(148, 103, 189);
    m_crossoverOnMagnitude =
        makeLine(m_magnitudePlot, QwtPlotMarker::VLine, crossover, Qt::SolidLine);
    m_crossoverOnPhase = makeLine(m_phasePlot, QwtPlotMarker::VLine, crossover, Qt::SolidLine);
    m_phaseCrossoverOnMagnitude =
        makeLine(m_magnitudePlot, QwtPlotMarker::VLine, phaseCrossover, Qt::DotLine);
    m_phaseCrossoverOnPhase =
        makeLine(m_phasePlot, QwtPlotMarker::VLine, phaseCrossover, Qt::DotLine);
    for (QwtPlotMarker* m : {m_crossoverOnMagnitude, m_crossoverOnPhase,
                             m_phaseCrossoverOnMagnitude, m_phaseCrossoverOnPhase}) {
        m->setLabelAlignment(Qt::AlignRight | Qt::AlignTop);
        m->setLabelOrientation(Qt::Horizontal);
    }
    // The gain margin's label at the bottom, clear of the crossover's at the top.
    m_phaseCrossoverOnMagnitude->setLabelAlignment(Qt::AlignRight | Qt::AlignBottom);
    m_summary = new QLabel(this);
    m_summary->setObjectName(QStringLiteral("bodeSummary"));
    m_summary->setWordWrap(true);
    m_summary->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_magnitudePlot, 1);
    layout->addWidget(m_phasePlot, 1);
    layout->addWidget(m_summary);
    retranslateUi();
    clear();
}

void BodePlot::setLoop(const LoopPlant& plant, const LinearController& controller,
                       const LoopMargins& margins, const QString& title) {
    const std::vector<BodePoint> points = bode(plant, controller, kFromHz, kToHz, 400);
    QVector<double> f;
    QVector<double> magnitude;
    QVector<double> phase;
    for (const BodePoint& p : points) {
        f.append(p.frequencyHz);
        magnitude.append(p.magnitudeDb);
        phase.append(p.phaseDeg);
    }
    m_magnitude->setSamples(f, magnitude);
    m_phase->setSamples(f, phase);
    m_margins = margins;
    m_title = title;
    m_hasLoop = true;
    const bool crossover = margins.crossoverHz > 0.0;
    const bool phaseCrossover = margins.phaseCrossoverHz > 0.0;
    m_crossoverOnMagnitude->setVisible(crossover);
    m_crossoverOnPhase->setVisible(crossover);
    m_crossoverOnMagnitude->setXValue(margins.crossoverHz);
    m_crossoverOnPhase->setXValue(margins.crossoverHz);
    m_phaseCrossoverOnMagnitude->setVisible(phaseCrossover);
    m_phaseCrossoverOnPhase->setVisible(phaseCrossover);
    m_phaseCrossoverOnMagnitude->setXValue(margins.phaseCrossoverHz);
    m_phaseCrossoverOnPhase->setXValue(margins.phaseCrossoverHz);
    m_magnitudePlot->setAxisAutoScale(QwtAxis::YLeft);
    m_phasePlot->setAxisAutoScale(QwtAxis::YLeft);
    retranslateUi();
    m_magnitudePlot->replot();
    m_phasePlot->replot();
}

void BodePlot::clear() {
    m_magnitude->setSamples(QVector<double>{}, QVector<double>{});
    m_phase->setSamples(QVector<double>{}, QVector<double>{});
    for (QwtPlotMarker* m : {m_crossoverOnMagnitude, m_crossoverOnPhase,
                             m_phaseCrossoverOnMagnitude, m_phaseCrossoverOnPhase}) {
        m->setVisible(false);
    }
    m_hasLoop = false;
    m_margins = LoopMargins{};
    m_title.clear();
    updateSummary();
    m_magnitudePlot->replot();
    m_phasePlot->replot();
}

std::size_t BodePlot::pointCount() const { return m_magnitude->dataSize(); }

double BodePlot::markedCrossoverHz() const {
    return m_crossoverOnMagnitude->isVisible() ? m_crossoverOnMagnitude->xValue() : 0.0;
}

QString BodePlot::summary() const { return m_summary->text(); }

void BodePlot::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
    }
    QWidget::changeEvent(event);
}

void BodePlot::updateSummary() {
    if (!m_hasLoop) {
        m_summary->setText(tr("No loop to show: identify the machine or load a model, then tune."));
        return;
    }
    QString text = tr("%1: phase margin %2 deg at %3 Hz (gain crossover)")
                       .arg(m_title)
                       .arg(m_margins.phaseMarginDeg, 0, 'f', 1)
                       .arg(m_margins.crossoverHz, 0, 'f', 2);
    if (m_margins.phaseCrossoverHz > 0.0) {
        text += QLatin1String("; ") + tr("gain margin %1 dB at %2 Hz (phase crossover)")
                                          .arg(m_margins.gainMarginDb, 0, 'f', 1)
                                          .arg(m_margins.phaseCrossoverHz, 0, 'f', 2);
    }
    m_summary->setText(text);
}

void BodePlot::retranslateUi() {
    m_magnitudePlot->setAxisTitle(QwtAxis::YLeft, tr("|L| (dB)"));
    m_phasePlot->setAxisTitle(QwtAxis::YLeft, tr("Phase of L (deg)"));
    m_phasePlot->setAxisTitle(QwtAxis::XBottom, tr("Frequency (Hz)"));
    m_magnitudePlot->setTitle(m_hasLoop ? tr("Open loop of %1").arg(m_title)
                                        : tr("Open loop (Bode plot)"));
    m_magnitudePlot->setAccessibleName(tr("Loop magnitude"));
    m_phasePlot->setAccessibleName(tr("Loop phase"));
    m_magnitude->setTitle(tr("magnitude"));
    m_phase->setTitle(tr("phase"));
    const QString pm = tr("PM %1 deg").arg(m_margins.phaseMarginDeg, 0, 'f', 1);
    const QString gm = tr("GM %1 dB").arg(m_margins.gainMarginDb, 0, 'f', 1);
    m_crossoverOnMagnitude->setLabel(
        QwtText(tr("crossover %1 Hz").arg(m_margins.crossoverHz, 0, 'f', 2)));
    m_crossoverOnPhase->setLabel(QwtText(pm));
    m_phaseCrossoverOnMagnitude->setLabel(QwtText(gm));
    m_phaseCrossoverOnPhase->setLabel(QwtText(QString()));
    updateSummary();
}

}  // namespace softcpm
