#include "app/AppRigFactory.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QJsonObject>
#include <QStandardPaths>
#include <stdexcept>

#include "app/DeviceConfigFile.h"
#include "app/IdentifiedModelFile.h"
#include "app/JsonReader.h"
#include "app/SimulatedPatients.h"
#include "core/ControllerFactory.h"
#include "devices/ComediApi.h"
#include "devices/ComediJointDevice.h"
#include "devices/ModbusJointDevice.h"
#include "devices/MuscleLoadEstimator.h"
#include "devices/SimulatedJointDevice.h"
#include "sim/PlantParameters.h"

namespace softcpm {

namespace {

constexpr double kPeriodS = 0.001;

QString tr(const char* text) { return QCoreApplication::translate("softcpm::AppRigFactory", text); }

/// The device config file, or the defaults when it does not exist yet. Throws InputError
/// naming the file and key when it exists but is wrong.
ComediDeviceConfig loadConfigOrDefault(const QString& path) {
    if (path.isEmpty() || !QFileInfo::exists(path)) {
        return ComediDeviceConfig{};
    }
    return loadDeviceConfig(path);
}

QJsonObject calibrationJson(const ComediDeviceConfig& config) {
    return deviceConfigToJson(config).value(QStringLiteral("calibration")).toObject();
}

DeviceSpec parseOrThrow(const QString& spec) {
    QString error;
    const std::optional<DeviceSpec> parsed = DeviceSpec::parse(spec, &error);
    if (!parsed) {
        throw std::invalid_argument(error.toStdString());
    }
    return *parsed;
}

}  // namespace

AppRigFactory::AppRigFactory(const QString& deviceSpec, const QString& deviceConfigPath,
                             ConfigFile configFile)
    : m_spec(deviceSpec.trimmed()),
      m_parsed(parseOrThrow(deviceSpec)),
      m_configPath(deviceConfigPath.isEmpty() && configFile == ConfigFile::DefaultWhenEmpty
                       ? defaultDeviceConfigPath()
                       : deviceConfigPath) {}

QString AppRigFactory::defaultDeviceConfigPath() {
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppConfigLocation))
        .filePath(QStringLiteral("device.json"));
}

QString AppRigFactory::checkDeviceSpec(const QString& spec) {
    QString error;
    DeviceSpec::parse(spec, &error);
    return error;
}

QString AppRigFactory::deviceName() const { return m_parsed.displayName(); }

bool AppRigFactory::isSimulation() const { return m_parsed.isSimulation(); }

bool AppRigFactory::needsRealTime() const {
    return !m_parsed.isSimulation() || m_parsed.realTimeSimulation;
}

QString AppRigFactory::setDeviceSpec(const QString& spec) {
    QString error;
    if (const std::optional<DeviceSpec> parsed = DeviceSpec::parse(spec, &error)) {
        m_spec = spec.trimmed();
        m_parsed = *parsed;
    }
    return error;
}

QStringList AppRigFactory::controllerKinds() const {
    QStringList kinds;
    for (const std::string_view kind : softcpm::controllerKinds()) {
        kinds << QString::fromUtf8(kind.data(), static_cast<qsizetype>(kind.size()));
    }
    return kinds;
}

std::unique_ptr<Controller> AppRigFactory::makeController(const QString& kind) const {
    return softcpm::makeController(kind.toStdString());  // throws, listing the valid kinds
}

ModbusJointConfig AppRigFactory::modbusDeviceConfig() const {
    ModbusJointConfig modbus = m_modbus;
    modbus.host = m_parsed.host.toStdString();
    modbus.port = m_parsed.port;
    return modbus;
}

ComediDeviceConfig AppRigFactory::comediDeviceConfig() const {
    ComediDeviceConfig config = loadConfigOrDefault(m_configPath);  // throws InputError
    config.deviceFile = m_parsed.comediDevice.toStdString();
    return config;
}

