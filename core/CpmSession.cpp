#include "core/CpmSession.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace softcpm {

static_assert(
    std::is_trivially_copyable_v<CpmSessionConfig>,
    "the command channel copies CpmSessionConfig on the control thread: it must not allocate");

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Slack for comparing accumulated tick times with configured durations: 1000 additions of
/// 0.001 do not sum to exactly 1.
constexpr double kTimeSlackS = 1e-9;
/// Longest tick the session integrates; a longer gap (a stall) must not jump the reference.
constexpr double kMaxDtS = 0.1;
/// Time constant of the average of the commands sent that holds and ramps take over: about the
/// valves' own lag (25 ms on the reference plant), so it is close to what they pass on.
constexpr double kSentAverageTimeS = 0.025;

std::string formatNumber(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", value);
    return buffer;
}

/// Duration of a trapezoidal (MotionGenerator) stroke from rest to rest.
double strokeTimeS(double distanceDeg, double speedDegPerS, double accelDegPerS2) noexcept {
    if (distanceDeg <= 0.0) {
        return 0.0;
    }
    if (distanceDeg >= speedDegPerS * speedDegPerS / accelDegPerS2) {
        return distanceDeg / speedDegPerS + speedDegPerS / accelDegPerS2;
    }
    return 2.0 * std::sqrt(distanceDeg / accelDegPerS2);
}

double finiteOr(double value, double fallback) noexcept {
    return std::isfinite(value) ? value : fallback;
}

bool samePrescription(const CpmSessionConfig& a, const CpmSessionConfig& b) noexcept {
    return a.prescribedLowerDeg == b.prescribedLowerDeg &&
           a.prescribedUpperDeg == b.prescribedUpperDeg &&
           a.prescribedMaxSpeedDegPerS == b.prescribedMaxSpeedDegPerS &&
           a.machineLimitDeg == b.machineLimitDeg;
}

}  // namespace

// --- validation -----------------------------------------------------------------------------

namespace {

struct FieldInfo {
    const char* name;  ///< snake case, as in scenario files and the CLI
    const char* unit;  ///< "" for a count or a choice
    bool integer;      ///< an int (or enumeration) field: formatted without %g
};

/// Indexed by CpmSessionField.
constexpr FieldInfo kFieldInfo[] = {
    {"machine_limit_deg", "deg", false},
    {"prescribed_lower_deg", "deg", false},
    {"prescribed_upper_deg", "deg", false},
    {"prescribed_max_speed_deg_per_s", "deg/s", false},
    {"lower_deg", "deg", false},
    {"upper_deg", "deg", false},
    {"speed_deg_per_s", "deg/s", false},
    {"acceleration_deg_per_s2", "deg/s^2", false},
    {"pause_lower_s", "s", false},
    {"pause_upper_s", "s", false},
    {"cycles", "", true},
    {"duration_s", "s", false},
    {"warmup_cycles", "", true},
    {"rest_angle_deg", "deg", false},
    {"approach_speed_deg_per_s", "deg/s", false},
    {"approach_acceleration_deg_per_s2", "deg/s^2", false},
    {"supply_pressure_bar", "bar", false},
    {"nominal_pressure_bar", "bar", false},
    {"checks_duration_s", "s", false},
    {"checks_pressure_tolerance_bar", "bar", false},
    {"ramp_down_s", "s", false},
    {"rest_pressure_bar", "bar", false},
    {"reverse_on_load_threshold_nm", "N m", false},
    {"reverse_on_load_hold_s", "s", false},
    {"reverse_on_load_max_count", "", true},
    {"reverse_on_load_window_s", "s", false},
    {"comfort_shrink_deg", "deg", false},
    {"comfort_cycles", "", true},
    {"comfort_climb_deg_per_cycle", "deg", false},
    {"patient_stop_reaction", "", true},
};
static_assert(std::size(kFieldInfo) ==
              static_cast<std::size_t>(CpmSessionField::PatientStopReaction) + 1);

const FieldInfo& fieldInfo(CpmSessionField field) {
    return kFieldInfo[static_cast<std::size_t>(field)];
}

/// Collects check()'s issues.
class Checker {
public:
    explicit Checker(std::vector<CpmSessionIssue>& issues) : m_issues(issues) {}

    /// Reports @p value outside [lo, hi]; true when it did. A range that is not finite or
    /// empty derives from a bad field (reported already): nothing is checked against it. The
    /// negated comparison also rejects NaN.
    bool range(CpmSessionField field, double value, double lo, double hi,
               CpmSessionLimit loFrom = CpmSessionLimit::Fixed,
               CpmSessionLimit hiFrom = CpmSessionLimit::Fixed) {
        if (!(std::isfinite(lo) && std::isfinite(hi) && lo <= hi)) {
            return false;
        }
        if (value >= lo && value <= hi && std::isfinite(value)) {
            return false;
        }
        add(field, CpmSessionRule::Range, value, lo, hi, loFrom, hiFrom);
        return true;
    }

    /// Reports one issue; @p other as CpmSessionIssue::other (NaN where the rule has none).
    void add(CpmSessionField field, CpmSessionRule rule, double value, double lo, double hi,
             CpmSessionLimit loFrom = CpmSessionLimit::Fixed,
             CpmSessionLimit hiFrom = CpmSessionLimit::Fixed,
             double other = std::numeric_limits<double>::quiet_NaN()) {
        CpmSessionIssue issue;
        issue.field = field;
        issue.rule = rule;
        issue.value = value;
        issue.min = lo;
        issue.max = hi;
        issue.minFrom = loFrom;
        issue.maxFrom = hiFrom;
        issue.other = other;
        m_issues.push_back(issue);
    }

private:
    std::vector<CpmSessionIssue>& m_issues;
};

/// max(@p a, @p b), NaN when either is (std::max would drop a NaN @p b).
double nanMax(double a, double b) noexcept { return std::isnan(b) ? b : std::max(a, b); }
double nanMin(double a, double b) noexcept { return std::isnan(b) ? b : std::min(a, b); }

}  // namespace

