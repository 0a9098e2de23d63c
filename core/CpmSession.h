#pragma once
/// @file CpmSession.h
/// The state machine of one CPM session: pre-start checks, the approach to the start, the CPM
/// profile itself (generated online so it can pause, stop, reverse and change parameters at any
/// tick), the orderly finish, and the safe state. The control engine calls it every tick and
/// either runs the controller on the reference it produces or sends the valve commands it
/// dictates.
///
/// States and transitions. Every transition queues a StateChanged event; a command that is
/// not on an arrow is refused (CommandRefused event, no change).
///
/// @verbatim
///             Start          checks pass          at the start angle
///   Idle -------------> Checks -----------> Approach ----------------> Running
///   ^  ^                  |                  |   ^                     |   ^
///   |  |                  |            Pause |   | Resume        Pause |   | Resume
///   |  |                  |                  v   |                     v   |
///   |  |                  |                  Paused                    Paused
///   |  |                  |           (resumes to Approach)     (resumes to Running)
///   |  |                  |                    |                         |
///   |  |     Stop, patient stop from Checks, Approach, Paused, Running (Running: reaction
///   |  |     Stop); from Running also the last cycle completed or the duration elapsed
///   |  |                  |                    |                         |
///   |  |                  +--------------------+------------+------------+
///   |  |                                                    v
///   |  |                                                Finishing: to the rest angle, then
///   |  |           Acknowledge                              |        the pressures ramp down
///   |  +--------------------------------- Done <------------+
///   |
///   |      Acknowledge
///   +------------------ SafeStop <--- EmergencyStop from Checks, Approach, Running, Paused,
///                                     Finishing; fault() from any state; checks failed
/// @endverbatim
///
/// EmergencyStop in SafeStop is accepted and changes nothing; in Idle and Done it is refused,
/// nothing is driven there.
///
/// Checks holds the limb where it is: the controller is active with the reference fixed at the
/// angle measured when Checks began, while the mean of the two pressures ramps to p0 over the
/// first half of checksDurationS (equal pressures would let gravity drop the limb several
/// degrees). At the end both measured pressures must be within checksPressureToleranceBar of
/// their commands, averaged over about a valve lag as the valves pass them on (leak, stuck
/// valve, dead transducer), and the angle finite.
///
/// Finishing is two phases, both with the controller active: the reference goes to the rest
/// angle; then the controller holds the rest angle while the mean pressure (the joint's
/// stiffness) ramps linearly from p0 to restPressureBar over rampDownS. Done, and Idle after
/// an acknowledgement, hold the valve commands as they are (any other constant command would
/// move the limb); Done and the ramp take them over averaged over about a valve lag, since
/// the controller's last single command carries its share of sensor noise. A Stop during Checks
/// skips the motion phase: nothing has been verified yet, so the joint is held where it is while
/// the mean pressure ramps down.
///
/// The safe state (SafeStop) holds the last valve commands, i.e. the commands sent on the tick
/// before the fault (SessionInput::lastCommandABar/BBar of the update() that follows the
/// fault): venting both muscles would let gravity drop the limb, and continuing to control
/// could push it, while frozen pressures keep the joint stiff where it is. The exception is a
/// PressureLimit fault, where a commanded pressure itself may be the problem: both valves are
/// then equalised at the nominal pressure p0 (co-contraction at the usual stiffness, no net
/// torque). This is a software safe state for a living system; the hardware fail-safe (valves
/// vent when the controller dies or power is lost) is the DAQ watchdog's job, not this class's.
///
/// Clinical reactions while Running: reverse-on-load (the patient resists the motion for a
/// while) and the patient's stop button (set to Reverse) turn the stroke around and open a
/// comfort zone that narrows the range at the end being approached for a few cycles and then
/// widens it back cycle by cycle. The patient stop set to Stop, and any patient stop outside
/// Running (Checks, Approach, Paused: nothing to reverse there), finish the session.

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

#include "core/MotionGenerator.h"
#include "core/PressureMapping.h"
#include "core/SafetySupervisor.h"
#include "core/SafetyTypes.h"
#include "core/Trajectory.h"

