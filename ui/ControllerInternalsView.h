#pragma once
/// @file ControllerInternalsView.h
/// The engineer's live view of the controller: the sliding variable s, the boundary layer phi,
/// s/phi, the Fourier estimate f_hat, the fuzzy and robust terms, saturation, and a bar chart of
/// the 13 fuzzy activations xi(s) with the consequents C_i over the sets NVB..PVB. Shows the
/// newest sample of each frame from SessionHost::samplesArrived.
///
/// GUI thread only.

#include <QWidget>
#include <array>
#include <vector>

#include "core/ControlTypes.h"
#include "core/EngineSample.h"

class QLabel;
class QwtPlot;
class QwtPlotBarChart;
class QwtPlotCurve;

namespace softcpm {

class AppContext;

class ControllerInternalsView final : public QWidget {
    Q_OBJECT

public:
    explicit ControllerInternalsView(AppContext& context, QWidget* parent = nullptr);

    /// Shows the newest sample of @p samples (connected to SessionHost::samplesArrived).
    void showSamples(const std::vector<softcpm::EngineSample>& samples);

    /// What is on screen, for tests. GUI thread.
    const EngineSample& shownSample() const { return m_sample; }
    int framesShown() const { return m_framesShown; }
    /// The bar heights and stick heights drawn now. GUI thread.
    std::array<double, kFuzzySetCount> shownActivations() const;
    std::array<double, kFuzzySetCount> shownConsequents() const;
    /// The text of the readout of @p field ("s", "phi", "s_over_phi", "f_hat", "fuzzy",
    /// "robust", "saturation", "state"). GUI thread.
    QString readout(const QString& field) const;

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslateUi();
    void refresh();

    AppContext& m_context;
    EngineSample m_sample;
    int m_framesShown = 0;

    struct Readout {
        QLabel* caption = nullptr;
        QLabel* value = nullptr;
    };
    Readout m_s, m_phi, m_ratio, m_fHat, m_fuzzy, m_robust, m_saturation, m_state;
    QLabel* m_idleNote = nullptr;
    QwtPlot* m_plot = nullptr;
    QwtPlotBarChart* m_activationBars = nullptr;
    QwtPlotCurve* m_consequentSticks = nullptr;
};

}  // namespace softcpm
