#pragma once
/// @file SafetyTypes.h
/// The vocabulary shared by the session state machine, the safety supervisor, the control
/// engine, the logger and the GUI: states, commands, faults and events. Plain data, no
/// allocation, so events can cross threads through lock-free rings.

#include <cstdint>
#include <string>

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
    PatientStop,    ///< the patient's stop button, when set to stop
    EmergencyStop,  ///< the operator's emergency stop
    ChecksFailed,   ///< pre-start checks did not pass
    // A failed device read or write whose cause the device names (JointDevice::lastFailure):
    // the engine reports these instead of DeviceReadError/DeviceWriteError, with a FaultDetail.
    DeviceModbusException,  ///< the server answered with a Modbus exception (detail.code)
    DeviceReplyTimeout,     ///< no reply within the response timeout (detail.number: ms)
    DeviceConnectionLost,   ///< the connection closed or broke (detail.code: errno)
    DeviceFaultBit,         ///< the device's status word reports a fault (detail.code: the word)
    DeviceComediError,      ///< a Comedi call failed (detail.text: comedi's message)
    SaturatedNotMoving,  ///< command at a valve limit, joint not moving: blocked or at a stop
    TrackingErrorLimit,  ///< angle far from the reference for too long: the joint does not follow
};

/// The particulars of a fault that a device names: a code, a number and a short text, fixed
/// size so that the control thread carries them through the event rings without allocating.
/// faultDetailText() puts them in words. Plain data.
struct FaultDetail {
    static constexpr int kTextSize = 56;
    std::int32_t code = 0;  ///< Modbus exception code, errno, status word or comedi errno
    double number = 0.0;    ///< a time in ms (the reply timeout), else 0
    /// NUL-terminated: the operation ("read", "write") or the device's own message.
    char text[kTextSize] = {};
};

/// Copies @p text into @p detail.text, cut to fit and NUL-terminated. Control thread safe
/// (no allocation).
void setFaultDetailText(FaultDetail& detail, const char* text) noexcept;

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
    ParameterChanged,  ///< a controller gain changed live: channel = index, value new, limit old
    CommandRefused,
    SessionConfigChanged,  ///< the session's settings changed live (range, speed, pauses, ...)
    ModeEntered,           ///< an engine mode (calibration, identification) drives the valves
    ModeLeft,  ///< the engine mode ended: value = ModeEndReason (0 finished, 1 left, 2 fault)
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
        0;               ///< sensor/valve channel for per-channel faults (0 angle, 1 p_a, 2 p_b)
    FaultDetail detail;  ///< for the Device* faults a device names; empty otherwise
};

/// Stable lower-case names for files and logs. Any thread.
const char* sessionStateName(SessionState state) noexcept;
const char* sessionCommandName(SessionCommand command) noexcept;
const char* faultKindName(FaultKind fault) noexcept;
const char* eventKindName(EventKind kind) noexcept;

/// @p detail of a @p fault in English words for files, records and the PDF, e.g. "Modbus
/// exception 02 (illegal data address) on read"; empty when the fault carries no detail.
/// Off the loop (allocates). Any thread.
std::string faultDetailText(FaultKind fault, const FaultDetail& detail);

}  // namespace softcpm
