#pragma once
/// @file SessionCommandLine.h
/// softcpm-cli session: a whole CPM session through the engine (state machine, supervisor,
/// rings, device), from a session scenario file (docs/engine.md, "Session scenario").

#include <QString>
#include <QStringList>
#include <string>
#include <utility>
#include <vector>

#include "core/CpmSession.h"
#include "core/SafetySupervisor.h"
#include "devices/FaultInjectingDevice.h"
#include "sim/Disturbance.h"
#include "sim/PlantParameters.h"

namespace softcpm {

/// A command the scenario posts at a given session time.
struct ScriptedCommand {
    double timeS = 0.0;
    SessionCommand command = SessionCommand::Start;
};

/// A fault the scenario injects into the device at a given session time.
struct ScriptedFault {
    double timeS = 0.0;
    InjectedFault fault = InjectedFault::None;
    double parameter = 0.0;
};

/// A validated session scenario.
struct SessionScenario {
    std::string controllerKind = "ASTFC";
    std::vector<std::pair<std::string, double>> controllerParameters;
    CpmSessionConfig session;
    SupervisorLimits supervisor;
    PlantParameters plant = referencePlantParameters();
    DisturbanceConfig disturbance;
    std::uint64_t seed = 1;
    std::vector<ScriptedCommand> commands;
    std::vector<ScriptedFault> faults;
    double maxDurationS = 0.0;  ///< hard cap on the run; 0 = profile duration + 120 s
};

/// Reads and validates a session scenario. Throws InputError naming file, key and range.
SessionScenario loadSessionScenario(const QString& path);

/// softcpm-cli session --device sim|sim-realtime|modbus://HOST:PORT|comedi:/dev/comediN
///                     --scenario S.json [--out DIR] [--db DB --user LOGIN [--patient R]]
///                     [--device-config FILE.json] [--cpu N]
/// --out writes samples.csv, events.csv, timing.json; --db records the session in the
/// records database exactly as the GUI does (password from SOFTCPM_PASSWORD; a real device
/// needs --patient, whose current prescription replaces the scenario's). Either or both.
/// Exit codes: 0 session done, 1 ended by a fault (recorded in events.csv and the records),
/// failed to start, or the recording failed; 2 bad input (nothing written).
int sessionCommand(const QStringList& args);

}  // namespace softcpm
