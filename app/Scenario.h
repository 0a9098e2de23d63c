#pragma once
/// @file Scenario.h
/// A scenario file (docs/scenario-format.md): which controller with which gains, which motion,
/// how long, which disturbance, which seed, and which plant. Loading validates everything
/// before anything runs, so a bad file never produces half an output.

#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/Controller.h"
#include "core/CpmTrajectory.h"
#include "core/SineTrajectory.h"
#include "core/Trajectory.h"
#include "devices/SimulatedJointDevice.h"
#include "sim/Disturbance.h"
#include "sim/PlantParameters.h"

namespace softcpm {

enum class TrajectoryKind { Sine, Cpm };

/// A validated scenario. Plain data; off the loop.
struct Scenario {
    std::string controllerKind = "ASTFC";
    std::vector<std::pair<std::string, double>> controllerParameters;  ///< overrides, in file order
    /// Start as a session does: the controller is preset with the valves' holding dp
    /// (ClosedLoopOptions::bumplessStart). Set by the evaluation; not a file key.
    bool bumplessStart = false;
    TrajectoryKind trajectoryKind = TrajectoryKind::Sine;
    SineTrajectoryConfig sine;
    CpmTrajectoryConfig cpm;
    double durationS = 60.0;
    DisturbanceConfig disturbance;
    std::uint64_t seed = 1;
    PlantParameters plant = referencePlantParameters();
    double nominalPressureBar = 2.94;
    double samplePeriodS = 0.001;
    double metricsStartS = 0.0;
    std::optional<double> initialAngleDeg;  ///< default: where the reference starts
};

class JsonObjectReader;

/// Rewrites a core validator message (struct field names like offsetDeg) into the file's keys
/// (offset_deg). Any thread.
QString toFileKeys(const std::string& message);

/// "ASTFC", "FSMC", "PID": every controller type a file may name. Any thread.
QStringList controllerKindNames();

/// Reads the "controller" object of @p top (type and parameter overrides, checked against the
/// controller's parameter specs). Throws InputError. Shared by every file that names a controller.
void readControllerSection(JsonObjectReader& top, std::string& kind,
                           std::vector<std::pair<std::string, double>>& parameters);

/// Reads a controller's parameter overrides (@p params, found under @p key of @p parent),
/// each checked against the spec of that name of a @p kind controller. Throws InputError.
void readControllerParameters(JsonObjectReader& parent, const QJsonObject& params,
                              const QString& key, const std::string& kind,
                              std::vector<std::pair<std::string, double>>& parameters);

/// Reads the optional "disturbance" object of @p top. Throws InputError.
void readDisturbanceSection(JsonObjectReader& top, DisturbanceConfig& disturbance);

/// Applies a JSON object of plant parameter names to numbers found under @p key of @p parent.
/// Throws InputError naming the key and the allowed range.
void readPlantOverrides(JsonObjectReader& parent, const QJsonObject& object, const QString& key,
                        PlantParameters& plant);

/// Reads and validates a scenario file and, if given, a plant file whose values apply before
/// the scenario's own "plant" overrides. Throws InputError naming file, key and allowed range.
Scenario loadScenario(const QString& scenarioPath, const QString& plantPath = {});

/// Whether a scenario file must name its controller. `evaluate` runs every scenario with each
/// of its own controllers, so there the section is optional (and ignored when present).
enum class ControllerSection { Required, Optional };

/// Reads and validates a scenario file on @p basePlant (the scenario's "plant" overrides apply
/// on top). Throws InputError naming file, key and allowed range. Off the loop.
Scenario loadScenarioOnPlant(const QString& scenarioPath, const PlantParameters& basePlant,
                             ControllerSection controller);

/// Applies a plant file (a JSON object of plant parameter names to numbers) to @p plant.
/// Throws InputError naming the file, the key and the allowed range.
void applyPlantFile(const QString& plantPath, PlantParameters& plant);

/// The scenario's reference motion. Off the loop.
std::unique_ptr<Trajectory> makeTrajectory(const Scenario& scenario);

/// The scenario's controller with its parameter overrides applied (not yet configured).
std::unique_ptr<Controller> makeScenarioController(const Scenario& scenario);

/// The simulated joint of the scenario (not yet configured). Off the loop.
SimulatedJointConfig simulatedJointConfig(const Scenario& scenario, const Trajectory& trajectory);

}  // namespace softcpm
