#include "core/SafetySupervisor.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace softcpm {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The timers sum dtS tick by tick; 0.001 added 500 times is not exactly 0.5. This relative
// slack makes "reaches the time" land on the tick the header promises instead of one later.
constexpr double kTimerSlack = 1e-9;

// The stuck check is due early once the reference, at its present speed, has moved this many
// stuck bands while the reading stayed inside one (2 deg with the default 0.1 deg band).
constexpr double kStuckEarlyTravelBands = 20.0;

// ---- validate() helpers (off the loop: they allocate) ------------------------------------

std::string formatNumber(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

// "'name' must be <range> <unit><why> (got <value>)"; the one shape of every message.
std::string rangeMessage(const char* name, const std::string& range, const char* unit,
                         const std::string& why, double value) {
    std::string message = "'";
    message += name;
    message += "' must be ";
    message += range;
    if (*unit != '\0') {
        message += " ";
        message += unit;
    }
    message += why;
    message += " (got ";
    message += formatNumber(value);
    message += ")";
    return message;
}

std::string checkFinite(const char* name, double value, const char* unit, const std::string& why) {
    if (std::isfinite(value)) {
        return {};
    }
    return rangeMessage(name, "a finite number of", unit, why, value);
}

// value > min (strict) or value >= min; finite in both cases.
std::string checkAbove(const char* name, double value, double min, bool inclusive, const char* unit,
                       const std::string& why = {}) {
    const bool ok = std::isfinite(value) && (inclusive ? value >= min : value > min);
    if (ok) {
        return {};
    }
    return rangeMessage(name, (inclusive ? "at least " : "greater than ") + formatNumber(min), unit,
                        why, value);
}

// value < max (strict); finite.
std::string checkBelow(const char* name, double value, double max, const char* unit,
                       const std::string& why) {
    if (std::isfinite(value) && value < max) {
        return {};
    }
    return rangeMessage(name, "less than " + formatNumber(max), unit, why, value);
}

// lower <= value < upper, or lower < value <= upper when the open end is the lower one.
std::string checkInterval(const char* name, double value, double lower, bool lowerInclusive,
                          double upper, bool upperInclusive, const char* unit,
                          const std::string& why) {
    const bool lowerOk = lowerInclusive ? value >= lower : value > lower;
    const bool upperOk = upperInclusive ? value <= upper : value < upper;
    if (std::isfinite(value) && lowerOk && upperOk) {
        return {};
    }
    const std::string range = std::string("in ") + (lowerInclusive ? "[" : "(") +
                              formatNumber(lower) + ", " + formatNumber(upper) +
                              (upperInclusive ? "]" : ")");
    return rangeMessage(name, range, unit, why, value);
}

std::string checkCount(const char* name, int value) {
    if (value >= 1) {
        return {};
    }
    return rangeMessage(name, "a whole number of at least 1", "", "", value);
}

// ---- check() helpers (control thread: no allocation) --------------------------------------

FaultReport report(FaultKind kind, double value, double limit, std::uint8_t channel) noexcept {
    FaultReport r;
    r.kind = kind;
    r.value = value;
    r.limit = limit;
    r.channel = channel;
    return r;
}

// Two-sided span or limit check of one reading; kind None when inside [lower, upper].
FaultReport checkBand(FaultKind kind, double value, double lower, double upper,
                      std::uint8_t channel) noexcept {
    if (value < lower) {
        return report(kind, value, lower, channel);
    }
    if (value > upper) {
        return report(kind, value, upper, channel);
    }
    return {};
}

// |value| <= limit or a fault with the limit signed on the side crossed. Written as a negated
// "inside" test so that NaN, which compares false, lands on the fault side.
FaultReport checkMagnitude(FaultKind kind, double value, double limit,
                           std::uint8_t channel) noexcept {
    if (std::fabs(value) <= limit) {
        return {};
    }
    return report(kind, value, std::signbit(value) ? -limit : limit, channel);
}

bool timerReached(double accumulatedS, double requiredS) noexcept {
    return accumulatedS >= requiredS * (1.0 - kTimerSlack);
}

}  // namespace

