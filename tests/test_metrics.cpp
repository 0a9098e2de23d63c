// Tests of computeTrackingMetrics on synthetic signals with known answers.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/CpmTrajectory.h"
#include "core/TrackingMetrics.h"

namespace softcpm {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kAmplitudeDeg = 30.0;
constexpr double kFrequencyHz = 0.2;
constexpr double kPeriodS = 1.0 / kFrequencyHz;

struct Signals {
    std::vector<double> t;
    std::vector<double> ref;
    std::vector<double> out;
};

RunMetrics compute(const Signals& s, double periodS = kPeriodS, double analysisStartS = 0.0) {
    return computeTrackingMetrics(s.t, s.ref, s.out, periodS, analysisStartS);
}

/// Samples reference(t) and output(t) at 1 kHz over [0, durationS).
Signals sample(double durationS, const std::function<double(double)>& reference,
               const std::function<double(double)>& output, double dt = 1e-3) {
    Signals s;
    const auto n = static_cast<long>(std::llround(durationS / dt));
    for (long i = 0; i < n; ++i) {
        const double t = static_cast<double>(i) * dt;
        s.t.push_back(t);
        s.ref.push_back(reference(t));
        s.out.push_back(output(t));
    }
    return s;
}

double sineDeg(double t) { return kAmplitudeDeg * std::sin(2.0 * kPi * kFrequencyHz * t); }

/// Reference sine and the output gain * reference(t - delay).
Signals delayedSine(double durationS, double delayS, double gain = 1.0) {
    return sample(durationS, sineDeg, [=](double t) { return gain * sineDeg(t - delayS); });
}

double lagDegOf(double delayS, double periodS = kPeriodS) { return delayS / periodS * 360.0; }

TEST(TrackingMetrics, PureDelayOf1p4MsGivesTenthOfADegree) {
    const RunMetrics m = compute(delayedSine(20.0, 1.4e-3));
    ASSERT_EQ(m.cycles.size(), 4u);
    EXPECT_EQ(m.analysedCycleCount, 4);
    EXPECT_NEAR(m.whole.phaseLagDeg, 0.1, 0.005);
    EXPECT_NEAR(m.whole.phaseLagMs, 1.4, 0.07);
    EXPECT_NEAR(m.wholeMean.phaseLagDeg, 0.1, 0.005);
    for (const TrackingMetrics& c : m.cycles) {
        EXPECT_NEAR(c.phaseLagDeg, lagDegOf(1.4e-3), 1e-4) << c.cycleIndex;
        EXPECT_NEAR(c.phaseLagMs, 1.4, 0.01) << c.cycleIndex;
        EXPECT_NEAR(c.peakToPeakErrorPct, 0.0, 1e-3) << c.cycleIndex;
    }
}

TEST(TrackingMetrics, RecoversDelaysWithSubSampleResolution) {
    for (double delayS : {0.0, 0.37e-3, 5e-3, 100e-3}) {
        const RunMetrics m = compute(delayedSine(15.0, delayS));
        EXPECT_NEAR(m.whole.phaseLagDeg, lagDegOf(delayS), 1e-3) << delayS;
        EXPECT_NEAR(m.whole.phaseLagMs, delayS * 1000.0, 0.02) << delayS;
        EXPECT_NEAR(m.wholeMean.phaseLagDeg, lagDegOf(delayS), 1e-3) << delayS;
    }
}

TEST(TrackingMetrics, LeadingOutputHasNegativeLag) {
    const RunMetrics m = compute(delayedSine(15.0, -3e-3));
    EXPECT_NEAR(m.whole.phaseLagDeg, -lagDegOf(3e-3), 1e-3);
    EXPECT_NEAR(m.whole.phaseLagMs, -3.0, 0.02);
    // Lags beyond half a period wrap into (-180, 180].
    const RunMetrics wrapped = compute(delayedSine(15.0, 0.75 * kPeriodS));
    EXPECT_NEAR(wrapped.whole.phaseLagDeg, -90.0, 1e-3);
}

/// Output: gain * reference(t - delay) plus Gaussian noise, quantised like an A/D converter.
Signals noisyDelayedSine(double durationS, double delayS, double gain, double sigmaDeg,
                         double stepDeg, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, sigmaDeg);
    return sample(durationS, sineDeg, [&](double t) {
        const double y = gain * sineDeg(t - delayS) + noise(rng);
        return stepDeg * std::round(y / stepDeg);
    });
}

