#include "core/SafetyTypes.h"

namespace softcpm {

const char* sessionStateName(SessionState state) noexcept {
    switch (state) {
        case SessionState::Idle:
            return "idle";
        case SessionState::Checks:
            return "checks";
        case SessionState::Approach:
            return "approach";
        case SessionState::Running:
            return "running";
        case SessionState::Paused:
            return "paused";
        case SessionState::Finishing:
            return "finishing";
        case SessionState::Done:
            return "done";
        case SessionState::SafeStop:
            return "safe_stop";
    }
    return "unknown";
}

const char* sessionCommandName(SessionCommand command) noexcept {
    switch (command) {
        case SessionCommand::Start:
            return "start";
        case SessionCommand::Pause:
            return "pause";
        case SessionCommand::Resume:
            return "resume";
        case SessionCommand::Stop:
            return "stop";
        case SessionCommand::EmergencyStop:
            return "emergency_stop";
        case SessionCommand::Acknowledge:
            return "acknowledge";
    }
    return "unknown";
}

const char* faultKindName(FaultKind fault) noexcept {
    switch (fault) {
        case FaultKind::None:
            return "none";
        case FaultKind::AngleOutsidePrescribedRange:
            return "angle_outside_prescribed_range";
        case FaultKind::AngleOutsideMachineRange:
            return "angle_outside_machine_range";
        case FaultKind::VelocityLimit:
            return "velocity_limit";
        case FaultKind::PressureLimit:
            return "pressure_limit";
        case FaultKind::SensorNotFinite:
            return "sensor_not_finite";
        case FaultKind::SensorOutOfRange:
            return "sensor_out_of_range";
        case FaultKind::SensorStuck:
            return "sensor_stuck";
        case FaultKind::PressureNotFollowing:
            return "pressure_not_following";
        case FaultKind::DeviceReadError:
            return "device_read_error";
        case FaultKind::DeviceWriteError:
            return "device_write_error";
        case FaultKind::DeviceTimeout:
            return "device_timeout";
        case FaultKind::ConsecutiveOverruns:
            return "consecutive_overruns";
        case FaultKind::GuiHeartbeatLost:
            return "gui_heartbeat_lost";
        case FaultKind::PatientStop:
            return "patient_stop";
        case FaultKind::EmergencyStop:
            return "emergency_stop";
        case FaultKind::ChecksFailed:
            return "checks_failed";
        case FaultKind::SaturatedNotMoving:
            return "saturated_not_moving";
        case FaultKind::TrackingErrorLimit:
            return "tracking_error_limit";
    }
    return "unknown";
}

const char* eventKindName(EventKind kind) noexcept {
    switch (kind) {
        case EventKind::StateChanged:
            return "state_changed";
        case EventKind::Fault:
            return "fault";
        case EventKind::Acknowledged:
            return "acknowledged";
        case EventKind::Paused:
            return "paused";
        case EventKind::Resumed:
            return "resumed";
        case EventKind::PatientStop:
            return "patient_stop";
        case EventKind::ReverseOnLoad:
            return "reverse_on_load";
        case EventKind::ComfortZoneEntered:
            return "comfort_zone_entered";
        case EventKind::ParameterChanged:
            return "parameter_changed";
        case EventKind::CommandRefused:
            return "command_refused";
        case EventKind::ReverseOnLoadLimit:
            return "reverse_on_load_limit";
        case EventKind::RunCapReached:
            return "run_cap_reached";
    }
    return "unknown";
}

}  // namespace softcpm
