#include "core/PidController.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace softcpm {

namespace {
using P = PidParams;
ParameterTable<PidParams> makeTable() {
    return ParameterTable<PidParams>({
        {{"kp_bar_per_deg", "bar/deg", 0.8, 0.0, 100.0, "proportional gain",
          "grid search on the reference plant (docs/controller.md)"},
         &P::kpBarPerDeg},
        {{"ki_bar_per_deg_s", "bar/(deg*s)", 16.0, 0.0, 1000.0, "integral gain",
          "tuned on the reference plant (docs/controller.md)"},
         &P::kiBarPerDegS},
        {{"kd_bar_s_per_deg", "bar*s/deg", 0.04, 0.0, 10.0, "derivative gain on e'",
          "tuned on the reference plant (docs/controller.md)"},
         &P::kdBarSPerDeg},
        {{"anti_windup_time_s", "s", 0.1, 1.0e-3, 100.0,
          "back-calculation time constant: how fast the integrator unwinds while saturated",
          "rule of thumb Tt ~ sqrt(Ti*Td) = 0.05 s; 0.1 s unwinds without chatter"},
         &P::antiWindupTimeS},
        {{"velocity_bandwidth_hz", "Hz", 150.0, 0.5, 400.0,
          "bandwidth of the alpha-beta observer that estimates velocity from the angle",
          "same observer as the ASTFC", false, false},
         &P::velocityBandwidthHz},
        {valveLeadTimeSpec(), &P::valveLeadTimeS},
        {valveLeadRatioSpec(), &P::valveLeadRatio},
    });
}
}  // namespace

const ParameterTable<PidParams>& PidController::parameterTable() {
    static const ParameterTable<PidParams> table = makeTable();
    return table;
}

PidController::PidController() : TunableController(parameterTable()) {
    configure(ControllerContext{});
}

void PidController::configure(const ControllerContext& context) {
    checkConfiguration(context, "PID");
    m_context = context;
    m_velocity.configure(m_params.velocityBandwidthHz, context.samplePeriodS);
    m_valveLead.configure(m_params.valveLeadTimeS, m_params.valveLeadRatio, context.samplePeriodS);
    reset();
}

void PidController::presetOutput(double controlBar) noexcept {
    if (std::isfinite(controlBar) && m_params.kiBarPerDegS > 0.0) {
        m_integral = -controlBar / m_params.kiBarPerDegS;
        m_valveLead.reset(controlBar);
    }
}

void PidController::reset() noexcept {
    m_velocityInitialised = false;
    m_integral = 0.0;
    m_valveLead.clear();
    m_diag = ControllerDiagnostics{};
}

double PidController::update(const ControlInput& in) noexcept {
    const PidParams& p = m_params;
    const double dt = in.dtS > 0.0 ? in.dtS : m_context.samplePeriodS;
    if (!m_velocityInitialised) {
        m_velocity.reset(in.angleDeg);
        m_velocityInitialised = true;
    }
    const double velocity = m_velocity.update(in.angleDeg, dt);
    const double e = in.angleDeg - in.reference.positionDeg;
    const double eDot = velocity - in.reference.velocityDegPerS;

    m_valveLead.follow(p.valveLeadTimeS, p.valveLeadRatio);  // a live change, if any
    const double unsaturated = m_valveLead.update(
        -(p.kpBarPerDeg * e + p.kiBarPerDegS * m_integral + p.kdBarSPerDeg * eDot));
    const double command = std::clamp(unsaturated, m_context.outputMinBar, m_context.outputMaxBar);
    if (std::isfinite(e)) {
        // u = -Ki*I, so the back-calculation term enters I with the opposite sign.
        const double backCalculation =
            p.kiBarPerDegS > 0.0 ? (unsaturated - command) / (p.kiBarPerDegS * p.antiWindupTimeS)
                                 : 0.0;
        m_integral += dt * (e + backCalculation);
    }

    m_diag.errorDeg = e;
    m_diag.errorRateDegPerS = eDot;
    m_diag.velocityEstimateDegPerS = velocity;
    m_diag.unsaturatedCommandBar = unsaturated;
    m_diag.commandBar = command;
    m_diag.saturated = command != unsaturated;
    return std::isfinite(command) ? command : 0.0;
}

}  // namespace softcpm