TEST(TrackingMetrics, PhaseLagRobustToNoiseAndQuantisation) {
    const RunMetrics m = compute(noisyDelayedSine(20.0, 1.4e-3, 1.0, 0.01, 0.005, 42u));
    EXPECT_NEAR(m.whole.phaseLagDeg, lagDegOf(1.4e-3), 0.01);
    for (const TrackingMetrics& c : m.cycles) {
        EXPECT_NEAR(c.phaseLagDeg, lagDegOf(1.4e-3), 0.01) << c.cycleIndex;
    }
}

TEST(TrackingMetrics, PeakToPeakErrorOfAmplitudeRatio) {
    const RunMetrics small = compute(delayedSine(15.0, 2e-3, 0.99));
    EXPECT_NEAR(small.whole.peakToPeakErrorPct, 1.0, 1e-3);
    EXPECT_NEAR(small.whole.peakToPeakErrorSignedPct, 1.0, 1e-3);
    const RunMetrics large = compute(delayedSine(15.0, 2e-3, 1.01));
    EXPECT_NEAR(large.whole.peakToPeakErrorPct, 1.0, 1e-3);
    EXPECT_NEAR(large.whole.peakToPeakErrorSignedPct, -1.0, 1e-3);
    for (const TrackingMetrics& c : large.cycles) {
        EXPECT_NEAR(c.peakToPeakErrorSignedPct, -1.0, 1e-3) << c.cycleIndex;
    }
}

TEST(TrackingMetrics, PeakToPeakErrorRobustToNoise) {
    // Raw max/min samples would inflate the output's peak-to-peak by about 5 sigma (0.08 %).
    for (unsigned seed : {1u, 2u, 3u}) {
        const RunMetrics m = compute(noisyDelayedSine(20.0, 3e-3, 0.98, 0.01, 0.005, seed));
        EXPECT_NEAR(m.wholeMean.peakToPeakErrorPct, 2.0, 0.05) << seed;
        for (const TrackingMetrics& c : m.cycles) {
            EXPECT_NEAR(c.peakToPeakErrorPct, 2.0, 0.05) << seed << " " << c.cycleIndex;
        }
    }
}

TEST(TrackingMetrics, RmsAndMaxOfKnownError) {
    // error = 0.2 + 0.5 sin(2 pi t): RMS sqrt(0.2^2 + 0.5^2 / 2), max 0.7.
    const Signals s = sample(
        20.0, sineDeg, [](double t) { return sineDeg(t) + 0.2 + 0.5 * std::sin(2.0 * kPi * t); });
    const RunMetrics m = compute(s);
    const double rms = std::sqrt(0.04 + 0.125);
    EXPECT_NEAR(m.whole.rmsErrorDeg, rms, 1e-6);
    EXPECT_NEAR(m.whole.maxAbsErrorDeg, 0.7, 1e-6);
    EXPECT_NEAR(m.wholeMean.rmsErrorDeg, rms, 1e-6);
    for (const TrackingMetrics& c : m.cycles) {
        EXPECT_NEAR(c.rmsErrorDeg, rms, 1e-6) << c.cycleIndex;
        EXPECT_NEAR(c.maxAbsErrorDeg, 0.7, 1e-6) << c.cycleIndex;
    }
}

