#pragma once
/// @file BodePlot.h
/// The open loop's Bode plot (core/LoopModel.h): magnitude in dB and phase in degrees against
/// a logarithmic frequency axis, with the 0 dB and -180 deg lines, the gain crossover marked
/// with the phase margin and the phase crossover marked with the gain margin.
///
/// GUI thread only.

#include <QString>
#include <QWidget>
#include <cstddef>

#include "core/LoopModel.h"

class QEvent;
class QLabel;
class QwtPlot;
class QwtPlotCurve;
class QwtPlotMarker;

namespace softcpm {

class BodePlot final : public QWidget {
    Q_OBJECT

public:
    explicit BodePlot(QWidget* parent = nullptr);

    /// Plots L(j w) of @p controller on @p plant and marks @p margins; @p title names the
    /// controller. GUI thread.
    void setLoop(const LoopPlant& plant, const LinearController& controller,
                 const LoopMargins& margins, const QString& title);
    /// Empties the plot (no model, or nothing tuned yet). GUI thread.
    void clear();

    /// Points of the magnitude curve, and the frequency marked as the gain crossover (Hz, 0
    /// when none), for tests.
    std::size_t pointCount() const;
    double markedCrossoverHz() const;
    /// The text under the plots (controller, margins).
    QString summary() const;

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslateUi();
    void updateSummary();

    QLabel* m_summary = nullptr;
    QwtPlot* m_magnitudePlot = nullptr;
    QwtPlot* m_phasePlot = nullptr;
    QwtPlotCurve* m_magnitude = nullptr;
    QwtPlotCurve* m_phase = nullptr;
    QwtPlotMarker* m_crossoverOnMagnitude = nullptr;
    QwtPlotMarker* m_crossoverOnPhase = nullptr;
    QwtPlotMarker* m_phaseCrossoverOnMagnitude = nullptr;
    QwtPlotMarker* m_phaseCrossoverOnPhase = nullptr;
    QwtPlotMarker* m_zeroDb = nullptr;
    QwtPlotMarker* m_minus180 = nullptr;
    LoopMargins m_margins;
    QString m_title;
    bool m_hasLoop = false;
};

}  // namespace softcpm
