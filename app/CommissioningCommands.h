#pragma once
/// @file CommissioningCommands.h
/// softcpm-cli identify, tune and whatif (docs/commissioning.md). Exit codes as every
/// command: 0 done, 1 the run failed, was refused by a fit quality or ended by a fault
/// (nothing stored), 2 bad input (nothing written).

#include <QStringList>

namespace softcpm {

/// softcpm-cli identify --device sim|modbus://HOST:PORT|comedi:/dev/comediN --out DIR
///     [--device-config F] [--plant PLANT.json] [--nominal-pressure BAR] [--angles A,B,C]
///     --no-patient-attached
/// Writes DIR/model.json and the measured-against-model CSVs; stores the model in F.
int identifyCommand(const QStringList& args);

/// softcpm-cli tune --model DIR/model.json|DEVICE.json --out DIR2 [--phase-margin DEG]
///     [--gain-margin DB] [--reference-period S] [--name NAME]
/// Writes DIR2/gains.json (parameters per controller with the predicted margins and
/// crossover) and DIR2/bode.csv.
int tuneCommand(const QStringList& args);

/// softcpm-cli whatif --samples SAMPLES.csv --model DIR/model.json --gains GAINS.json
///     [--controller ASTFC|PID|FSMC] [--period S] --out DIR
/// Replays the running part of a recorded session on the identified plant with the candidate
/// gains; writes DIR/whatif.csv (both angles against time) and DIR/whatif.md (the table).
int whatIfCommand(const QStringList& args);

}  // namespace softcpm
