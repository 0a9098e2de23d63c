#pragma once
/// @file AppRigFactory.h
/// The GUI's RigFactory: the only place of the GUI program that knows the concrete devices
/// (simulated joint, Modbus TCP, Comedi), controllers and load estimator, for the GUI and for
/// softcpm-cli session alike (both run their sessions through the SessionRunner).

#include <QString>
#include <QStringList>
#include <memory>
#include <optional>

#include "devices/ComediJointDevice.h"
#include "devices/ModbusJointDevice.h"
#include "ui/session/DeviceSpec.h"
#include "ui/session/RigFactory.h"

namespace softcpm {

class AppRigFactory : public RigFactory {
public:
    /// Where the Comedi device config comes from when no path is given.
    enum class ConfigFile {
        DefaultWhenEmpty,  ///< the GUI: defaultDeviceConfigPath()
        AsGiven,           ///< softcpm-cli: --device-config or none (the defaults, no calibration)
    };

    /// @p deviceSpec as DeviceSpec parses it; throws std::invalid_argument with its message
    /// for anything else. @p deviceConfigPath the device config file (docs/comedi.md) holding
    /// the calibration. Owner thread.
    explicit AppRigFactory(const QString& deviceSpec = QStringLiteral("sim"),
                           const QString& deviceConfigPath = QString(),
                           ConfigFile configFile = ConfigFile::DefaultWhenEmpty);

    /// QStandardPaths::AppConfigLocation/device.json. Any thread after QCoreApplication.
    static QString defaultDeviceConfigPath();
    /// Empty when @p spec names a device this factory can build, else why not. Any thread.
    static QString checkDeviceSpec(const QString& spec);

    QString deviceName() const override;
    bool isSimulation() const override;
    QString deviceSpec() const override { return m_spec; }
    QString setDeviceSpec(const QString& spec) override;
    /// softcpm-cli: the Modbus settings of --device-config (host, port and safe pressure still
    /// come from the spec and the session). Owner thread, before makeRig().
    void setModbusConfig(const ModbusJointConfig& config) { m_modbus = config; }
    /// True when sessions on this device run on the engine's real-time thread whatever the
    /// shell asks ("sim-realtime" and every hardware device). Any thread.
    bool needsRealTime() const;

    QStringList controllerKinds() const override;
    std::unique_ptr<Controller> makeController(const QString& kind) const override;

    /// Any thread (reads only this factory's spec and the device config file).
    SessionRig makeRig(const SessionRequest& request) const override;

    std::unique_ptr<DeviceHandle> makeCalibrationDevice() const override;
    JointCalibration calibration() const override;
    QString calibrationPath() const override { return m_configPath; }
    QString saveCalibration(const JointCalibration& calibration) override;

    /// The simulated machine an identification runs on (device "sim"; default the reference
    /// plant): softcpm --plant and tests. Owner thread, before identify().
    void setIdentificationPlant(const PlantParameters& plant) { m_identificationPlant = plant; }
    IdentificationRunConfig identificationConfig() const override;
    QString identificationRefusal() const override;
    /// Any thread (builds its own device; reads only this factory's settings).
    IdentificationRunOutcome identify(const IdentificationRunConfig& config,
                                      const std::function<void(double)>& progress,
                                      const std::atomic<bool>* cancel) const override;
    std::optional<IdentifiedModel> identifiedModel(QString* error) const override;
    std::optional<IdentifiedModel> readIdentifiedModel(const QString& path,
                                                       QString* error) const override;
    QString storeIdentifiedModel(const IdentifiedModel& model, double machineTimeS) override;

private:
    /// The device's settings with the spec's address or device file. Throws InputError for
    /// a damaged device config file.
    ModbusJointConfig modbusDeviceConfig() const;
    ComediDeviceConfig comediDeviceConfig() const;

    QString m_spec;
    DeviceSpec m_parsed;
    QString m_configPath;
    ModbusJointConfig m_modbus;
    PlantParameters m_identificationPlant = referencePlantParameters();
};

}  // namespace softcpm
