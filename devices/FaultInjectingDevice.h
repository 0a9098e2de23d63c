#pragma once
/// @file FaultInjectingDevice.h
/// Wraps any JointDevice and corrupts it on request: the faults the safety supervisor must
/// catch, for fault-injection tests and for trainees who practise the safety reactions in
/// simulation. Faults are armed from any thread and take effect at the device's next call.

#include <atomic>
#include <cstdint>

#include "devices/JointDevice.h"

namespace softcpm {

/// The longest delay SlowRead adds to a read (s): beyond every allowed device timeout.
inline constexpr double kMaxSlowReadS = 1.0;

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
    SlowRead,             ///< read() sleeps `parameter` s (at most kMaxSlowReadS) first
    PatientStop,          ///< the patient's stop button is pressed
    JointBlocked,         ///< the simulated joint is blocked mechanically where it is
    AngleStuckNoisy,      ///< the angle stays where it was, plus the sensor's own noise
    SensorSlipped,        ///< the angle follows only `parameter` (0..1) of the joint's motion from
                          ///< the slip on, plus the sensor's noise (a slipping potentiometer)
};

class FaultInjectingDevice final : public JointDevice {
public:
    explicit FaultInjectingDevice(JointDevice& inner) : m_inner(inner) {}

    /// Arms @p fault (None clears). Any thread. JointBlocked needs a device that can block
    /// (the simulator); on others it changes nothing.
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
    InjectedFault m_heldFault = InjectedFault::None;  ///< the fault m_heldAngleDeg belongs to
    double m_heldAngleDeg = 0.0;      ///< the reading when the stuck or slipped fault began
    double m_heldTrueAngleDeg = 0.0;  ///< the true angle then (slip)
    bool m_blockRequested = false;
    JointCommand m_frozenCommand;
    bool m_haveFrozenCommand = false;
};

}  // namespace softcpm
