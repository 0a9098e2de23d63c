#pragma once
/// @file PamJointPlant.h
/// Simulated one-joint machine: two antagonistic PAMs over a pulley, a limb under gravity with
/// friction and hard stops, proportional pressure valves with lag, flow limit and dead time,
/// quantised noisy sensors and an external disturbance torque. Integrated in SI internally;
/// the interface speaks degrees, bar (gauge) and N*m. Equations: docs/plant.md.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "sim/Disturbance.h"
#include "sim/PlantParameters.h"

namespace softcpm {

/// What the DAQ reads: quantised, noisy sensor values.
struct PlantMeasurement {
    double angleDeg = 0.0;
    double pressureABar = 0.0;
    double pressureBBar = 0.0;
};

/// The simulator's true state, for logging and tests (a controller must use PlantMeasurement).
struct PlantState {
    double angleDeg = 0.0;         ///< joint angle; 0 is horizontal, positive raises the limb
    double velocityDegPerS = 0.0;  ///< joint angular velocity
    double pressureABar = 0.0;     ///< gauge pressure in muscle a (raising it raises the angle)
    double pressureBBar = 0.0;     ///< gauge pressure in muscle b
    double commandABar = 0.0;      ///< latest valve command a, after clamping (before dead time)
    double commandBBar = 0.0;      ///< latest valve command b, after clamping
    double disturbanceNm = 0.0;    ///< external torque acting now
    double muscleForceAN = 0.0;    ///< cable tension of muscle a (never negative)
    double muscleForceBN = 0.0;    ///< cable tension of muscle b (never negative)
    double timeS = 0.0;            ///< simulated time since reset()
    bool atHardStop = false;       ///< |angle| beyond the stop angle (in contact)
};

/// The simulated PAM joint. Not thread-safe: one control thread drives it; construct and
/// reset it off the loop. The real-time calls (setValveCommands, step, measure, state) never
/// allocate, lock or throw. Same parameters, seed and command sequence give bit-identical
/// results.
class PamJointPlant {
public:
    /// Validates the parameters and disturbance config (throws std::invalid_argument naming
    /// the offending field), allocates all buffers and resets to 0 deg with empty muscles.
    /// Off the loop.
    PamJointPlant(const PlantParameters& params, const DisturbanceConfig& disturbance,
                  std::uint64_t seed);

    /// Restarts at time 0, at rest at @p initialAngleDeg, with both valves settled at the given
    /// pressures (which also become the pending commands) and all random generators re-seeded.
    /// Throws std::invalid_argument on a non-finite angle or a pressure outside [0, supply].
    /// Off the loop.
    void reset(double initialAngleDeg, double initialPressureABar, double initialPressureBBar);

    /// Sets both valve commands (gauge bar), clamped to [0, supply]; a NaN keeps the previous
    /// command of that valve. The valves see it after the dead time. Control thread.
    void setValveCommands(double pressureABar, double pressureBBar) noexcept;

    /// Advances the simulation by @p dtS seconds in integration_substeps equal steps of
    /// linearly implicit Euler (see docs/plant.md). Ignores dtS <= 0 or non-finite.
    /// Control thread.
    void step(double dtS) noexcept;

    /// Samples the sensors: true values plus seeded Gaussian noise, quantised by the A/D and
    /// saturated at the sensor ranges. Each call draws new noise. Control thread.
    PlantMeasurement measure() noexcept;

    /// An extra external torque (N*m, positive towards positive angles) added to the
    /// disturbance from the next step() on, until changed (training mode's torque pulses).
    /// Non-finite values count as 0; reset() does not clear it. Control thread.
    void setExtraTorqueNm(double torqueNm) noexcept {
        m_extraTorqueNm = std::isfinite(torqueNm) ? torqueNm : 0.0;
    }

    /// A mechanical block (fault injection): while set, the joint stays at its present angle
    /// whatever the muscles do; the valves and muscles work on. reset() does not clear it.
    /// Control thread.
    void setBlocked(bool blocked) noexcept { m_blocked = blocked; }

    /// The true state after the last reset() or step(). Control thread.
    const PlantState& state() const noexcept { return m_state; }

    /// The validated parameters. Any thread.
    const PlantParameters& parameters() const noexcept { return m_params; }

    /// Control pressure dp (p_a = p0 + dp, p_b = p0 - dp) that holds the joint at rest at
    /// @p angleDeg against gravity (no disturbance). Throws std::invalid_argument when p0 is
    /// outside [0, supply] and std::domain_error when no admissible dp balances the load.
    /// Off the loop.
    double equilibriumPressureDifferenceBar(double angleDeg, double nominalPressureBar) const;

private:
    /// A valve command and the plant time at which it was issued.
    struct TimedCommand {
        double timeS;
        double pressureAPa;
        double pressureBPa;
    };

    /// Net joint torque and the partial derivatives the implicit update needs.
    struct TorqueTerms {
        double torqueNm = 0.0;
        double dTorqueDVelocity = 0.0;  ///< N*m*s/rad, never positive
        double dTorqueDAngle = 0.0;     ///< N*m/rad, stop stiffness only, never positive
        double tensionAN = 0.0;
        double tensionBN = 0.0;
    };

    /// @p cosAngle is cos(angleRad), passed in because step() advances it by rotation.
    TorqueTerms evaluateTorque(double angleRad, double cosAngle, double velocityRadPerS,
                               double pressureAPa, double pressureBPa,
                               double disturbanceNm) const noexcept;
    void pushCommand(double pressureAPa, double pressureBPa) noexcept;
    const TimedCommand& delayedCommand(double tS) noexcept;
    void refreshState(double disturbanceNm) noexcept;

    PlantParameters m_params;
    DisturbanceSource m_disturbance;
    std::uint64_t m_seed;
    std::mt19937_64 m_noiseGenerator;
    std::normal_distribution<double> m_normal;

    // Constants derived once from the parameters (SI).
    MuscleCoefficients m_muscle;
    double m_inertiaKgM2;
    double m_supplyPa;
    double m_hardStopRad;
    double m_coulombScaleRadPerS;
    double m_travelRatio;      ///< r/L0 = d(eps)/d(theta)
    double m_gravityTorqueNm;  ///< -M*g*l, times cos(theta)
    int m_substeps;
    double m_angleStepDeg;
    double m_angleMaxCode;
    double m_pressureStepBar;
    double m_pressureMaxCode;

    // True continuous state (SI).
    double m_timeS = 0.0;
    double m_angleRad = 0.0;
    double m_velocityRadPerS = 0.0;
    double m_pressureAPa = 0.0;
    double m_pressureBPa = 0.0;
    double m_commandAPa = 0.0;
    double m_commandBPa = 0.0;
    bool m_blocked = false;

    // Disturbance torque of each substep of the current step (sized at construction).
    std::vector<double> m_substepTorquesNm;

    // Commands waiting out the dead time: fixed ring, allocated at construction.
    std::vector<TimedCommand> m_commandHistory;
    std::size_t m_historyOldest = 0;
    std::size_t m_historyCount = 0;

    PlantState m_state;
    double m_extraTorqueNm = 0.0;
};

}  // namespace softcpm
