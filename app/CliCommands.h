#pragma once
/// @file CliCommands.h
/// The subcommands of softcpm-cli. Each returns the process exit code: 0 success, 1 a run
/// that failed (device error), 2 bad input (nothing written).

#include <QStringList>

namespace softcpm {

/// softcpm-cli run SCENARIO.json [--plant PLANT.json] --out DIR
int runScenarioCommand(const QStringList& args);

/// softcpm-cli plant-params: every plant parameter with unit, default and range as JSON.
int plantParamsCommand(const QStringList& args);

/// softcpm-cli evaluate --plants FAMILY.json --scenarios DIR --out DIR [--controllers LIST]
/// [--gains GAINS.json] [--threads N]: every (plant, scenario, controller) on the simulator.
int evaluateCommand(const QStringList& args);

/// softcpm-cli reproduce-paper --out DIR
int reproducePaperCommand(const QStringList& args);

}  // namespace softcpm
