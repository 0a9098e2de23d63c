#pragma once
/// @file SessionExport.h
/// A recorded session out of the database as files, and a CSV back in for replay.
///   samples.csv  one row per 1 kHz tick (header samplesCsvHeader(), channels in SampleSchema.h)
///   events.csv   one row per event (header kEventsCsvHeader)
///   session.json settings, controller and gains, calibration, metrics, patient, prescription
/// (The PDF report is ui/SessionReport: it needs Qwt.) The same row writers serve
/// softcpm-cli session, so a file from the CLI and one exported from the records have one
/// layout, and importSamplesCsv() reads both.

#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <functional>
#include <optional>
#include <vector>

#include "core/Controller.h"
#include "core/CpmSession.h"
#include "core/EngineSample.h"
#include "ui/records/Database.h"
#include "ui/records/RecordTypes.h"
#include "ui/records/SampleSchema.h"
#include "ui/records/SampleStorage.h"

namespace softcpm {

/// Columns of events.csv (no line end):
/// time_s,kind,cause,from_state,to_state,value,limit,channel,detail
extern const char* const kEventsCsvHeader;

struct RecordedEvent {
    double timeS = 0.0;
    QString kind, cause, fromState, toState;
    double value = 0.0, limit = 0.0;  ///< NaN when not applicable
    int channel = 0;
    QString detail;
};

/// The sample of an engine tick as the records keep it (each channel at its resolution,
/// storedValue()). Any thread.
RecordedSample toRecordedSample(const EngineSample& sample);
/// The event as the records keep it. Any thread.
RecordedEvent toRecordedEvent(const SessionEvent& event);
/// Appends one samples.csv / events.csv line (with '\n'). Any thread.
void appendSamplesCsvRow(QByteArray& csv, const RecordedSample& sample);
void appendEventsCsvRow(QByteArray& csv, const RecordedEvent& event);

/// Every CpmSessionConfig field as snake_case keys (sessions.cpm_settings_json). Any thread.
QJsonObject cpmSettingsToJson(const CpmSessionConfig& config);
/// Every parameter of @p controller with its present value (sessions.gains_json). Off the loop.
QJsonObject controllerGainsToJson(const Controller& controller);

/// Reads a session's samples (in sequence order) and events. Throws RecordsError.
/// The thread that owns @p db.
std::vector<RecordedSample> loadSamples(Database& db, qint64 sessionId);
std::vector<RecordedEvent> loadEvents(Database& db, qint64 sessionId);
/// Streams the samples in sequence order without holding them all (a 30-minute session has
/// 1.8 million), decoding one block at a time. Throws RecordsError, also for a damaged block
/// (naming its session and time range); forEachStoredSample() (SampleStorage.h) reads a time
/// range and skips and lists damaged blocks instead. The thread that owns @p db.
void forEachSample(Database& db, qint64 sessionId,
                   const std::function<void(const RecordedSample&)>& visit);

/// The prescription that applied when the session started (newest valid one created before
/// it), or nullopt (no patient, none recorded). The thread that owns @p db.
std::optional<Prescription> prescriptionAtSessionStart(Database& db, const SessionRecord& session);

/// session.json's content: {"format", "session": {...}, "cpm_settings", "controller": {kind,
/// gain_set, gains}, "calibration", "metrics", "patient"?, "prescription"?}. Throws
/// RecordsError. The thread that owns @p db.
QJsonObject sessionSummaryJson(Database& db, qint64 sessionId);

/// Writes samples.csv, events.csv and session.json into @p dir (each written to a temporary
/// file and renamed). A damaged sample block is left out of samples.csv and returned (the
/// caller says which); everything else is exported. @p progress (may be empty) gets samples
/// written and the session's sample count, about every 10 000 samples. Throws RecordsError
/// naming the file. The thread that owns @p db.
std::vector<DamagedSampleBlock> exportSessionFiles(
    Database& db, qint64 sessionId, const QString& dir,
    const std::function<void(qint64 done, qint64 total)>& progress = {});

/// Reads a samples.csv written by this program (export or softcpm-cli session). Throws
/// InvalidRecord "FILE: line L, column C (NAME): why" on the first problem; nothing is
/// returned for a malformed file. RecordsError when it cannot be read. Any thread.
std::vector<RecordedSample> importSamplesCsv(const QString& path);

}  // namespace softcpm
