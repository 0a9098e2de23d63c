#pragma once
/// @file MarginWarning.h
/// The check before a manual gain change is applied (docs/commissioning.md): with an
/// identified model, the loop model predicts the phase margin of the new values; below
/// kMinManualPhaseMarginDeg (20 deg) the engineer sees a warning and must confirm, and a
/// confirmation is written to the audit log. Nothing is checked without a model (the
/// status line says so).
///
/// GUI thread only.

#include <QString>
#include <map>
#include <vector>

#include "core/ParameterSpec.h"

class QWidget;

namespace softcpm {

class AppContext;

/// Returns true when the change may go ahead: the predicted phase margin is at least 20 deg,
/// no model is known, or the engineer confirmed the warning (then audited: entity "gains",
/// field "KIND phase margin warning confirmed", entityId @p sessionId). False when the engineer
/// cancelled: nothing may be applied. @p note gets one line for the caller's status (the
/// predicted margins, or that none could be predicted). The warning is a modal QMessageBox
/// named "lowMarginWarning" whose default button is Cancel.
bool confirmPredictedMargins(QWidget* parent, AppContext& context, const QString& kind,
                             const std::vector<ParameterSpec>& specs,
                             const std::map<QString, double>& values, qint64 sessionId,
                             QString* note);

}  // namespace softcpm
