#include "devices/FaultInjectingDevice.h"

#include <chrono>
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
    if (fault == InjectedFault::SlowRead) {
        // Busy-wait: a sleeping thread would be rescheduled late and exaggerate the delay.
        const auto until =
            std::chrono::steady_clock::now() + std::chrono::duration<double>(parameter);
        while (std::chrono::steady_clock::now() < until) {
        }
    }
    if (!m_inner.read(reading)) {
        m_lastFailureInjected = false;
        return false;
    }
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
        default:
            break;
    }
    m_lastAngleDeg = reading.angleDeg;
    return true;
}

bool FaultInjectingDevice::write(const JointCommand& command) noexcept {
    const InjectedFault fault = m_fault.load(std::memory_order_acquire);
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