namespace softcpm {

/// What the patient's stop button does while Running.
enum class PatientStopReaction : std::uint8_t {
    Stop,     ///< orderly finish back to the rest angle
    Reverse,  ///< turn the stroke around and open a comfort zone (like reverse-on-load)
};

/// Parameters of a session. Angles deg, speeds deg/s, accelerations deg/s^2, pressures bar
/// (gauge), times s, torques N m. validate() states every allowed range. Plain data (trivially
/// copyable, so it can go through the engine's lock-free command ring); any thread.
struct CpmSessionConfig {
    // --- profile (like CpmTrajectoryConfig, but generated online) ---
    double lowerDeg = -30.0;     ///< lower end, inside the machine range and the prescription
    double upperDeg = 30.0;      ///< upper end, at least kMinSpanDeg above lowerDeg
    double speedDegPerS = 10.0;  ///< cruise speed, 0.5..60 and <= prescribedMaxSpeedDegPerS
    double accelerationDegPerS2 = 20.0;  ///< 1..500
    double pauseLowerS = 1.0;  ///< rest at the lower end at the start of every cycle, 0..600
    double pauseUpperS = 1.0;  ///< rest at the upper end, 0..600
    int cycles = 10;           ///< 1..100000, or 0 to run for durationS (exactly one is > 0)
    /// Run time, (0, 86400], when cycles == 0; the cycle in progress is completed.
    double durationS = 0.0;
    /// 0..50: cycle i < warmupCycles uses centre +/- half-range * (i + 1) / (warmupCycles + 1).
    int warmupCycles = 0;

    // --- prescription of this patient (checked before start and on every change; frozen
    // while a session is in progress) ---
    double prescribedLowerDeg = -40.0;
    double prescribedUpperDeg = 40.0;
    double prescribedMaxSpeedDegPerS = 30.0;  ///< 0.5..60
    double machineLimitDeg = 40.0;            ///< the machine's range is +/- this, 1..40

    // --- motion around the profile ---
    double restAngleDeg = 0.0;  ///< where Finishing goes; inside machine range and prescription
    double approachSpeedDegPerS = 5.0;  ///< Approach, Finishing; 0.5..60, <= prescribed max
    double approachAccelerationDegPerS2 = 10.0;  ///< Approach, Finishing, Pause braking; 1..500

    // --- co-contraction: joint stiffness ---
    double nominalPressureBar = 2.94;  ///< p0, 0.1..supply
    double supplyPressureBar = 5.88;   ///< 0.5..10

    // --- pre-start checks ---
    /// 0.2..60. The controller holds the limb while the mean pressure ramps to p0 over the
    /// first half (no pressure step on the patient's limb) and stays at p0 over the second,
    /// so the pressures can settle.
    double checksDurationS = 1.0;
    /// 0.01..2: both measured pressures must be within this of their commands at the end of
    /// the checks (leak, stuck valve, dead transducer).
    double checksPressureToleranceBar = 0.4;

    // --- finishing ---
    double rampDownS = 2.0;  ///< 0..60: the mean pressure ramps from p0 to rest at the end
    double restPressureBar =
        1.5;  ///< 0..supply: mean pressure at rest, still enough to hold the limb

