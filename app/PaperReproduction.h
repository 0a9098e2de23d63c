#pragma once
/// @file PaperReproduction.h
/// The paper's two experiments (sinusoidal tracking without and with an external disturbance
/// torque) with ASTFC, FSMC and PID on the reference plant, plus a frequency sweep.

#include <QString>
#include <vector>

#include "app/Scenario.h"

namespace softcpm {

/// One experiment of the paper: the motion and whether the disturbance is on.
struct PaperExperiment {
    QString name;      ///< "no_disturbance" or "disturbance"
    bool disturbance;  ///< the paper's Figure 9-like cylinder torque
};

/// The ASTFC gains of the paper experiments, given explicitly: the paper's law (mode 0) with
/// the gains tuned on the reference plant (docs/controller.md, section 8), which were the
/// shipped defaults until the robust defaults replaced them. Any thread.
const std::vector<std::pair<std::string, double>>& referencePlantAstfcGains();

/// The scenario the reproduction uses for @p controllerKind in @p experiment: a +/-30 deg
/// sine at 0.2 Hz for 60 s; metrics on the cycles after the learning phase. The ASTFC runs
/// referencePlantAstfcGains(), the others their defaults.
Scenario paperScenario(const std::string& controllerKind, bool disturbance,
                       double frequencyHz = 0.2);

/// Cycles the reproduction leaves for learning before the whole-run figures (per-cycle
/// figures cover every cycle).
inline constexpr int kPaperLearningCycles = 6;

/// Runs both experiments and the sweep; writes results.md, metrics.json and PNG plots into
/// @p outDir (which must exist). False with a message on failure. GUI thread (renders).
bool reproducePaper(const QString& outDir, QString* error);

}  // namespace softcpm
