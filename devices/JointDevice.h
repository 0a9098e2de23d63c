#pragma once
/// @file JointDevice.h
/// The hardware interface of the joint, with an explicit lifecycle in the manner of
/// ros2_control: configure -> activate -> (read, write)* -> deactivate. The simulated joint and
/// every DAQ backend implement it, so the control loop cannot tell them apart.

#include <limits>
#include <string>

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

    /// True when the joint's own time advances by one sample period per write() whatever the
    /// wall clock does (the lock-step simulator). False for hardware and for servers that run
    /// on their own clock: there a stalled loop finds the joint moved further. Any thread.
    virtual bool advancesPerWrite() const noexcept { return false; }

    /// Loads configuration, opens nothing yet. False with a reason on failure. Off the loop.
    virtual bool configure(std::string* error) = 0;

    /// Opens the device and brings the outputs to a safe initial state. Off the loop.
    virtual bool activate(std::string* error) = 0;

    /// Reads every sensor. False on a read error or timeout. Control thread.
    virtual bool read(JointReading& reading) noexcept = 0;

    /// Writes both valve commands; for a lock-step simulator this also advances the plant by
    /// one sample period. False on a write error. Control thread.
    virtual bool write(const JointCommand& command) noexcept = 0;

    /// Brings the outputs to the safe state and releases the device. Off the loop.
    virtual void deactivate() noexcept = 0;

    /// Reads the raw volts of the analog inputs (for calibration). False when the device has
    /// no raw side or the read failed. Same thread as read(), never concurrently with it.
    virtual bool readRaw(JointRawReading& raw) noexcept {
        (void)raw;
        return false;
    }

    /// Training mode: an extra torque (N*m, positive towards positive angles) that a simulated
    /// joint adds to its load from its next step on, until set to 0. False on hardware.
    /// Any thread (an atomic store).
    virtual bool setTrainingTorqueNm(double torqueNm) noexcept {
        (void)torqueNm;
        return false;
    }

    /// Fault injection: a simulated joint blocked mechanically where it is, from its next step
    /// on, until cleared. False on hardware. Any thread (an atomic store).
    virtual bool setJointBlocked(bool blocked) noexcept {
        (void)blocked;
        return false;
    }
};

}  // namespace softcpm