    // --- clinical reactions ---
    bool reverseOnLoadEnabled = true;
    double reverseOnLoadThresholdNm = 3.0;  ///< 0.1..100: resisting torque that reverses
    double reverseOnLoadHoldS = 0.05;       ///< 0..5: it must persist this long
    /// 1..kMaxReversalsInWindow: at most this many reverse-on-load reversals within
    /// reverseOnLoadWindowS; the one after pauses the session (ReverseOnLoadLimit) for the
    /// therapist to resume, change the range or stop, instead of reversing for ever.
    int reverseOnLoadMaxCount = 3;
    double reverseOnLoadWindowS = 60.0;  ///< 1..3600: the window of reverseOnLoadMaxCount
    double comfortShrinkDeg = 5.0;       ///< 0..40: the comfort zone narrows that end this much...
    int comfortCycles = 3;               ///< 0..1000: ...for this many cycles...
    double comfortClimbDegPerCycle = 1.0;  ///< 0.01..40: ...then widens back this much a cycle
    PatientStopReaction patientStopReaction = PatientStopReaction::Stop;
};

/// Largest CpmSessionConfig::reverseOnLoadMaxCount: the session keeps that many reversal times.
inline constexpr int kMaxReversalsInWindow = 100;

/// A field of CpmSessionConfig that CpmSession::check() can find a problem with, in the order
/// it checks them (the order of validate()'s messages).
enum class CpmSessionField : std::uint8_t {
    MachineLimit,
    PrescribedLower,
    PrescribedUpper,
    PrescribedMaxSpeed,
    Lower,
    Upper,
    Speed,
    Acceleration,
    PauseLower,
    PauseUpper,
    Cycles,
    Duration,
    Warmup,
    RestAngle,
    ApproachSpeed,
    ApproachAcceleration,
    SupplyPressure,
    NominalPressure,
    ChecksDuration,
    ChecksPressureTolerance,
    RampDown,
    RestPressure,
    ReverseOnLoadThreshold,
    ReverseOnLoadHold,
    ReverseOnLoadMaxCount,
    ReverseOnLoadWindow,
    ComfortShrink,
    ComfortCycles,
    ComfortClimb,
    PatientStopReaction,
};

/// The rule a CpmSessionIssue breaks.
enum class CpmSessionRule : std::uint8_t {
    /// The value is outside [min, max] or not finite.
    Range,
    /// The upper end (value; field Upper or PrescribedUpper) is less than
    /// CpmSession::kMinSpanDeg above the lower end (other); both must lie in [min, max].
    MinSpan,
    /// Exactly one of cycles (other) and durationS (value; field Duration) must be > 0: cycles
    /// in [1, CpmSession::kMaxCycles] or the duration in (min, max].
    CyclesOrDuration,
    /// An enumeration's value is none of its choices, which are numbered min..max.
    Choice,
};

/// Where a limit of a CpmSessionIssue comes from.
enum class CpmSessionLimit : std::uint8_t {
    Fixed,         ///< a constant of the session (e.g. CpmSession::kMaxSpeedDegPerS)
    Machine,       ///< the machine's range, +/- machineLimitDeg
    Prescription,  ///< prescribedLowerDeg, prescribedUpperDeg or prescribedMaxSpeedDegPerS
    Supply,        ///< supplyPressureBar
};

/// One problem CpmSession::check() found, in the units of CpmSessionConfig (a count's or an
/// enumeration's value as a number). Plain data; any thread.
struct CpmSessionIssue {
    CpmSessionField field = CpmSessionField::MachineLimit;
    CpmSessionRule rule = CpmSessionRule::Range;
    double value = 0.0;  ///< the field's value
    double min = 0.0;    ///< the allowed range (see CpmSessionRule)
    double max = 0.0;
    /// Where min and max come from: an angle above the prescription's upper angle but inside
    /// the machine's range has maxFrom Prescription. Where the prescription's limit coincides
    /// with another (training with the machine's range as the prescription), the other.
    CpmSessionLimit minFrom = CpmSessionLimit::Fixed;
    CpmSessionLimit maxFrom = CpmSessionLimit::Fixed;
    /// MinSpan: the lower end; CyclesOrDuration: cycles; else NaN.
    double other = std::numeric_limits<double>::quiet_NaN();
};

/// What the engine saw this tick.
struct SessionInput {
    double timeS = 0.0;            ///< engine time of this tick
    double dtS = 0.001;            ///< tick period
    double angleDeg = 0.0;         ///< measured
    double velocityDegPerS = 0.0;  ///< estimated
    double pressureABar = 0.0;     ///< measured
    double pressureBBar = 0.0;
    bool patientStop = false;  ///< the patient's stop button (digital input, level)
    /// Patient's torque on the joint, positive towards positive angles: a patient resisting
    /// an upward stroke produces a negative torque.
    double loadTorqueNm = 0.0;
    double lastCommandABar = 0.0;  ///< valve commands actually sent on the previous tick
    double lastCommandBBar = 0.0;
};

/// What the session wants this tick.
struct SessionOutput {
    SessionState state = SessionState::Idle;
    /// True in Checks, Approach, Running, Paused and Finishing: the controller tracks
    /// `reference` and its output is mapped around `nominalPressureBar`.
    bool controllerActive = false;
    ReferenceSample reference;  ///< x_d, x_d', x_d'' (deg)
    /// Time base for the controller's Fourier approximation: advances only while Running.
    double profileTimeS = 0.0;
    double nominalPressureBar = 0.0;  ///< p0 to map the controller output with
    /// The commands to send when controllerActive is false (Idle, Done, SafeStop: the held
    /// commands). When it is true: p0/p0, not meant to be sent.
    ValveCommand valves;
    int cyclesDone = 0;
    double rangeLowerDeg = 0.0;  ///< the present cycle's range (warm-up, comfort zone)
    double rangeUpperDeg = 0.0;
    double elapsedS = 0.0;    ///< Running time so far (equals profileTimeS)
    double remainingS = 0.0;  ///< estimate of the Running time still to go; 0 when done
};

/// One CPM session. Owned by the app; the control engine drives it on its thread.
///
/// Threads: update(), command(), fault(), pollEvent() only on the control thread (they are
/// noexcept, never allocate, lock or block). acceptConfigChange(), check(), message() and
/// validate() off the loop (any thread, they allocate). state() and nominalCyclePeriodS() from any
/// thread. config() on the control thread, or anywhere while the engine is not running.
class CpmSession {
public:
    static constexpr double kMaxMachineLimitDeg = 40.0;  ///< the reference machine's range
    static constexpr double kMinSpanDeg = 2.0;           ///< smallest range, also of a comfort zone
    static constexpr int kMaxCycles = 100000;
    static constexpr double kMaxDurationS = 24.0 * 3600.0;
    static constexpr int kMaxWarmupCycles = 50;
    static constexpr double kMinSpeedDegPerS = 0.5;  ///< profile, approach and prescribed speed
    static constexpr double kMaxSpeedDegPerS = 60.0;
    static constexpr double kMaxPauseS = 600.0;
    static constexpr std::size_t kEventCapacity = 64;