TEST(TrackingMetrics, CyclesAreCompleteReferencePeriods) {
    const RunMetrics m = compute(delayedSine(23.0, 1e-3));
    ASSERT_EQ(m.cycles.size(), 4u);  // the partial window [20, 25) is ignored
    for (int k = 0; k < 4; ++k) {
        const TrackingMetrics& c = m.cycles[static_cast<std::size_t>(k)];
        EXPECT_EQ(c.cycleIndex, k);
        EXPECT_DOUBLE_EQ(c.tStartS, k * kPeriodS);
        EXPECT_DOUBLE_EQ(c.tEndS, (k + 1) * kPeriodS);
        EXPECT_NEAR(c.sampleCount, 5000, 1);
    }
    EXPECT_EQ(m.whole.cycleIndex, -1);
    EXPECT_DOUBLE_EQ(m.whole.tStartS, 0.0);
    EXPECT_DOUBLE_EQ(m.whole.tEndS, 20.0);

    // Samples 0 .. 19.999 s hold four full periods; 0 .. 19.9 s only three.
    EXPECT_EQ(compute(delayedSine(20.0, 1e-3)).cycles.size(), 4u);
    EXPECT_EQ(compute(delayedSine(19.9, 1e-3)).cycles.size(), 3u);
}

TEST(TrackingMetrics, AnalysisStartExcludesEarlyCycles) {
    // A poor first cycle (gain 0.5), then gain 0.99.
    const Signals s = sample(
        20.0, sineDeg, [](double t) { return (t < kPeriodS ? 0.5 : 0.99) * sineDeg(t - 2e-3); });
    const RunMetrics all = compute(s);
    EXPECT_EQ(all.cycles.size(), 4u);
    EXPECT_EQ(all.analysedCycleCount, 4);
    EXPECT_NEAR(all.whole.peakToPeakErrorPct, 50.0, 1e-2);
    EXPECT_NEAR(all.whole.maxAbsErrorDeg, 15.0, 0.05);

    const RunMetrics late = compute(s, kPeriodS, kPeriodS);
    EXPECT_EQ(late.cycles.size(), 4u);  // still listed
    EXPECT_EQ(late.analysedCycleCount, 3);
    EXPECT_NEAR(late.cycles[0].peakToPeakErrorPct, 50.0, 1e-2);
    EXPECT_NEAR(late.whole.peakToPeakErrorPct, 1.0, 1e-3);
    EXPECT_NEAR(late.whole.phaseLagDeg, lagDegOf(2e-3), 1e-3);
    EXPECT_LT(late.whole.maxAbsErrorDeg, 0.5);
    EXPECT_LT(late.whole.rmsErrorDeg, all.whole.rmsErrorDeg / 5.0);
    EXPECT_DOUBLE_EQ(late.whole.tStartS, kPeriodS);
}

TEST(TrackingMetrics, WholeRunReportsWorstAndMeanCycle) {
    // Gains 0.99, 0.97, 0.98 in cycles 0, 1, 2: worst 3 %, mean 2 %.
    const Signals s = sample(15.0, sineDeg, [](double t) {
        const double gain = t < 5.0 ? 0.99 : (t < 10.0 ? 0.97 : 0.98);
        return gain * sineDeg(t);
    });
    const RunMetrics m = compute(s);
    EXPECT_NEAR(m.whole.peakToPeakErrorPct, 3.0, 1e-3);
    EXPECT_NEAR(m.whole.peakToPeakErrorSignedPct, 3.0, 1e-3);
    EXPECT_NEAR(m.wholeMean.peakToPeakErrorPct, 2.0, 1e-3);
    EXPECT_NEAR(m.wholeMean.peakToPeakErrorSignedPct, 2.0, 1e-3);
}

