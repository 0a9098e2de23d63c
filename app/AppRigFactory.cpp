#include "app/AppRigFactory.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonObject>
#include <QRegularExpression>
#include <QStandardPaths>
#include <stdexcept>

#include "app/DeviceConfigFile.h"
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

const QRegularExpression& modbusPattern() {
    static const QRegularExpression re(QStringLiteral("^modbus://([^:/]+):(\\d{1,5})$"));
    return re;
}

const QRegularExpression& comediPattern() {
    static const QRegularExpression re(QStringLiteral("^comedi:(/dev/comedi\\d+)$"));
    return re;
}

bool isSimSpec(const QString& spec) { return spec == QLatin1String("sim"); }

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

}  // namespace

AppRigFactory::AppRigFactory(const QString& deviceSpec, const QString& deviceConfigPath)
    : m_spec(deviceSpec),
      m_configPath(deviceConfigPath.isEmpty() ? defaultDeviceConfigPath() : deviceConfigPath) {
    const QString error = checkDeviceSpec(deviceSpec);
    if (!error.isEmpty()) {
        throw std::invalid_argument(error.toStdString());
    }
}

QString AppRigFactory::defaultDeviceConfigPath() {
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppConfigLocation))
        .filePath(QStringLiteral("device.json"));
}

QString AppRigFactory::checkDeviceSpec(const QString& spec) {
    if (isSimSpec(spec) || comediPattern().match(spec).hasMatch()) {
        return {};
    }
    if (const auto m = modbusPattern().match(spec); m.hasMatch()) {
        const int port = m.captured(2).toInt();
        if (port < 1 || port > 65535) {
            return tr("Device '%1': the port must be between 1 and 65535.").arg(spec);
        }
        return {};
    }
    return tr("Device '%1': must be sim, modbus://HOST:PORT or comedi:/dev/comediN.").arg(spec);
}

QString AppRigFactory::deviceName() const {
    if (isSimSpec(m_spec)) {
        return QStringLiteral("SIMULATION");
    }
    if (const auto m = modbusPattern().match(m_spec); m.hasMatch()) {
        return QStringLiteral("Modbus %1:%2").arg(m.captured(1), m.captured(2));
    }
    if (const auto m = comediPattern().match(m_spec); m.hasMatch()) {
        return QStringLiteral("Comedi %1").arg(m.captured(1));
    }
    return m_spec;
}

bool AppRigFactory::isSimulation() const { return isSimSpec(m_spec); }

QString AppRigFactory::setDeviceSpec(const QString& spec) {
    const QString error = checkDeviceSpec(spec);
    if (error.isEmpty()) {
        m_spec = spec;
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
    PlantParameters plant = referencePlantParameters();
    if (isSimSpec(m_spec)) {
        SimulatedJointConfig joint;
        if (!applySimulatedPatient(request.simulatedPatient, joint.plant, joint.disturbance)) {
            throw std::invalid_argument(
                tr("Unknown simulated patient '%1'.").arg(request.simulatedPatient).toStdString());
        }
        joint.seed = request.seed;
        joint.samplePeriodS = kPeriodS;
        joint.initialAngleDeg = c.restAngleDeg;
        joint.nominalPressureBar = c.nominalPressureBar;
        plant = joint.plant;
        rig.device = std::make_unique<DeviceHandle>(std::make_unique<SimulatedJointDevice>(joint));
    } else if (const auto m = modbusPattern().match(m_spec); m.hasMatch()) {
        ModbusJointConfig modbus;
        modbus.host = m.captured(1).toStdString();
        modbus.port = m.captured(2).toInt();
        modbus.safePressureBar = c.nominalPressureBar;
        rig.device = std::make_unique<DeviceHandle>(std::make_unique<ModbusJointDevice>(modbus));
    } else if (const auto m = comediPattern().match(m_spec); m.hasMatch()) {
        ComediDeviceConfig config = loadConfigOrDefault(m_configPath);  // throws InputError
        config.deviceFile = m.captured(1).toStdString();
        rig.calibration = calibrationJson(config);
        rig.device = std::make_unique<DeviceHandle>(
            std::make_unique<ComediJointDevice>(config, std::make_unique<LibComediApi>()));
    } else {
        throw std::invalid_argument(checkDeviceSpec(m_spec).toStdString());
    }
    rig.load = std::make_unique<MuscleLoadEstimator>(plant);

    // As softcpm-cli session derives them from a scenario without a "supervisor" section.
    SupervisorLimits& l = rig.limits;
    l.prescribedLowerDeg = c.prescribedLowerDeg;
    l.prescribedUpperDeg = c.prescribedUpperDeg;
    l.machineLimitDeg = c.machineLimitDeg;
    l.maxPressureBar = c.supplyPressureBar + 0.4;
    l.maxConsecutiveWriteErrors = 3;  // a networked device may lose one reply now and then
    return rig;
}

std::unique_ptr<DeviceHandle> AppRigFactory::makeCalibrationDevice() const {
    if (isSimSpec(m_spec)) {
        SimulatedJointConfig joint;
        joint.samplePeriodS = kPeriodS;
        return std::make_unique<DeviceHandle>(std::make_unique<SimulatedJointDevice>(joint));
    }
    if (const auto m = modbusPattern().match(m_spec); m.hasMatch()) {
        ModbusJointConfig modbus;
        modbus.host = m.captured(1).toStdString();
        modbus.port = m.captured(2).toInt();
        return std::make_unique<DeviceHandle>(std::make_unique<ModbusJointDevice>(modbus));
    }
    if (const auto m = comediPattern().match(m_spec); m.hasMatch()) {
        ComediDeviceConfig config = loadConfigOrDefault(m_configPath);
        config.deviceFile = m.captured(1).toStdString();
        return std::make_unique<DeviceHandle>(
            std::make_unique<ComediJointDevice>(config, std::make_unique<LibComediApi>()));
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
    if (const auto m = comediPattern().match(m_spec); m.hasMatch()) {
        config.deviceFile = m.captured(1).toStdString();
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

}  // namespace softcpm