    /// Every problem of @p config, at most one a field, in CpmSessionField order; empty when it
    /// is valid. Checks the profile against the machine range and the prescription (range and
    /// maximum speed); NaN and infinity are rejected. A limit that derives from a bad field is
    /// still used while it is a finite, non-empty range (a prescription beyond the machine's
    /// range still checks the profile against the machine's), else the checks that need it are
    /// left out. Off the loop (allocates); any thread.
    static std::vector<CpmSessionIssue> check(const CpmSessionConfig& config);

    /// The English message for @p issue of @p config (as check() reported it): the field in
    /// snake case (e.g. "upper_deg"), its allowed range and why, and the value. Off the loop
    /// (allocates); any thread.
    static std::string message(const CpmSessionIssue& issue, const CpmSessionConfig& config);

    /// "" when the configuration is valid, else message() of check()'s first issue. Off the
    /// loop (allocates); any thread.
    static std::string validate(const CpmSessionConfig& config);

    /// "" when the configuration is valid, else message() of every issue check() found, in
    /// its order, joined by "; ": what a user who fixes one field should not have to ask for
    /// again. Off the loop (allocates); any thread.
    static std::string describe(const CpmSessionConfig& config);

    /// Starts in Idle. Throws std::invalid_argument with validate()'s message. Off the loop.
    explicit CpmSession(const CpmSessionConfig& config);

    CpmSession(const CpmSession&) = delete;
    CpmSession& operator=(const CpmSession&) = delete;

