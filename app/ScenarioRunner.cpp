#include "app/ScenarioRunner.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "app/RunOutputs.h"

namespace softcpm {

std::string checkScenarioJoint(const Scenario& scenario) {
    const auto trajectory = makeTrajectory(scenario);
    SimulatedJointDevice device(simulatedJointConfig(scenario, *trajectory));
    std::string error;
    if (!device.configure(&error) || !device.activate(&error)) {
        return error;
    }
    device.deactivate();
    return {};
}

namespace {

/// Trajectory, controller and activated simulated joint of a scenario.
struct ScenarioRig {
    explicit ScenarioRig(const Scenario& scenario)
        : trajectory(makeTrajectory(scenario)),
          controller(makeScenarioController(scenario)),
          device(simulatedJointConfig(scenario, *trajectory)) {
        std::string error;
        if (!device.configure(&error) || !device.activate(&error)) {
            throw std::runtime_error("simulated joint: " + error);
        }
        options.samplePeriodS = scenario.samplePeriodS;
        options.mapping = {scenario.nominalPressureBar, scenario.plant.supplyPressureBar};
        options.bumplessStart = scenario.bumplessStart;
    }
    ~ScenarioRig() { device.deactivate(); }
    ScenarioRig(const ScenarioRig&) = delete;
    ScenarioRig& operator=(const ScenarioRig&) = delete;

    std::unique_ptr<Trajectory> trajectory;
    std::unique_ptr<Controller> controller;
    SimulatedJointDevice device;
    ClosedLoopOptions options;
};

}  // namespace

RunResult runScenario(const Scenario& scenario) {
    ScenarioRig rig(scenario);
    RunResult result;
    result.run = runClosedLoop(*rig.controller, *rig.trajectory, rig.device, scenario.durationS,
                               rig.options);
    result.periodS = rig.trajectory->period();
    if (!result.run.samples.empty()) {
        result.metrics =
            computeRunMetrics(result.run.samples, result.periodS, scenario.metricsStartS);
    }
    return result;
}

StreamedRunResult streamScenario(const Scenario& scenario, const ClosedLoopSampleSink& sink) {
    ScenarioRig rig(scenario);
    StreamedRunResult result;
    result.periodS = rig.trajectory->period();
    // The fallback window (no complete cycle after metrics_start_s) needs at most the samples
    // of the last partial period; two periods leave room.
    const auto fallbackLimit =
        static_cast<std::size_t>(std::ceil(2.0 * result.periodS / scenario.samplePeriodS)) + 64;
    TrackingMetricsStream metrics(result.periodS, scenario.metricsStartS, fallbackLimit);
    result.end = streamClosedLoop(*rig.controller, *rig.trajectory, rig.device, scenario.durationS,
                                  rig.options, [&](const ClosedLoopSample& s) {
                                      metrics.add(s.timeS, s.referenceDeg, s.angleDeg);
                                      result.maxRetainedSamples = std::max(
                                          result.maxRetainedSamples, metrics.retainedSampleCount());
                                      return sink(s);
                                  });
    if (result.end.sampleCount > 0) {
        result.metrics = metrics.finish();
    }
    return result;
}

}  // namespace softcpm
