#pragma once
/// @file GainsFile.h
/// gains.json: a named gain set per controller kind with the margins the tuning predicted
/// (softcpm-cli tune, the GUI's tuning page); softcpm-cli run and session apply it with
/// --gains in place of the defaults.

#include <QJsonObject>
#include <QString>
#include <string>
#include <utility>
#include <vector>

#include "core/LoopModel.h"

namespace softcpm {

/// The gain set as JSON (format "softcpm-gains", version 1). Off the loop.
QJsonObject gainsToJson(const QString& name, const std::vector<TunedGains>& gains,
                        const LoopPlant& plant, const TuningTargets& targets);

/// The parameters gains.json gives for @p kind, each checked against that controller's
/// parameter specs (name and range). Throws InputError naming the file, the controller, the
/// key and the allowed range, or when the file has no gains for @p kind. Off the loop.
std::vector<std::pair<std::string, double>> loadGainsFor(const QString& path,
                                                         const std::string& kind);

}  // namespace softcpm
