#pragma once
/// @file IdentificationPlan.h
/// The excitation of an identification run (docs/commissioning.md): the joint is held
/// closed-loop at three or more angles while a bounded pseudo-random binary signal (PRBS) in
/// dp is added to the holding command, then a slow quasi-static sweep goes down and up through
/// the same range. The plan is a pure function of time: the control thread evaluates it, the
/// estimators use it to find the segments of the record.

#include <cstdint>
#include <string>
#include <vector>

namespace softcpm {

/// What the plan asks for; angles deg, pressures bar, times s. Plain data; validate() names
/// the first field out of range.
struct IdentificationPlanConfig {
    std::vector<double> anglesDeg{-15.0, 0.0, 15.0};  ///< holding angles, ascending, >= 3
    double settleS = 1.0;      ///< hold before each excitation (the holding loop settles)
    double excitationS = 4.0;  ///< PRBS length at each angle
    /// The most dp excitation, +/- this. The IdentificationController scales the plan's PRBS
    /// between prbsStartFraction of it and all of it so that the joint moves at about
    /// targetSpeedDegPerS: a light limb needs far less than a stiff, rough one.
    double prbsAmplitudeBar = 0.45;
    double prbsStartFraction = 0.1;  ///< the level at the first angle, of prbsAmplitudeBar
    /// RMS joint speed the excitation level aims at. 10 deg/s: enough sliding to fit b on a
    /// joint with four times the reference friction, and slow enough that the valves' flow
    /// limit does not show in the valve fit of a 10 ms valve.
    double targetSpeedDegPerS = 10.0;
    double prbsClockS = 0.06;        ///< one PRBS bit: a doublet of two half-clocks
    double moveSpeedDegPerS = 10.0;  ///< peak speed between holding angles
    double sweepSpeedDegPerS = 4.0;  ///< quasi-static sweep speed
    double sweepEndHoldS = 0.5;      ///< rest at each end of the sweep
    std::uint64_t seed = 1;          ///< the PRBS is reproducible

    /// Empty when usable, else a message naming the field and the allowed range. Any thread.
    std::string validate() const;
};

/// Which part of the plan a time falls in.
enum class IdentificationPhase { Settle, Excite, Move, SweepDown, SweepUp, Done };

/// The plan at one instant.
struct IdentificationPoint {
    IdentificationPhase phase = IdentificationPhase::Done;
    double setpointDeg = 0.0;              ///< where the holding loop keeps the joint
    double setpointVelocityDegPerS = 0.0;  ///< its rate
    double excitationBar = 0.0;            ///< dp added to the holding command
    int angleIndex = -1;                   ///< holding angle of a Settle/Excite phase, else -1
};

/// One contiguous part of the plan, in plan time.
struct IdentificationSegment {
    IdentificationPhase phase = IdentificationPhase::Done;
    double startS = 0.0;
    double endS = 0.0;
    double fromDeg = 0.0;
    double toDeg = 0.0;
    int angleIndex = -1;
};

/// The whole run, laid out at construction: settle and excite at each angle (the one nearest 0
/// first, then the others in ascending order), move between them, then sweep from the highest
/// angle down to the lowest and back up, and return to the first angle. Immutable; at() never
/// allocates.
class IdentificationPlan {
public:
    /// Throws std::invalid_argument with validate()'s message. Off the loop.
    explicit IdentificationPlan(const IdentificationPlanConfig& config);

    /// The plan at plan time @p tS (before 0: the first hold; after the end: Done at the
    /// start angle). Any thread; real-time safe.
    IdentificationPoint at(double tS) const noexcept;

    double durationS() const noexcept { return m_durationS; }
    const IdentificationPlanConfig& config() const noexcept { return m_config; }
    const std::vector<IdentificationSegment>& segments() const noexcept { return m_segments; }
    /// Lowest and highest angle the plan visits. Any thread.
    double lowestDeg() const noexcept { return m_config.anglesDeg.front(); }
    /// Where the plan starts and ends: the holding angle nearest 0. Any thread.
    double startDeg() const noexcept { return m_config.anglesDeg[m_order.front()]; }
    double highestDeg() const noexcept { return m_config.anglesDeg.back(); }

private:
    double prbsLevel(const IdentificationSegment& segment, double tS) const noexcept;

    IdentificationPlanConfig m_config;
    std::vector<IdentificationSegment> m_segments;
    std::vector<std::size_t> m_order;              ///< holding angles in the order visited
    std::vector<std::vector<signed char>> m_prbs;  ///< per angle, one +/-1 per clock
    double m_durationS = 0.0;
};

/// "settle", "excite", "move", "sweep_down", "sweep_up", "done". Any thread.
const char* identificationPhaseName(IdentificationPhase phase) noexcept;

}  // namespace softcpm
