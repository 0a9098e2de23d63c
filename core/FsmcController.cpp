#include "core/FsmcController.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace softcpm {

namespace {
using P = FsmcParams;
ParameterTable<FsmcParams> makeTable() {
    return ParameterTable<FsmcParams>({
        {{"slope_per_s", "1/s", 20.0, 0.0, 1000.0,
          "lambda: slope of the sliding surface s = e' + lambda*e",
          "tuned on the reference plant by a grid search (docs/controller.md; paper: 0.02)"},
         &P::slopePerS},
        {{"input_scale_s_per_deg", "s/deg", 0.04, 1.0e-4, 100.0,
          "GS: scales s onto the fuzzy universe [-3, 3]",
          "grid search on the reference plant (paper: GS = 0.3 in its own units)"},
         &P::inputScaleSPerDeg},
        {{"output_scale_bar", "bar", 1.0, 0.0, 10.0,
          "Gu: control pressure per unit of fuzzy output (full output is 3*Gu)",
          "tuned on the reference plant by a grid search (paper: 0.04 in its own units)"},
         &P::outputScaleBar},
        {{"velocity_bandwidth_hz", "Hz", 150.0, 0.5, 400.0,
          "bandwidth of the alpha-beta observer that estimates velocity from the angle",
          "same observer as the ASTFC, so the comparison is about the control law", false, false},
         &P::velocityBandwidthHz},
        {{"incremental_gain_per_s", "1/s", 0.0, 0.0, 1000.0,
          "K_I: integral of the fuzzy output, u_I' = K_I*Gu*phi(GS*s); 0 = the paper's "
          "positional Eq. 16",
          "set by the same grid search as the other controllers for the incremental baseline "
          "(docs/controller.md)"},
         &P::incrementalGainPerS},
        {valveLeadTimeSpec(), &P::valveLeadTimeS},
        {valveLeadRatioSpec(), &P::valveLeadRatio},
    });
}
}  // namespace

const ParameterTable<FsmcParams>& FsmcController::parameterTable() {
    static const ParameterTable<FsmcParams> table = makeTable();
    return table;
}

FsmcController::FsmcController() : TunableController(parameterTable()) {
    configure(ControllerContext{});
}

void FsmcController::configure(const ControllerContext& context) {
    checkConfiguration(context, "FSMC");
    m_context = context;
    m_velocity.configure(m_params.velocityBandwidthHz, context.samplePeriodS);
    m_valveLead.configure(m_params.valveLeadTimeS, m_params.valveLeadRatio, context.samplePeriodS);
    reset();
}

void FsmcController::presetOutput(double controlBar) noexcept {
    if (std::isfinite(controlBar) && m_params.incrementalGainPerS > 0.0) {
        m_integralBar = std::clamp(controlBar, m_context.outputMinBar, m_context.outputMaxBar);
        m_valveLead.reset(m_integralBar);
    }
}

void FsmcController::reset() noexcept {
    m_velocityInitialised = false;
    m_integralBar = 0.0;
    m_valveLead.clear();
    m_diag = ControllerDiagnostics{};
    m_diag.consequents = kRules;
}

double FsmcController::update(const ControlInput& in) noexcept {
    const double dt = in.dtS > 0.0 ? in.dtS : m_context.samplePeriodS;
    if (!m_velocityInitialised) {
        m_velocity.reset(in.angleDeg);
        m_velocityInitialised = true;
    }
    const double velocity = m_velocity.update(in.angleDeg, dt);
    const double e = in.angleDeg - in.reference.positionDeg;
    const double eDot = velocity - in.reference.velocityDegPerS;
    const double s = eDot + m_params.slopePerS * e;
    const double scaled = m_params.inputScaleSPerDeg * s;

    FuzzySurface13::activations(scaled, m_diag.activations);
    const double fuzzy = FuzzySurface13::infer(scaled, kRules);
    const double positional = m_params.outputScaleBar * fuzzy;
    m_valveLead.follow(m_params.valveLeadTimeS, m_params.valveLeadRatio);  // a live change
    const double unsaturated = m_valveLead.update(positional + m_integralBar);
    const double command = std::clamp(unsaturated, m_context.outputMinBar, m_context.outputMaxBar);
    if (m_params.incrementalGainPerS > 0.0 && std::isfinite(positional)) {
        // Conditional integration: never wind further into a limit the command is cut at.
        const double change = dt * m_params.incrementalGainPerS * positional;
        const bool intoLimit = (unsaturated > m_context.outputMaxBar && change > 0.0) ||
                               (unsaturated < m_context.outputMinBar && change < 0.0);
        if (!intoLimit) {
            m_integralBar =
                std::clamp(m_integralBar + change, m_context.outputMinBar, m_context.outputMaxBar);
        }
    }

    m_diag.errorDeg = e;
    m_diag.errorRateDegPerS = eDot;
    m_diag.velocityEstimateDegPerS = velocity;
    m_diag.slidingVariable = s;
    m_diag.fuzzyTerm = fuzzy;
    m_diag.unsaturatedCommandBar = unsaturated;
    m_diag.commandBar = command;
    m_diag.saturated = command != unsaturated;
    return std::isfinite(command) ? command : 0.0;
}

}  // namespace softcpm
