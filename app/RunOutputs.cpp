#include "app/RunOutputs.h"

#include <QJsonArray>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ui/records/PrivateFiles.h"

namespace softcpm {

RunMetrics computeRunMetrics(const std::vector<ClosedLoopSample>& samples, double periodS,
                             double analysisStartS) {
    std::vector<double> t;
    std::vector<double> ref;
    std::vector<double> out;
    t.reserve(samples.size());
    ref.reserve(samples.size());
    out.reserve(samples.size());
    for (const auto& s : samples) {
        t.push_back(s.timeS);
        ref.push_back(s.referenceDeg);
        out.push_back(s.angleDeg);
    }
    return computeTrackingMetrics(t, ref, out, periodS, analysisStartS);
}

double commandRippleBar(const std::vector<ClosedLoopSample>& samples, double fromS) {
    constexpr std::size_t kWindow = 50;  // 50 ms at 1 kHz
    double windowSum = 0.0;
    double squares = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        windowSum += samples[i].controlBar;
        if (i >= kWindow) {
            windowSum -= samples[i - kWindow].controlBar;
            if (samples[i].timeS >= fromS) {
                const double ripple = samples[i].controlBar - windowSum / kWindow;
                squares += ripple * ripple;
                ++count;
            }
        }
    }
    return count > 0 ? std::sqrt(squares / static_cast<double>(count)) : 0.0;
}

QJsonObject metricsToJson(const TrackingMetrics& m) {
    auto num = [](double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); };
    QJsonObject o;
    o[QStringLiteral("peak_to_peak_error_pct")] = num(m.peakToPeakErrorPct);
    o[QStringLiteral("peak_to_peak_error_signed_pct")] = num(m.peakToPeakErrorSignedPct);
    o[QStringLiteral("phase_lag_deg")] = num(m.phaseLagDeg);
    o[QStringLiteral("phase_lag_ms")] = num(m.phaseLagMs);
    o[QStringLiteral("rms_error_deg")] = num(m.rmsErrorDeg);
    o[QStringLiteral("max_abs_error_deg")] = num(m.maxAbsErrorDeg);
    o[QStringLiteral("t_start_s")] = num(m.tStartS);
    o[QStringLiteral("t_end_s")] = num(m.tEndS);
    if (m.cycleIndex >= 0) {
        o[QStringLiteral("cycle")] = m.cycleIndex;
    }
    return o;
}

QJsonObject runMetricsToJson(const RunMetrics& metrics) {
    QJsonObject o = metricsToJson(metrics.whole);
    o[QStringLiteral("whole_run_rule")] = QStringLiteral(
        "peak-to-peak error and phase lag: worst analysed cycle; rms and max: all "
        "analysed cycles");
    o[QStringLiteral("analysed_cycles")] = metrics.analysedCycleCount;
    o[QStringLiteral("mean")] = metricsToJson(metrics.wholeMean);
    QJsonArray cycles;
    for (const auto& c : metrics.cycles) {
        cycles.append(metricsToJson(c));
    }
    o[QStringLiteral("cycles")] = cycles;
    return o;
}

bool writeFileAtomically(const QString& path, const QByteArray& bytes, QString* error) {
    return writePrivateFile(path, bytes, error);
}

QByteArray runSamplesCsvHeader() {
    return QByteArrayLiteral(
        "time_s,reference_deg,angle_deg,error_deg,pressure_a_bar,pressure_b_bar,"
        "command_a_bar,command_b_bar,control_bar,s_deg_per_s,f_hat_deg_per_s2,"
        "fuzzy_deg_per_s2,disturbance_nm,true_angle_deg,saturated\n");
}

void appendSamplesCsvRow(QByteArray& csv, const ClosedLoopSample& s) {
    char line[512];
    const int n =
        std::snprintf(line, sizeof line,
                      "%.4f,%.6f,%.6f,%.6f,%.5f,%.5f,%.5f,%.5f,%.6f,%.6g,%.6g,%.6g,%.5f,%.6f,%d\n",
                      s.timeS, s.referenceDeg, s.angleDeg, s.errorDeg, s.pressureABar,
                      s.pressureBBar, s.commandABar, s.commandBBar, s.controlBar, s.slidingVariable,
                      s.fHat, s.fuzzyTerm, s.disturbanceNm, s.trueAngleDeg, s.saturated ? 1 : 0);
    csv.append(line, std::clamp(n, 0, static_cast<int>(sizeof line) - 1));
}

QByteArray samplesToCsv(const std::vector<ClosedLoopSample>& samples, int decimation) {
    QByteArray csv;
    csv.reserve(static_cast<qsizetype>(samples.size() / std::max(1, decimation) * 160 + 256));
    csv += runSamplesCsvHeader();
    for (std::size_t i = 0; i < samples.size();
         i += static_cast<std::size_t>(std::max(1, decimation))) {
        appendSamplesCsvRow(csv, samples[i]);
    }
    return csv;
}

}  // namespace softcpm
