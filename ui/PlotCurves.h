#pragma once
/// @file PlotCurves.h
/// Small helpers the Qwt plots of the replay, what-if and commissioning windows share.

#include <QColor>
#include <Qt>

class QwtPlot;
class QwtPlotCurve;

namespace softcpm {

/// A new anti-aliased curve with the given pen, attached to @p plot (which owns it).
/// GUI thread.
QwtPlotCurve* addAntialiasedCurve(QwtPlot* plot, const QColor& color, qreal width,
                                  Qt::PenStyle style);

}  // namespace softcpm