std::string SafetySupervisor::validate(const SupervisorLimits& l) {
    // Ordered so that every bound a message quotes has been checked before it is quoted.
    if (auto e = checkAbove("machine_limit_deg", l.machineLimitDeg, 0.0, false, "deg");
        !e.empty()) {
        return e;
    }
    if (auto e = checkAbove("machine_margin_deg", l.machineMarginDeg, 0.0, true, "deg");
        !e.empty()) {
        return e;
    }
    if (auto e =
            checkInterval("prescribed_lower_deg", l.prescribedLowerDeg, -l.machineLimitDeg, true,
                          l.machineLimitDeg, false, "deg", ", inside +-machine_limit_deg");
        !e.empty()) {
        return e;
    }
    if (auto e = checkInterval("prescribed_upper_deg", l.prescribedUpperDeg, l.prescribedLowerDeg,
                               false, l.machineLimitDeg, true, "deg",
                               ", above prescribed_lower_deg and at most machine_limit_deg");
        !e.empty()) {
        return e;
    }
    if (auto e = checkAbove("prescribed_margin_deg", l.prescribedMarginDeg, 0.0, true, "deg");
        !e.empty()) {
        return e;
    }
    if (auto e = checkAbove("max_velocity_deg_per_s", l.maxVelocityDegPerS, 0.0, false, "deg/s");
        !e.empty()) {
        return e;
    }
    if (auto e =
            checkFinite("min_pressure_bar", l.minPressureBar, "bar", ", below max_pressure_bar");
        !e.empty()) {
        return e;
    }
    if (auto e = checkAbove("max_pressure_bar", l.maxPressureBar, l.minPressureBar, false, "bar",
                            ", above min_pressure_bar");
        !e.empty()) {
        return e;
    }
    // The sensor must see past the fault thresholds: a reading saturated at the end of its
    // span must still trip the machine range or the pressure limit.
    const double machineEdgeDeg = l.machineLimitDeg + l.machineMarginDeg;
    if (auto e = checkBelow("angle_sensor_min_deg", l.angleSensorMinDeg, -machineEdgeDeg, "deg",
                            ", below -(machine_limit_deg + machine_margin_deg)");
        !e.empty()) {
        return e;
    }
    if (auto e = checkAbove("angle_sensor_max_deg", l.angleSensorMaxDeg, machineEdgeDeg, false,
                            "deg", ", above machine_limit_deg + machine_margin_deg");
        !e.empty()) {
        return e;
    }
    if (auto e = checkBelow("pressure_sensor_min_bar", l.pressureSensorMinBar, l.minPressureBar,
                            "bar", ", below min_pressure_bar");
        !e.empty()) {
        return e;
    }
    if (auto e = checkAbove("pressure_sensor_max_bar", l.pressureSensorMaxBar, l.maxPressureBar,
                            false, "bar", ", above max_pressure_bar");
        !e.empty()) {
        return e;
    }
    if (auto e = checkAbove("stuck_time_s", l.stuckTimeS, 0.0, false, "s"); !e.empty()) {
        return e;
    }
    if (auto e = checkAbove("stuck_band_deg", l.stuckBandDeg, 0.0, false, "deg"); !e.empty()) {
        return e;
    }
    // Zero would flag a joint that rests because its reference rests.
    if (auto e = checkAbove("stuck_min_reference_speed_deg_per_s", l.stuckMinReferenceSpeedDegPerS,
                            0.0, false, "deg/s");
        !e.empty()) {
        return e;
    }
    if (auto e =
            checkAbove("pressure_follow_error_bar", l.pressureFollowErrorBar, 0.0, false, "bar");
        !e.empty()) {
        return e;
    }
    if (auto e = checkAbove("pressure_follow_time_s", l.pressureFollowTimeS, 0.0, false, "s");
        !e.empty()) {
        return e;
    }
    if (auto e = checkCount("max_consecutive_overruns", l.maxConsecutiveOverruns); !e.empty()) {
        return e;
    }
    if (auto e = checkAbove("heartbeat_timeout_s", l.heartbeatTimeoutS, 0.0, false, "s");
        !e.empty()) {
        return e;
    }
    if (auto e = checkCount("max_consecutive_read_errors", l.maxConsecutiveReadErrors);
        !e.empty()) {
        return e;
    }
    if (auto e = checkCount("max_consecutive_write_errors", l.maxConsecutiveWriteErrors);
        !e.empty()) {
        return e;
    }
    if (auto e = checkAbove("device_timeout_s", l.deviceTimeoutS, 0.0, false, "s"); !e.empty()) {
        return e;
    }
    if (auto e = checkAbove("tracking_error_limit_deg", l.trackingErrorLimitDeg, 0.0, false, "deg");
        !e.empty()) {
        return e;
    }
    if (auto e = checkAbove("tracking_error_time_s", l.trackingErrorTimeS, 0.0, false, "s");
        !e.empty()) {
        return e;
    }
    if (auto e = checkAbove("saturated_still_speed_deg_per_s", l.saturatedStillSpeedDegPerS, 0.0,
                            false, "deg/s");
        !e.empty()) {
        return e;
    }
    if (auto e = checkAbove("saturated_still_time_s", l.saturatedStillTimeS, 0.0, false, "s");
        !e.empty()) {
        return e;
    }
    return {};
}

