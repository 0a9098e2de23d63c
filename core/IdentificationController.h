#pragma once
/// @file IdentificationController.h
/// The identification run as a Controller, so that it goes through the ControlEngine under the
/// SafetySupervisor like every other motion (range, velocity, pressures, device timeouts). It
/// holds the joint on the IdentificationPlan's set-point with a gentle PID and adds the plan's
/// dp excitation at a level it adjusts towards the plan's target RMS speed (a light limb needs
/// a fraction of what a rough, heavy one needs), faded out above 25 deg/s (gone at 50 deg/s) so
/// the joint stays slow. Before the
/// plan starts (checks, approach) and after it ends (finishing) it follows the session's reference,
/// reaching it at no more than the plan's move speed.

#include <string>
#include <string_view>
#include <vector>

#include "core/Controller.h"
#include "core/IdentificationPlan.h"
#include "core/PidController.h"

namespace softcpm {

class IdentificationController final : public Controller {
public:
    /// Throws std::invalid_argument on a bad plan. The holding PID starts with
    /// holdingPidDefaults(); its parameters are this controller's parameters. Off the loop.
    explicit IdentificationController(const IdentificationPlanConfig& plan);

    /// Holding gains low enough to leave the excitation visible and to stay stable on every
    /// plant of the family (valve lags up to 50 ms, control gains down to 700 deg/s^2/bar),
    /// with the integral that holds gravity.
    static PidParams holdingPidDefaults() noexcept;

    std::string_view kind() const noexcept override { return "IDENT"; }
    const std::vector<ParameterSpec>& parameterSpecs() const override {
        return m_hold.parameterSpecs();
    }
    std::string setParameter(std::string_view name, double value) override {
        return m_hold.setParameter(name, value);
    }
    void applyLiveParameter(std::size_t index, double value) noexcept override {
        m_hold.applyLiveParameter(index, value);
    }
    double liveParameter(std::size_t index) const noexcept override {
        return m_hold.liveParameter(index);
    }
    double parameter(std::string_view name) const override { return m_hold.parameter(name); }
    void configure(const ControllerContext& context) override;
    void reset() noexcept override;
    void presetOutput(double controlBar) noexcept override { m_hold.presetOutput(controlBar); }
    /// Plan time is ControlInput::timeS (the session's profile time): 0 before the session
    /// runs, then counting. Control thread.
    double update(const ControlInput& input) noexcept override;
    const ControllerDiagnostics& diagnostics() const noexcept override { return m_diag; }

    const IdentificationPlan& plan() const noexcept { return m_plan; }
    /// The excitation level at the latest excitation tick, bar (0 before the first). Control
    /// thread.
    double excitationLevelBar() const noexcept { return m_level; }

private:
    /// Adjusts and returns the excitation level for the holding angle @p angleIndex from the
    /// joint's speed @p speed (deg/s). Control thread; real-time safe.
    double updateLevel(int angleIndex, double speed, double dt) noexcept;
    /// The joint's speed from the angle, low-passed (deg/s). Control thread; real-time safe.
    double smoothedSpeed(double angleDeg, double dt) noexcept;

    IdentificationPlan m_plan;
    PidController m_hold;
    ControllerContext m_context;
    ControllerDiagnostics m_diag;
    double m_setpointDeg = 0.0;
    bool m_setpointKnown = false;
    // Excitation level control (per holding angle).
    double m_level = 0.0;            ///< current amplitude, bar
    double m_meanSquareSpeed = 0.0;  ///< (deg/s)^2, averaged over kSpeedAveragingS
    int m_levelAngle = -1;           ///< the holding angle m_level belongs to
    double m_angleLowPass1 = 0.0;    ///< the angle through one and two low-passes, deg
    double m_angleLowPass2 = 0.0;
    bool m_speedFilterPrimed = false;
    double m_speedFilterAlpha = 0.0;  ///< the low-passes' coefficient at the nominal period
};

}  // namespace softcpm