std::vector<CpmSessionIssue> CpmSession::check(const CpmSessionConfig& c) {
    using F = CpmSessionField;
    using L = CpmSessionLimit;
    std::vector<CpmSessionIssue> issues;
    Checker report(issues);
    const double m = c.machineLimitDeg;
    report.range(F::MachineLimit, m, 1.0, kMaxMachineLimitDeg);
    report.range(F::PrescribedLower, c.prescribedLowerDeg, -m, m, L::Machine, L::Machine);
    const bool prescribedUpperBad =
        report.range(F::PrescribedUpper, c.prescribedUpperDeg, -m, m, L::Machine, L::Machine);
    const auto span = [&](F field, double lower, double upper, double lo, double hi, L loFrom,
                          L hiFrom) {
        // A lower end that is not a number has its own issue; a span from it says nothing.
        if (std::isfinite(lower) && !(upper - lower >= kMinSpanDeg)) {
            report.add(field, CpmSessionRule::MinSpan, upper, lo, hi, loFrom, hiFrom, lower);
        }
    };
    if (!prescribedUpperBad) {
        span(F::PrescribedUpper, c.prescribedLowerDeg, c.prescribedUpperDeg, -m, m, L::Machine,
             L::Machine);
    }
    report.range(F::PrescribedMaxSpeed, c.prescribedMaxSpeedDegPerS, kMinSpeedDegPerS,
                 kMaxSpeedDegPerS);

    // Every angle the session drives to must lie in both the machine range and the
    // prescription; every speed must respect the prescription.
    const double lo = nanMax(-m, c.prescribedLowerDeg);
    const double hi = nanMin(m, c.prescribedUpperDeg);
    const L loFrom = c.prescribedLowerDeg > -m ? L::Prescription : L::Machine;
    const L hiFrom = c.prescribedUpperDeg < m ? L::Prescription : L::Machine;
    report.range(F::Lower, c.lowerDeg, lo, hi, loFrom, hiFrom);
    if (!report.range(F::Upper, c.upperDeg, lo, hi, loFrom, hiFrom)) {
        span(F::Upper, c.lowerDeg, c.upperDeg, lo, hi, loFrom, hiFrom);
    }
    const double maxSpeed = nanMin(kMaxSpeedDegPerS, c.prescribedMaxSpeedDegPerS);
    const L maxSpeedFrom =
        c.prescribedMaxSpeedDegPerS < kMaxSpeedDegPerS ? L::Prescription : L::Fixed;
    report.range(F::Speed, c.speedDegPerS, kMinSpeedDegPerS, maxSpeed, L::Fixed, maxSpeedFrom);
    report.range(F::Acceleration, c.accelerationDegPerS2, 1.0, 500.0);
    report.range(F::PauseLower, c.pauseLowerS, 0.0, kMaxPauseS);
    report.range(F::PauseUpper, c.pauseUpperS, 0.0, kMaxPauseS);
    const bool cyclesBad = report.range(F::Cycles, c.cycles, 0, kMaxCycles);
    if (!report.range(F::Duration, c.durationS, 0.0, kMaxDurationS) && !cyclesBad &&
        (c.cycles > 0) == (c.durationS > 0.0)) {
        report.add(F::Duration, CpmSessionRule::CyclesOrDuration, c.durationS, 0.0, kMaxDurationS,
                   L::Fixed, L::Fixed, c.cycles);
    }
    report.range(F::Warmup, c.warmupCycles, 0, kMaxWarmupCycles);
    report.range(F::RestAngle, c.restAngleDeg, lo, hi, loFrom, hiFrom);
    report.range(F::ApproachSpeed, c.approachSpeedDegPerS, kMinSpeedDegPerS, maxSpeed, L::Fixed,
                 maxSpeedFrom);
    report.range(F::ApproachAcceleration, c.approachAccelerationDegPerS2, 1.0, 500.0);
    report.range(F::SupplyPressure, c.supplyPressureBar, 0.5, 10.0);
    report.range(F::NominalPressure, c.nominalPressureBar, 0.1, c.supplyPressureBar, L::Fixed,
                 L::Supply);
    report.range(F::ChecksDuration, c.checksDurationS, 0.2, 60.0);
    report.range(F::ChecksPressureTolerance, c.checksPressureToleranceBar, 0.01, 2.0);
    report.range(F::RampDown, c.rampDownS, 0.0, 60.0);
    report.range(F::RestPressure, c.restPressureBar, 0.0, c.supplyPressureBar, L::Fixed, L::Supply);
    report.range(F::ReverseOnLoadThreshold, c.reverseOnLoadThresholdNm, 0.1, 100.0);
    report.range(F::ReverseOnLoadHold, c.reverseOnLoadHoldS, 0.0, 5.0);
    report.range(F::ReverseOnLoadMaxCount, c.reverseOnLoadMaxCount, 1, kMaxReversalsInWindow);
    report.range(F::ReverseOnLoadWindow, c.reverseOnLoadWindowS, 1.0, 3600.0);
    report.range(F::ComfortShrink, c.comfortShrinkDeg, 0.0, 40.0);
    report.range(F::ComfortCycles, c.comfortCycles, 0, 1000);
    report.range(F::ComfortClimb, c.comfortClimbDegPerCycle, 0.01, 40.0);
    if (c.patientStopReaction != PatientStopReaction::Stop &&
        c.patientStopReaction != PatientStopReaction::Reverse) {
        report.add(F::PatientStopReaction, CpmSessionRule::Choice,
                   static_cast<int>(c.patientStopReaction),
                   static_cast<int>(PatientStopReaction::Stop),
                   static_cast<int>(PatientStopReaction::Reverse));
    }
    return issues;
}

