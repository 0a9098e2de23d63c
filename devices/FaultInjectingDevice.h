#pragma once
/// @file FaultInjectingDevice.h
/// Wraps any JointDevice and corrupts it on request: the faults the safety supervisor must
/// catch, for fault-injection tests and for trainees who practise the safety reactions in
/// simulation. Faults are armed from any thread and take effect at the device's next call.

#include <atomic>
#include <cstdint>

#include "devices/JointDevice.h"

namespace softcpm {

/// What can be injected.
enum class InjectedFault : std::uint8_t {
    None,
    AngleNotFinite,       ///< the angle reads NaN
    AngleOutOfRange,      ///< the angle reads beyond the sensor span
    AngleStuck,           ///< the angle repeats the last value
    AngleOffset,          ///< the angle reads offsetDeg too high (a slipped sensor)
    PressureALeak,        ///< muscle a's measured pressure falls to a fraction of the truth
    PressureAStuckValve,  ///< muscle a's valve ignores new commands
    PressureSpike,        ///< both pressures read far above supply
    ReadError,            ///< read() fails
    WriteError,           ///< write() fails
    SlowRead,             ///< read() takes delayS
    PatientStop,          ///< the patient's stop button is pressed
};

class FaultInjectingDevice final : public JointDevice {
public:
    explicit FaultInjectingDevice(JointDevice& inner) : m_inner(inner) {}

    /// Arms @p fault (None clears). Any thread.
    void inject(InjectedFault fault, double parameter = 0.0) noexcept;
    InjectedFault injected() const noexcept { return m_fault.load(std::memory_order_acquire); }

    std::string name() const override { return m_inner.name(); }
    bool isSimulation() const noexcept override { return m_inner.isSimulation(); }
    SimulationHooks* simulationHooks() noexcept override { return m_inner.simulationHooks(); }
    bool configure(std::string* error) override { return m_inner.configure(error); }
    bool activate(std::string* error) override { return m_inner.activate(error); }
    bool read(JointReading& reading) noexcept override;
    bool write(const JointCommand& command) noexcept override;
    void deactivate() noexcept override { m_inner.deactivate(); }
    void setHealthy(bool healthy) noexcept override {
        m_healthy.store(healthy, std::memory_order_relaxed);
        m_inner.setHealthy(healthy);
    }
    /// What the engine last passed to setHealthy(), for the fault-injection tests. Any thread.
    bool lastHealthy() const noexcept { return m_healthy.load(std::memory_order_relaxed); }
    /// The inner device's cause, unless the last failure was injected here. Control thread.
    FaultKind lastFailure(FaultDetail& detail) const noexcept override;
    bool readRaw(JointRawReading& raw) noexcept override { return m_inner.readRaw(raw); }

private:
    bool innerWrite(const JointCommand& command) noexcept;

    JointDevice& m_inner;
    bool m_lastFailureInjected = false;  ///< control thread
    std::atomic<bool> m_healthy{true};
    std::atomic<InjectedFault> m_fault{InjectedFault::None};
    std::atomic<double> m_parameter{0.0};
    double m_lastAngleDeg = 0.0;
    JointCommand m_frozenCommand;
    bool m_haveFrozenCommand = false;
};

}  // namespace softcpm