TEST(TrackingMetrics, HandlesNonUniformTimeSteps) {
    std::mt19937 rng(7u);
    std::uniform_real_distribution<double> step(0.5e-3, 1.5e-3);
    Signals s;
    const double delayS = 5e-3;
    for (double t = 0.0; t < 20.0; t += step(rng)) {
        s.t.push_back(t);
        s.ref.push_back(sineDeg(t));
        s.out.push_back(0.99 * sineDeg(t - delayS));
    }
    const RunMetrics m = compute(s);
    EXPECT_EQ(m.cycles.size(), 4u);
    EXPECT_NEAR(m.whole.phaseLagDeg, lagDegOf(delayS), 1e-3);
    EXPECT_NEAR(m.whole.peakToPeakErrorPct, 1.0, 1e-3);
    EXPECT_NEAR(m.whole.rmsErrorDeg, 0.0, 0.3);
}

TEST(TrackingMetrics, FewerThanOneCycleUsesWhatExists) {
    const RunMetrics m = compute(delayedSine(3.0, 5e-3, 0.99));
    EXPECT_TRUE(m.cycles.empty());
    EXPECT_EQ(m.analysedCycleCount, 0);
    EXPECT_EQ(m.whole.cycleIndex, -1);
    EXPECT_NEAR(m.whole.phaseLagDeg, lagDegOf(5e-3), 0.01);
    EXPECT_TRUE(std::isfinite(m.whole.rmsErrorDeg));
    EXPECT_GT(m.whole.sampleCount, 2900);
}

TEST(TrackingMetrics, SkipsNaNSamples) {
    Signals s = delayedSine(15.0, 5e-3, 0.99);
    for (std::size_t i = 0; i < s.t.size(); i += 97) {
        s.out[i] = kNaN;
    }
    s.ref[1250] = kNaN;  // on the first peak
    s.ref[1251] = std::numeric_limits<double>::infinity();
    const RunMetrics m = compute(s);
    ASSERT_EQ(m.cycles.size(), 3u);
    EXPECT_NEAR(m.whole.phaseLagDeg, lagDegOf(5e-3), 1e-3);
    EXPECT_NEAR(m.whole.peakToPeakErrorPct, 1.0, 1e-3);
    EXPECT_TRUE(std::isfinite(m.whole.rmsErrorDeg));
    EXPECT_LT(m.cycles[0].sampleCount, 5000 - 40);
}

TEST(TrackingMetrics, RejectsInvalidInput) {
    const Signals s = delayedSine(10.0, 1e-3);
    const std::vector<double> empty;
    EXPECT_THROW(computeTrackingMetrics(empty, empty, empty, kPeriodS), std::invalid_argument);
    std::vector<double> shorter(s.out.begin(), s.out.end() - 1);
    EXPECT_THROW(computeTrackingMetrics(s.t, s.ref, shorter, kPeriodS), std::invalid_argument);
    EXPECT_THROW(compute(s, 0.0), std::invalid_argument);
    EXPECT_THROW(compute(s, -5.0), std::invalid_argument);
    EXPECT_THROW(compute(s, kNaN), std::invalid_argument);
    EXPECT_THROW(compute(s, kPeriodS, kNaN), std::invalid_argument);
    Signals decreasing = s;
    std::swap(decreasing.t[10], decreasing.t[11]);
    EXPECT_THROW(compute(decreasing), std::invalid_argument);
    Signals nanTime = s;
    nanTime.t[5] = kNaN;
    EXPECT_THROW(compute(nanTime), std::invalid_argument);
    Signals allNaN = s;
    std::fill(allNaN.out.begin(), allNaN.out.end(), kNaN);
    EXPECT_THROW(compute(allNaN), std::invalid_argument);
}