std::string CpmSession::message(const CpmSessionIssue& issue, const CpmSessionConfig& c) {
    using F = CpmSessionField;
    const FieldInfo& info = fieldInfo(issue.field);
    const std::string name = info.name;
    const auto number = [&info](double value) {
        return info.integer ? std::to_string(static_cast<int>(value)) : formatNumber(value);
    };
    const std::string machine = "machine range -" + formatNumber(c.machineLimitDeg) + "..+" +
                                formatNumber(c.machineLimitDeg);
    switch (issue.rule) {
        case CpmSessionRule::Range: {
            // Why a bound is not a fixed constant.
            std::string why;
            switch (issue.field) {
                case F::PrescribedLower:
                case F::PrescribedUpper:
                    why = machine;
                    break;
                case F::Lower:
                case F::Upper:
                case F::RestAngle:
                    why = machine + " deg, prescribed " + formatNumber(c.prescribedLowerDeg) +
                          ".." + formatNumber(c.prescribedUpperDeg) + " deg";
                    break;
                case F::Speed:
                case F::ApproachSpeed:
                    why = "prescribed maximum " + formatNumber(c.prescribedMaxSpeedDegPerS) +
                          " deg/s";
                    break;
                case F::NominalPressure:
                case F::RestPressure:
                    why = "at most supply_pressure_bar";
                    break;
                case F::Cycles:
                    why = "0: run for duration_s";
                    break;
                default:
                    break;
            }
            std::string text =
                name + " must be in [" + number(issue.min) + ", " + number(issue.max) + "]";
            if (*info.unit != '\0') {
                text += std::string(" ") + info.unit;
            }
            if (!why.empty()) {
                text += " (" + why + ")";
            }
            return text + ", got " + number(issue.value);
        }
        case CpmSessionRule::MinSpan: {
            const bool profile = issue.field == F::Upper;
            const std::string lowerName = profile ? "lower_deg" : "prescribed_lower_deg";
            std::string text = name + " must exceed " + lowerName + " by at least " +
                               formatNumber(kMinSpanDeg) + " deg";
            // Without a machine range or prescription (their own issues) there is no "both in".
            if (profile && std::isfinite(issue.min) && std::isfinite(issue.max)) {
                text += " (both in [" + formatNumber(issue.min) + ", " + formatNumber(issue.max) +
                        "] deg)";
            }
            return text + ", got " + lowerName + " " + formatNumber(issue.other) + ", " + name +
                   " " + formatNumber(issue.value);
        }
        case CpmSessionRule::CyclesOrDuration:
            return "exactly one of cycles (1.." + std::to_string(kMaxCycles) +
                   ") and duration_s (" + formatNumber(issue.min) + ".." + formatNumber(issue.max) +
                   " s) must be > 0, got cycles " + std::to_string(static_cast<int>(issue.other)) +
                   ", duration_s " + formatNumber(issue.value);
        case CpmSessionRule::Choice:
            return name + " must be stop (0) or reverse (1), got " + number(issue.value);
    }
    return name + " is invalid";
}

std::string CpmSession::validate(const CpmSessionConfig& c) {
    const std::vector<CpmSessionIssue> issues = check(c);
    return issues.empty() ? std::string() : message(issues.front(), c);
}

std::string CpmSession::describe(const CpmSessionConfig& c) {
    std::string all;
    for (const CpmSessionIssue& issue : check(c)) {
        all += (all.empty() ? "" : "; ") + message(issue, c);
    }
    return all;
}

// --- construction and configuration (off the loop) ------------------------------------------

CpmSession::CpmSession(const CpmSessionConfig& config) : m_config(config), m_accepted(config) {
    if (std::string error = validate(config); !error.empty()) {
        throw std::invalid_argument(error);
    }
    publishNominalPeriod();
    m_range = rangeOfCycle(0);
    m_motion.reset(config.restAngleDeg);
    m_ramp.start({config.restPressureBar, config.restPressureBar}, config.rampDownS);
}

std::string CpmSession::acceptConfigChange(const CpmSessionConfig& config) {
    if (std::string error = describe(config); !error.empty()) {
        return error;
    }
    const std::lock_guard<std::mutex> lock(m_changeMutex);
    const SessionState s = state();
    const bool inSession =
        s != SessionState::Idle && s != SessionState::Done && s != SessionState::SafeStop;
    // Validating against a prescription the same request may widen would make the check
    // meaningless; a new prescription is for a new session.
    if (inSession && !samePrescription(config, m_accepted)) {
        const char* field =
            config.prescribedLowerDeg != m_accepted.prescribedLowerDeg   ? "prescribed_lower_deg"
            : config.prescribedUpperDeg != m_accepted.prescribedUpperDeg ? "prescribed_upper_deg"
            : config.prescribedMaxSpeedDegPerS != m_accepted.prescribedMaxSpeedDegPerS
                ? "prescribed_max_speed_deg_per_s"
                : "machine_limit_deg";
        return std::string(field) + " cannot change while a session is in progress (state " +
               sessionStateName(s) + "); stop the session first";
    }
    m_accepted = config;
    return {};
}

void CpmSession::publishNominalPeriod() noexcept {
    const CpmSessionConfig& c = m_config;
    const double stroke =
        strokeTimeS(c.upperDeg - c.lowerDeg, c.speedDegPerS, c.accelerationDegPerS2);
    m_nominalPeriodS.store(c.pauseLowerS + c.pauseUpperS + 2.0 * stroke, std::memory_order_relaxed);
}

void CpmSession::applyConfig(const CpmSessionConfig& config, double timeS) noexcept {
    m_config = config;
    publishNominalPeriod();
    retarget();
    pushSimple(EventKind::SessionConfigChanged, timeS, kNaN, kNaN);
}

