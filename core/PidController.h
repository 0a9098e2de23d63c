#pragma once
/// @file PidController.h
/// PID baseline with back-calculation anti-windup:
///   u = -(Kp*e + Ki*I + Kd*e'),  I' = e + (u_sat - u)/(Ki*Tt)
/// so the integrator stops growing while the valves are saturated.

#include "core/TunableController.h"
#include "core/ValveLead.h"
#include "core/VelocityEstimator.h"

namespace softcpm {

/// PID parameters; units in the names.
struct PidParams {
    double kpBarPerDeg;          ///< proportional gain
    double kiBarPerDegS;         ///< integral gain
    double kdBarSPerDeg;         ///< derivative gain (on e' from the observer)
    double antiWindupTimeS;      ///< Tt of the back-calculation; smaller unwinds faster
    double velocityBandwidthHz;  ///< alpha-beta observer bandwidth
    double valveLeadTimeS;       ///< tau of the valve lead on the command (0 = off)
    double valveLeadRatio;       ///< N of the valve lead
};

class PidController final : public TunableController<PidParams> {
public:
    PidController();

    /// The parameter table (names, units, ranges, meanings). Any thread.
    static const ParameterTable<PidParams>& parameterTable();

    std::string_view kind() const noexcept override { return "PID"; }
    void configure(const ControllerContext& context) override;
    void reset() noexcept override;
    double update(const ControlInput& input) noexcept override;
    /// Puts the hold into the integrator: I = -controlBar / Ki.
    void presetOutput(double controlBar) noexcept override;
    const ControllerDiagnostics& diagnostics() const noexcept override { return m_diag; }

    /// The integral state I in deg*s. Control thread or off the loop.
    double integralDegS() const noexcept { return m_integral; }

private:
    ControllerContext m_context;
    VelocityEstimator m_velocity;
    ValveLead m_valveLead;
    bool m_velocityInitialised = false;
    double m_integral = 0.0;
    ControllerDiagnostics m_diag;
};

}  // namespace softcpm
