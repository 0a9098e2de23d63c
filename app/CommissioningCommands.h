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

}  // namespace softcpm