TEST(TrackingMetrics, NonSinusoidalCpmWaveWithKnownDelay) {
    CpmTrajectoryConfig config;
    config.lowerDeg = -30.0;
    config.upperDeg = 30.0;
    config.speedDegPerS = 20.0;
    config.accelerationDegPerS2 = 40.0;
    config.pauseLowerS = 1.0;
    config.pauseUpperS = 1.5;
    config.cycles = 8;
    const CpmTrajectory cpm(config);
    const double periodS = cpm.period();
    for (double delayS : {0.0, 1.4e-3, 37.3e-3, 250e-3}) {
        const Signals s = sample(
            cpm.duration(), [&](double t) { return cpm.evaluate(t).positionDeg; },
            [&](double t) { return cpm.evaluate(t - delayS).positionDeg; });
        const RunMetrics m = compute(s, periodS);
        ASSERT_EQ(m.cycles.size(), 8u) << delayS;
        EXPECT_NEAR(m.whole.phaseLagDeg, lagDegOf(delayS, periodS), 0.05) << delayS;
        for (const TrackingMetrics& c : m.cycles) {
            EXPECT_NEAR(c.phaseLagDeg, lagDegOf(delayS, periodS), 0.05)
                << delayS << " " << c.cycleIndex;
            EXPECT_NEAR(c.peakToPeakErrorPct, 0.0, 0.01) << delayS << " " << c.cycleIndex;
        }
    }
}

}  // namespace
// --- TrackingMetricsStream: the same figures, sample by sample, in bounded memory ----------

RunMetrics streamed(const Signals& s, double periodS = kPeriodS, double analysisStartS = 0.0,
                    std::size_t* maxRetained = nullptr) {
    TrackingMetricsStream stream(periodS, analysisStartS);
    std::size_t most = 0;
    for (std::size_t i = 0; i < s.t.size(); ++i) {
        stream.add(s.t[i], s.ref[i], s.out[i]);
        most = std::max(most, stream.retainedSampleCount());
    }
    if (maxRetained != nullptr) {
        *maxRetained = most;
    }
    return stream.finish();
}

void expectSameFigures(const TrackingMetrics& a, const TrackingMetrics& b) {
    const auto same = [](double x, double y) { return (std::isnan(x) && std::isnan(y)) || x == y; };
    EXPECT_TRUE(same(a.peakToPeakErrorPct, b.peakToPeakErrorPct));
    EXPECT_TRUE(same(a.peakToPeakErrorSignedPct, b.peakToPeakErrorSignedPct));
    EXPECT_TRUE(same(a.phaseLagDeg, b.phaseLagDeg));
    EXPECT_TRUE(same(a.phaseLagMs, b.phaseLagMs));
    EXPECT_TRUE(same(a.rmsErrorDeg, b.rmsErrorDeg));
    EXPECT_TRUE(same(a.maxAbsErrorDeg, b.maxAbsErrorDeg));
    EXPECT_EQ(a.tStartS, b.tStartS);
    EXPECT_EQ(a.tEndS, b.tEndS);
    EXPECT_EQ(a.cycleIndex, b.cycleIndex);
    EXPECT_EQ(a.sampleCount, b.sampleCount);
}

void expectSameRun(const RunMetrics& a, const RunMetrics& b) {
    expectSameFigures(a.whole, b.whole);
    expectSameFigures(a.wholeMean, b.wholeMean);
    EXPECT_EQ(a.analysedCycleCount, b.analysedCycleCount);
    ASSERT_EQ(a.cycles.size(), b.cycles.size());
    for (std::size_t i = 0; i < a.cycles.size(); ++i) {
        SCOPED_TRACE(i);
        expectSameFigures(a.cycles[i], b.cycles[i]);
    }
}

TEST(TrackingMetricsStream, GivesTheBatchFiguresBitForBit) {
    const Signals s = delayedSine(31.0, 7e-3, 0.98);
    expectSameRun(streamed(s), compute(s));
    expectSameRun(streamed(s, kPeriodS, 10.0), compute(s, kPeriodS, 10.0));
    expectSameRun(streamed(s, 2.5, 0.0), compute(s, 2.5, 0.0));
}

