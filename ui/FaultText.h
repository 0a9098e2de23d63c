#pragma once
/// @file FaultText.h
/// Fault causes in words and the units of the value and limit a fault carries, for the main
/// window's messages and the PDF report.

#include <QString>
#include <optional>

#include "core/SafetyTypes.h"

namespace softcpm {

/// The cause of @p fault in words, translated ("angle outside the prescribed range"); empty for
/// FaultKind::None. Any thread (after the translators are installed).
QString faultText(FaultKind fault);

/// The fault whose faultKindName() is @p name (as the records keep it); nullopt for an unknown
/// name. Any thread.
std::optional<FaultKind> faultKindFromName(const QString& name);

/// The unit of the value and limit that the supervisor or the session reports with @p fault on
/// @p channel (0 angle, 1 and 2 the muscle pressures): "°", "°/s", "bar", "s", or empty for a
/// count or a fault without a measurement. Any thread.
QString faultValueUnit(FaultKind fault, int channel);

}  // namespace softcpm
