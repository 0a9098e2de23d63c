#pragma once
/// @file RigFactory.h
/// What the session runner (ui/session/SessionRunner.h), and through it the GUI and
/// softcpm-cli session, asks the app for: the concrete device, controller and load estimator of
/// a session. The app (app/AppRigFactory) is the only place that knows the concrete types; the
/// ui sees this interface.

#include <QCoreApplication>
#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/Controller.h"
#include "core/CpmSession.h"
#include "core/Identification.h"
#include "core/SafetySupervisor.h"
#include "devices/Calibration.h"
#include "devices/DeviceHandle.h"
#include "devices/IdentificationRun.h"
#include "devices/LoadEstimator.h"
#include "sim/Disturbance.h"
#include "sim/PlantParameters.h"

namespace softcpm {

/// Simulated patients a trainee can choose (ids; the ui translates their labels).
///   "typical"   the reference limb
///   "light"     a light limb (60 % of the reference mass and inertia)
///   "heavy"     a heavy limb (160 %)
///   "stiff"     stiff joint: passive stiffness and damping raised
///   "spastic"   bursts of resisting torque that come and go
///   "resisting" the patient resists the motion steadily (reverse-on-load reacts)
inline const QStringList kSimulatedPatients = {"typical", "light",   "heavy",
                                               "stiff",   "spastic", "resisting"};

/// A simulated joint given in full (a session scenario's plant and disturbance).
struct SimulatedPlant {
    PlantParameters plant = referencePlantParameters();
    DisturbanceConfig disturbance;
};

/// One session as the GUI or softcpm-cli asks for it. Values validated by the setup page or
/// the scenario reader already (the runner and the engine validate again).
struct SessionRequest {
    CpmSessionConfig session;
    QString controllerKind = QStringLiteral("ASTFC");
    /// Parameters that differ from the controller's defaults, by name.
    std::vector<std::pair<std::string, double>> gains;
    QString gainSetName;  ///< empty unless loaded from a named set
    QString jointSide;    ///< "left" or "right" (recorded with the settings); empty: not given
    QString simulatedPatient = QStringLiteral("typical");  ///< one of kSimulatedPatients
    std::uint64_t seed = 1;
    /// softcpm-cli: the scenario's plant and disturbance instead of simulatedPatient (and the
    /// load estimator's model on any device). Unset: the simulated patient's.
    std::optional<SimulatedPlant> simulatedPlant;
    /// softcpm-cli: the scenario's supervisor section. Unset: the factory derives the limits
    /// from the session and the machine.
    std::optional<SupervisorLimits> supervisor;
};

/// The concrete parts of one session. The host owns them for the session's lifetime.
struct SessionRig {
    /// Not yet configured or activated. A handle: the GUI drives the device only through a
    /// ControlEngine built on it.
    std::unique_ptr<DeviceHandle> device;
    std::unique_ptr<Controller> controller;  ///< gains applied, not yet configured
    std::unique_ptr<LoadEstimator> load;
    SupervisorLimits limits;  ///< from the session's prescription and machine
    QJsonObject calibration;  ///< the calibration in use ({} in simulation)
};

/// Thread: the owner's thread (the GUI thread), except makeRig(), which the SessionRunner calls
/// on its worker thread.
class RigFactory {
public:
    virtual ~RigFactory() = default;

    /// "SIMULATION" or the DAQ's name, e.g. "Comedi /dev/comedi0", "Modbus 10.0.0.5:502".
    virtual QString deviceName() const = 0;
    virtual bool isSimulation() const = 0;
    /// The device as given on the command line or in the settings, in the forms DeviceSpec
    /// parses ("sim", "modbus://HOST:PORT", "comedi:/dev/comediN").
    virtual QString deviceSpec() const = 0;
    /// Switches device (no session may be running). Empty when done, else why not.
    virtual QString setDeviceSpec(const QString& spec) = 0;

    /// "ASTFC", "FSMC", "PID".
    virtual QStringList controllerKinds() const = 0;
    /// A controller of @p kind with default gains (for the tuning panel's specs and defaults).
    virtual std::unique_ptr<Controller> makeController(const QString& kind) const = 0;

    /// Everything a session needs. Throws std::exception with a message for the user.
    virtual SessionRig makeRig(const SessionRequest& request) const = 0;

    /// A device for the calibration wizard (not configured). Throws std::exception.
    virtual std::unique_ptr<DeviceHandle> makeCalibrationDevice() const = 0;
    /// The calibration the next session will use, and where it is stored.
    virtual JointCalibration calibration() const = 0;
    virtual QString calibrationPath() const = 0;
    /// Stores the calibration in the device config file (atomically). Empty, else why not.
    virtual QString saveCalibration(const JointCalibration& calibration) = 0;

    /// The machine's range is +/- this (deg); the setup page validates against it.
    virtual double machineLimitDeg() const { return 40.0; }

    // --- commissioning (docs/commissioning.md). The defaults: not available on this factory.

    /// The identification settings of this machine (range, supply and nominal pressure, the
    /// default plan). Owner thread.
    virtual IdentificationRunConfig identificationConfig() const {
        IdentificationRunConfig config;
        config.machineLimitDeg = machineLimitDeg();
        return config;
    }
    /// Why this machine cannot be identified now (no device of this factory, a Comedi card
    /// whose device file does not calibrate angle and pressures, ...); empty when it can.
    /// Owner thread.
    virtual QString identificationRefusal() const {
        return QCoreApplication::translate("softcpm::RigFactory",
                                           "This device cannot be identified.");
    }
    /// Runs an identification (devices/IdentificationRun.h) through a ControlEngine under the
    /// SafetySupervisor on a device this factory builds, configures, activates and deactivates
    /// here: nothing else touches the device. Blocks for the whole run, so the GUI calls it on a
    /// worker thread, never on the GUI thread; @p progress (0..1) is called on that thread and
    /// @p cancel ends the run through the session's stop (the safe state). Throws
    /// std::exception with a message when the device cannot be built or started. Any thread.
    virtual IdentificationRunOutcome identify(const IdentificationRunConfig& config,
                                              const std::function<void(double)>& progress,
                                              const std::atomic<bool>* cancel) const {
        (void)config;
        (void)progress;
        (void)cancel;
        throw std::runtime_error(identificationRefusal().toStdString());
    }
    /// The model stored for this machine ("identified_model" of its device file); nullopt
    /// with the reason in @p error when there is none or it does not load. Owner thread.
    virtual std::optional<IdentifiedModel> identifiedModel(QString* error) const {
        if (error != nullptr) {
            *error = QCoreApplication::translate("softcpm::RigFactory",
                                                 "No identified model is stored for this device.");
        }
        return std::nullopt;
    }
    /// Reads a model.json (softcpm-cli identify) or the model of another device file; nullopt
    /// with the reason (file and key) in @p error. Owner thread.
    virtual std::optional<IdentifiedModel> readIdentifiedModel(const QString& path,
                                                               QString* error) const {
        (void)path;
        if (error != nullptr) {
            *error = QCoreApplication::translate("softcpm::RigFactory",
                                                 "This factory reads no model files.");
        }
        return std::nullopt;
    }
    /// Stores @p model in this machine's device file (atomically, keeping every other key).
    /// Empty when done, else why not. Owner thread.
    virtual QString storeIdentifiedModel(const IdentifiedModel& model, double machineTimeS) {
        (void)model;
        (void)machineTimeS;
        return QCoreApplication::translate("softcpm::RigFactory",
                                           "This factory stores no identified model.");
    }
};

}  // namespace softcpm
