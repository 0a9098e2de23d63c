#include "devices/WhatIfReplay.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/ControllerFactory.h"
#include "core/RecordedTrajectory.h"
#include "core/Units.h"
#include "devices/ClosedLoop.h"
#include "devices/SimulatedJointDevice.h"

namespace softcpm {

PlantParameters plantFromIdentifiedModel(const IdentifiedModel& m) {
    PlantParameters p = referencePlantParameters();
    auto set = [&p](const char* name, double value) {
        const ParameterSpec* spec = findParameterSpec(plantParameterSpecs(), name);
        setPlantParameter(p, name, std::clamp(value, spec->minValue, spec->maxValue), nullptr);
    };
    set("valve_time_constant_s", m.valveTimeConstantS.value);
    set("valve_dead_time_s", m.valveDeadTimeS.value);
    // b = torque per bar / J: keep the muscles, choose the limb mass whose inertia gives b.
    const double bReference = nominalControlGainDegPerS2PerBar(p, m.nominalPressureBar);
    const double inertia = jointInertiaKgM2(p) * bReference / m.controlGain.value;
    set("link_mass_kg", (inertia - p.extraInertiaKgM2) / (p.linkComDistanceM * p.linkComDistanceM));
    const double torquePerBar = degToRad(m.controlGain.value) * jointInertiaKgM2(p);
    if (std::isfinite(m.staticMap.frictionBar.value)) {
        set("coulomb_friction_nm", std::max(0.0, m.staticMap.frictionBar.value) * torquePerBar);
    }
    return p;
}

ReplayFigures replayFigures(const std::vector<double>& error) {
    ReplayFigures f;
    if (error.empty()) {
        return f;
    }
    std::vector<double> magnitude(error.size());
    double sum = 0.0;
    for (std::size_t i = 0; i < error.size(); ++i) {
        magnitude[i] = std::abs(error[i]);
        sum += error[i] * error[i];
        f.maxAbsErrorDeg = std::max(f.maxAbsErrorDeg, magnitude[i]);
    }
    f.rmsErrorDeg = std::sqrt(sum / double(error.size()));
    const auto k = static_cast<std::ptrdiff_t>(0.95 * double(magnitude.size() - 1));
    std::nth_element(magnitude.begin(), magnitude.begin() + k, magnitude.end());
    f.p95AbsErrorDeg = magnitude[std::size_t(k)];
    return f;
}

WhatIfResult replayWhatIf(const RecordedMotion& motion, const IdentifiedModel& model,
                          const std::string& kind,
                          const std::vector<std::pair<std::string, double>>& parameters,
                          double motionPeriodS) {
    if (motion.referenceDeg.size() < 100) {
        throw std::invalid_argument("the recorded motion is shorter than 100 samples");
    }
    const RecordedTrajectory trajectory(motion.referenceDeg, motion.samplePeriodS, motionPeriodS);
    auto controller = makeController(kind);
    for (const auto& [name, value] : parameters) {
        if (const std::string e = controller->setParameter(name, value); !e.empty()) {
            throw std::invalid_argument(e);
        }
    }
    SimulatedJointConfig joint;
    joint.plant = plantFromIdentifiedModel(model);
    joint.samplePeriodS = motion.samplePeriodS;
    joint.nominalPressureBar = model.nominalPressureBar;
    joint.initialAngleDeg = motion.referenceDeg.front();
    SimulatedJointDevice device(joint);
    std::string error;
    if (!device.configure(&error) || !device.activate(&error)) {
        throw std::invalid_argument("simulated plant: " + error);
    }
    ClosedLoopOptions options;
    options.samplePeriodS = motion.samplePeriodS;
    options.mapping = {model.nominalPressureBar, joint.plant.supplyPressureBar};
    const double duration = double(motion.referenceDeg.size()) * motion.samplePeriodS;
    const ClosedLoopRun run = runClosedLoop(*controller, trajectory, device, duration, options);
    WhatIfResult result;
    std::vector<double> recordedError;
    std::vector<double> replayError;
    const std::size_t n = std::min(run.samples.size(), motion.referenceDeg.size());
    for (std::size_t i = 0; i < n; ++i) {
        result.replayAngleDeg.push_back(run.samples[i].angleDeg);
        replayError.push_back(run.samples[i].angleDeg - motion.referenceDeg[i]);
        recordedError.push_back(motion.angleDeg[i] - motion.referenceDeg[i]);
    }
    result.recorded = replayFigures(recordedError);
    result.replay = replayFigures(replayError);
    return result;
}

}  // namespace softcpm