    /// Validates @p config as a change of the running session: "" when it may be applied, else
    /// the reason for the refusal. While a session is in progress (Checks to Finishing) the
    /// prescription and the machine limit cannot change, and the new profile is checked
    /// against them. An accepted config becomes the reference for the next check; the caller
    /// then hands it to the control thread (ControlEngine's command channel), which calls
    /// applyConfig(). Off the loop (allocates; any one thread at a time).
    std::string acceptConfigChange(const CpmSessionConfig& config);

    /// Puts a config accepted by acceptConfigChange() in force now, with a
    /// SessionConfigChanged event; a change mid-stroke retargets the stroke smoothly.
    /// Control thread (the engine calls it at the top of a tick, before update()).
    void applyConfig(const CpmSessionConfig& config, double timeS) noexcept;

    /// Applies an operator command now (the engine calls it at the top of a tick, before
    /// update()). False when illegal in the present state: a CommandRefused event is queued
    /// and nothing changes. Control thread.
    bool command(SessionCommand command, double timeS) noexcept;

    /// A fault found by the supervisor (or the device layer): SafeStop now, from any state,
    /// with a Fault event carrying cause, value, limit and channel, and @p detail (a device
    /// failure's particulars). A report of kind None is ignored. The following update() already
    /// returns the safe state. Control thread.
    void fault(const FaultReport& report, double timeS, const FaultDetail& detail = {}) noexcept;

    /// Advances the session by one tick. Control thread.
    SessionOutput update(const SessionInput& input) noexcept;

    /// Oldest queued event; false when there is none. The queue keeps kEventCapacity events;
    /// when it is full, new events are dropped and counted (droppedEvents()). Control thread.
    bool pollEvent(SessionEvent& out) noexcept;

    /// Events lost to a full queue since construction. Control thread.
    std::uint64_t droppedEvents() const noexcept { return m_eventsDropped; }

    /// Present state. Any thread.
    SessionState state() const noexcept { return m_state.load(std::memory_order_acquire); }

    /// Steady cycle period of the configured profile after the warm-up: both pauses plus two
    /// full-range strokes; the Running profile repeats with exactly this period (the base
    /// period of the controller's Fourier approximation). Any thread.
    double nominalCyclePeriodS() const noexcept {
        return m_nominalPeriodS.load(std::memory_order_relaxed);
    }

    /// The configuration in effect (changes are applied by applyConfig()). Control thread, or
    /// any thread while update() is not running.
    const CpmSessionConfig& config() const noexcept { return m_config; }

private:
    /// Phase of a Running cycle: pause at the lower end, stroke up, pause, stroke down.
    enum class Segment : std::uint8_t { PauseLower, StrokeUp, PauseUpper, StrokeDown };

    struct Range {
        double lowerDeg = 0.0;
        double upperDeg = 0.0;
    };

    /// Linear ramp of both valve commands from the commands sent last (captured at the first
    /// update() after start(), because command() sees no input) to a target.
    struct ValveRamp {
        ValveCommand from;
        ValveCommand to;
        double durationS = 0.0;
        double tS = 0.0;
        bool capturePending = true;
        void start(ValveCommand target, double duration) noexcept;
        ValveCommand advance(const SessionInput& in, double dtS, double fallbackBar) noexcept;
        bool finished() const noexcept;
    };

    /// Comfort zone at one end: narrowed from the cycle it was opened in.
    struct ComfortZone {
        bool active = false;
        int startCycle = 0;
    };

    void transition(SessionState to, double timeS) noexcept;
    void pushEvent(const SessionEvent& event) noexcept;
    void pushSimple(EventKind kind, double timeS, double value, double limit) noexcept;
    void enterSafeStop(double timeS) noexcept;
    void enterFinishing(double timeS) noexcept;
    void resetProfileProgress() noexcept;  ///< profile time, cycles, segment, range: to the start
    void enterRunning() noexcept;
    void startStroke(Segment segment, double targetDeg) noexcept;
    void retarget() noexcept;

    void updateChecks(const SessionInput& in, double dtS) noexcept;
    void updateRunning(const SessionInput& in, double dtS) noexcept;
    void updateFinishing(const SessionInput& in, double dtS) noexcept;
    /// The down-stroke reached the lower end @p leftoverS before the end of this tick.
    void completeCycle(double timeS, double leftoverS) noexcept;

