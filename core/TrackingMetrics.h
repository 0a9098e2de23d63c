#pragma once
/// @file TrackingMetrics.h
/// Tracking figures of a recorded run: the paper's peak-to-peak error (eq. 42) and phase lag,
/// plus RMS and maximum error, per reference cycle and for the whole run.
///
/// Method
/// - Cycles are the complete windows [k*T, (k+1)*T), k >= 0, of the reference period T that lie
///   inside the data (within 1.5 mean sample steps at either end); a partial last window is
///   ignored. The figures of a cycle use the samples with t in its window.
/// - Peaks: the extreme sample of the window is refined by a least-squares parabola through
///   the samples within +/- 2 % of T around it (at least two samples each side, taken from the
///   neighbouring data where the window ends), which gives sub-sample resolution and averages
///   noise and quantisation instead of picking the noisiest sample. The vertex is used when it
///   lies inside the fitted span, else the fitted value at the extreme sample (flat plateaus).
///   M = max - min; peak-to-peak error = (M_ref - M_out) / M_ref * 100 (positive = the output
///   falls short of the reference).
/// - Phase lag: a*cos(wt) + b*sin(wt) + c, w = 2*pi/T, is fitted by time-weighted least squares
///   (weight = half the distance between a sample's neighbours, so non-uniform sampling
///   approximates the continuous projection) to the reference and to the output over the
///   window; lag = phase(output) - phase(reference), wrapped to (-180, 180] degrees of the
///   period, positive when the output lags. Over a full period this is the phase of the
///   fundamental, so harmonics of a non-sinusoidal wave (e.g. a CPM trapezoid) do not bias it.
/// - RMS (time-weighted) and max |output - reference| over the window.
/// - Invalid samples: a sample whose reference or output is NaN or infinite is skipped (sensor
///   dropouts). A window with fewer than 8 valid samples gets NaN figures and is left out of
///   the whole-run figures. Time stamps must be finite and non-decreasing.

#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace softcpm {

/// Tracking figures for one cycle or for a whole run. NaN marks a figure that could not be
/// computed (too few samples, or a reference without motion for the peak-to-peak error). Plain
/// data; any thread.
struct TrackingMetrics {
    double peakToPeakErrorPct = 0.0;        ///< |(M_i - M_o) / M_i| * 100, paper eq. 42
    double peakToPeakErrorSignedPct = 0.0;  ///< (M_i - M_o) / M_i * 100; > 0: output too small
    double phaseLagDeg = 0.0;               ///< degrees of the reference period, > 0: output lags
    double phaseLagMs = 0.0;                ///< phaseLagDeg / 360 * T * 1000
    double rmsErrorDeg = 0.0;               ///< RMS of output - reference
    double maxAbsErrorDeg = 0.0;            ///< max |output - reference|
    double tStartS = 0.0;                   ///< start of the analysed time span
    double tEndS = 0.0;                     ///< end of the analysed time span (exclusive)
    int cycleIndex = -1;                    ///< k of the window [k*T, (k+1)*T); -1 for a whole run
    int sampleCount = 0;                    ///< valid samples used
};

/// Figures of a run.
///
/// whole: peak-to-peak error and phase lag of the worst analysed cycle (largest magnitude; the
/// signed fields keep that cycle's sign); RMS and max error over all analysed cycles.
/// wholeMean: the same, but peak-to-peak error and phase lag averaged over the analysed cycles
/// (peakToPeakErrorPct is the mean magnitude, the signed fields the arithmetic mean); RMS and
/// max error equal whole's. Analysed cycles are those starting at or after analysisStartS with
/// valid figures. When there are none (less than one full cycle of data, or analysisStartS
/// too late), whole and wholeMean are computed on all samples at or after analysisStartS as one
/// window, which is only an estimate for data shorter than a period. Plain data; any thread.
struct RunMetrics {
    TrackingMetrics whole;
    TrackingMetrics wholeMean;
    std::vector<TrackingMetrics> cycles;  ///< every complete cycle, analysed or not
    int analysedCycleCount = 0;           ///< cycles that entered whole and wholeMean
};

/// Computes the tracking figures (see the file comment for the method). timeS, referenceDeg and
/// outputDeg are samples of the same instants; periodS is the reference period T. Throws
/// std::invalid_argument for empty or mismatched spans, non-finite or decreasing times, a
/// non-finite or non-positive period, a NaN analysisStartS, more cycles than samples, or when
/// no sample is valid. Any thread, off the loop (allocates; O(n log n)).
RunMetrics computeTrackingMetrics(std::span<const double> timeS,
                                  std::span<const double> referenceDeg,
                                  std::span<const double> outputDeg, double periodS,
                                  double analysisStartS = 0.0);

/// The same figures computed while the samples arrive, keeping only the samples the current
/// cycle's window needs (about one period plus the peak fit's margins), so that memory does not
/// grow with the duration of a run (only the per-cycle figures, a few dozen bytes per period).
/// Gives exactly computeTrackingMetrics's figures when the sampling is uniform; otherwise the
/// first window is chosen from the first time step instead of the mean step (the two differ
/// only when the data starts within 1.5 steps of a multiple of the period). Until a cycle has
/// been analysed, the samples after analysisStartS are kept for the fallback window, at most
/// @p fallbackLimit of them (0: all, as the batch does; else the fallback covers the last
/// fallbackLimit samples). One thread at a time, off the loop (allocates).
class TrackingMetricsStream {
public:
    /// Throws std::invalid_argument for a non-finite or non-positive period or a NaN start.
    TrackingMetricsStream(double periodS, double analysisStartS, std::size_t fallbackLimit = 0);
    ~TrackingMetricsStream();
    TrackingMetricsStream(const TrackingMetricsStream&) = delete;
    TrackingMetricsStream& operator=(const TrackingMetricsStream&) = delete;

    /// The next sample. Throws std::invalid_argument for a non-finite or decreasing time.
    void add(double timeS, double referenceDeg, double outputDeg);

    /// The figures of everything added; throws std::invalid_argument where
    /// computeTrackingMetrics would. Call once.
    RunMetrics finish();

    /// Samples held at the moment (what the memory of the stream grows with).
    std::size_t retainedSampleCount() const { return m_t.size(); }

private:
    struct State;
    void analyseNextWindow();
    void dropUnneeded();

    double m_periodS;
    double m_analysisStartS;
    std::size_t m_fallbackLimit;
    double m_halfPeakWindowS;
    std::unique_ptr<State> m_state;
    std::vector<double> m_t;
    std::vector<double> m_ref;
    std::vector<double> m_out;
    std::size_t m_count = 0;
    double m_frontS = 0.0;
    double m_nextK = 0.0;
    bool m_started = false;
    bool m_anyValid = false;
};

}  // namespace softcpm
