#pragma once
/// @file SessionExport.h
/// A recorded session out of the database as files, and a CSV back in for replay.
///   samples.csv  one row per 1 kHz tick (header kSamplesCsvHeader)
///   events.csv   one row per event
///   session.json settings, controller and gains, calibration, metrics, patient, prescription
/// (The PDF report is ui/SessionReport: it needs Qwt.)

#include <QString>
#include <vector>

#include "devices/ControlEngine.h"
#include "ui/records/Database.h"
#include "ui/records/RecordTypes.h"

namespace softcpm {

/// Columns of samples.csv, the same layout softcpm-cli session writes.
extern const char* const kSamplesCsvHeader;

/// One recorded sample as read back (the columns of samples.csv).
struct RecordedSample {
    std::uint64_t sequence = 0;
    double timeS = 0.0;
    QString state;
    double referenceDeg = 0.0, angleDeg = 0.0, errorDeg = 0.0;
    double pressureABar = 0.0, pressureBBar = 0.0, commandABar = 0.0, commandBBar = 0.0;
    double controlBar = 0.0, slidingVariable = 0.0, fHat = 0.0, loadNm = 0.0;
    std::uint32_t flags = 0;  ///< bit 0 controller active, bit 1 saturated
};

struct RecordedEvent {
    double timeS = 0.0;
    QString kind, cause, fromState, toState;
    double value = 0.0, limit = 0.0;
    int channel = 0;
    QString detail;
};

/// Reads a session's samples (in sequence order) and events. Throws RecordsError.
std::vector<RecordedSample> loadSamples(Database& db, qint64 sessionId);
std::vector<RecordedEvent> loadEvents(Database& db, qint64 sessionId);

/// Writes samples.csv, events.csv and session.json into @p dir (each written to a temporary
/// file and renamed). Throws RecordsError naming the file.
void exportSessionFiles(Database& db, qint64 sessionId, const QString& dir);

/// Reads a samples.csv written by this program (export or softcpm-cli session). Throws
/// InvalidRecord "FILE: line L, column C (NAME): why" on the first problem; nothing is
/// returned for a malformed file.
std::vector<RecordedSample> importSamplesCsv(const QString& path);

}  // namespace softcpm
