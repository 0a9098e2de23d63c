#include "app/ScenarioRunner.h"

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

RunResult runScenario(const Scenario& scenario) {
    const auto trajectory = makeTrajectory(scenario);
    const auto controller = makeScenarioController(scenario);
    SimulatedJointDevice device(simulatedJointConfig(scenario, *trajectory));
    std::string error;
    if (!device.configure(&error) || !device.activate(&error)) {
        throw std::runtime_error("simulated joint: " + error);
    }
    ClosedLoopOptions options;
    options.samplePeriodS = scenario.samplePeriodS;
    options.mapping = {scenario.nominalPressureBar, scenario.plant.supplyPressureBar};

    RunResult result;
    result.run = runClosedLoop(*controller, *trajectory, device, scenario.durationS, options);
    device.deactivate();
    result.periodS = trajectory->period();
    if (!result.run.samples.empty()) {
        result.metrics =
            computeRunMetrics(result.run.samples, result.periodS, scenario.metricsStartS);
    }
    return result;
}

}  // namespace softcpm