/// Makes whatever is in progress follow the configuration in force.
void CpmSession::retarget() noexcept {
    const CpmSessionConfig& c = m_config;
    switch (state()) {
        case SessionState::Idle:
        case SessionState::Done:
            m_ramp.to = {c.restPressureBar, c.restPressureBar};
            break;
        case SessionState::Checks:
            m_ramp.to = {c.nominalPressureBar, c.nominalPressureBar};
            m_ramp.durationS = 0.5 * c.checksDurationS;
            break;
        case SessionState::Approach:
            m_range = rangeOfCycle(0);
            m_motion.setTarget(m_range.lowerDeg, c.approachSpeedDegPerS,
                               c.approachAccelerationDegPerS2);
            break;
        case SessionState::Running:
            m_range = rangeOfCycle(m_cyclesDone);
            if (m_segment == Segment::StrokeUp || m_segment == Segment::StrokeDown) {
                if (!m_strokeReversed) {
                    m_strokeTargetDeg =
                        m_segment == Segment::StrokeUp ? m_range.upperDeg : m_range.lowerDeg;
                }
                m_motion.setTarget(m_strokeTargetDeg, c.speedDegPerS, c.accelerationDegPerS2);
            }
            break;
        case SessionState::Paused:
            m_range = rangeOfCycle(m_pausedFrom == SessionState::Running ? m_cyclesDone : 0);
            break;  // resume() picks up the new targets
        case SessionState::Finishing:
            if (m_finishMotion) {
                m_motion.setTarget(c.restAngleDeg, c.approachSpeedDegPerS,
                                   c.approachAccelerationDegPerS2);
            } else {
                m_ramp.to = {c.restPressureBar, c.restPressureBar};
            }
            break;
        case SessionState::SafeStop:
            break;  // the safe state does not follow parameters
    }
}

// --- events ---------------------------------------------------------------------------------

void CpmSession::pushEvent(const SessionEvent& event) noexcept {
    if (m_eventCount == kEventCapacity) {
        ++m_eventsDropped;  // keep the oldest: the first event explains the ones after it
        return;
    }
    m_events[(m_eventHead + m_eventCount) % kEventCapacity] = event;
    ++m_eventCount;
}

void CpmSession::pushSimple(EventKind kind, double timeS, double value, double limit) noexcept {
    SessionEvent e;
    e.timeS = timeS;
    e.kind = kind;
    e.fromState = e.toState = state();
    e.value = value;
    e.limit = limit;
    pushEvent(e);
}

bool CpmSession::pollEvent(SessionEvent& out) noexcept {
    if (m_eventCount == 0) {
        return false;
    }
    out = m_events[m_eventHead];
    m_eventHead = (m_eventHead + 1) % kEventCapacity;
    --m_eventCount;
    return true;
}

void CpmSession::transition(SessionState to, double timeS) noexcept {
    const SessionState from = state();
    if (from == to) {
        return;
    }
    m_state.store(to, std::memory_order_release);
    SessionEvent e;
    e.timeS = timeS;
    e.kind = EventKind::StateChanged;
    e.fromState = from;
    e.toState = to;
    e.value = kNaN;
    e.limit = kNaN;
    pushEvent(e);
}

// --- commands and faults --------------------------------------------------------------------

bool CpmSession::command(SessionCommand command, double timeS) noexcept {
    const SessionState s = state();
    const CpmSessionConfig& c = m_config;
    switch (command) {
        case SessionCommand::Start:
            if (s != SessionState::Idle) {
                break;
            }
            resetProfileProgress();  // Checks and Approach already report the new session
            m_comfort = {};
            m_finishMotion = false;
            m_holdEqualise = false;
            m_ramp.start({c.nominalPressureBar, c.nominalPressureBar}, 0.5 * c.checksDurationS);
            m_checksAnchored = false;
            transition(SessionState::Checks, timeS);
            return true;
        case SessionCommand::Pause:
            if (s != SessionState::Approach && s != SessionState::Running) {
                break;
            }
            m_pausedFrom = s;
            m_motion.stop(c.approachAccelerationDegPerS2);
            pushSimple(EventKind::Paused, timeS, kNaN, kNaN);
            transition(SessionState::Paused, timeS);
            return true;
        case SessionCommand::Resume:
            if (s != SessionState::Paused) {
                break;
            }
            pushSimple(EventKind::Resumed, timeS, kNaN, kNaN);
            m_reversalCount = 0;  // the therapist decided: a fresh budget of reversals
            m_reversalNext = 0;
            transition(m_pausedFrom, timeS);
            if (m_pausedFrom == SessionState::Approach || m_segment == Segment::StrokeUp ||
                m_segment == Segment::StrokeDown) {
                retarget();  // continue the interrupted motion
            }
            return true;
        case SessionCommand::Stop:
            if (s != SessionState::Checks && s != SessionState::Approach &&
                s != SessionState::Running && s != SessionState::Paused) {
                break;
            }
            enterFinishing(timeS);
            return true;
        case SessionCommand::EmergencyStop:
            if (s == SessionState::Idle || s == SessionState::Done) {
                break;  // nothing is driven: there is nothing to stop
            }
            if (s != SessionState::SafeStop) {
                SessionEvent e;
                e.timeS = timeS;
                e.kind = EventKind::Fault;
                e.fault = FaultKind::EmergencyStop;
                e.fromState = e.toState = s;
                e.value = kNaN;
                e.limit = kNaN;
                pushEvent(e);
                enterSafeStop(timeS);
            }
            return true;  // an emergency stop is never refused once something may move
        case SessionCommand::Acknowledge:
            if (s != SessionState::SafeStop && s != SessionState::Done) {
                break;
            }
            pushSimple(EventKind::Acknowledged, timeS, kNaN, kNaN);
            // Idle keeps holding what the valves have (see update()).
            m_holdEqualise = false;
            transition(SessionState::Idle, timeS);
            return true;
    }
    SessionEvent e;
    e.timeS = timeS;
    e.kind = EventKind::CommandRefused;
    e.fromState = e.toState = s;
    e.value = static_cast<double>(command);  // the refused SessionCommand
    e.limit = kNaN;
    pushEvent(e);
    return false;
}

