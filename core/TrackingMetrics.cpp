#include "core/TrackingMetrics.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

#include "core/Units.h"

namespace softcpm {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kMinWindowSamples = 8;      // below this no fit is meaningful
constexpr double kPeakHalfWindowFraction = 0.02;  // of the period, each side of an extremum
constexpr std::ptrdiff_t kMinPeakNeighbours = 2;  // per side, for sparse sampling
constexpr double kMinPeakToPeakDeg = 1e-9;        // a reference without motion has no eq. 42

void setFiguresNaN(TrackingMetrics& m) {
    m.peakToPeakErrorPct = kNaN;
    m.peakToPeakErrorSignedPct = kNaN;
    m.phaseLagDeg = kNaN;
    m.phaseLagMs = kNaN;
    m.rmsErrorDeg = kNaN;
    m.maxAbsErrorDeg = kNaN;
}

/// Wraps an angle in radians to (-pi, pi].
double wrapToPi(double rad) {
    double d = std::remainder(rad, 2.0 * kPi);
    if (d <= -kPi) {
        d += 2.0 * kPi;
    }
    return d;
}

/// One window's figures plus the sums the whole-run RMS is assembled from.
struct WindowResult {
    TrackingMetrics metrics;
    double sumWeightedSquaredError = 0.0;
    double sumWeight = 0.0;
    bool valid = false;
};

class Analyser {
public:
    Analyser(std::span<const double> t, std::span<const double> ref, std::span<const double> out,
             double periodS)
        : m_t(t), m_ref(ref), m_out(out), m_periodS(periodS), m_omega(2.0 * kPi / periodS) {}

    bool isValid(std::size_t i) const { return std::isfinite(m_ref[i]) && std::isfinite(m_out[i]); }

    /// First sample index with t >= tS.
    std::size_t indexAtOrAfter(double tS) const {
        return static_cast<std::size_t>(std::lower_bound(m_t.begin(), m_t.end(), tS) - m_t.begin());
    }

    WindowResult analyse(std::size_t begin, std::size_t end, double tStartS, double tEndS,
                         int cycleIndex) const {
        WindowResult r;
        r.metrics.tStartS = tStartS;
        r.metrics.tEndS = tEndS;
        r.metrics.cycleIndex = cycleIndex;

        std::size_t count = 0;
        double maxAbs = 0.0;
        std::size_t iRefMax = begin, iRefMin = begin, iOutMax = begin, iOutMin = begin;
        for (std::size_t i = begin; i < end; ++i) {
            if (!isValid(i)) {
                continue;
            }
            const double e = m_out[i] - m_ref[i];
            const double w = weight(i);
            r.sumWeightedSquaredError += w * e * e;
            r.sumWeight += w;
            maxAbs = std::max(maxAbs, std::abs(e));
            if (count == 0) {
                iRefMax = iRefMin = iOutMax = iOutMin = i;
            } else {
                if (m_ref[i] > m_ref[iRefMax]) iRefMax = i;
                if (m_ref[i] < m_ref[iRefMin]) iRefMin = i;
                if (m_out[i] > m_out[iOutMax]) iOutMax = i;
                if (m_out[i] < m_out[iOutMin]) iOutMin = i;
            }
            ++count;
        }
        r.metrics.sampleCount = static_cast<int>(count);
        setFiguresNaN(r.metrics);
        if (count < kMinWindowSamples) {
            return r;
        }
        r.valid = true;
        r.metrics.maxAbsErrorDeg = maxAbs;
        if (r.sumWeight > 0.0) {
            r.metrics.rmsErrorDeg = std::sqrt(r.sumWeightedSquaredError / r.sumWeight);
        }

        const double mIn =
            refinedExtreme(m_ref, iRefMax, true) - refinedExtreme(m_ref, iRefMin, false);
        const double mOut =
            refinedExtreme(m_out, iOutMax, true) - refinedExtreme(m_out, iOutMin, false);
        if (mIn > kMinPeakToPeakDeg) {
            r.metrics.peakToPeakErrorSignedPct = (mIn - mOut) / mIn * 100.0;
            r.metrics.peakToPeakErrorPct = std::abs(r.metrics.peakToPeakErrorSignedPct);
        }

        const double phaseRef = fundamentalPhase(m_ref, begin, end, tStartS);
        const double phaseOut = fundamentalPhase(m_out, begin, end, tStartS);
        if (std::isfinite(phaseRef) && std::isfinite(phaseOut)) {
            r.metrics.phaseLagDeg = radToDeg(wrapToPi(phaseOut - phaseRef));
            r.metrics.phaseLagMs = r.metrics.phaseLagDeg / 360.0 * m_periodS * 1000.0;
        }
        return r;
    }

private:
    /// Time a sample stands for: half the distance between its neighbours (one-sided at the
    /// ends), so that uniform sampling weighs all samples equally.
    double weight(std::size_t i) const {
        const std::size_t n = m_t.size();
        if (n < 2) {
            return 1.0;
        }
        if (i == 0) {
            return m_t[1] - m_t[0];
        }
        if (i + 1 == n) {
            return m_t[n - 1] - m_t[n - 2];
        }
        return 0.5 * (m_t[i + 1] - m_t[i - 1]);
    }