    /// Turns the motion around (reverse-on-load, patient stop set to Reverse) and opens the
    /// comfort zone at the end that was being approached.
    void reverse(double timeS) noexcept;
    /// Reverse-on-load triggered at @p timeS: reverses, or pauses when that would be one
    /// reversal more than the configured limit within its window.
    void reverseOnLoad(double timeS, double loadTorqueNm, double thresholdNm) noexcept;
    /// +1 the stroke heads up, -1 down, 0 pausing at an end.
    int motionDirection() const noexcept;

    Range baseRange(int cycle) const noexcept;
    Range rangeOfCycle(int cycle) const noexcept;
    double comfortShrinkDeg(int end, int cycle) const noexcept;
    double remainingEstimateS() const noexcept;
    void publishNominalPeriod() noexcept;

    CpmSessionConfig m_config;
    MotionGenerator m_motion;
    std::atomic<SessionState> m_state{SessionState::Idle};

    // Running profile.
    SessionState m_pausedFrom = SessionState::Running;
    Segment m_segment = Segment::PauseLower;
    double m_segmentS = 0.0;         ///< time spent in a pause segment
    bool m_strokeReversed = false;   ///< the present stroke is a reversal, keep its target
    double m_strokeFromDeg = 0.0;    ///< where the present stroke started ("the end it came from")
    double m_strokeTargetDeg = 0.0;  ///< where it goes (the MotionGenerator's differs while paused)
    int m_cyclesDone = 0;            ///< also the index of the cycle in progress
    double m_profileS = 0.0;
    double m_cycleStartS = 0.0;
    Range m_range;
    double m_loadHoldS = 0.0;  ///< how long the resisting torque has been beyond the threshold
    /// Times of the latest reverse-on-load reversals (a ring; cleared by Start and Resume).
    std::array<double, kMaxReversalsInWindow> m_reversalTimesS{};
    int m_reversalCount = 0;  ///< entries in m_reversalTimesS
    int m_reversalNext = 0;   ///< where the next one goes
    bool m_lastPatientStop = false;
    std::array<ComfortZone, 2> m_comfort{};  ///< [0] lower end, [1] upper end

    // Valves when the controller is off.
    bool m_finishMotion = false;      ///< Finishing: still moving to the rest angle
    ValveRamp m_ramp;                 ///< Idle, Checks, Finishing ramp-down
    bool m_checksAnchored = false;    ///< Checks has captured the angle and mean pressure to hold
    double m_checksStartMeanBar = 0;  ///< mean valve pressure when Checks began
    double m_checksMeanBar = 0;       ///< the mean pressure Checks commands now (ramps to p0)
    double m_finishStartMeanBar = 0;  ///< mean pressure the Finishing ramp-down starts from
    ValveCommand m_valves;            ///< this tick's commands when the controller is off
    ValveCommand m_hold;
    /// The valve commands sent, averaged over about a valve lag (kSentAverageTimeS): what the
    /// checks compare the pressures with and what the finishing ramp and Done take over. The last
    /// command alone carries the controller's share of sensor noise (a few tenths of a bar from
    /// tick to tick with a valve lead), and holding one noisy tick dropped the limb at the end of a
    /// session.
    ValveCommand m_sentAverage;
    bool m_sentAverageValid = false;
    bool m_holdCapturePending = false;
    bool m_holdEqualise = false;

    // Events (control thread only).
    std::array<SessionEvent, kEventCapacity> m_events{};
    std::size_t m_eventHead = 0;
    std::size_t m_eventCount = 0;
    std::uint64_t m_eventsDropped = 0;

    std::mutex m_changeMutex;     ///< off-loop callers of acceptConfigChange() only
    CpmSessionConfig m_accepted;  ///< last accepted config, guarded by m_changeMutex

    std::atomic<double> m_nominalPeriodS{0.0};
};

}  // namespace softcpm