void CpmSession::fault(const FaultReport& report, double timeS,
                       const FaultDetail& detail) noexcept {
    if (report.kind == FaultKind::None) {
        return;
    }
    SessionEvent e;
    e.timeS = timeS;
    e.kind = EventKind::Fault;
    e.fault = report.kind;
    e.fromState = e.toState = state();
    e.value = report.value;
    e.limit = report.limit;
    e.channel = report.channel;
    e.detail = detail;
    pushEvent(e);
    if (report.kind == FaultKind::PressureLimit) {
        m_holdEqualise = true;  // also when already in SafeStop: the held pressures are suspect
    }
    enterSafeStop(timeS);
}

void CpmSession::enterSafeStop(double timeS) noexcept {
    if (state() == SessionState::SafeStop) {
        return;  // keep holding what was captured at the first fault
    }
    m_holdCapturePending = true;  // the next update() sees the commands sent last
    transition(SessionState::SafeStop, timeS);
}

void CpmSession::enterFinishing(double timeS) noexcept {
    const CpmSessionConfig& c = m_config;
    if (state() == SessionState::Checks) {
        // Nothing verified yet: do not move the joint; keep holding it while the mean
        // pressure ramps down from wherever the Checks ramp had brought it.
        m_finishMotion = false;
        m_finishStartMeanBar = m_checksMeanBar;
        m_ramp.start({c.restPressureBar, c.restPressureBar}, c.rampDownS);
    } else {
        m_finishMotion = true;
        m_finishStartMeanBar = c.nominalPressureBar;
        m_motion.setTarget(c.restAngleDeg, c.approachSpeedDegPerS, c.approachAccelerationDegPerS2);
    }
    transition(SessionState::Finishing, timeS);
}

// --- the tick -------------------------------------------------------------------------------

SessionOutput CpmSession::update(const SessionInput& in) noexcept {
    double dt = in.dtS;
    if (!(dt >= 0.0) || !std::isfinite(dt)) {
        dt = 0.0;
    }
    dt = std::min(dt, kMaxDtS);
    const CpmSessionConfig& c = m_config;

    if (std::isfinite(in.lastCommandABar) && std::isfinite(in.lastCommandBBar)) {
        const ValveCommand sent{in.lastCommandABar, in.lastCommandBBar};
        if (!m_sentAverageValid) {
            m_sentAverage = sent;
            m_sentAverageValid = true;
        } else {
            const double a = dt / (kSentAverageTimeS + dt);
            m_sentAverage.pressureABar += a * (sent.pressureABar - m_sentAverage.pressureABar);
            m_sentAverage.pressureBBar += a * (sent.pressureBBar - m_sentAverage.pressureBBar);
        }
    }
    // What the checks compare with and the finishing ramp and Done take over: the commands
    // sent, averaged (m_sentAverage). The safe state keeps the exact last commands (class
    // comment).
    SessionInput held = in;
    if (m_sentAverageValid) {
        held.lastCommandABar = m_sentAverage.pressureABar;
        held.lastCommandBBar = m_sentAverage.pressureBBar;
    }

    const bool patientStopEdge = in.patientStop && !m_lastPatientStop;
    m_lastPatientStop = in.patientStop;
    const SessionState s0 = state();
    const bool stopsHere = s0 == SessionState::Checks || s0 == SessionState::Approach ||
                           s0 == SessionState::Paused || s0 == SessionState::Running;
    if (patientStopEdge && stopsHere) {
        SessionEvent e;
        e.timeS = in.timeS;
        e.kind = EventKind::PatientStop;
        e.fault = FaultKind::PatientStop;
        e.fromState = e.toState = s0;
        e.value = in.angleDeg;
        e.limit = kNaN;
        pushEvent(e);
        // Only a running stroke can be reversed; everywhere else the session finishes.
        if (s0 == SessionState::Running && c.patientStopReaction == PatientStopReaction::Reverse) {
            reverse(in.timeS);
        } else {
            enterFinishing(in.timeS);
        }
    }

    switch (state()) {
        case SessionState::Idle:
        case SessionState::Done:
            m_motion.reset(in.angleDeg);  // the reference shows where the joint is
            // Hold what the valves have: any other constant command would move the limb.
            if (std::isfinite(in.lastCommandABar) && std::isfinite(in.lastCommandBBar)) {
                m_valves = {in.lastCommandABar, in.lastCommandBBar};
            }
            break;
        case SessionState::Checks:
            updateChecks(held, dt);
            break;
        case SessionState::Approach:
            m_motion.step(dt);
            if (m_motion.atTarget()) {
                enterRunning();
                transition(SessionState::Running, in.timeS);
            }
            break;
        case SessionState::Running:
            updateRunning(in, dt);
            break;
        case SessionState::Paused:
            m_motion.step(dt);  // braking to a stop, then holding
            break;
        case SessionState::Finishing:
            updateFinishing(held, dt);
            break;
        case SessionState::SafeStop:
            break;
    }

    const SessionState s = state();
    if (s == SessionState::SafeStop) {
        if (m_holdCapturePending) {
            // Unusable readings of the last commands: co-contraction at p0 is the next best.
            m_hold = {finiteOr(in.lastCommandABar, c.nominalPressureBar),
                      finiteOr(in.lastCommandBBar, c.nominalPressureBar)};
            m_holdCapturePending = false;
        }
        m_valves =
            m_holdEqualise ? ValveCommand{c.nominalPressureBar, c.nominalPressureBar} : m_hold;
    }

    SessionOutput out;
    out.state = s;
    out.controllerActive = s == SessionState::Checks || s == SessionState::Approach ||
                           s == SessionState::Running || s == SessionState::Paused ||
                           s == SessionState::Finishing;
    out.reference = m_motion.sample();
    if (!out.controllerActive) {
        out.reference.velocityDegPerS = 0.0;
        out.reference.accelerationDegPerS2 = 0.0;
    }
    out.profileTimeS = m_profileS;
    out.nominalPressureBar =
        s == SessionState::Checks ? m_checksMeanBar
        : s == SessionState::Finishing && !m_finishMotion
            ? m_finishStartMeanBar +
                  (c.restPressureBar - m_finishStartMeanBar) *
                      std::clamp(m_ramp.tS / std::max(c.rampDownS, 1e-9), 0.0, 1.0)
            : c.nominalPressureBar;
    out.valves =
        out.controllerActive ? ValveCommand{c.nominalPressureBar, c.nominalPressureBar} : m_valves;
    out.cyclesDone = m_cyclesDone;
    out.rangeLowerDeg = m_range.lowerDeg;
    out.rangeUpperDeg = m_range.upperDeg;
    out.elapsedS = m_profileS;
    out.remainingS = remainingEstimateS();
    return out;
}

