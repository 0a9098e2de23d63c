#include "ui/ControllerInternalsView.h"

#include <qwt_column_symbol.h>
#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_barchart.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_grid.h>
#include <qwt_scale_draw.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QVBoxLayout>
#include <cmath>

#include "core/FuzzySurface13.h"
#include "ui/AppContext.h"
#include "ui/SessionHost.h"

namespace softcpm {

namespace {

/// Labels the 13 set positions 0..12 as NVB..PVB.
class FuzzySetScaleDraw final : public QwtScaleDraw {
public:
    QwtText label(double value) const override {
        const int j = static_cast<int>(std::lround(value));
        if (j < 0 || j >= kFuzzySetCount || std::abs(value - j) > 1e-6) {
            return QwtText();
        }
        return QwtText(QString::fromLatin1(FuzzySurface13::label(j)));
    }
};

/// The consequent of set j stands right of its activation bar, so neither hides the other.
constexpr double kStickOffset = 0.3;

QString formatValue(double value, const QString& unit) {
    return QStringLiteral("%1 %2").arg(QString::number(value, 'f', 3), unit);
}

}  // namespace

ControllerInternalsView::ControllerInternalsView(AppContext& context, QWidget* parent)
    : QWidget(parent), m_context(context) {
    auto* grid = new QGridLayout;
    int row = 0;
    for (Readout* r :
         {&m_state, &m_s, &m_phi, &m_ratio, &m_fHat, &m_fuzzy, &m_robust, &m_saturation}) {
        r->caption = new QLabel(this);
        r->value = new QLabel(this);
        r->value->setTextInteractionFlags(Qt::TextSelectableByMouse);
        r->value->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
        r->value->setMinimumWidth(
            r->value->fontMetrics().horizontalAdvance(QStringLiteral("-00000.000 deg/s^2")));
        QFont font = r->value->font();
        font.setFamily(QStringLiteral("monospace"));
        font.setStyleHint(QFont::Monospace);
        r->value->setFont(font);
        r->caption->setBuddy(r->value);
        grid->addWidget(r->caption, row / 2, (row % 2) * 2);
        grid->addWidget(r->value, row / 2, (row % 2) * 2 + 1);
        ++row;
    }
    m_s.value->setObjectName(QStringLiteral("readout_s"));
    m_phi.value->setObjectName(QStringLiteral("readout_phi"));
    m_ratio.value->setObjectName(QStringLiteral("readout_s_over_phi"));
    m_fHat.value->setObjectName(QStringLiteral("readout_f_hat"));
    m_fuzzy.value->setObjectName(QStringLiteral("readout_fuzzy"));
    m_robust.value->setObjectName(QStringLiteral("readout_robust"));
    m_saturation.value->setObjectName(QStringLiteral("readout_saturation"));
    m_state.value->setObjectName(QStringLiteral("readout_state"));

    m_idleNote = new QLabel(this);
    m_idleNote->setWordWrap(true);

    m_plot = new QwtPlot(this);
    m_plot->setObjectName(QStringLiteral("activationPlot"));
    m_plot->setCanvasBackground(Qt::white);
    m_plot->setAxisScaleDraw(QwtPlot::xBottom, new FuzzySetScaleDraw);
    m_plot->setAxisScale(QwtPlot::xBottom, -0.6, kFuzzySetCount - 0.2, 1.0);
    m_plot->setAxisMaxMinor(QwtPlot::xBottom, 0);
    m_plot->setAxisScale(QwtPlot::yLeft, 0.0, 1.0);
    m_plot->setAxisVisible(QwtPlot::yRight, true);
    m_plot->setAxisAutoScale(QwtPlot::yRight, true);
    m_plot->setMinimumHeight(220);

    auto* grid2 = new QwtPlotGrid;
    grid2->enableX(false);
    grid2->setMajorPen(QColor(220, 220, 220), 0.0, Qt::DotLine);
    grid2->attach(m_plot);

    m_activationBars = new QwtPlotBarChart;
    auto* column = new QwtColumnSymbol(QwtColumnSymbol::Box);
    column->setFrameStyle(QwtColumnSymbol::Plain);
    column->setLineWidth(1);
    column->setPalette(QPalette(QColor(70, 130, 180)));
    m_activationBars->setSymbol(column);
    m_activationBars->setLayoutPolicy(QwtPlotBarChart::ScaleSamplesToAxes);
    m_activationBars->setLayoutHint(0.45);  // bar width in set units; the sticks stand beside
    m_activationBars->setLegendMode(QwtPlotBarChart::LegendChartTitle);
    m_activationBars->attach(m_plot);

    m_consequentSticks = new QwtPlotCurve;
    m_consequentSticks->setStyle(QwtPlotCurve::Sticks);
    m_consequentSticks->setPen(QColor(200, 60, 40), 2.0);
    m_consequentSticks->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(QColor(200, 60, 40)),
                                                QPen(Qt::NoPen), QSize(7, 7)));
    m_consequentSticks->setYAxis(QwtPlot::yRight);
    m_consequentSticks->setBaseline(0.0);
    m_consequentSticks->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    m_consequentSticks->attach(m_plot);
    m_plot->insertLegend(new QwtLegend, QwtPlot::BottomLegend);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(grid);
    layout->addWidget(m_idleNote);
    layout->addWidget(m_plot, 1);

    connect(&m_context.session(), &SessionHost::samplesArrived, this,
            &ControllerInternalsView::showSamples);
    retranslateUi();
    refresh();
}

