#pragma once
/// @file StubRigFactory.h
/// A RigFactory for tests and benchmarks of pages and plots that never start a session (the
/// plots are fed directly): it names a device and switches spec, and refuses to build a rig.

#include <QString>
#include <QStringList>
#include <memory>
#include <stdexcept>

#include "ui/session/RigFactory.h"

namespace softcpm::test_support {

class StubRigFactory final : public RigFactory {
public:
    QString deviceName() const override {
        return m_spec == QLatin1String("sim") ? QStringLiteral("SIMULATION")
                                              : QStringLiteral("STUB ") + m_spec;
    }
    bool isSimulation() const override { return m_spec == QLatin1String("sim"); }
    QString deviceSpec() const override { return m_spec; }
    QString setDeviceSpec(const QString& spec) override {
        m_spec = spec;
        return {};
    }
    QStringList controllerKinds() const override {
        return {QStringLiteral("ASTFC"), QStringLiteral("FSMC"), QStringLiteral("PID")};
    }
    std::unique_ptr<Controller> makeController(const QString&) const override { return nullptr; }
    SessionRig makeRig(const SessionRequest&) const override {
        throw std::runtime_error("the stub factory builds no sessions");
    }
    std::unique_ptr<DeviceHandle> makeCalibrationDevice() const override {
        throw std::runtime_error("the stub factory has no device");
    }
    JointCalibration calibration() const override { return {}; }
    QString calibrationPath() const override { return {}; }
    QString saveCalibration(const JointCalibration&) override {
        return QStringLiteral("the stub factory stores no calibration");
    }

private:
    QString m_spec = QStringLiteral("sim");
};

}  // namespace softcpm::test_support