void CpmSession::updateChecks(const SessionInput& in, double dtS) noexcept {
    const CpmSessionConfig& c = m_config;
    if (!m_checksAnchored) {
        // Hold the limb where it is: the controller keeps this angle while the mean pressure
        // moves to p0. Equal pressures would let gravity drop the limb by several degrees.
        m_checksAnchored = true;
        m_motion.reset(std::isfinite(in.angleDeg) ? in.angleDeg : 0.0);
        const double mean = 0.5 * (in.lastCommandABar + in.lastCommandBBar);
        m_checksStartMeanBar = std::isfinite(mean) ? mean : c.nominalPressureBar;
    }
    m_valves = m_ramp.advance(in, dtS, c.nominalPressureBar);
    const double rampS = 0.5 * c.checksDurationS;
    const double progress = std::clamp(m_ramp.tS / rampS, 0.0, 1.0);
    m_checksMeanBar =
        m_checksStartMeanBar + (c.nominalPressureBar - m_checksStartMeanBar) * progress;
    if (m_ramp.tS < c.checksDurationS - kTimeSlackS) {
        return;
    }
    // Both muscles must follow their commands (no leak, no stuck valve, sensors alive) around
    // p0, and the angle must be readable, since the approach starts from it.
    FaultReport failed;
    const double tol = c.checksPressureToleranceBar;
    const double measured[2] = {in.pressureABar, in.pressureBBar};
    const double commanded[2] = {in.lastCommandABar, in.lastCommandBBar};
    for (int i = 0; i < 2 && failed.kind == FaultKind::None; ++i) {
        if (!(std::abs(measured[i] - commanded[i]) <= tol)) {
            failed = {FaultKind::ChecksFailed, measured[i],
                      measured[i] > commanded[i] ? commanded[i] + tol : commanded[i] - tol,
                      static_cast<std::uint8_t>(i + 1)};
        }
    }
    if (failed.kind == FaultKind::None && !std::isfinite(in.angleDeg)) {
        failed = {FaultKind::ChecksFailed, in.angleDeg, kNaN, 0};
    }
    if (failed.kind != FaultKind::None) {
        fault(failed, in.timeS);
        return;
    }
    m_motion.reset(in.angleDeg);
    m_range = rangeOfCycle(0);
    m_motion.setTarget(m_range.lowerDeg, c.approachSpeedDegPerS, c.approachAccelerationDegPerS2);
    transition(SessionState::Approach, in.timeS);
}

void CpmSession::resetProfileProgress() noexcept {
    m_profileS = 0.0;
    m_cycleStartS = 0.0;
    m_cyclesDone = 0;
    m_segment = Segment::PauseLower;
    m_segmentS = 0.0;
    m_strokeReversed = false;
    m_loadHoldS = 0.0;
    m_reversalCount = 0;
    m_reversalNext = 0;
    m_range = rangeOfCycle(0);
}

void CpmSession::enterRunning() noexcept {
    resetProfileProgress();
    m_strokeFromDeg = m_motion.sample().positionDeg;
    m_strokeTargetDeg = m_strokeFromDeg;
}

void CpmSession::startStroke(Segment segment, double targetDeg) noexcept {
    m_segment = segment;
    m_strokeReversed = false;
    m_strokeFromDeg = m_motion.sample().positionDeg;
    m_strokeTargetDeg = targetDeg;
    m_loadHoldS = 0.0;
    m_motion.setTarget(targetDeg, m_config.speedDegPerS, m_config.accelerationDegPerS2);
}

int CpmSession::motionDirection() const noexcept {
    // The way the stroke is heading, not the sign of the velocity: while a reversal brakes,
    // the velocity still points the old way, and resistance against it is what is already
    // being answered (counting it again would bounce the joint back and forth).
    if (m_segment == Segment::StrokeUp || m_segment == Segment::StrokeDown) {
        const double ahead = m_strokeTargetDeg - m_motion.sample().positionDeg;
        if (ahead > 0.0) {
            return 1;
        }
        if (ahead < 0.0) {
            return -1;
        }
        return m_segment == Segment::StrokeUp ? 1 : -1;
    }
    return 0;
}

