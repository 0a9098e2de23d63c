#pragma once
/// @file ValveLead.h
/// Valve-lag compensation: the lead (tau s + 1)/(tau/N s + 1) on the control pressure, with
/// tau the identified valve time constant. The valve's first-order lag costs the loop
/// atan(w tau) of phase at the crossover; the lead gives back atan(w tau) - atan(w tau/N) of
/// it, and its high-frequency gain N bounds how much the command's noise grows
/// (docs/controller.md, "Valve lead").

#include "core/ParameterSpec.h"

namespace softcpm {

/// The parameter `valve_lead_time_s` (tau; 0 = off) that every controller offers with the same
/// meaning. Any thread.
ParameterSpec valveLeadTimeSpec();
/// The parameter `valve_lead_ratio` (N). Any thread.
ParameterSpec valveLeadRatioSpec();

/// y = N u - (N - 1) lp(u), lp a first-order low-pass of time constant tau/N (exact for a
/// zero-order hold), which is the lead above. tau = 0 passes u through unchanged.
class ValveLead {
public:
    /// Time constant tau (s, 0 = off), ratio N (>= 1) and sample period. Off the loop.
    void configure(double timeConstantS, double ratio, double samplePeriodS) noexcept;

    /// Takes a live change of tau or N at the top of a tick, keeping the filter's state (a
    /// compare when nothing changed, an exp when something did). Control thread.
    void follow(double timeConstantS, double ratio) noexcept;

    /// Starts from rest at @p controlBar: the next output for that input is that input.
    /// Off the loop or at a session start (bumpless).
    void reset(double controlBar) noexcept;

    /// Forgets the state: the next update() starts from rest at its input. Off the loop.
    void clear() noexcept { m_initialised = false; }

    /// The led command for this tick's command @p controlBar. Control thread.
    double update(double controlBar) noexcept;

    bool active() const noexcept { return m_ratio > 1.0 && m_alpha > 0.0; }

private:
    double m_timeConstantS = 0.0;
    double m_samplePeriodS = 0.001;
    double m_ratio = 1.0;
    double m_alpha = 0.0;  ///< 1 - exp(-dt N / tau)
    double m_lowPass = 0.0;
    bool m_initialised = false;
};

}  // namespace softcpm