SessionRig AppRigFactory::makeRig(const SessionRequest& request) const {
    SessionRig rig;
    rig.controller = makeController(request.controllerKind);
    for (const auto& [name, value] : request.gains) {
        const std::string error = rig.controller->setParameter(name, value);
        if (!error.empty()) {
            throw std::invalid_argument(error);
        }
    }

    const CpmSessionConfig& c = request.session;
    PlantParameters plant =
        request.simulatedPlant ? request.simulatedPlant->plant : referencePlantParameters();
    switch (m_parsed.kind) {
        case DeviceSpec::Kind::Simulation: {
            SimulatedJointConfig joint;
            if (request.simulatedPlant) {
                joint.plant = request.simulatedPlant->plant;
                joint.disturbance = request.simulatedPlant->disturbance;
            } else if (!applySimulatedPatient(request.simulatedPatient, joint.plant,
                                              joint.disturbance)) {
                throw std::invalid_argument(tr("Unknown simulated patient '%1'.")
                                                .arg(request.simulatedPatient)
                                                .toStdString());
            }
            joint.seed = request.seed;
            joint.samplePeriodS = kPeriodS;
            joint.initialAngleDeg = c.restAngleDeg;
            joint.nominalPressureBar = c.nominalPressureBar;
            plant = joint.plant;
            rig.device =
                std::make_unique<DeviceHandle>(std::make_unique<SimulatedJointDevice>(joint));
            break;
        }
        case DeviceSpec::Kind::Modbus: {
            ModbusJointConfig modbus = modbusDeviceConfig();
            modbus.safePressureBar = c.nominalPressureBar;
            rig.device =
                std::make_unique<DeviceHandle>(std::make_unique<ModbusJointDevice>(modbus));
            break;
        }
        case DeviceSpec::Kind::Comedi: {
            const ComediDeviceConfig config = comediDeviceConfig();
            if (!m_configPath.isEmpty()) {
                rig.calibration = calibrationJson(config);
            }
            rig.device = std::make_unique<DeviceHandle>(
                std::make_unique<ComediJointDevice>(config, std::make_unique<LibComediApi>()));
            break;
        }
    }
    rig.load = std::make_unique<MuscleLoadEstimator>(plant);

    if (request.supervisor) {
        rig.limits = *request.supervisor;
        return rig;
    }
    // As the session scenario reader derives them when the scenario has no "supervisor"
    // section.
    SupervisorLimits& l = rig.limits;
    l.prescribedLowerDeg = c.prescribedLowerDeg;
    l.prescribedUpperDeg = c.prescribedUpperDeg;
    l.machineLimitDeg = c.machineLimitDeg;
    l.maxPressureBar = c.supplyPressureBar + 0.4;
    l.maxConsecutiveWriteErrors = 3;  // a networked device may lose one reply now and then
    return rig;
}

std::unique_ptr<DeviceHandle> AppRigFactory::makeCalibrationDevice() const {
    switch (m_parsed.kind) {
        case DeviceSpec::Kind::Simulation: {
            SimulatedJointConfig joint;
            joint.samplePeriodS = kPeriodS;
            return std::make_unique<DeviceHandle>(std::make_unique<SimulatedJointDevice>(joint));
        }
        case DeviceSpec::Kind::Modbus:
            return std::make_unique<DeviceHandle>(
                std::make_unique<ModbusJointDevice>(modbusDeviceConfig()));
        case DeviceSpec::Kind::Comedi:
            return std::make_unique<DeviceHandle>(std::make_unique<ComediJointDevice>(
                comediDeviceConfig(), std::make_unique<LibComediApi>()));
    }
    throw std::invalid_argument(checkDeviceSpec(m_spec).toStdString());
}

JointCalibration AppRigFactory::calibration() const {
    try {
        return loadConfigOrDefault(m_configPath).calibration;
    } catch (const std::exception&) {
        // A damaged file: the wizard starts from the defaults; saving replaces the file.
        return JointCalibration{};
    }
}

QString AppRigFactory::saveCalibration(const JointCalibration& calibration) {
    ComediDeviceConfig config;
    try {
        config = loadConfigOrDefault(m_configPath);
    } catch (const std::exception& e) {
        return tr("%1 cannot be read, so the calibration was not saved: %2")
            .arg(m_configPath, QString::fromStdString(e.what()));
    }
    if (m_parsed.kind == DeviceSpec::Kind::Comedi) {
        config.deviceFile = m_parsed.comediDevice.toStdString();
    }
    config.calibration = calibration;
    const QFileInfo info(m_configPath);
    if (!QDir().mkpath(info.absolutePath())) {
        return tr("Cannot create the folder %1.").arg(info.absolutePath());
    }
    QString error;
    if (!saveDeviceConfig(m_configPath, config, &error)) {
        return error;
    }
    return {};
}

IdentificationRunConfig AppRigFactory::identificationConfig() const {
    IdentificationRunConfig config;
    config.machineLimitDeg = machineLimitDeg();
    config.periodS = kPeriodS;
    if (m_parsed.kind == DeviceSpec::Kind::Simulation) {
        config.supplyPressureBar = m_identificationPlant.supplyPressureBar;
    }
    config.nominalPressureBar = 0.5 * config.supplyPressureBar;
    return config;
}