void CpmSession::updateRunning(const SessionInput& in, double dtS) noexcept {
    const CpmSessionConfig& c = m_config;
    m_profileS += dtS;

    const bool stroking = m_segment == Segment::StrokeUp || m_segment == Segment::StrokeDown;
    const int dir = motionDirection();
    if (c.reverseOnLoadEnabled && stroking && dir != 0) {
        // Positive torque pushes towards positive angles: resisting an upward stroke is a
        // negative torque and vice versa. The negated form keeps NaN from counting.
        const double threshold = c.reverseOnLoadThresholdNm;
        const bool resisting = dir > 0 ? in.loadTorqueNm < -threshold : in.loadTorqueNm > threshold;
        m_loadHoldS = resisting ? m_loadHoldS + dtS : 0.0;
        if (resisting && m_loadHoldS >= c.reverseOnLoadHoldS - kTimeSlackS) {
            reverseOnLoad(in.timeS, in.loadTorqueNm, dir > 0 ? -threshold : threshold);
            if (state() != SessionState::Running) {
                return;
            }
        }
    } else {
        m_loadHoldS = 0.0;
    }

    // Consume the tick segment by segment: a pause or stroke that ends inside the tick hands
    // its leftover to the next one, so the profile's timing is exact and does not drift
    // against nominalCyclePeriodS() (the controller's Fourier base period).
    double left = dtS;
    for (int guard = 0; guard < 8 && left > 0.0; ++guard) {
        switch (m_segment) {
            case Segment::PauseLower:
            case Segment::PauseUpper: {
                const bool lower = m_segment == Segment::PauseLower;
                const double need = (lower ? c.pauseLowerS : c.pauseUpperS) - m_segmentS;
                if (need > left + kTimeSlackS) {
                    m_segmentS += left;
                    m_motion.step(left);  // at rest on the end: holds it
                    left = 0.0;
                    break;
                }
                left -= std::max(need, 0.0);
                if (lower) {
                    startStroke(Segment::StrokeUp, m_range.upperDeg);
                } else {
                    startStroke(Segment::StrokeDown, m_range.lowerDeg);
                }
                break;
            }
            case Segment::StrokeUp:
            case Segment::StrokeDown:
                m_motion.step(left);
                if (!m_motion.atTarget()) {
                    left = 0.0;
                    break;
                }
                left = m_motion.timeAtTargetS();
                if (m_segment == Segment::StrokeUp) {
                    m_segment = Segment::PauseUpper;
                    m_segmentS = 0.0;
                } else {
                    completeCycle(in.timeS, left);
                    if (state() != SessionState::Running) {
                        return;
                    }
                }
                break;
        }
    }
}

void CpmSession::completeCycle(double timeS, double leftoverS) noexcept {
    const CpmSessionConfig& c = m_config;
    ++m_cyclesDone;
    const bool done = c.cycles > 0 ? m_cyclesDone >= c.cycles
                                   : m_profileS - leftoverS >= c.durationS - kTimeSlackS;
    if (done) {
        enterFinishing(timeS);
        return;
    }
    m_cycleStartS = m_profileS - leftoverS;
    for (int end = 0; end < 2; ++end) {
        if (m_comfort[end].active && comfortShrinkDeg(end, m_cyclesDone) <= 0.0) {
            m_comfort[end].active = false;  // climbed back to the profile's range
        }
    }
    m_range = rangeOfCycle(m_cyclesDone);
    m_segment = Segment::PauseLower;
    m_segmentS = 0.0;
}

void CpmSession::reverseOnLoad(double timeS, double loadTorqueNm, double thresholdNm) noexcept {
    const CpmSessionConfig& c = m_config;
    // Reversals still inside the window, counted from the newest back.
    int recent = 0;
    for (int i = 0; i < m_reversalCount; ++i) {
        const int slot = (m_reversalNext - 1 - i + kMaxReversalsInWindow) % kMaxReversalsInWindow;
        if (timeS - m_reversalTimesS[static_cast<std::size_t>(slot)] > c.reverseOnLoadWindowS) {
            break;
        }
        ++recent;
    }
    m_loadHoldS = 0.0;
    if (recent >= c.reverseOnLoadMaxCount) {
        // The patient keeps resisting: reversing again could go on for ever (the profile never
        // completes a cycle). Hold where the joint is and ask the therapist.
        SessionEvent e;
        e.timeS = timeS;
        e.kind = EventKind::ReverseOnLoadLimit;
        e.fromState = SessionState::Running;
        e.toState = SessionState::Paused;
        e.value = recent + 1;
        e.limit = c.reverseOnLoadMaxCount;
        pushEvent(e);
        m_pausedFrom = SessionState::Running;
        m_motion.stop(c.approachAccelerationDegPerS2);
        pushSimple(EventKind::Paused, timeS, kNaN, kNaN);
        transition(SessionState::Paused, timeS);
        return;
    }
    m_reversalTimesS[static_cast<std::size_t>(m_reversalNext)] = timeS;
    m_reversalNext = (m_reversalNext + 1) % kMaxReversalsInWindow;
    m_reversalCount = std::min(m_reversalCount + 1, kMaxReversalsInWindow);
    SessionEvent e;
    e.timeS = timeS;
    e.kind = EventKind::ReverseOnLoad;
    e.fromState = e.toState = SessionState::Running;
    e.value = loadTorqueNm;
    e.limit = thresholdNm;
    pushEvent(e);
    reverse(timeS);
}

