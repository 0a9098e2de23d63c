#pragma once
/// @file SimulatedJointDevice.h
/// The PAM joint simulator behind the JointDevice interface, in lock-step: each write()
/// advances the plant by one sample period, so a run is deterministic and may go as fast as
/// the machine allows.

#include <atomic>
#include <cstdint>
#include <memory>

#include "devices/Calibration.h"
#include "devices/JointDevice.h"
#include "sim/Disturbance.h"
#include "sim/PamJointPlant.h"
#include "sim/PlantParameters.h"

namespace softcpm {

/// Everything that defines one simulated joint run.
struct SimulatedJointConfig {
    PlantParameters plant = referencePlantParameters();
    DisturbanceConfig disturbance;
    std::uint64_t seed = 1;
    double samplePeriodS = 0.001;
    double initialAngleDeg = 0.0;      ///< the joint starts here, at rest
    double nominalPressureBar = 2.94;  ///< p0; the valves start at p0 -/+ the holding dp
    /// How the simulated sensors really map physical values to volts (the "hardware").
    JointCalibration sensorCalibration;
    /// The calibration the station applies to those volts (the device config file's). When it
    /// differs from sensorCalibration the readings are off, as on a badly calibrated machine;
    /// equal (the default) reads the plant's measurement unchanged.
    JointCalibration calibration;
};

class SimulatedJointDevice final : public JointDevice, public SimulationHooks {
public:
    explicit SimulatedJointDevice(SimulatedJointConfig config);
    ~SimulatedJointDevice() override;

    std::string name() const override { return "SIMULATION"; }
    bool isSimulation() const noexcept override { return true; }
    SimulationHooks* simulationHooks() noexcept override { return this; }
    bool advancesPerWrite() const noexcept override { return true; }
    bool configure(std::string* error) override;
    bool activate(std::string* error) override;
    bool read(JointReading& reading) noexcept override;
    bool write(const JointCommand& command) noexcept override;
    void deactivate() noexcept override;
    /// Volts of the simulated sensors: sensorCalibration's inverse of the plant's measurement.
    bool readRaw(JointRawReading& raw) noexcept override;
    /// Adds @p torqueNm to the plant's load from the next write() on. Any thread.
    void setTrainingTorqueNm(double torqueNm) noexcept override;
    /// Blocks the plant's joint from the next write() on. Any thread (an atomic store).
    void setJointBlocked(bool blocked) noexcept override;

    /// The plant after configure(); nullptr before. Same thread as read()/write().
    const PamJointPlant* plant() const noexcept { return m_plant.get(); }

private:
    SimulatedJointConfig m_config;
    std::unique_ptr<PamJointPlant> m_plant;
    bool m_active = false;
    bool m_recalibrate = false;  ///< calibration != sensorCalibration
    std::atomic<double> m_trainingTorqueNm{0.0};
    std::atomic<bool> m_jointBlocked{false};
};

}  // namespace softcpm
