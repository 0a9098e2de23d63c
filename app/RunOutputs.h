#pragma once
/// @file RunOutputs.h
/// What a closed-loop run leaves on disk: samples.csv and metrics.json. Files are written
/// through QSaveFile, so a crash or a full disk never leaves a half-written file behind.

#include <QJsonObject>
#include <QString>
#include <vector>

#include "core/TrackingMetrics.h"
#include "devices/ClosedLoop.h"

namespace softcpm {

/// Tracking metrics of a run, on the measured angle, cut into reference periods.
RunMetrics computeRunMetrics(const std::vector<ClosedLoopSample>& samples, double periodS,
                             double analysisStartS);

/// RMS of the control pressure minus its 50 ms moving average, from @p fromS on: the part of
/// the command a proportional valve turns into buzzing rather than motion. In bar.
double commandRippleBar(const std::vector<ClosedLoopSample>& samples, double fromS);

/// {peak_to_peak_error_pct, phase_lag_deg, phase_lag_ms, rms_error_deg, max_abs_error_deg, ...}
QJsonObject metricsToJson(const TrackingMetrics& m);

/// Whole-run keys at the top level plus "mean" and a "cycles" list with the same keys.
QJsonObject runMetricsToJson(const RunMetrics& metrics);

/// Writes @p bytes to @p path owner-only and atomically (writePrivateFile: write, fsync,
/// rename); false with a message naming the OS error, the old file then unchanged.
bool writeFileAtomically(const QString& path, const QByteArray& bytes, QString* error);

/// samples.csv's header line (with its newline): every column with its unit.
QByteArray runSamplesCsvHeader();

/// Appends one samples.csv row (with its newline) for @p sample to @p csv.
void appendSamplesCsvRow(QByteArray& csv, const ClosedLoopSample& sample);

/// samples.csv: one row per tick, header names every column with its unit. Every
/// @p decimation-th sample is written (1 = all).
QByteArray samplesToCsv(const std::vector<ClosedLoopSample>& samples, int decimation = 1);

}  // namespace softcpm
