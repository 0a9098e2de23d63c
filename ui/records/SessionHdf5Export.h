#pragma once
/// @file SessionHdf5Export.h
/// A recorded session as one HDF5 file for engineers (Python h5py, MATLAB h5read):
///   /samples/<channel>  one dataset per channel of the sample schema (SampleSchema.h), in
///                       sequence order; attributes unit, resolution, csv_column (state: uint8
///                       with attribute states = the names by number; flags: uint32 with
///                       attribute bits = "controller_active=1,saturated=2")
///   /events             a compound table: time_s, kind, cause, from_state, to_state, value,
///                       limit, channel, detail (the columns of events.csv)
///   attributes          session.json's content (sessionSummaryJson) as attributes of the root
///                       and of groups of the same names: /session, /cpm_settings,
///                       /controller (kind, gain_set) with /controller/gains, /calibration,
///                       /metrics, /patient, /prescription
/// The file is written under a temporary name, owner-only (it may hold patient data), and
/// renamed when complete.

#include <QString>
#include <functional>
#include <vector>

#include "ui/records/Database.h"
#include "ui/records/SampleStorage.h"

namespace softcpm {

/// Writes session @p sessionId of @p db to @p path. A damaged sample block is left out and
/// returned; @p progress (may be empty) gets samples written and the session's sample count.
/// Throws RecordsError naming the file or the session. The thread that owns @p db.
std::vector<DamagedSampleBlock> exportSessionHdf5(
    Database& db, qint64 sessionId, const QString& path,
    const std::function<void(qint64 done, qint64 total)>& progress = {});

}  // namespace softcpm
