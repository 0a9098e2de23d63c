#pragma once
/// @file JointDevice.h
/// The hardware interface of the joint, with an explicit lifecycle in the manner of
/// ros2_control: configure -> activate -> (read, write)* -> deactivate -> cleanup. The simulated
/// joint and every DAQ backend implement it, so the control loop cannot tell them apart.

#include <limits>
#include <string>

#include "core/SafetyTypes.h"
#include "devices/SimulationHooks.h"

namespace softcpm {

/// One reading of the joint's sensors, in engineering units.
struct JointReading {
    double angleDeg = 0.0;      ///< potentiometer
    double pressureABar = 0.0;  ///< transducer of muscle a, gauge
    double pressureBBar = 0.0;  ///< transducer of muscle b, gauge
    bool patientStop = false;   ///< the patient's stop button (digital input)
    /// Ground truth a simulator knows and hardware does not (NaN on hardware).
    double trueAngleDeg = std::numeric_limits<double>::quiet_NaN();
    double disturbanceNm = std::numeric_limits<double>::quiet_NaN();
};

/// Raw values of the three analog inputs (volts, before calibration), for the two-point
/// calibration wizard.
struct JointRawReading {
    double angleVolts = 0.0;
    double pressureAVolts = 0.0;
    double pressureBVolts = 0.0;
};

/// Valve pressure commands, bar gauge.
struct JointCommand {
    double pressureABar = 0.0;
    double pressureBBar = 0.0;
};

/// A joint the controller can drive.
class JointDevice {
public:
    virtual ~JointDevice() = default;

    /// Human-readable name shown in the GUI and logs, e.g. "SIMULATION". Any thread.
    virtual std::string name() const = 0;

    /// True for a simulated joint: the GUI must say so everywhere. Any thread.
    virtual bool isSimulation() const noexcept = 0;

    /// The simulator-only hooks (lock-step clock, training torque); nullptr on hardware and
    /// on servers that run on their own clock. Any thread.
    virtual SimulationHooks* simulationHooks() noexcept { return nullptr; }

    /// Loads configuration, opens nothing yet. False with a reason on failure. Off the loop.
    virtual bool configure(std::string* error) = 0;

    /// Opens the device and brings the outputs to a safe initial state. Off the loop.
    virtual bool activate(std::string* error) = 0;

    /// Reads every sensor. False on a read error or timeout. Control thread.
    virtual bool read(JointReading& reading) noexcept = 0;

    /// Writes both valve commands; for a lock-step simulator this also advances the plant by
    /// one sample period. False on a write error. Control thread.
    virtual bool write(const JointCommand& command) noexcept = 0;

    /// Names the cause of the most recent failed read() or write(), when the device knows
    /// it: one of the FaultKind::Device* causes (DeviceModbusException, DeviceReplyTimeout,
    /// DeviceConnectionLost, DeviceFaultBit, DeviceComediError) with its particulars in
    /// @p detail. None when there was no failure or the device cannot name a cause (it may
    /// still put its words in @p detail.text); the engine then reports the supervisor's
    /// DeviceReadError/DeviceWriteError with that detail. Control thread, after the failed
    /// call; no allocation.
    virtual FaultKind lastFailure(FaultDetail& detail) const noexcept {
        (void)detail;
        return FaultKind::None;
    }

    /// The engine's verdict before each write(): false while the session is in its safe state
    /// after a fault. A device with a watchdog heartbeat output stops toggling it, so external
    /// hardware can cut the valves' supply. Control thread; no allocation.
    virtual void setHealthy(bool healthy) noexcept { (void)healthy; }

    /// Brings the outputs to the safe state and releases the device. Off the loop.
    virtual void deactivate() noexcept = 0;

    /// Forgets what configure() loaded (after deactivate()); configure() may follow again.
    /// Off the loop.
    virtual void cleanup() noexcept {}

    /// Reads the raw volts of the analog inputs (for calibration). False when the device has
    /// no raw side or the read failed. Same thread as read(), never concurrently with it.
    virtual bool readRaw(JointRawReading& raw) noexcept {
        (void)raw;
        return false;
    }
};

}  // namespace softcpm
