#pragma once
/// @file Evaluation.h
/// `softcpm-cli evaluate`: every (plant, scenario, controller) of a plant family and a
/// scenario directory, run on the simulator through runScenario in a pool of threads, and the
/// figures of each run (docs/evaluation.md defines every one of them).

#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <string>
#include <utility>
#include <vector>

#include "app/PlantFamily.h"
#include "app/Scenario.h"
#include "app/ScenarioRunner.h"
#include "core/LoopModel.h"
#include "core/TrackingMetrics.h"

namespace softcpm {

/// A controller as the evaluation runs it: a type, parameter overrides and the label used in
/// tables ("ASTFC", "ASTFC:fa_gain_per_s=0"). Plain data.
struct ControllerSetup {
    std::string label;
    std::string kind;
    std::vector<std::pair<std::string, double>> parameters;  ///< applied in order
};

/// Parses "KIND[:name=value]..." (e.g. "ASTFC:fuzzy_gain_per_s2=0"), checking the kind and
/// every parameter against its spec. Throws InputError naming the option, the parameter and its
/// allowed range. Off the loop.
ControllerSetup parseControllerSetup(const QString& text);

/// Reads a gains file: {"ASTFC": {"parameters": {...}}, "PID": {...}, "description": "..."}.
/// Each controller entry may also carry "description" and "predicted_margins" (not used
/// here). Returns the overrides per kind. Throws InputError naming file, key and range.
std::vector<std::pair<std::string, std::vector<std::pair<std::string, double>>>> loadGainsFile(
    const QString& path);

/// Puts the gains of @p gains for each setup's kind in front of its own overrides. Off the loop.
void applyGains(
    const std::vector<std::pair<std::string, std::vector<std::pair<std::string, double>>>>& gains,
    std::vector<ControllerSetup>& setups);

/// Figures of one run. Angles in deg, pressures in bar, times in s. NaN = not computable.
struct CaseFigures {
    TrackingMetrics fromStart;      ///< worst cycle from t = 0, RMS and max over the whole run
    TrackingMetrics afterLearning;  ///< the same from the scenario's metrics_start_s on
    double commandRippleBar = 0.0;  ///< RMS of dp minus its 50 ms average, after learning
    double convergenceTimeS = 0.0;  ///< first t after which |e| stays within the band; NaN: never
    double convergenceBandDeg = 0.0;
    double maxAbsTrueErrorDeg = 0.0;  ///< simulator ground truth, whole run
    double limitCycleRmsDeg = 0.0;    ///< smallest quarter-window RMS of the > ~5 Hz error
    bool hardStop = false;            ///< the joint touched a mechanical stop
    bool deviceOk = true;
    bool diverged = false;
    bool limitCycle = false;
};

/// One evaluated case.
struct EvaluationRow {
    std::string plant;
    std::string scenario;
    std::string controller;
    CaseFigures figures;
};

/// The thresholds of the flags (docs/evaluation.md).
inline constexpr double kDivergedErrorDeg = 3.0;
inline constexpr double kLimitCycleRmsDeg = 0.05;
inline constexpr double kConvergenceBandMinDeg = 0.25;
inline constexpr double kConvergenceBandFraction = 0.01;

/// Computes the figures of a finished run of @p scenario. Any thread (allocates).
CaseFigures evaluateRun(const Scenario& scenario, const RunResult& result);

/// Gain overrides per controller kind ("ASTFC" -> {name, value}...), as a gains file gives them.
using GainsByKind =
    std::vector<std::pair<std::string, std::vector<std::pair<std::string, double>>>>;

/// What `evaluate --commission` did on one plant: the identification run on the simulated
/// plant, the tuning with margins and the gains the plant's cases then run with.
struct PlantCommissioning {
    std::string plant;
    bool identified = false;  ///< false: the run failed or a fit was refused (message says why)
    std::string message;
    double machineTimeS = 0.0;
    double valveTimeConstantS = 0.0;  ///< identified
    double valveDeadTimeS = 0.0;
    double gainDegPerS2PerBar = 0.0;
    double trueValveTimeConstantS = 0.0;  ///< the simulator's truth
    double trueValveDeadTimeS = 0.0;
    double trueGainDegPerS2PerBar = 0.0;
    std::vector<TunedGains> tuned;  ///< empty when not identified or the tuning failed
    GainsByKind gains;              ///< what the cases of this plant run with (may be empty)
};

/// Everything an evaluation needs, validated. Loading reads the family and every scenario
/// on every plant up front, so a bad entry is refused before anything runs.
struct EvaluationPlan {
    PlantFamily family;
    std::vector<std::string> scenarioNames;        ///< file names without .json
    std::vector<std::vector<Scenario>> scenarios;  ///< [plant][scenario]
    std::vector<ControllerSetup> controllers;
    /// Per plant (same order as family.plants), gains put in front of each setup's own
    /// overrides; empty = every plant runs the setups as given.
    std::vector<GainsByKind> plantGains;
    std::vector<PlantCommissioning> commissioning;  ///< filled by commissionPlants()
};

/// Loads the family and every *.json of @p scenarioDir (sorted by name) on every plant; the
/// controller section of a scenario file is ignored. Throws InputError. Off the loop.
EvaluationPlan loadEvaluationPlan(const QString& familyPath, const QString& scenarioDir,
                                  std::vector<ControllerSetup> controllers);

/// Identifies every plant of the plan on the simulator (the run `softcpm-cli identify --device
/// sim` makes, p0 = half the plant's supply), tunes the ASTFC, PID and FSMC with @p targets
/// and stores the tuned gains as plan.plantGains (plants whose identification or tuning failed
/// keep the setups' gains; plan.commissioning says why). Off the loop.
void commissionPlants(EvaluationPlan& plan, const TuningTargets& targets, int threads);

/// Runs every case on @p threads worker threads (each run is independent and seeded, so the
/// result does not depend on the thread count). Rows are ordered plant, scenario, controller.
/// Off the loop.
std::vector<EvaluationRow> runEvaluation(const EvaluationPlan& plan, int threads);

/// evaluation.json: every case and a summary per controller.
QJsonObject evaluationToJson(const EvaluationPlan& plan, const std::vector<EvaluationRow>& rows);

/// evaluation.md: the summary per controller, then one line per case.
QByteArray evaluationToMarkdown(const EvaluationPlan& plan, const std::vector<EvaluationRow>& rows,
                                const QString& commandLine);

}  // namespace softcpm