QString AppRigFactory::identificationRefusal() const {
    if (m_parsed.kind != DeviceSpec::Kind::Comedi) {
        return {};  // the simulator is its own truth; a Modbus rig reports calibrated values
    }
    if (m_configPath.isEmpty() || !QFileInfo::exists(m_configPath)) {
        return tr("%1 is not calibrated: it has no device file (%2). Calibrate angle and both "
                  "pressures first.")
            .arg(deviceName(), m_configPath);
    }
    try {
        const QJsonObject file = readJsonObjectFile(m_configPath);
        deviceConfigFromJson(file, m_configPath);
        if (const QString missing = missingCalibration(file); !missing.isEmpty()) {
            return tr("%1 is not calibrated: %2 has no calibration for %3. Calibrate them "
                      "first.")
                .arg(deviceName(), m_configPath, missing);
        }
    } catch (const std::exception& e) {
        return tr("The device file cannot be read: %1").arg(QString::fromUtf8(e.what()));
    }
    return {};
}

IdentificationRunOutcome AppRigFactory::identify(const IdentificationRunConfig& config,
                                                 const std::function<void(double)>& progress,
                                                 const std::atomic<bool>* cancel) const {
    std::unique_ptr<JointDevice> device;
    switch (m_parsed.kind) {
        case DeviceSpec::Kind::Simulation: {
            SimulatedJointConfig sc;
            sc.plant = m_identificationPlant;
            sc.samplePeriodS = config.periodS;
            sc.nominalPressureBar = config.nominalPressureBar;
            sc.initialAngleDeg = config.restAngleDeg;
            device = std::make_unique<SimulatedJointDevice>(sc);
            break;
        }
        case DeviceSpec::Kind::Modbus: {
            ModbusJointConfig mc = modbusDeviceConfig();
            mc.safePressureBar = config.nominalPressureBar;
            device = std::make_unique<ModbusJointDevice>(mc);
            break;
        }
        case DeviceSpec::Kind::Comedi:
            device = std::make_unique<ComediJointDevice>(comediDeviceConfig(),
                                                         std::make_unique<LibComediApi>());
            break;
    }
    if (!device) {
        throw std::invalid_argument(checkDeviceSpec(m_spec).toStdString());
    }
    std::string error;
    if (!device->configure(&error) || !device->activate(&error)) {
        device->cleanup();
        throw std::runtime_error(device->name() + ": " + error + "; nothing identified");
    }
    struct Deactivate {
        JointDevice& d;
        ~Deactivate() {
            d.deactivate();
            d.cleanup();
        }
    } guard{*device};
    return runIdentification(*device, config, progress, cancel);
}

std::optional<IdentifiedModel> AppRigFactory::identifiedModel(QString* error) const {
    if (m_configPath.isEmpty() || !QFileInfo::exists(m_configPath)) {
        if (error != nullptr) {
            *error =
                tr("No identified model: the device file %1 does not exist yet.").arg(m_configPath);
        }
        return std::nullopt;
    }
    try {
        const QJsonObject file = readJsonObjectFile(m_configPath);
        if (!file.contains(QStringLiteral("identified_model"))) {
            if (error != nullptr) {
                *error = tr("No identified model is stored in %1 yet.").arg(m_configPath);
            }
            return std::nullopt;
        }
        return loadIdentifiedModel(m_configPath);
    } catch (const std::exception& e) {
        if (error != nullptr) {
            *error = QString::fromUtf8(e.what());
        }
        return std::nullopt;
    }
}

std::optional<IdentifiedModel> AppRigFactory::readIdentifiedModel(const QString& path,
                                                                  QString* error) const {
    try {
        return loadIdentifiedModel(path);
    } catch (const std::exception& e) {
        if (error != nullptr) {
            *error = QString::fromUtf8(e.what());
        }
        return std::nullopt;
    }
}

QString AppRigFactory::storeIdentifiedModel(const IdentifiedModel& model, double machineTimeS) {
    if (m_configPath.isEmpty()) {
        return tr("No device file is set, so the model cannot be stored.");
    }
    IdentificationProvenance provenance;
    provenance.device = deviceName();
    provenance.simulation = isSimulation();
    provenance.identifiedAt = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
    provenance.machineTimeS = machineTimeS;
    provenance.supplyPressureBar = identificationConfig().supplyPressureBar;
    QString error;
    if (!QFileInfo::exists(m_configPath)) {
        // A machine without a device file yet (the simulator, a Modbus rig): start one with
        // the defaults, which load again, then add the model to it.
        const QFileInfo info(m_configPath);
        if (!QDir().mkpath(info.absolutePath())) {
            return tr("Cannot create the folder %1.").arg(info.absolutePath());
        }
        if (!saveDeviceConfig(m_configPath, ComediDeviceConfig{}, &error)) {
            return error;
        }
    }
    if (!softcpm::storeIdentifiedModel(m_configPath, identifiedModelToJson(model, provenance),
                                       &error)) {
        return error;
    }
    return {};
}

}  // namespace softcpm