SafetySupervisor::SafetySupervisor(const SupervisorLimits& limits) : m_limits(limits) {
    if (auto e = validate(limits); !e.empty()) {
        throw std::invalid_argument(e);
    }
}

void SafetySupervisor::setLimits(const SupervisorLimits& limits) {
    if (auto e = validate(limits); !e.empty()) {
        throw std::invalid_argument(e);
    }
    m_limits = limits;
}

void SafetySupervisor::reset() noexcept {
    m_stuckAnchorDeg = 0.0;
    m_stuckForS = 0.0;
    m_haveStuckAnchor = false;
    m_saturatedStillForS = 0.0;
    m_trackingErrorForS = 0.0;
    m_highWater = {};
    m_followErrorForS[0] = 0.0;
    m_followErrorForS[1] = 0.0;
    m_consecutiveReadErrors = 0;
    m_consecutiveWriteErrors = 0;
}

FaultReport SafetySupervisor::check(const SupervisorInput& in) noexcept {
    const SupervisorLimits& l = m_limits;
    // A broken tick period must not poison the timers with NaN (which would never reach
    // the time again) nor run them backwards.
    const double dtS = (std::isfinite(in.dtS) && in.dtS > 0.0) ? in.dtS : 0.0;

    // State first, every tick, independent of which fault ends up reported.
    if (in.readOk) {
        m_consecutiveReadErrors = 0;
    } else if (m_consecutiveReadErrors < INT_MAX) {
        ++m_consecutiveReadErrors;
    }
    if (in.lastWriteOk) {
        m_consecutiveWriteErrors = 0;
    } else if (m_consecutiveWriteErrors < INT_MAX) {
        ++m_consecutiveWriteErrors;
    }
    const bool stuckApplies =
        in.motionActive && in.referenceSpeedDegPerS >= l.stuckMinReferenceSpeedDegPerS;
    if (in.readOk) {
        // Within a band, not bit-identical: a frozen converter repeats its last word, but a
        // stuck potentiometer or a blocked joint still shows the noise of the reading. A
        // non-finite reading (reported below) anchors nothing.
        const bool withinBand =
            m_haveStuckAnchor && std::fabs(in.angleDeg - m_stuckAnchorDeg) <= l.stuckBandDeg;
        if (stuckApplies && withinBand) {
            m_stuckForS += dtS;
        } else {
            m_stuckForS = 0.0;
            m_stuckAnchorDeg = in.angleDeg;
            m_haveStuckAnchor = stuckApplies && std::isfinite(in.angleDeg);
        }

        // Negated comparisons: a NaN velocity counts as still, a NaN error as too large.
        const bool saturatedStill =
            in.controllerActive && in.commandSaturated &&
            !(std::fabs(in.velocityDegPerS) >= l.saturatedStillSpeedDegPerS);
        m_saturatedStillForS = saturatedStill ? m_saturatedStillForS + dtS : 0.0;
        const bool tracking = std::fabs(in.angleDeg - in.referenceDeg) <= l.trackingErrorLimitDeg;
        m_trackingErrorForS = (in.controllerActive && !tracking) ? m_trackingErrorForS + dtS : 0.0;
        SupervisorHighWater& h = m_highWater;
        h.stuckForS = std::max(h.stuckForS, m_stuckForS);
        h.saturatedStillForS = std::max(h.saturatedStillForS, m_saturatedStillForS);
        h.trackingErrorForS = std::max(h.trackingErrorForS, m_trackingErrorForS);
        if (in.controllerActive && std::isfinite(in.angleDeg)) {
            h.trackingErrorDeg =
                std::max(h.trackingErrorDeg, std::fabs(in.angleDeg - in.referenceDeg));
        }

        const double measured[2] = {in.pressureABar, in.pressureBBar};
        const double commanded[2] = {in.commandABar, in.commandBBar};
        for (int valve = 0; valve < 2; ++valve) {
            // Negated so that a NaN error counts as not following.
            const bool following =
                std::fabs(measured[valve] - commanded[valve]) <= l.pressureFollowErrorBar;
            m_followErrorForS[valve] =
                (in.pressureCheckActive && !following) ? m_followErrorForS[valve] + dtS : 0.0;
            m_highWater.pressureNotFollowingForS =
                std::max(m_highWater.pressureNotFollowingForS, m_followErrorForS[valve]);
        }
    }

    // 1. Device.
    if (m_consecutiveReadErrors >= l.maxConsecutiveReadErrors) {
        return report(FaultKind::DeviceReadError, m_consecutiveReadErrors,
                      l.maxConsecutiveReadErrors, 0);
    }
    if (m_consecutiveWriteErrors >= l.maxConsecutiveWriteErrors) {
        return report(FaultKind::DeviceWriteError, m_consecutiveWriteErrors,
                      l.maxConsecutiveWriteErrors, 0);
    }
    if (!(in.deviceCallS <= l.deviceTimeoutS)) {
        return report(FaultKind::DeviceTimeout, in.deviceCallS, l.deviceTimeoutS, 0);
    }

    if (in.readOk) {
        // 2. Sensors: a non-finite reading on any channel outranks a span violation.
        const double readings[3] = {in.angleDeg, in.pressureABar, in.pressureBBar};
        for (std::uint8_t channel = 0; channel < 3; ++channel) {
            if (!std::isfinite(readings[channel])) {
                return report(FaultKind::SensorNotFinite, readings[channel], kNaN, channel);
            }
        }
        if (auto r = checkBand(FaultKind::SensorOutOfRange, in.angleDeg, l.angleSensorMinDeg,
                               l.angleSensorMaxDeg, 0);
            r.kind != FaultKind::None) {
            return r;
        }
        for (std::uint8_t channel = 1; channel < 3; ++channel) {
            if (auto r = checkBand(FaultKind::SensorOutOfRange, readings[channel],
                                   l.pressureSensorMinBar, l.pressureSensorMaxBar, channel);
                r.kind != FaultKind::None) {
                return r;
            }
        }
        // 3. Pressures.
        for (std::uint8_t channel = 1; channel < 3; ++channel) {
            if (auto r = checkBand(FaultKind::PressureLimit, readings[channel], l.minPressureBar,
                                   l.maxPressureBar, channel);
                r.kind != FaultKind::None) {
                return r;
            }
        }
        // 4. The machine's range, in every state.
        if (auto r = checkMagnitude(FaultKind::AngleOutsideMachineRange, in.angleDeg,
                                    l.machineLimitDeg + l.machineMarginDeg, 0);
            r.kind != FaultKind::None) {
            return r;
        }
        // 5. The patient's range, only while the machine moves the patient.
        if (in.motionActive) {
            if (auto r = checkBand(FaultKind::AngleOutsidePrescribedRange, in.angleDeg,
                                   l.prescribedLowerDeg - l.prescribedMarginDeg,
                                   l.prescribedUpperDeg + l.prescribedMarginDeg, 0);
                r.kind != FaultKind::None) {
                return r;
            }
        }
        // 6. Velocity.
        if (auto r = checkMagnitude(FaultKind::VelocityLimit, in.velocityDegPerS,
                                    l.maxVelocityDegPerS, 0);
            r.kind != FaultKind::None) {
            return r;
        }
        // 7. Stuck angle sensor (the timer is zero whenever the check does not apply).
        // Fast strokes need no full stuckTimeS: a joint left behind by 20 bands of reference
        // motion is far off already, and a controller on a frozen reading drives the joint
        // into its stop within a few tenths of a second at 15 deg/s.
        if (stuckApplies) {
            const double travelTimeS = kStuckEarlyTravelBands * l.stuckBandDeg /
                                       std::max(in.referenceSpeedDegPerS, 1e-9);
            const double dueS =
                std::min(l.stuckTimeS, std::max(l.stuckTimeS / 3.0, travelTimeS));
            if (timerReached(m_stuckForS, dueS)) {
                return report(FaultKind::SensorStuck, m_stuckForS, dueS, 0);
            }
        }
        // 8. Pressures not following their commands (timers zero while the check is off).
        const double commanded[2] = {in.commandABar, in.commandBBar};
        for (int valve = 0; valve < 2; ++valve) {
            if (in.pressureCheckActive &&
                timerReached(m_followErrorForS[valve], l.pressureFollowTimeS)) {
                const double error = readings[valve + 1] - commanded[valve];
                const double limit =
                    std::signbit(error) ? -l.pressureFollowErrorBar : l.pressureFollowErrorBar;
                return report(FaultKind::PressureNotFollowing, error, limit,
                              static_cast<std::uint8_t>(valve + 1));
            }
        }
        // 9. Pushing at a valve limit and not moving.
        if (in.controllerActive && timerReached(m_saturatedStillForS, l.saturatedStillTimeS)) {
            return report(FaultKind::SaturatedNotMoving, m_saturatedStillForS,
                          l.saturatedStillTimeS, 0);
        }
        // 10. Not following the reference.
        if (in.controllerActive && timerReached(m_trackingErrorForS, l.trackingErrorTimeS)) {
            const double error = in.angleDeg - in.referenceDeg;
            return report(FaultKind::TrackingErrorLimit, error,
                          std::signbit(error) ? -l.trackingErrorLimitDeg : l.trackingErrorLimitDeg,
                          0);
        }
    }

    // 11. Timing.
    if (in.consecutiveOverruns >= l.maxConsecutiveOverruns) {
        return report(FaultKind::ConsecutiveOverruns, in.consecutiveOverruns,
                      l.maxConsecutiveOverruns, 0);
    }
    // 12. GUI alive (negated so that a NaN age counts as lost).
    if (l.heartbeatRequired && !(in.heartbeatAgeS <= l.heartbeatTimeoutS)) {
        return report(FaultKind::GuiHeartbeatLost, in.heartbeatAgeS, l.heartbeatTimeoutS, 0);
    }
    // 13. The patient's stop button; also on a failed read, stopping is the safe side.
    if (in.patientStop) {
        return report(FaultKind::PatientStop, kNaN, kNaN, 0);
    }
    return {};
}

}  // namespace softcpm
