#include "core/IdentificationController.h"

#include <algorithm>
#include <cmath>

namespace softcpm {

namespace {
constexpr double kFullExcitationBelowDegPerS = 25.0;
}  // namespace

IdentificationController::IdentificationController(const IdentificationPlanConfig& plan)
    : m_plan(plan) {
    m_hold.setParams(holdingPidDefaults());
    configure(ControllerContext{});
}

PidParams IdentificationController::holdingPidDefaults() noexcept {
    PidParams p{};
    p.kpBarPerDeg = 0.1;
    p.kiBarPerDegS = 1.0;
    p.kdBarSPerDeg = 0.004;
    p.antiWindupTimeS = 0.1;
    p.velocityBandwidthHz = 40.0;
    return p;
}

void IdentificationController::configure(const ControllerContext& context) {
    m_hold.configure(context);
    m_context = context;
    reset();
}

void IdentificationController::reset() noexcept {
    m_hold.reset();
    m_diag = ControllerDiagnostics{};
    m_setpointKnown = false;
}

double IdentificationController::update(const ControlInput& in) noexcept {
    const double dt = in.dtS > 0.0 ? in.dtS : m_context.samplePeriodS;
    ControlInput hold = in;
    double excitation = 0.0;
    if (in.timeS > 0.0 && in.timeS < m_plan.durationS()) {
        const IdentificationPoint p = m_plan.at(in.timeS);
        hold.reference.positionDeg = p.setpointDeg;
        hold.reference.velocityDegPerS = p.setpointVelocityDegPerS;
        excitation = p.excitationBar;
    } else {
        // Outside the plan: the session's reference, approached at the move speed so that the
        // change from the plan's last set-point to the session's is never a jump.
        const double target = in.reference.positionDeg;
        const double from = m_setpointKnown ? m_setpointDeg : target;
        const double maxStep = m_plan.config().moveSpeedDegPerS * dt;
        const double next = from + std::clamp(target - from, -maxStep, maxStep);
        hold.reference.positionDeg = next;
        hold.reference.velocityDegPerS = next == target ? in.reference.velocityDegPerS : 0.0;
    }
    hold.reference.accelerationDegPerS2 = 0.0;
    if (std::isfinite(hold.reference.positionDeg)) {
        m_setpointDeg = hold.reference.positionDeg;
        m_setpointKnown = true;
    }
    const double holding = m_hold.update(hold);
    // Velocity governor: the excitation fades out between 25 and 50 deg/s, so a light limb
    // never reaches the supervisor's velocity limit. The fits use the measured pressures, so
    // a scaled excitation costs them nothing.
    const double speed = std::abs(m_hold.diagnostics().velocityEstimateDegPerS);
    excitation *= std::clamp(2.0 - speed / kFullExcitationBelowDegPerS, 0.0, 1.0);
    const double unsaturated = holding + excitation;
    const double command = std::clamp(unsaturated, m_context.outputMinBar, m_context.outputMaxBar);
    m_diag = m_hold.diagnostics();
    m_diag.unsaturatedCommandBar = unsaturated;
    m_diag.commandBar = command;
    m_diag.saturated = command != unsaturated;
    return std::isfinite(command) ? command : 0.0;
}

}  // namespace softcpm
