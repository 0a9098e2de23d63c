#pragma once
/// @file SafetySupervisor.h
/// Checks every tick whether the machine is still safe to drive. Pure logic: it sees what the
/// control engine saw this tick and answers with the first fault found (or None). The engine
/// turns a fault into the safe state on the same tick; see docs/engine.md for the reactions.

#include <cstdint>
#include <string>

#include "core/SafetyTypes.h"

namespace softcpm {

/// Thresholds. Angles deg, pressures bar (gauge), times s. Defaults are for the reference
/// machine; every field is checked by validate(). Plain data.
struct SupervisorLimits {
    double prescribedLowerDeg = -40.0;  ///< the patient's prescribed range
    double prescribedUpperDeg = 40.0;
    double prescribedMarginDeg = 3.0;  ///< tolerated excursion beyond the prescribed range
    double machineLimitDeg = 40.0;     ///< the machine's rated range, symmetric
    double machineMarginDeg = 1.5;     ///< tolerated excursion beyond the machine range
    double maxVelocityDegPerS = 90.0;  ///< |estimated velocity| above this is a fault
    double minPressureBar = -0.3;      ///< measured pressures outside [min, max] are faults
    double maxPressureBar = 6.3;
    double angleSensorMinDeg = -170.0;  ///< physical span of the angle sensor
    double angleSensorMaxDeg = 170.0;
    double pressureSensorMinBar = -0.5;  ///< physical span of the pressure transducers
    double pressureSensorMaxBar = 10.5;
    double stuckTimeS = 0.3;    ///< angle within +-stuckBandDeg of where it was this long while
                                ///< the reference moves: twice the longest stall of a normal
                                ///< session (0.14 s, a spastic burst), and a controller on a
                                ///< frozen reading drives the joint into its stop within 0.5 s
    double stuckBandDeg = 0.1;  ///< half-width of "not moving": well above the reading's noise
                                ///< (10 sigma of the reference sensor), below 0.2 s of motion
                                ///< at the reference's 2 deg/s
    double stuckMinReferenceSpeedDegPerS = 2.0;  ///< reference speed that counts as "moving"
    double pressureFollowErrorBar = 1.0;         ///< |measured - commanded| beyond this ...
    double pressureFollowTimeS = 0.3;            ///< ... for this long: leak or stuck valve
    int maxConsecutiveOverruns = 50;             ///< configurable: real hardware and this VM differ
    double heartbeatTimeoutS = 1.0;              ///< GUI heartbeat older than this is a fault
    bool heartbeatRequired = false;              ///< only a GUI session sends heartbeats
    int maxConsecutiveReadErrors = 3;            ///< read failures before DeviceReadError
    int maxConsecutiveWriteErrors =
        1;  ///< failed writes in a row before DeviceWriteError (a networked device may lose a
            ///< reply: the CLI uses 3 for Modbus)
    double deviceTimeoutS = 0.01;             ///< a read/write slower than this counts as a timeout
    double trackingErrorLimitDeg = 10.0;      ///< |angle - reference| beyond this while the
                                              ///< controller drives ...
    double trackingErrorTimeS = 1.0;          ///< ... for this long: the joint does not follow
    double saturatedStillSpeedDegPerS = 1.0;  ///< |velocity| below this while the command is
                                              ///< cut at a valve limit ...
    double saturatedStillTimeS = 0.3;  ///< ... for this long: pushing with all it has, not moving
};

/// Everything the supervisor looks at in one tick.
struct SupervisorInput {
    double timeS = 0.0;         ///< engine time of this tick
    double dtS = 0.001;         ///< tick period
    bool readOk = true;         ///< device read succeeded this tick
    bool lastWriteOk = true;    ///< device write of the previous tick succeeded
    double deviceCallS = 0.0;   ///< duration of this tick's read (and last write)
    double angleDeg = 0.0;      ///< measured
    double pressureABar = 0.0;  ///< measured
    double pressureBBar = 0.0;
    bool patientStop = false;      ///< digital input
    double velocityDegPerS = 0.0;  ///< estimated (the controller's observer)
    double commandABar = 0.0;      ///< valve commands of the previous tick
    double commandBBar = 0.0;
    double referenceSpeedDegPerS = 0.0;  ///< |x_d'|, for the stuck-sensor check
    double referenceDeg = 0.0;           ///< x_d the controller tracked on the previous tick
    bool controllerActive = false;       ///< the controller drove the valves on the previous tick
    bool commandSaturated = false;       ///< ... and its command was cut at a valve limit
    bool motionActive = false;         ///< Approach/Running/Finishing: range and stuck checks apply
    bool pressureCheckActive = false;  ///< commands are meaningful (not in Idle)
    int consecutiveOverruns = 0;
    double heartbeatAgeS = 0.0;  ///< time since the GUI's last heartbeat
};

/// The first fault found this tick (kind None when all is well) and the values behind it.
struct FaultReport {
    FaultKind kind = FaultKind::None;
    double value = 0.0;        ///< the offending measurement
    double limit = 0.0;        ///< the threshold it crossed
    std::uint8_t channel = 0;  ///< 0 angle, 1 p_a, 2 p_b
};

/// The longest each timed check ran without reaching its time, and the largest tracking error
/// while the controller drove, since the last reset(): how close a session came to each limit.
struct SupervisorHighWater {
    double stuckForS = 0.0;
    double pressureNotFollowingForS = 0.0;  ///< the longer of the two valves
    double saturatedStillForS = 0.0;
    double trackingErrorForS = 0.0;
    double trackingErrorDeg = 0.0;  ///< largest |angle - reference| while controllerActive
};

/// Stateful (timers for the stuck, following, saturation and tracking checks, error counters)
/// but allocation-free.
///
/// check() reports the first fault in this priority order (first found wins):
///  1. Device. DeviceReadError once maxConsecutiveReadErrors reads in a row failed (value: the
///     failures in a row, limit: maxConsecutiveReadErrors); DeviceWriteError when lastWriteOk
///     is false (value and limit NaN); DeviceTimeout when deviceCallS > deviceTimeoutS.
///     While readOk is false the reading is not trusted: checks 2 to 8 are skipped for that
///     tick and their timers neither advance nor restart.
///  2. SensorNotFinite: angle, p_a or p_b NaN or infinite, channels 0, 1, 2 in that order
///     (limit NaN); then SensorOutOfRange: outside the sensor's span (limit: the span end).
///  3. PressureLimit: p_a or p_b outside [minPressureBar, maxPressureBar].
///  4. AngleOutsideMachineRange: |angle| > machineLimitDeg + machineMarginDeg; checked in
///     every state, idle too: it is the hardware limit.
///  5. AngleOutsidePrescribedRange, only while motionActive: angle below
///     prescribedLowerDeg - prescribedMarginDeg or above prescribedUpperDeg + prescribedMarginDeg.
///  6. VelocityLimit: |velocityDegPerS| > maxVelocityDegPerS.
///  7. SensorStuck, only while motionActive and referenceSpeedDegPerS >= stuckMinReference-
///     SpeedDegPerS: the angle stayed within +-stuckBandDeg of an anchor reading for stuckTimeS,
///     or for a third of it while the reference (at its present speed) moved 20 bands (value:
///     that time, limit: the time that applied). A noisy reading that does not follow trips it
///     as surely as a frozen one; so does a blocked joint, which the angle reading cannot tell
///     from a stuck sensor. A reading outside the band, and any tick on which the check does
///     not apply, makes that reading the new anchor and restarts the timer.
///  8. PressureNotFollowing, only while pressureCheckActive: |measured - commanded| >
///     pressureFollowErrorBar for pressureFollowTimeS without a break, per valve (channel 1
///     p_a first, then 2 p_b; value: measured - commanded, limit: the threshold on that side).
///  9. SaturatedNotMoving, only while controllerActive: commandSaturated and |velocityDegPerS|
///     < saturatedStillSpeedDegPerS (a NaN velocity counts as still) for saturatedStillTimeS
///     without a break (value: that time, limit: saturatedStillTimeS): the muscles push with
///     everything the valves give and the joint stays where it is (blocked joint, a stop, a
///     slipped sensor that drove the joint into its stop).
/// 10. TrackingErrorLimit, only while controllerActive: |angleDeg - referenceDeg| >
///     trackingErrorLimitDeg for trackingErrorTimeS without a break (value: the error, limit:
///     the bound on the side crossed): the joint does not follow, whatever the cause.
/// 11. ConsecutiveOverruns: consecutiveOverruns >= maxConsecutiveOverruns.
/// 12. GuiHeartbeatLost: heartbeatRequired and heartbeatAgeS > heartbeatTimeoutS.
/// 13. PatientStop: patientStop set (value and limit NaN). Honoured even on a failed read:
///     stopping on a doubtful stop request is the safe side.
///
/// value is the offending measurement and limit the threshold it crossed, signed on the side
/// crossed for two-sided checks (angle, pressure, velocity limits: e.g. limit -41.5 for an angle
/// of -42). channel is 0 (angle) unless stated; it is 0 for the non-sensor faults.
///
/// Timing: a threshold fault is reported on the tick its input crosses the threshold. The timed
/// checks (8, 9, 10) add dtS on every tick their condition holds, counting the first such
/// tick, and report on the tick the sum reaches the time (a relative 1e-9 absorbs the rounding
/// of the sum). The stuck check (7) adds dtS on every tick after its anchor tick: a reading
/// that stops on tick k (its anchor set at the latest on k) is reported on tick
/// k + stuckTimeS / dtS at the latest. DeviceReadError is reported on the
/// maxConsecutiveReadErrors-th failed read. The timers advance on every trusted tick whatever fault
/// is reported, so a higher-priority fault does not hide a lower one's history. Comparisons fail
/// safe: a NaN velocity, device-call time, heartbeat age or command counts as beyond its threshold;
/// a non-finite or negative dtS adds nothing.
class SafetySupervisor {
public:
    /// Empty string when the limits are consistent, else a message naming the first bad field
    /// (snake_case, e.g. 'prescribed_lower_deg') and its allowed range. Every field must be
    /// finite; the prescribed range must lie inside the machine range (lower < upper); margins
    /// >= 0; times, speeds and thresholds > 0; counts >= 1; min pressure < max pressure; each
    /// sensor span must reach strictly beyond the limits checked on it, so that a reading
    /// saturated at the end of its span still trips the limit. Any thread; off the loop.
    static std::string validate(const SupervisorLimits& limits);