TEST(TrackingMetricsStream, GivesTheBatchFiguresOnNaNsShortRunsAndLateStarts) {
    Signals nans = delayedSine(15.0, 5e-3, 0.99);
    for (std::size_t i = 0; i < nans.t.size(); i += 97) {
        nans.out[i] = kNaN;
    }
    expectSameRun(streamed(nans), compute(nans));
    const Signals shortRun = delayedSine(3.0, 5e-3, 0.99);  // less than a period: fallback
    expectSameRun(streamed(shortRun), compute(shortRun));
    const Signals s = delayedSine(23.0, 5e-3, 0.99);  // no complete cycle after 19 s: fallback
    expectSameRun(streamed(s, kPeriodS, 19.0), compute(s, kPeriodS, 19.0));
}

TEST(TrackingMetricsStream, GivesTheBatchFiguresOnNonUniformSteps) {
    std::mt19937 rng(11u);
    std::uniform_real_distribution<double> step(0.5e-3, 1.5e-3);
    Signals s;
    for (double t = 0.0; t < 20.0; t += step(rng)) {
        s.t.push_back(t);
        s.ref.push_back(sineDeg(t));
        s.out.push_back(0.99 * sineDeg(t - 5e-3));
    }
    expectSameRun(streamed(s), compute(s));
}

TEST(TrackingMetricsStream, RetainsAboutOnePeriodWhateverTheDuration) {
    std::size_t retainedShort = 0;
    std::size_t retainedLong = 0;
    const Signals shorter = delayedSine(20.0, 5e-3, 0.99);
    const Signals longer = delayedSine(200.0, 5e-3, 0.99);
    expectSameRun(streamed(shorter, kPeriodS, 0.0, &retainedShort), compute(shorter));
    expectSameRun(streamed(longer, kPeriodS, 0.0, &retainedLong), compute(longer));
    // One 5 s period at 1 kHz plus the peak fit's margins and the batched erase.
    EXPECT_LE(retainedLong, 2u * 5000u + 2048u);
    EXPECT_EQ(retainedLong, retainedShort);
}

TEST(TrackingMetricsStream, BoundsTheFallbackWindow) {
    // metrics_start_s past the data's last complete cycle: nothing is ever analysed, and the
    // samples kept for the fallback window stay at the given limit.
    const Signals s = delayedSine(60.0, 5e-3, 0.99);
    TrackingMetricsStream stream(kPeriodS, 1000.0, 12000);
    std::size_t most = 0;
    for (std::size_t i = 0; i < s.t.size(); ++i) {
        stream.add(s.t[i], s.ref[i], s.out[i]);
        most = std::max(most, stream.retainedSampleCount());
    }
    EXPECT_LE(most, 2u * 12000u + 2048u);
    const RunMetrics m = stream.finish();
    EXPECT_EQ(m.analysedCycleCount, 0);
}

TEST(TrackingMetricsStream, RejectsInvalidInput) {
    EXPECT_THROW(TrackingMetricsStream(0.0, 0.0), std::invalid_argument);
    EXPECT_THROW(TrackingMetricsStream(kPeriodS, kNaN), std::invalid_argument);
    TrackingMetricsStream empty(kPeriodS, 0.0);
    EXPECT_THROW(empty.finish(), std::invalid_argument);
    TrackingMetricsStream decreasing(kPeriodS, 0.0);
    decreasing.add(1.0, 0.0, 0.0);
    EXPECT_THROW(decreasing.add(0.5, 0.0, 0.0), std::invalid_argument);
    EXPECT_THROW(decreasing.add(kNaN, 0.0, 0.0), std::invalid_argument);
    TrackingMetricsStream allNaN(kPeriodS, 0.0);
    allNaN.add(0.0, 1.0, kNaN);
    allNaN.add(0.001, 1.0, kNaN);
    EXPECT_THROW(allNaN.finish(), std::invalid_argument);
}

}  // namespace softcpm
