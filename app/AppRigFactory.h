#pragma once
/// @file AppRigFactory.h
/// The GUI's RigFactory: the only place of the GUI program that knows the concrete devices
/// (simulated joint, Modbus TCP, Comedi), controllers and load estimator. Sessions are
/// assembled as `softcpm-cli session` assembles them (app/SessionCommandLine.cpp).

#include <QString>
#include <QStringList>
#include <memory>
#include <optional>

#include "ui/RigFactory.h"

namespace softcpm {

class AppRigFactory final : public RigFactory {
public:
    /// @p deviceSpec "sim", "modbus://HOST:PORT" or "comedi:/dev/comediN"; throws
    /// std::invalid_argument with a message for anything else. @p deviceConfigPath the device
    /// config file (docs/comedi.md) holding the calibration; empty: defaultDeviceConfigPath().
    /// GUI thread.
    explicit AppRigFactory(const QString& deviceSpec = QStringLiteral("sim"),
                           const QString& deviceConfigPath = QString());

    /// QStandardPaths::AppConfigLocation/device.json. Any thread after QCoreApplication.
    static QString defaultDeviceConfigPath();
    /// Empty when @p spec names a device this factory can build, else why not. Any thread.
    static QString checkDeviceSpec(const QString& spec);

    QString deviceName() const override;
    bool isSimulation() const override;
    QString deviceSpec() const override { return m_spec; }
    QString setDeviceSpec(const QString& spec) override;

    QStringList controllerKinds() const override;
    std::unique_ptr<Controller> makeController(const QString& kind) const override;

    /// Any thread (reads only this factory's spec and the device config file).
    SessionRig makeRig(const SessionRequest& request) const override;

    std::unique_ptr<DeviceHandle> makeCalibrationDevice() const override;
    JointCalibration calibration() const override;
    QString calibrationPath() const override { return m_configPath; }
    QString saveCalibration(const JointCalibration& calibration) override;

private:
    QString m_spec;
    QString m_configPath;
};

}  // namespace softcpm
