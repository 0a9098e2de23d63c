#pragma once
/// @file SafetyTypes.h
/// The vocabulary shared by the session state machine, the safety supervisor, the control
/// engine, the logger and the GUI: states, commands, faults and events. Plain data, no
/// allocation, so events can cross threads through lock-free rings.

#include <cstdint>

namespace softcpm {

/// States of a CPM session (docs/engine.md has the diagram).
enum class SessionState : std::uint8_t {
    Idle,       ///< nothing runs; valves at the resting command
    Checks,     ///< device, sensors, pressures brought to p0 and verified
    Approach,   ///< soft move from the present angle to the start of the profile
    Running,    ///< the CPM profile
    Paused,     ///< holding the present reference, profile time frozen
    Finishing,  ///< back to the rest angle, pressures ramped down
    Done,       ///< finished normally
    SafeStop,   ///< fault or emergency stop: safe state, needs an acknowledgement
};

/// What the GUI (or the CLI) asks of a session. Applied at the top of the next tick.
enum class SessionCommand : std::uint8_t {
    Start,
    Pause,
    Resume,
    Stop,           ///< orderly: Finishing, then Done
    EmergencyStop,  ///< immediate SafeStop
    Acknowledge,    ///< leaves SafeStop (to Idle) or Done (to Idle)
};

/// Every reason the supervisor or the session can stop a session.
enum class FaultKind : std::uint8_t {
    None,
    AngleOutsidePrescribedRange,  ///< beyond the patient's range plus the margin
    AngleOutsideMachineRange,     ///< beyond the machine's -40..+40 deg plus the margin
    VelocityLimit,
    PressureLimit,     ///< a measured pressure outside [min, max]
    SensorNotFinite,   ///< NaN or infinite reading
    SensorOutOfRange,  ///< reading outside the sensor's physical span
    SensorStuck,  ///< reading (nearly) still while the reference moves: stuck sensor or blocked
                  ///< joint
    PressureNotFollowing,  ///< measured pressure far from the command: leak or stuck valve
    DeviceReadError,
    DeviceWriteError,
    DeviceTimeout,
    ConsecutiveOverruns,
    GuiHeartbeatLost,
    PatientStop,         ///< the patient's stop button, when set to stop
    EmergencyStop,       ///< the operator's emergency stop
    ChecksFailed,        ///< pre-start checks did not pass
    SaturatedNotMoving,  ///< command at a valve limit, joint not moving: blocked or at a stop
    TrackingErrorLimit,  ///< angle far from the reference for too long: the joint does not follow
};

/// What happened; one event per record in events.csv and the session log.
enum class EventKind : std::uint8_t {
    StateChanged,
    Fault,
    Acknowledged,
    Paused,
    Resumed,
    PatientStop,
    ReverseOnLoad,
    ComfortZoneEntered,
    ParameterChanged,
    CommandRefused,
    ReverseOnLoadLimit,  ///< too many reversals in the window: paused for the therapist
    RunCapReached,       ///< the run's time cap ended the session (value: elapsed, limit: cap)
};

/// One event. value/limit carry the measurement that triggered it and the threshold it
/// crossed (NaN when not applicable); fromState/toState for StateChanged.
struct SessionEvent {
    double timeS = 0.0;
    EventKind kind = EventKind::StateChanged;
    FaultKind fault = FaultKind::None;
    SessionState fromState = SessionState::Idle;
    SessionState toState = SessionState::Idle;
    double value = 0.0;
    double limit = 0.0;
    std::uint8_t channel =
        0;  ///< sensor/valve channel for per-channel faults (0 angle, 1 p_a, 2 p_b)
};

/// Stable lower-case names for files and logs. Any thread.
const char* sessionStateName(SessionState state) noexcept;
const char* sessionCommandName(SessionCommand command) noexcept;
const char* faultKindName(FaultKind fault) noexcept;
const char* eventKindName(EventKind kind) noexcept;

}  // namespace softcpm