void CpmSession::reverse(double timeS) noexcept {
    const CpmSessionConfig& c = m_config;
    const int dir = motionDirection();
    // The end the patient is uncomfortable at: the one being approached or, in a pause, the
    // one the joint rests at.
    const int end = dir > 0 ? 1 : dir < 0 ? 0 : (m_segment == Segment::PauseUpper ? 1 : 0);
    if (c.comfortShrinkDeg > 0.0) {
        m_comfort[end] = {true, m_cyclesDone};
        m_range = rangeOfCycle(m_cyclesDone);
        const Range base = baseRange(m_cyclesDone);
        SessionEvent e;
        e.timeS = timeS;
        e.kind = EventKind::ComfortZoneEntered;
        e.fromState = e.toState = SessionState::Running;
        e.value = end == 1 ? m_range.upperDeg : m_range.lowerDeg;
        e.limit = end == 1 ? base.upperDeg : base.lowerDeg;
        e.channel = 0;
        pushEvent(e);
    }
    if (dir == 0) {
        // Pausing at an end: leave it now instead of waiting out the pause.
        if (end == 1) {
            startStroke(Segment::StrokeDown, m_range.lowerDeg);
        } else {
            startStroke(Segment::StrokeUp, m_range.upperDeg);
        }
        return;
    }
    // Back to the end the stroke came from; a further reversal would head for the (narrowed)
    // end this stroke was approaching.
    const double target = m_strokeFromDeg;
    m_strokeFromDeg = end == 1 ? m_range.upperDeg : m_range.lowerDeg;
    m_segment = dir > 0 ? Segment::StrokeDown : Segment::StrokeUp;
    m_strokeReversed = true;
    m_strokeTargetDeg = target;
    m_loadHoldS = 0.0;
    m_motion.setTarget(target, c.speedDegPerS, c.accelerationDegPerS2);
}

void CpmSession::updateFinishing(const SessionInput& in, double dtS) noexcept {
    const CpmSessionConfig& c = m_config;
    if (m_finishMotion) {
        m_motion.step(dtS);
        if (!m_motion.atTarget()) {
            return;
        }
        // At rest: the controller keeps holding the rest angle while the mean pressure (the
        // joint's stiffness) ramps down to the rest pressure.
        m_finishMotion = false;
        m_ramp.start({c.restPressureBar, c.restPressureBar}, c.rampDownS);
        m_valves = m_ramp.advance(in, 0.0, c.restPressureBar);
    } else {
        m_valves = m_ramp.advance(in, dtS, c.restPressureBar);
    }
    if (m_ramp.finished()) {
        // Done holds what the valves have now (the controller's last commands at rest).
        m_valves = {in.lastCommandABar, in.lastCommandBBar};
        transition(SessionState::Done, in.timeS);
    }
}

// --- ranges ---------------------------------------------------------------------------------

CpmSession::Range CpmSession::baseRange(int cycle) const noexcept {
    const CpmSessionConfig& c = m_config;
    if (cycle >= c.warmupCycles) {
        return {c.lowerDeg, c.upperDeg};  // exactly the configured ends
    }
    const double centre = 0.5 * (c.lowerDeg + c.upperDeg);
    const double half =
        0.5 * (c.upperDeg - c.lowerDeg) * (cycle + 1) / static_cast<double>(c.warmupCycles + 1);
    return {centre - half, centre + half};
}

double CpmSession::comfortShrinkDeg(int end, int cycle) const noexcept {
    const ComfortZone& zone = m_comfort[static_cast<std::size_t>(end)];
    if (!zone.active) {
        return 0.0;
    }
    const CpmSessionConfig& c = m_config;
    const int k = cycle - zone.startCycle;  // 0: the cycle it was opened in
    if (k <= c.comfortCycles) {
        return c.comfortShrinkDeg;
    }
    return std::max(0.0, c.comfortShrinkDeg - (k - c.comfortCycles) * c.comfortClimbDegPerCycle);
}

CpmSession::Range CpmSession::rangeOfCycle(int cycle) const noexcept {
    Range r = baseRange(cycle);
    // Narrow towards the other end, never below kMinSpanDeg (nor widen a range that already is
    // narrower, e.g. an early warm-up cycle).
    const double upper = std::max(r.upperDeg - comfortShrinkDeg(1, cycle),
                                  std::min(r.upperDeg, r.lowerDeg + kMinSpanDeg));
    const double lower = std::min(r.lowerDeg + comfortShrinkDeg(0, cycle),
                                  std::max(r.lowerDeg, upper - kMinSpanDeg));
    return {lower, upper};
}

double CpmSession::remainingEstimateS() const noexcept {
    const CpmSessionConfig& c = m_config;
    const double period = nominalCyclePeriodS();
    const SessionState s = state();
    if (s == SessionState::Finishing || s == SessionState::Done || s == SessionState::SafeStop) {
        return 0.0;
    }
    const bool started = s == SessionState::Running || s == SessionState::Paused;
    if (c.cycles > 0) {
        if (!started) {
            return c.cycles * period;
        }
        return std::max(0.0, (c.cycles - m_cyclesDone) * period - (m_profileS - m_cycleStartS));
    }
    // Duration mode: the cycle in progress when the duration elapses is completed.
    const double cycleStart = started ? m_cycleStartS : 0.0;
    const double k = std::max(1.0, std::ceil((c.durationS - cycleStart) / period));
    return std::max(0.0, cycleStart + k * period - (started ? m_profileS : 0.0));
}

// --- valve ramp -----------------------------------------------------------------------------

void CpmSession::ValveRamp::start(ValveCommand target, double duration) noexcept {
    to = target;
    durationS = duration;
    tS = 0.0;
    capturePending = true;
}

ValveCommand CpmSession::ValveRamp::advance(const SessionInput& in, double dtS,
                                            double fallbackBar) noexcept {
    if (capturePending) {
        from = {finiteOr(in.lastCommandABar, fallbackBar),
                finiteOr(in.lastCommandBBar, fallbackBar)};
        tS = 0.0;
        capturePending = false;
    } else {
        tS += dtS;
    }
    const double f = durationS > 0.0 ? std::min(1.0, tS / durationS) : 1.0;
    return {from.pressureABar + (to.pressureABar - from.pressureABar) * f,
            from.pressureBBar + (to.pressureBBar - from.pressureBBar) * f};
}

bool CpmSession::ValveRamp::finished() const noexcept {
    return !capturePending && tS >= durationS - kTimeSlackS;
}

}  // namespace softcpm
