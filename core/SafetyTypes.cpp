#include "core/SafetyTypes.h"

#include <cstdio>
#include <cstring>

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
        case FaultKind::DeviceModbusException:
            return "device_modbus_exception";
        case FaultKind::DeviceReplyTimeout:
            return "device_reply_timeout";
        case FaultKind::DeviceConnectionLost:
            return "device_connection_lost";
        case FaultKind::DeviceFaultBit:
            return "device_fault_bit";
        case FaultKind::DeviceComediError:
            return "device_comedi_error";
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
        case EventKind::SessionConfigChanged:
            return "session_config_changed";
        case EventKind::ModeEntered:
            return "mode_entered";
        case EventKind::ModeLeft:
            return "mode_left";
        case EventKind::ReverseOnLoadLimit:
            return "reverse_on_load_limit";
        case EventKind::RunCapReached:
            return "run_cap_reached";
    }
    return "unknown";
}

}  // namespace softcpm

namespace softcpm {

void setFaultDetailText(FaultDetail& detail, const char* text) noexcept {
    int i = 0;
    for (; text != nullptr && text[i] != '\0' && i < FaultDetail::kTextSize - 1; ++i) {
        detail.text[i] = text[i];
    }
    detail.text[i] = '\0';
}

namespace {

/// The names of the Modbus Application Protocol V1.1b3, section 7.
const char* modbusExceptionName(int code) noexcept {
    switch (code) {
        case 0x01:
            return "illegal function";
        case 0x02:
            return "illegal data address";
        case 0x03:
            return "illegal data value";
        case 0x04:
            return "server device failure";
        case 0x05:
            return "acknowledge";
        case 0x06:
            return "server device busy";
        case 0x08:
            return "memory parity error";
        case 0x0A:
            return "gateway path unavailable";
        case 0x0B:
            return "gateway target device failed to respond";
        default:
            return "unknown exception code";
    }
}

}  // namespace

std::string faultDetailText(FaultKind fault, const FaultDetail& detail) {
    const std::string text(detail.text, ::strnlen(detail.text, FaultDetail::kTextSize));
    const std::string on = text.empty() ? std::string() : " on " + text;
    char buffer[160];
    switch (fault) {
        case FaultKind::DeviceModbusException:
            std::snprintf(buffer, sizeof buffer, "Modbus exception %02X (%s)%s", detail.code,
                          modbusExceptionName(detail.code), on.c_str());
            return buffer;
        case FaultKind::DeviceReplyTimeout:
            std::snprintf(buffer, sizeof buffer, "no reply within %g ms%s", detail.number,
                          on.c_str());
            return buffer;
        case FaultKind::DeviceConnectionLost:
            std::snprintf(buffer, sizeof buffer, "connection lost%s (%s)", on.c_str(),
                          detail.code != 0 ? std::strerror(detail.code) : "closed by the peer");
            return buffer;
        case FaultKind::DeviceFaultBit:
            std::snprintf(buffer, sizeof buffer,
                          "the device reports a fault (status word 0x%04X)%s",
                          static_cast<unsigned>(detail.code) & 0xFFFFu, on.c_str());
            return buffer;
        case FaultKind::DeviceComediError:
            return "comedi: " + (text.empty() ? std::string("unknown error") : text) +
                   (detail.code != 0 ? " (comedi errno " + std::to_string(detail.code) + ")" : "");
        default:
            return text;
    }
}

}  // namespace softcpm
