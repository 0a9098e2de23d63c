#pragma once
/// @file SessionReport.h
/// The PDF report of one recorded session (A4, QPdfWriter + QPainter): patient, prescription,
/// CPM settings, controller and gains, metrics, the tracking and pressure plots (Qwt's
/// QwtPlotRenderer) and the events. Long sessions are decimated to a few thousand points per
/// curve, keeping the minimum and maximum of every bucket so that peaks survive.

#include <QJsonObject>
#include <QString>
#include <optional>
#include <vector>

#include "ui/records/Database.h"
#include "ui/records/RecordTypes.h"
#include "ui/records/SessionExport.h"

namespace softcpm {

/// One curve reduced for plotting: for every bucket of samples its minimum and maximum, in
/// time order (so a curve of 1.8 million samples keeps its peaks in a few thousand points).
struct ReportSeries {
    std::vector<double> timeS;
    std::vector<double> value;
};

/// Everything the report shows, read from the database.
struct SessionReportData {
    SessionRecord session;
    QString userLogin, userName;
    std::optional<Patient> patient;
    std::optional<Prescription> prescription;
    std::vector<RecordedEvent> events;
    ReportSeries reference, angle, error, pressureA, pressureB;
    std::uint64_t samples = 0;
};

/// Points per curve at most (two per bucket).
constexpr std::size_t kReportMaxPointsPerCurve = 4000;

/// Min/max decimation: adds samples one by one, keeps per bucket of @p bucketSize samples the
/// smallest and the largest (in their time order). Any thread.
class MinMaxDecimator {
public:
    explicit MinMaxDecimator(std::uint64_t bucketSize)
        : m_bucketSize(bucketSize ? bucketSize : 1) {}
    void add(double timeS, double value);
    /// Flushes the last partial bucket and returns the series.
    ReportSeries finish();

private:
    void flush();
    std::uint64_t m_bucketSize;
    std::uint64_t m_inBucket = 0;
    double m_minT = 0, m_minV = 0, m_maxT = 0, m_maxV = 0;
    ReportSeries m_series;
};

/// Reads what the report shows (streams the samples through MinMaxDecimator). Throws
/// RecordsError. The thread that owns @p db (may be a worker).
SessionReportData loadSessionReportData(Database& db, qint64 sessionId);

/// Renders the report to @p path (written to a temporary file and renamed). False with a
/// message on failure. GUI thread (Qwt plots are widgets; needs a QApplication, the offscreen
/// platform is enough).
bool renderSessionReportPdf(const SessionReportData& data, const QString& path, QString* error);

/// loadSessionReportData + renderSessionReportPdf. Any thread that owns @p db: off the GUI
/// thread, the database work stays on the caller and only the rendering (a fraction of a
/// second) is done on the GUI thread, which must be running its event loop.
bool writeSessionReportPdf(Database& db, qint64 sessionId, const QString& path, QString* error);

}  // namespace softcpm