    /// Throws std::invalid_argument with validate()'s message. Off the loop.
    explicit SafetySupervisor(const SupervisorLimits& limits);

    /// Replaces the limits (e.g. a new prescription); throws like the constructor and then keeps
    /// the old ones. Timers and counters are kept: reset() clears them. Off the loop.
    void setLimits(const SupervisorLimits& limits);
    const SupervisorLimits& limits() const noexcept { return m_limits; }

    /// Clears timers and counters (at session start and after an acknowledgement). Control thread.
    void reset() noexcept;

    /// Checks one tick; returns the first fault by the priority documented above (kind None,
    /// value, limit and channel 0 when all is well). Call once per tick, in tick order.
    /// Control thread: no allocation, lock, exception or I/O.
    FaultReport check(const SupervisorInput& input) noexcept;

    /// How close the checks came to their limits since the last reset(). Control thread (or
    /// any thread once the loop has stopped).
    const SupervisorHighWater& highWater() const noexcept { return m_highWater; }

private:
    SupervisorLimits m_limits;
    double m_stuckAnchorDeg = 0.0;
    double m_stuckForS = 0.0;
    bool m_haveStuckAnchor = false;
    double m_saturatedStillForS = 0.0;
    double m_trackingErrorForS = 0.0;
    SupervisorHighWater m_highWater;
    double m_followErrorForS[2] = {0.0, 0.0};
    int m_consecutiveReadErrors = 0;
    int m_consecutiveWriteErrors = 0;
};

}  // namespace softcpm