    /// Least-squares parabola through the samples around the extreme sample i0 (see header).
    double refinedExtreme(std::span<const double> y, std::size_t i0, bool isMax) const {
        const double t0 = m_t[i0];
        const double half = kPeakHalfWindowFraction * m_periodS;
        const auto n = static_cast<std::ptrdiff_t>(m_t.size());
        const auto centre = static_cast<std::ptrdiff_t>(i0);
        std::ptrdiff_t lo = std::lower_bound(m_t.begin(), m_t.end(), t0 - half) - m_t.begin();
        std::ptrdiff_t hi = std::upper_bound(m_t.begin(), m_t.end(), t0 + half) - m_t.begin();
        lo = std::max<std::ptrdiff_t>(0, std::min(lo, centre - kMinPeakNeighbours));
        hi = std::min(n, std::max(hi, centre + kMinPeakNeighbours + 1));

        double scale = 0.0;
        for (std::ptrdiff_t j = lo; j < hi; ++j) {
            scale = std::max(scale, std::abs(m_t[static_cast<std::size_t>(j)] - t0));
        }
        if (!(scale > 0.0)) {
            return y[i0];
        }
        // Normal equations of y = c0 + c1 x + c2 x^2 in x = (t - t0) / scale (well conditioned).
        Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
        Eigen::Vector3d b = Eigen::Vector3d::Zero();
        double xMin = 0.0;
        double xMax = 0.0;
        int used = 0;
        for (std::ptrdiff_t j = lo; j < hi; ++j) {
            const auto k = static_cast<std::size_t>(j);
            if (!std::isfinite(y[k])) {
                continue;
            }
            const double x = (m_t[k] - t0) / scale;
            const Eigen::Vector3d phi(1.0, x, x * x);
            a += phi * phi.transpose();
            b += phi * y[k];
            xMin = std::min(xMin, x);
            xMax = std::max(xMax, x);
            ++used;
        }
        if (used < 3) {
            return y[i0];
        }
        const Eigen::Vector3d c = a.colPivHouseholderQr().solve(b);
        if (!c.allFinite()) {
            return y[i0];
        }
        const bool opensTowardsExtreme = isMax ? c[2] < 0.0 : c[2] > 0.0;
        if (opensTowardsExtreme) {
            const double xv = -c[1] / (2.0 * c[2]);
            if (xv >= xMin && xv <= xMax) {
                return c[0] + c[1] * xv + c[2] * xv * xv;
            }
        }
        return c[0];  // flat or one-sided: the smoothed value at the extreme sample
    }

