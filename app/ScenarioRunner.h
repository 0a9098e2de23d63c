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
/// duration, as fast as the machine allows, keeping every sample (for runs of minutes: the
/// evaluation and the paper's experiments). Off the loop.
RunResult runScenario(const Scenario& scenario);

/// A streamed run: how it ended and its metrics; no samples.
struct StreamedRunResult {
    ClosedLoopEnd end;
    RunMetrics metrics;
    double periodS = 0.0;
    std::size_t maxRetainedSamples = 0;  ///< the most samples the metrics held at once
};

/// runScenario for runs of any duration: each sample goes to @p sink as it is made and the
/// metrics are computed on the way (TrackingMetricsStream), so memory is flat in the duration.
/// The same metrics as runScenario for the same scenario. Off the loop; @p sink is called on
/// the calling thread.
StreamedRunResult streamScenario(const Scenario& scenario, const ClosedLoopSampleSink& sink);

/// Empty when the scenario's simulated joint can be set up (among other things: its supply
/// and nominal pressure can hold the link at the start angle), else why not. Values that are
/// each inside their ranges can still make such a joint together. Off the loop.
std::string checkScenarioJoint(const Scenario& scenario);

}  // namespace softcpm
