#pragma once
/// @file ApplicationLog.h
/// The program's own log (start, stop, warnings, errors: what IT staff look at), one file a day
/// under QStandardPaths::AppLocalDataLocation/logs, kept for 30 days. Session data and safety
/// events are not here: they are in the records database.

#include <QString>

namespace softcpm {

/// Installs a Qt message handler that appends every message to today's log file
/// (softcpm-YYYY-MM-DD.log) and still prints it on stderr; removes logs older than 30 days.
/// Returns the log folder. Main thread, after QCoreApplication and its names exist; the handler
/// itself may be called from any thread (it locks; the control thread never logs).
QString installApplicationLog();

}  // namespace softcpm
