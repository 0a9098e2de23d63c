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

/// softcpm-cli gains list --db DB --user LOGIN [--controller ASTFC|PID|FSMC]
/// softcpm-cli gains save --db DB --user LOGIN --gains GAINS.json --controller K --name NAME
/// softcpm-cli gains show --db DB --user LOGIN --controller K --name NAME [--out GAINS.json]
/// The records' named gain sets (engineer and up; the password from SOFTCPM_PASSWORD): list
/// them with their predicted margins, save the tuned gains of one controller of a gains.json
/// (from softcpm-cli tune) with its predicted margins (audited), show one and write it as a
/// gains.json that run --gains and session --gains take.
int gainsCommand(const QStringList& args);

}  // namespace softcpm
