#pragma once
/// @file ScenarioRunner.h
/// Runs a validated scenario in lock-step against the simulated joint.

#include <string>

#include "app/Scenario.h"
#include "core/TrackingMetrics.h"
#include "devices/ClosedLoop.h"

namespace softcpm {

/// A finished run and its metrics.
struct RunResult {
    ClosedLoopRun run;
    RunMetrics metrics;
    double periodS = 0.0;
};

/// Builds controller, trajectory and simulated joint from the scenario and runs it for its
/// duration, as fast as the machine allows. Off the loop.
RunResult runScenario(const Scenario& scenario);

/// Empty when the scenario's simulated joint can be set up (among other things: its supply
/// and nominal pressure can hold the link at the start angle), else why not. Values that are
/// each inside their ranges can still make such a joint together. Off the loop.
std::string checkScenarioJoint(const Scenario& scenario);

}  // namespace softcpm