    /// Phase phi of the fundamental R*cos(w(t - origin) - phi) fitted (with an offset) over
    /// [begin, end); NaN when the fit fails or the fundamental is absent.
    double fundamentalPhase(std::span<const double> y, std::size_t begin, std::size_t end,
                            double originS) const {
        Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
        Eigen::Vector3d b = Eigen::Vector3d::Zero();
        double sumWeightedSquares = 0.0;
        double sumWeight = 0.0;
        for (std::size_t i = begin; i < end; ++i) {
            if (!isValid(i)) {
                continue;
            }
            const double w = weight(i);
            const double arg = m_omega * (m_t[i] - originS);
            const Eigen::Vector3d phi(std::cos(arg), std::sin(arg), 1.0);
            a += w * phi * phi.transpose();
            b += w * phi * y[i];
            sumWeightedSquares += w * y[i] * y[i];
            sumWeight += w;
        }
        if (!(sumWeight > 0.0)) {
            return kNaN;
        }
        const Eigen::Vector3d c = a.colPivHouseholderQr().solve(b);
        if (!c.allFinite()) {
            return kNaN;
        }
        // A fundamental lost in rounding has no meaningful phase.
        const double rms = std::sqrt(sumWeightedSquares / sumWeight);
        if (!(std::hypot(c[0], c[1]) > 1e-9 * std::max(1.0, rms))) {
            return kNaN;
        }
        return std::atan2(c[1], c[0]);
    }

    std::span<const double> m_t;
    std::span<const double> m_ref;
    std::span<const double> m_out;
    double m_periodS;
    double m_omega;
};

void checkPeriodAndStart(double periodS, double analysisStartS) {
    if (!(std::isfinite(periodS) && periodS > 0.0)) {
        throw std::invalid_argument("computeTrackingMetrics: periodS must be finite and > 0");
    }
    if (std::isnan(analysisStartS)) {
        throw std::invalid_argument("computeTrackingMetrics: analysisStartS is NaN");
    }
}

void checkInputs(std::span<const double> timeS, std::span<const double> referenceDeg,
                 std::span<const double> outputDeg, double periodS, double analysisStartS) {
    if (timeS.empty()) {
        throw std::invalid_argument("computeTrackingMetrics: no samples");
    }
    if (referenceDeg.size() != timeS.size() || outputDeg.size() != timeS.size()) {
        throw std::invalid_argument(
            "computeTrackingMetrics: timeS, referenceDeg and outputDeg differ in length");
    }
    checkPeriodAndStart(periodS, analysisStartS);
    bool anyValid = false;
    for (std::size_t i = 0; i < timeS.size(); ++i) {
        if (!std::isfinite(timeS[i])) {
            throw std::invalid_argument("computeTrackingMetrics: non-finite time stamp");
        }
        if (i > 0 && timeS[i] < timeS[i - 1]) {
            throw std::invalid_argument("computeTrackingMetrics: time stamps decrease");
        }
        anyValid = anyValid || (std::isfinite(referenceDeg[i]) && std::isfinite(outputDeg[i]));
    }
    if (!anyValid) {
        throw std::invalid_argument("computeTrackingMetrics: no finite sample pair");
    }
}

/// The whole-run figures, assembled window by window in cycle order (the same sums for the
/// batch and the streaming computation, so that both give the same figures).
class CycleAccumulator {
public:
    CycleAccumulator(double periodS, double analysisStartS)
        : m_periodS(periodS), m_analysisStartS(analysisStartS) {}

    void add(const WindowResult& r, double t0, double t1) {
        m_run.cycles.push_back(r.metrics);
        // Relative tolerance so that analysisStartS = k * T admits cycle k despite rounding.
        if (!r.valid || t0 < m_analysisStartS - 1e-9 * m_periodS) {
            return;
        }
        const TrackingMetrics& m = m_run.cycles.back();
        if (m_run.analysedCycleCount == 0) {
            m_firstStartS = t0;
        }
        m_lastEndS = t1;
        ++m_run.analysedCycleCount;
        m_sumWeightedSquaredError += r.sumWeightedSquaredError;
        m_sumWeight += r.sumWeight;
        m_maxAbs = std::max(m_maxAbs, m.maxAbsErrorDeg);
        m_samples += m.sampleCount;
        if (std::isfinite(m.peakToPeakErrorSignedPct)) {
            m_sumPeakToPeakAbs += m.peakToPeakErrorPct;
            m_sumPeakToPeakSigned += m.peakToPeakErrorSignedPct;
            ++m_peakToPeakCount;
            if (m_worstPeakToPeak == kNone ||
                m.peakToPeakErrorPct > m_run.cycles[m_worstPeakToPeak].peakToPeakErrorPct) {
                m_worstPeakToPeak = m_run.cycles.size() - 1;
            }
        }
        if (std::isfinite(m.phaseLagDeg)) {
            m_sumPhaseDeg += m.phaseLagDeg;
            ++m_phaseCount;
            if (m_worstPhase == kNone ||
                std::abs(m.phaseLagDeg) > std::abs(m_run.cycles[m_worstPhase].phaseLagDeg)) {
                m_worstPhase = m_run.cycles.size() - 1;
            }
        }
    }

