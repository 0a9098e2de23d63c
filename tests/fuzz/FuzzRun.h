#pragma once
/// @file FuzzRun.h
/// The scenario and plant harnesses' common end: a scenario that loaded is checked as `run`
/// checks it and then simulated for a few ticks, so that values the readers let through also
/// reach the controller, the trajectory and the plant. One thread.

#include <algorithm>
#include <exception>

#include "app/Scenario.h"
#include "app/ScenarioRunner.h"

namespace softcpm::fuzz {

/// Runs @p scenario as `softcpm-cli run` would, for at most 20 ticks. Whatever it throws would
/// be an exit 1 with its message in the CLI (not an abort), so it is caught here; crashes,
/// sanitizer reports and hangs are what the fuzzer looks for.
inline void runBriefly(Scenario scenario) {
    try {
        if (!checkScenarioJoint(scenario).empty()) {
            return;  // run refuses it with exit 2
        }
        scenario.durationS = std::min(scenario.durationS, 20.0 * scenario.samplePeriodS);
        streamScenario(scenario, [](const ClosedLoopSample&) { return true; });
    } catch (const std::exception&) {
    }
}

}  // namespace softcpm::fuzz
