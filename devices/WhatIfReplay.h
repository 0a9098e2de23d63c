#pragma once
/// @file WhatIfReplay.h
/// What-if replay: a recorded session's reference motion re-run on the identified plant with a
/// candidate gain set, beside what was recorded, before the engineer applies the gains.

#include <string>
#include <utility>
#include <vector>

#include "core/Identification.h"
#include "sim/PlantParameters.h"

namespace softcpm {

/// The recorded motion: the Running part of a session, at a fixed sample period.
struct RecordedMotion {
    double samplePeriodS = 0.001;
    std::vector<double> timeS;
    std::vector<double> referenceDeg;
    std::vector<double> angleDeg;  ///< what the machine did
};

/// Tracking figures of one run of the motion.
struct ReplayFigures {
    double rmsErrorDeg = 0.0;
    double maxAbsErrorDeg = 0.0;
    double p95AbsErrorDeg = 0.0;
};

struct WhatIfResult {
    std::vector<double> replayAngleDeg;  ///< same length as the motion
    ReplayFigures recorded;
    ReplayFigures replay;
};

/// The simulated plant standing in for the identified machine: the reference plant with the
/// identified valve time constant and dead time, the inertia that gives the identified b and
/// the Coulomb friction that gives the identified hysteresis. Any thread.
PlantParameters plantFromIdentifiedModel(const IdentifiedModel& model);

/// Runs @p controllerKind with @p parameters on plantFromIdentifiedModel(model) along the
/// recorded reference. Throws std::invalid_argument on an unknown controller or parameter, or
/// a motion too short to replay. Off the loop.
WhatIfResult replayWhatIf(const RecordedMotion& motion, const IdentifiedModel& model,
                          const std::string& controllerKind,
                          const std::vector<std::pair<std::string, double>>& parameters,
                          double motionPeriodS);

/// The figures of @p error (deg). Any thread.
ReplayFigures replayFigures(const std::vector<double>& errorDeg);

}  // namespace softcpm
