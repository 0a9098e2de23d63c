#include "ui/FaultText.h"

#include <QCoreApplication>

namespace softcpm {

// Translation context "FaultText": the main window and the report share these texts.
QString faultText(FaultKind fault) {
    switch (fault) {
        case FaultKind::None:
            return {};
        case FaultKind::AngleOutsidePrescribedRange:
            return QCoreApplication::translate("FaultText", "angle outside the prescribed range");
        case FaultKind::AngleOutsideMachineRange:
            return QCoreApplication::translate("FaultText", "angle outside the machine's range");
        case FaultKind::VelocityLimit:
            return QCoreApplication::translate("FaultText", "speed above the limit");
        case FaultKind::PressureLimit:
            return QCoreApplication::translate("FaultText", "pressure outside its limits");
        case FaultKind::SensorNotFinite:
            return QCoreApplication::translate("FaultText",
                                               "sensor reading invalid (not a number)");
        case FaultKind::SensorOutOfRange:
            return QCoreApplication::translate("FaultText", "sensor reading outside its span");
        case FaultKind::SensorStuck:
            return QCoreApplication::translate(
                "FaultText",
                "angle reading not moving while the motion runs (stuck or slipped sensor, or "
                "blocked joint)");
        case FaultKind::PressureNotFollowing:
            return QCoreApplication::translate(
                "FaultText", "pressure not following its command (leak or stuck valve)");
        case FaultKind::DeviceReadError:
            return QCoreApplication::translate("FaultText", "device read error");
        case FaultKind::DeviceWriteError:
            return QCoreApplication::translate("FaultText", "device write error");
        case FaultKind::DeviceTimeout:
            return QCoreApplication::translate("FaultText", "device too slow (timeout)");
        case FaultKind::ConsecutiveOverruns:
            return QCoreApplication::translate("FaultText", "control loop overruns");
        case FaultKind::GuiHeartbeatLost:
            return QCoreApplication::translate("FaultText", "user interface not responding");
        case FaultKind::PatientStop:
            return QCoreApplication::translate("FaultText", "patient stop button");
        case FaultKind::EmergencyStop:
            return QCoreApplication::translate("FaultText", "emergency stop by the operator");
        case FaultKind::ChecksFailed:
            return QCoreApplication::translate("FaultText", "pre-start checks failed");
        case FaultKind::DeviceModbusException:
            return QCoreApplication::translate("FaultText",
                                               "the device refused a request (Modbus exception)");
        case FaultKind::DeviceReplyTimeout:
            return QCoreApplication::translate("FaultText", "no reply from the device in time");
        case FaultKind::DeviceConnectionLost:
            return QCoreApplication::translate("FaultText", "connection to the device lost");
        case FaultKind::DeviceFaultBit:
            return QCoreApplication::translate("FaultText", "the device reports a fault");
        case FaultKind::DeviceComediError:
            return QCoreApplication::translate("FaultText", "DAQ card error (Comedi)");
        case FaultKind::SaturatedNotMoving:
            return QCoreApplication::translate(
                "FaultText",
                "muscles at full pressure but the joint does not move (blocked joint or a stop)");
        case FaultKind::TrackingErrorLimit:
            return QCoreApplication::translate("FaultText",
                                               "joint not following the planned motion");
    }
    return {};
}

std::optional<FaultKind> faultKindFromName(const QString& name) {
    for (int k = 0; k <= static_cast<int>(FaultKind::TrackingErrorLimit); ++k) {
        const auto fault = static_cast<FaultKind>(k);
        if (name == QLatin1String(faultKindName(fault))) {
            return fault;
        }
    }
    return std::nullopt;
}

QString faultValueUnit(FaultKind fault, int channel) {
    const QString sensorUnit = channel == 0 ? QStringLiteral("°") : QStringLiteral("bar");
    switch (fault) {
        case FaultKind::AngleOutsidePrescribedRange:
        case FaultKind::AngleOutsideMachineRange:
        case FaultKind::TrackingErrorLimit:
            return QStringLiteral("°");
        case FaultKind::VelocityLimit:
            return QStringLiteral("°/s");
        case FaultKind::PressureLimit:
        case FaultKind::PressureNotFollowing:
            return QStringLiteral("bar");
        case FaultKind::SensorNotFinite:
        case FaultKind::SensorOutOfRange:
        case FaultKind::ChecksFailed:
            return sensorUnit;
        case FaultKind::SensorStuck:
        case FaultKind::SaturatedNotMoving:
        case FaultKind::DeviceTimeout:
        case FaultKind::GuiHeartbeatLost:
            return QStringLiteral("s");
        case FaultKind::None:
        case FaultKind::DeviceReadError:  // errors in a row
        case FaultKind::DeviceWriteError:
        case FaultKind::ConsecutiveOverruns:
        case FaultKind::PatientStop:
        case FaultKind::EmergencyStop:
        case FaultKind::DeviceModbusException:  // the detail says the rest in words
        case FaultKind::DeviceReplyTimeout:
        case FaultKind::DeviceConnectionLost:
        case FaultKind::DeviceFaultBit:
        case FaultKind::DeviceComediError:
            return {};
    }
    return {};
}

}  // namespace softcpm