    int analysedCycleCount() const { return m_run.analysedCycleCount; }
    std::size_t cycleCount() const { return m_run.cycles.size(); }
    void reserve(std::size_t cycles) { m_run.cycles.reserve(cycles); }

    /// The figures when at least one cycle was analysed; @p fallback (one window over what
    /// exists after analysisStartS) otherwise.
    RunMetrics finish(const TrackingMetrics& fallback) {
        RunMetrics run = std::move(m_run);
        if (run.analysedCycleCount == 0) {
            run.whole = fallback;
            run.wholeMean = fallback;
            return run;
        }
        TrackingMetrics& whole = run.whole;
        setFiguresNaN(whole);
        whole.tStartS = m_firstStartS;
        whole.tEndS = m_lastEndS;
        whole.cycleIndex = -1;
        whole.sampleCount = m_samples;
        whole.maxAbsErrorDeg = m_maxAbs;
        if (m_sumWeight > 0.0) {
            whole.rmsErrorDeg = std::sqrt(m_sumWeightedSquaredError / m_sumWeight);
        }
        TrackingMetrics& mean = run.wholeMean;
        mean = whole;
        if (m_worstPeakToPeak != kNone) {
            whole.peakToPeakErrorPct = run.cycles[m_worstPeakToPeak].peakToPeakErrorPct;
            whole.peakToPeakErrorSignedPct = run.cycles[m_worstPeakToPeak].peakToPeakErrorSignedPct;
            mean.peakToPeakErrorPct = m_sumPeakToPeakAbs / m_peakToPeakCount;
            mean.peakToPeakErrorSignedPct = m_sumPeakToPeakSigned / m_peakToPeakCount;
        }
        if (m_worstPhase != kNone) {
            whole.phaseLagDeg = run.cycles[m_worstPhase].phaseLagDeg;
            whole.phaseLagMs = run.cycles[m_worstPhase].phaseLagMs;
            mean.phaseLagDeg = m_sumPhaseDeg / m_phaseCount;
            mean.phaseLagMs = mean.phaseLagDeg / 360.0 * m_periodS * 1000.0;
        }
        return run;
    }

private:
    static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
    double m_periodS;
    double m_analysisStartS;
    RunMetrics m_run;
    double m_sumWeightedSquaredError = 0.0;
    double m_sumWeight = 0.0;
    double m_maxAbs = 0.0;
    int m_samples = 0;
    std::size_t m_worstPeakToPeak = kNone;  // indices into m_run.cycles
    std::size_t m_worstPhase = kNone;
    double m_sumPeakToPeakAbs = 0.0;
    double m_sumPeakToPeakSigned = 0.0;
    double m_sumPhaseDeg = 0.0;
    int m_peakToPeakCount = 0;
    int m_phaseCount = 0;
    double m_firstStartS = 0.0;
    double m_lastEndS = 0.0;
};

/// First window index k >= 0 whose window starts inside the data (see computeTrackingMetrics).
double firstWindow(double frontS, double toleranceS, double periodS) {
    return std::max(0.0, std::ceil((frontS - toleranceS) / periodS));
}

/// One past the last window index whose window ends inside the data.
double endWindow(double backS, double toleranceS, double periodS) {
    return std::floor((backS + toleranceS) / periodS);
}

void checkWindowCount(double firstK, double endK, std::size_t sampleCount) {
    if (std::max(0.0, endK - firstK) > static_cast<double>(sampleCount)) {
        throw std::invalid_argument(
            "computeTrackingMetrics: periodS is shorter than the sample spacing");
    }
}

/// The window over what exists at or after analysisStartS, when no cycle could be analysed.
TrackingMetrics fallbackWindow(const Analyser& analyser, std::span<const double> timeS,
                               double analysisStartS) {
    const std::size_t n = timeS.size();
    const std::size_t begin = analyser.indexAtOrAfter(analysisStartS);
    const double t0 = begin < n ? timeS[begin] : analysisStartS;
    const double t1 = begin < n ? timeS.back() : analysisStartS;
    return analyser.analyse(begin, n, t0, t1, -1).metrics;
}

}  // namespace

