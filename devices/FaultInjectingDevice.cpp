#include "devices/FaultInjectingDevice.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

namespace softcpm {

void FaultInjectingDevice::inject(InjectedFault fault, double parameter) noexcept {
    m_parameter.store(parameter, std::memory_order_relaxed);
    m_fault.store(fault, std::memory_order_release);
}

bool FaultInjectingDevice::read(JointReading& reading) noexcept {
    const InjectedFault fault = m_fault.load(std::memory_order_acquire);
    const double parameter = m_parameter.load(std::memory_order_relaxed);
    if (fault == InjectedFault::ReadError) {
        m_lastFailureInjected = true;
        return false;
    }
    if (fault == InjectedFault::SlowRead && parameter > 0.0) {
        // Sleep, never spin: the control thread may run at real-time priority, where a spin
        // starves the rest of the machine. Late wake-ups only lengthen the delay a little,
        // which a timeout test tolerates. At most kMaxSlowReadS: beyond every device timeout.
        std::this_thread::sleep_for(
            std::chrono::duration<double>(std::min(parameter, kMaxSlowReadS)));
    }
    if (!m_inner.read(reading)) {
        m_lastFailureInjected = false;
        return false;
    }
    // Stuck and slipped readings start from the reading and the true angle of the moment the
    // fault began; the sensor's noise is what the inner reading has beyond the truth (zero on
    // hardware, whose true angle is unknown: NaN there, so the reading then has no noise).
    const bool holds =
        fault == InjectedFault::AngleStuckNoisy || fault == InjectedFault::SensorSlipped;
    if (holds && m_heldFault != fault) {
        m_heldFault = fault;
        m_heldAngleDeg = m_lastAngleDeg;
        m_heldTrueAngleDeg =
            std::isfinite(reading.trueAngleDeg) ? reading.trueAngleDeg : reading.angleDeg;
    } else if (!holds) {
        m_heldFault = InjectedFault::None;
    }
    const double trueAngle =
        std::isfinite(reading.trueAngleDeg) ? reading.trueAngleDeg : reading.angleDeg;
    const double sensorNoise = reading.angleDeg - trueAngle;
    switch (fault) {
        case InjectedFault::AngleNotFinite:
            reading.angleDeg = std::numeric_limits<double>::quiet_NaN();
            break;
        case InjectedFault::AngleOutOfRange:
            reading.angleDeg = 400.0;
            break;
        case InjectedFault::AngleStuck:
            reading.angleDeg = m_lastAngleDeg;
            break;
        case InjectedFault::AngleOffset:
            reading.angleDeg += parameter;
            break;
        case InjectedFault::PressureALeak:
            reading.pressureABar *= parameter;
            break;
        case InjectedFault::PressureSpike:
            reading.pressureABar = 9.0;
            reading.pressureBBar = 9.0;
            break;
        case InjectedFault::PatientStop:
            reading.patientStop = true;
            break;
        case InjectedFault::AngleStuckNoisy:
            reading.angleDeg = m_heldAngleDeg + sensorNoise;
            break;
        case InjectedFault::SensorSlipped:
            reading.angleDeg = m_heldAngleDeg +
                               std::clamp(parameter, 0.0, 1.0) * (trueAngle - m_heldTrueAngleDeg) +
                               sensorNoise;
            break;
        default:
            break;
    }
    m_lastAngleDeg = reading.angleDeg;
    return true;
}

bool FaultInjectingDevice::write(const JointCommand& command) noexcept {
    const InjectedFault fault = m_fault.load(std::memory_order_acquire);
    const bool block = fault == InjectedFault::JointBlocked;
    if (block != m_blockRequested) {
        if (SimulationHooks* hooks = m_inner.simulationHooks()) {
            hooks->setJointBlocked(block);  // only a simulated joint can be blocked on purpose
        }
        m_blockRequested = block;
    }
    if (fault == InjectedFault::WriteError) {
        m_lastFailureInjected = true;
        return false;
    }
    if (fault == InjectedFault::PressureAStuckValve) {
        if (!m_haveFrozenCommand) {
            m_frozenCommand = command;
            m_haveFrozenCommand = true;
        }
        return innerWrite({m_frozenCommand.pressureABar, command.pressureBBar});
    }
    m_haveFrozenCommand = false;
    return innerWrite(command);
}

bool FaultInjectingDevice::innerWrite(const JointCommand& command) noexcept {
    const bool ok = m_inner.write(command);
    if (!ok) {
        m_lastFailureInjected = false;
    }
    return ok;
}

FaultKind FaultInjectingDevice::lastFailure(FaultDetail& detail) const noexcept {
    // An injected read or write error has no device cause: the supervisor's kind stands.
    return m_lastFailureInjected ? FaultKind::None : m_inner.lastFailure(detail);
}

}  // namespace softcpm
