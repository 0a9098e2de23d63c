#include "core/IdentificationController.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace softcpm {

namespace {
constexpr double kFullExcitationBelowDegPerS = 25.0;
/// The speed the level control sees is averaged over this long: several PRBS clocks.
constexpr double kSpeedAveragingS = 0.25;
/// The level falls by at most a factor e per second and rises by at most e^2 per second: a
/// joint held by friction is freed within the excitation, and one that breaks away is met by
/// the velocity governor below (the excitation fades out above 25 deg/s) while the level
/// comes down.
constexpr double kMaxLevelFallPerS = 1.0;
constexpr double kMaxLevelRisePerS = 2.0;
/// The level control's speed comes from the angle through two first-order low-passes at this
/// corner and a difference: the holding loop's 40 Hz observer passes a 12-bit angle's
/// quantisation steps as speed, which would turn the level down on exactly the joints whose
/// fit needs the most motion.
constexpr double kSpeedFilterHz = 30.0;
/// Loop gain of the level control on log(target / measured speed), per second, outside a
/// dead band of speeds within a factor kLevelDeadBand of the target. A joint with friction
/// needs more dp to break away than to keep sliding; without the dead band the level hunts
/// between the two.
constexpr double kLevelGainPerS = 2.0;
constexpr double kLevelDeadBand = 1.5;
const double kLogLevelDeadBand = std::log(kLevelDeadBand);
}  // namespace

IdentificationController::IdentificationController(const IdentificationPlanConfig& plan)
    : m_plan(plan) {
    m_hold.setParams(holdingPidDefaults());
    configure(ControllerContext{});
}

PidParams IdentificationController::holdingPidDefaults() noexcept {
    PidParams p = PidController::parameterTable().defaults();  // no valve lead
    // Without the valve the holding loop b*(kd s^2 + kp s + ki)/s^3 is stable only for
    // b > ki / (kp * kd): 667 deg/s^2/bar with these, below the family's lowest b (about 2000).
    p.kpBarPerDeg = 0.05;
    p.kiBarPerDegS = 0.1;
    p.kdBarSPerDeg = 0.003;
    p.antiWindupTimeS = 0.1;
    p.velocityBandwidthHz = 40.0;
    return p;
}

void IdentificationController::configure(const ControllerContext& context) {
    m_hold.configure(context);
    m_context = context;
    // The low-pass coefficient at the nominal period, once, not an exp per tick.
    m_speedFilterAlpha = 1.0 - std::exp(-2.0 * M_PI * kSpeedFilterHz * context.samplePeriodS);
    reset();
}

void IdentificationController::reset() noexcept {
    m_hold.reset();
    m_diag = ControllerDiagnostics{};
    m_setpointKnown = false;
    m_level = 0.0;
    m_meanSquareSpeed = 0.0;
    m_levelAngle = -1;
    m_speedFilterPrimed = false;
}

double IdentificationController::smoothedSpeed(double angleDeg, double dt) noexcept {
    if (!std::isfinite(angleDeg)) {
        return std::numeric_limits<double>::quiet_NaN();
    }
    if (!m_speedFilterPrimed) {
        m_angleLowPass1 = m_angleLowPass2 = angleDeg;
        m_speedFilterPrimed = true;
    }
    const double alpha = m_speedFilterAlpha;
    const double previous = m_angleLowPass2;
    m_angleLowPass1 += alpha * (angleDeg - m_angleLowPass1);
    m_angleLowPass2 += alpha * (m_angleLowPass1 - m_angleLowPass2);
    return (m_angleLowPass2 - previous) / dt;
}

double IdentificationController::updateLevel(int angleIndex, double speed, double dt) noexcept {
    const IdentificationPlanConfig& c = m_plan.config();
    if (angleIndex != m_levelAngle) {
        // A later angle keeps the level the previous one ended at: the same joint, so about
        // the same level, and no jump when gravity holds the limb harder on friction there.
        if (m_levelAngle < 0) {
            m_level = c.prbsStartFraction * c.prbsAmplitudeBar;
        }
        m_levelAngle = angleIndex;
        // Start from the target, so the first ticks do not read a still joint as too slow.
        m_meanSquareSpeed = c.targetSpeedDegPerS * c.targetSpeedDegPerS;
    }
    if (std::isfinite(speed)) {
        m_meanSquareSpeed +=
            (speed * speed - m_meanSquareSpeed) * std::min(1.0, dt / kSpeedAveragingS);
    }
    const double rms = std::max(std::sqrt(m_meanSquareSpeed), 0.05 * c.targetSpeedDegPerS);
    const double mismatch = std::log(c.targetSpeedDegPerS / rms);
    const double band = kLogLevelDeadBand;
    const double outside =
        mismatch > band ? mismatch - band : (mismatch < -band ? mismatch + band : 0.0);
    const double rate = std::clamp(kLevelGainPerS * outside, -kMaxLevelFallPerS, kMaxLevelRisePerS);
    m_level =
        std::clamp(m_level * std::exp(rate * dt), 0.01 * c.prbsAmplitudeBar, c.prbsAmplitudeBar);
    return m_level;
}

double IdentificationController::update(const ControlInput& in) noexcept {
    const double dt = in.dtS > 0.0 ? in.dtS : m_context.samplePeriodS;
    ControlInput hold = in;
    double excitation = 0.0;
    int excitedAngle = -1;
    if (in.timeS > 0.0 && in.timeS < m_plan.durationS()) {
        const IdentificationPoint p = m_plan.at(in.timeS);
        hold.reference.positionDeg = p.setpointDeg;
        hold.reference.velocityDegPerS = p.setpointVelocityDegPerS;
        excitation = p.excitationBar;
        if (p.phase == IdentificationPhase::Excite) {
            excitedAngle = p.angleIndex;
        }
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
    const double smoothSpeed = smoothedSpeed(in.angleDeg, dt);
    if (excitedAngle >= 0) {
        // The plan's PRBS is +/- the most amplitude; scale it to the level in effect.
        excitation *= updateLevel(excitedAngle, smoothSpeed, dt) / m_plan.config().prbsAmplitudeBar;
    }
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