RunMetrics computeTrackingMetrics(std::span<const double> timeS,
                                  std::span<const double> referenceDeg,
                                  std::span<const double> outputDeg, double periodS,
                                  double analysisStartS) {
    checkInputs(timeS, referenceDeg, outputDeg, periodS, analysisStartS);
    const Analyser analyser(timeS, referenceDeg, outputDeg, periodS);
    const std::size_t n = timeS.size();

    // A window counts as inside the data when it misses at most about one sample at either end
    // (the last sample of 0 .. 10 s at 1 kHz is 9.999 s).
    const double meanStepS =
        n > 1 ? (timeS.back() - timeS.front()) / static_cast<double>(n - 1) : 0.0;
    const double toleranceS = 1.5 * meanStepS;
    const double firstK = firstWindow(timeS.front(), toleranceS, periodS);
    const double endK = endWindow(timeS.back(), toleranceS, periodS);  // exclusive
    checkWindowCount(firstK, endK, n);

    CycleAccumulator cycles(periodS, analysisStartS);
    cycles.reserve(static_cast<std::size_t>(std::max(0.0, endK - firstK)));
    for (double k = firstK; k < endK; k += 1.0) {
        const double t0 = k * periodS;
        const double t1 = (k + 1.0) * periodS;
        cycles.add(analyser.analyse(analyser.indexAtOrAfter(t0), analyser.indexAtOrAfter(t1), t0,
                                    t1, static_cast<int>(k)),
                   t0, t1);
    }
    if (cycles.analysedCycleCount() > 0) {
        return cycles.finish({});
    }
    return cycles.finish(fallbackWindow(analyser, timeS, analysisStartS));
}

// --- TrackingMetricsStream ------------------------------------------------------------------

struct TrackingMetricsStream::State {
    State(double periodS, double analysisStartS) : cycles(periodS, analysisStartS) {}
    CycleAccumulator cycles;
};

TrackingMetricsStream::TrackingMetricsStream(double periodS, double analysisStartS,
                                             std::size_t fallbackLimit)
    : m_periodS(periodS),
      m_analysisStartS(analysisStartS),
      m_fallbackLimit(fallbackLimit),
      m_halfPeakWindowS(kPeakHalfWindowFraction * periodS) {
    checkPeriodAndStart(periodS, analysisStartS);
    m_state = std::make_unique<State>(periodS, analysisStartS);
}

TrackingMetricsStream::~TrackingMetricsStream() = default;

void TrackingMetricsStream::add(double timeS, double referenceDeg, double outputDeg) {
    if (!std::isfinite(timeS)) {
        throw std::invalid_argument("computeTrackingMetrics: non-finite time stamp");
    }
    if (m_count > 0 && timeS < m_t.back()) {
        throw std::invalid_argument("computeTrackingMetrics: time stamps decrease");
    }
    if (m_count == 0) {
        m_frontS = timeS;
    }
    m_t.push_back(timeS);
    m_ref.push_back(referenceDeg);
    m_out.push_back(outputDeg);
    ++m_count;
    m_anyValid = m_anyValid || (std::isfinite(referenceDeg) && std::isfinite(outputDeg));
    if (m_count == 2 && !m_started) {
        // The first window from the first step; finish() uses the mean step instead when no
        // window has been analysed by then (the same for uniform sampling).
        m_nextK = firstWindow(m_frontS, 1.5 * (m_t[1] - m_t[0]), m_periodS);
    }
    if (m_count < 2) {
        return;
    }
    // A window is analysed once three samples lie beyond its end plus the peak fit's half
    // window: then every sample its fits and weights use has arrived.
    for (;;) {
        const std::size_t n = m_t.size();
        const double t1 = (m_nextK + 1.0) * m_periodS;
        if (n < 3 || !(m_t[n - 3] > t1 + m_halfPeakWindowS)) {
            break;
        }
        analyseNextWindow();
        dropUnneeded();
        m_started = true;
    }
}

