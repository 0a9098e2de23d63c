#include "ui/PlotCurves.h"

#include <qwt_plot.h>
#include <qwt_plot_curve.h>

namespace softcpm {

QwtPlotCurve* addAntialiasedCurve(QwtPlot* plot, const QColor& color, qreal width,
                                  Qt::PenStyle style) {
    auto* curve = new QwtPlotCurve;
    curve->setPen(color, width, style);
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    curve->attach(plot);
    return curve;
}

}  // namespace softcpm