void ControllerInternalsView::showSamples(const std::vector<softcpm::EngineSample>& samples) {
    if (samples.empty()) {
        return;
    }
    m_sample = samples.back();
    ++m_framesShown;
    refresh();  // 13 bars and 8 labels at 30 Hz: cheap enough to draw every frame
}

std::array<double, kFuzzySetCount> ControllerInternalsView::shownActivations() const {
    std::array<double, kFuzzySetCount> out{};
    for (std::size_t j = 0; j < m_activationBars->dataSize() && j < out.size(); ++j) {
        out[j] = m_activationBars->sample(static_cast<int>(j)).y();
    }
    return out;
}

std::array<double, kFuzzySetCount> ControllerInternalsView::shownConsequents() const {
    std::array<double, kFuzzySetCount> out{};
    for (std::size_t j = 0; j < m_consequentSticks->dataSize() && j < out.size(); ++j) {
        out[j] = m_consequentSticks->sample(static_cast<int>(j)).y();
    }
    return out;
}

QString ControllerInternalsView::readout(const QString& field) const {
    if (const auto* label = findChild<QLabel*>(QStringLiteral("readout_") + field)) {
        return label->text();
    }
    return QString();
}

void ControllerInternalsView::refresh() {
    const EngineSample& s = m_sample;
    const double phi = s.internals.boundaryLayer;
    const QString degS = QStringLiteral("deg/s");
    const QString degS2 = QStringLiteral("deg/s^2");
    m_state.value->setText(QString::fromLatin1(sessionStateName(s.state)));
    m_s.value->setText(formatValue(s.loop.slidingVariable, degS));
    m_phi.value->setText(formatValue(phi, degS));
    m_ratio.value->setText(phi != 0.0 ? QString::number(s.loop.slidingVariable / phi, 'f', 3)
                                      : QStringLiteral("-"));
    m_fHat.value->setText(formatValue(s.loop.fHat, degS2));
    m_fuzzy.value->setText(formatValue(s.loop.fuzzyTerm, degS2));
    m_robust.value->setText(formatValue(s.internals.robustTerm, degS2));
    m_saturation.value->setText(
        (s.loop.saturated ? tr("SATURATED") : tr("no")) +
        QStringLiteral(" (dp %1 bar)").arg(QString::number(s.loop.controlBar, 'f', 3)));
    m_saturation.value->setStyleSheet(s.loop.saturated ? QStringLiteral("color: #b00020;")
                                                       : QString());
    m_idleNote->setVisible(!s.controllerActive);

    QVector<double> bars;
    QVector<QPointF> sticks;
    for (int j = 0; j < kFuzzySetCount; ++j) {
        bars << static_cast<double>(s.internals.activations[j]);
        sticks << QPointF(j + kStickOffset, static_cast<double>(s.internals.consequents[j]));
    }
    m_activationBars->setSamples(bars);
    m_consequentSticks->setSamples(sticks);
    m_plot->replot();
}

void ControllerInternalsView::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslateUi();
    }
    QWidget::changeEvent(event);
}

void ControllerInternalsView::retranslateUi() {
    m_state.caption->setText(tr("Session state:"));
    m_s.caption->setText(tr("Sliding variable s:"));
    m_phi.caption->setText(tr("Boundary layer \u03c6:"));
    m_ratio.caption->setText(tr("s/\u03c6:"));
    m_fHat.caption->setText(tr("Fourier estimate f\u0302:"));
    m_fuzzy.caption->setText(tr("Fuzzy term C\u1d40\u03be:"));
    m_robust.caption->setText(tr("Robust term \u03b7\u00b7sat(s/\u03c6):"));
    m_saturation.caption->setText(tr("Valve saturation:"));
    for (Readout* r :
         {&m_state, &m_s, &m_phi, &m_ratio, &m_fHat, &m_fuzzy, &m_robust, &m_saturation}) {
        r->value->setAccessibleName(r->caption->text().chopped(1));
    }
    m_idleNote->setText(
        tr("The controller is not driving the joint now (no session, checks, "
           "pause or safe stop): its internals read zero."));
    m_plot->setTitle(tr("Fuzzy activations \u03be(s) and consequents C"));
    m_plot->setAxisTitle(QwtPlot::xBottom, tr("fuzzy set"));
    m_plot->setAxisTitle(QwtPlot::yLeft, tr("activation \u03be (1)"));
    m_plot->setAxisTitle(QwtPlot::yRight, tr("consequent C (deg/s\u00b2)"));
    m_plot->setAccessibleName(tr("Fuzzy activations and consequents"));
    m_activationBars->setTitle(tr("activation \u03be"));
    m_consequentSticks->setTitle(tr("consequent C"));
    m_plot->replot();
}

}  // namespace softcpm
