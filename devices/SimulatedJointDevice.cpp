#include "devices/SimulatedJointDevice.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace softcpm {

SimulatedJointDevice::SimulatedJointDevice(SimulatedJointConfig config)
    : m_config(std::move(config)),
      m_recalibrate(!(m_config.calibration == m_config.sensorCalibration)) {}

SimulatedJointDevice::~SimulatedJointDevice() = default;

bool SimulatedJointDevice::configure(std::string* error) {
    try {
        m_plant =
            std::make_unique<PamJointPlant>(m_config.plant, m_config.disturbance, m_config.seed);
    } catch (const std::exception& e) {
        if (error != nullptr) {
            *error = e.what();
        }
        return false;
    }
    return true;
}

bool SimulatedJointDevice::activate(std::string* error) {
    if (!m_plant) {
        if (error != nullptr) {
            *error = "simulated joint: activate() before configure()";
        }
        return false;
    }
    // Start at rest: the valves already hold the joint against gravity at the initial angle.
    const double p0 = m_config.nominalPressureBar;
    const double supply = m_config.plant.supplyPressureBar;
    try {
        const double hold = m_plant->equilibriumPressureDifferenceBar(m_config.initialAngleDeg, p0);
        m_plant->reset(m_config.initialAngleDeg, std::clamp(p0 + hold, 0.0, supply),
                       std::clamp(p0 - hold, 0.0, supply));
    } catch (const std::exception& e) {
        if (error != nullptr) {
            *error = std::string("simulated joint cannot start at ") +
                     std::to_string(m_config.initialAngleDeg) +
                     " deg with p0 = " + std::to_string(p0) + " bar: " + e.what();
        }
        return false;
    }
    m_active = true;
    return true;
}

bool SimulatedJointDevice::read(JointReading& reading) noexcept {
    if (!m_active) {
        return false;
    }
    const PlantMeasurement m = m_plant->measure();
    const PlantState& truth = m_plant->state();
    if (m_recalibrate) {
        const JointCalibration& sensor = m_config.sensorCalibration;
        const JointCalibration& applied = m_config.calibration;
        reading.angleDeg = applied.angle.toPhysical(sensor.angle.toRaw(m.angleDeg));
        reading.pressureABar = applied.pressureA.toPhysical(sensor.pressureA.toRaw(m.pressureABar));
        reading.pressureBBar = applied.pressureB.toPhysical(sensor.pressureB.toRaw(m.pressureBBar));
    } else {
        reading.angleDeg = m.angleDeg;
        reading.pressureABar = m.pressureABar;
        reading.pressureBBar = m.pressureBBar;
    }
    reading.patientStop = false;
    reading.trueAngleDeg = truth.angleDeg;
    reading.disturbanceNm = truth.disturbanceNm;
    return true;
}

bool SimulatedJointDevice::write(const JointCommand& command) noexcept {
    if (!m_active) {
        return false;
    }
    m_plant->setValveCommands(command.pressureABar, command.pressureBBar);
    m_plant->setExtraTorqueNm(m_trainingTorqueNm.load(std::memory_order_relaxed));
    m_plant->setBlocked(m_jointBlocked.load(std::memory_order_relaxed));
    m_plant->step(m_config.samplePeriodS);
    return true;
}

bool SimulatedJointDevice::readRaw(JointRawReading& raw) noexcept {
    if (!m_active) {
        return false;
    }
    const PlantMeasurement m = m_plant->measure();
    const JointCalibration& sensor = m_config.sensorCalibration;
    raw.angleVolts = sensor.angle.toRaw(m.angleDeg);
    raw.pressureAVolts = sensor.pressureA.toRaw(m.pressureABar);
    raw.pressureBVolts = sensor.pressureB.toRaw(m.pressureBBar);
    return true;
}

void SimulatedJointDevice::setJointBlocked(bool blocked) noexcept {
    m_jointBlocked.store(blocked, std::memory_order_relaxed);
}

void SimulatedJointDevice::setTrainingTorqueNm(double torqueNm) noexcept {
    m_trainingTorqueNm.store(std::isfinite(torqueNm) ? torqueNm : 0.0, std::memory_order_relaxed);
}

void SimulatedJointDevice::deactivate() noexcept {
    if (m_plant && m_active) {
        // Safe state of the simulator: both valves to p0 (equalised, holds stiffness).
        m_plant->setValveCommands(m_config.nominalPressureBar, m_config.nominalPressureBar);
    }
    m_active = false;
}

}  // namespace softcpm