void TrackingMetricsStream::analyseNextWindow() {
    const Analyser analyser(m_t, m_ref, m_out, m_periodS);
    const double t0 = m_nextK * m_periodS;
    const double t1 = (m_nextK + 1.0) * m_periodS;
    m_state->cycles.add(analyser.analyse(analyser.indexAtOrAfter(t0), analyser.indexAtOrAfter(t1),
                                         t0, t1, static_cast<int>(m_nextK)),
                        t0, t1);
    m_nextK += 1.0;
}

void TrackingMetricsStream::dropUnneeded() {
    const Analyser analyser(m_t, m_ref, m_out, m_periodS);
    // Keep what the next window needs: its peak fits reach half a peak window and
    // kMinPeakNeighbours samples before its start, its weights one more.
    const auto margin = static_cast<std::size_t>(kMinPeakNeighbours) + 1;
    const auto firstNeeded = [&](double tS) {
        const std::size_t i = analyser.indexAtOrAfter(tS);
        return i > margin ? i - margin : 0;
    };
    std::size_t keepFrom = firstNeeded(m_nextK * m_periodS - m_halfPeakWindowS);
    if (m_state->cycles.analysedCycleCount() == 0) {
        // The fallback window may still be needed: what lies after analysisStartS, at most
        // m_fallbackLimit samples of it.
        std::size_t fallbackFrom = firstNeeded(m_analysisStartS - m_halfPeakWindowS);
        if (m_fallbackLimit > 0 && m_t.size() > m_fallbackLimit) {
            fallbackFrom = std::max(fallbackFrom, m_t.size() - m_fallbackLimit);
        }
        keepFrom = std::min(keepFrom, fallbackFrom);
    }
    // Erase in batches: each erase moves the retained samples.
    if (keepFrom >= std::max<std::size_t>(1024, m_t.size() / 2)) {
        const auto drop = static_cast<std::ptrdiff_t>(keepFrom);
        m_t.erase(m_t.begin(), m_t.begin() + drop);
        m_ref.erase(m_ref.begin(), m_ref.begin() + drop);
        m_out.erase(m_out.begin(), m_out.begin() + drop);
    }
}

RunMetrics TrackingMetricsStream::finish() {
    if (m_count == 0) {
        throw std::invalid_argument("computeTrackingMetrics: no samples");
    }
    if (!m_anyValid) {
        throw std::invalid_argument("computeTrackingMetrics: no finite sample pair");
    }
    const double meanStepS =
        m_count > 1 ? (m_t.back() - m_frontS) / static_cast<double>(m_count - 1) : 0.0;
    const double toleranceS = 1.5 * meanStepS;
    const double firstK = firstWindow(m_frontS, toleranceS, m_periodS);
    if (!m_started) {
        m_nextK = firstK;
    }
    const double endK = endWindow(m_t.back(), toleranceS, m_periodS);
    checkWindowCount(firstK, endK, m_count);
    while (m_nextK < endK) {
        analyseNextWindow();  // the retained samples reach the end of the data, as in the batch
    }
    if (m_state->cycles.analysedCycleCount() > 0) {
        return m_state->cycles.finish({});
    }
    const Analyser analyser(m_t, m_ref, m_out, m_periodS);
    return m_state->cycles.finish(fallbackWindow(analyser, m_t, m_analysisStartS));
}

}  // namespace softcpm
