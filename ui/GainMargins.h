#pragma once
/// @file GainMargins.h
/// The stability margins that the loop model (core/LoopModel.h) of an identified machine
/// predicts for a controller with given parameter values: what the tuning panel shows beside
/// a manual gain change and checks before applying it (docs/commissioning.md). Any thread.

#include <QString>
#include <map>
#include <optional>
#include <vector>

#include "core/Identification.h"
#include "core/LoopModel.h"
#include "core/ParameterSpec.h"

namespace softcpm {

/// Below this predicted phase margin a manual gain change is flagged before it is applied
/// and needs the engineer's confirmation (audited).
inline constexpr double kMinManualPhaseMarginDeg = 20.0;

/// The linear action of controller @p kind ("ASTFC", "PID", "FSMC") with @p values by
/// parameter name; names absent from @p values take their defaults from @p specs. nullopt
/// for another kind. Any thread.
std::optional<LinearController> linearActionOf(const QString& kind,
                                               const std::vector<ParameterSpec>& specs,
                                               const std::map<QString, double>& values);

/// The margins of that controller on @p model's loop plant; nullopt for another kind. Any
/// thread.
std::optional<LoopMargins> predictedMargins(const IdentifiedModel& model, const QString& kind,
                                            const std::vector<ParameterSpec>& specs,
                                            const std::map<QString, double>& values);

}  // namespace softcpm
