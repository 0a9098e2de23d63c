// Closed-loop tests: the controllers of core/ against the simulated joint of sim/.
#include <gtest/gtest.h>

#include <cmath>

#include "app/PaperReproduction.h"
#include "app/ScenarioRunner.h"
#include "core/AstfcController.h"
#include "core/CpmTrajectory.h"
#include "core/SineTrajectory.h"
#include "devices/ClosedLoop.h"
#include "devices/SimulatedJointDevice.h"

using namespace softcpm;

TEST(ClosedLoop, AstfcMeetsTheTargetsWithoutDisturbance) {
    const RunResult r = runScenario(paperScenario("ASTFC", false));
    ASSERT_TRUE(r.run.deviceOk);
    EXPECT_EQ(r.metrics.analysedCycleCount, 12 - kPaperLearningCycles);
    EXPECT_LE(r.metrics.whole.peakToPeakErrorPct, 0.5);
    EXPECT_LE(std::abs(r.metrics.whole.phaseLagDeg), 0.1);
}

TEST(ClosedLoop, AstfcMeetsTheTargetsUnderThePaperDisturbance) {
    const RunResult r = runScenario(paperScenario("ASTFC", true));
    ASSERT_TRUE(r.run.deviceOk);
    EXPECT_LE(r.metrics.whole.peakToPeakErrorPct, 0.5);
    EXPECT_LE(std::abs(r.metrics.whole.phaseLagDeg), 0.1);
}

TEST(ClosedLoop, AstfcIsAtLeastTwiceAsGoodAsFsmcUnderDisturbance) {
    const RunResult astfc = runScenario(paperScenario("ASTFC", true));
    const RunResult fsmc = runScenario(paperScenario("FSMC", true));
    EXPECT_LE(2.0 * astfc.metrics.whole.peakToPeakErrorPct, fsmc.metrics.whole.peakToPeakErrorPct);
    EXPECT_LE(2.0 * std::abs(astfc.metrics.whole.phaseLagDeg),
              std::abs(fsmc.metrics.whole.phaseLagDeg));
    EXPECT_LE(2.0 * astfc.metrics.whole.rmsErrorDeg, fsmc.metrics.whole.rmsErrorDeg);
}

TEST(ClosedLoop, LearningReducesTheErrorCycleOverCycle) {
    const RunResult r = runScenario(paperScenario("ASTFC", false));
    ASSERT_GE(r.metrics.cycles.size(), 12u);
    EXPECT_LT(r.metrics.cycles.back().rmsErrorDeg, 0.5 * r.metrics.cycles.front().rmsErrorDeg);
}

TEST(ClosedLoop, SameSeedSameRunDifferentSeedDifferentNoise) {
    Scenario s = paperScenario("ASTFC", true);
    s.durationS = 5.0;
    s.sine.durationS = 5.0;
    s.metricsStartS = 0.0;
    s.disturbance.kind = DisturbanceKind::Random;
    const RunResult a = runScenario(s);
    const RunResult b = runScenario(s);
    ASSERT_EQ(a.run.samples.size(), b.run.samples.size());
    for (std::size_t i = 0; i < a.run.samples.size(); ++i) {
        ASSERT_EQ(a.run.samples[i].angleDeg, b.run.samples[i].angleDeg) << i;
        ASSERT_EQ(a.run.samples[i].controlBar, b.run.samples[i].controlBar) << i;
    }
    s.seed += 1;
    const RunResult c = runScenario(s);
    int differing = 0;
    for (std::size_t i = 0; i < a.run.samples.size(); ++i) {
        differing += a.run.samples[i].angleDeg != c.run.samples[i].angleDeg ? 1 : 0;
    }
    EXPECT_GT(differing, 1000);
}

/// One plant change of the robustness sweep.
struct PlantChange {
    const char* parameter;
    double factor;
};

class RobustnessSweep : public ::testing::TestWithParam<PlantChange> {};

TEST_P(RobustnessSweep, SameGainsStayBoundedWhenThePlantChangesBy30Percent) {
    const PlantChange change = GetParam();
    SimulatedJointConfig joint;
    const double nominal = plantParameter(joint.plant, change.parameter);
    std::string error;
    ASSERT_TRUE(setPlantParameter(joint.plant, change.parameter, nominal * change.factor, &error))
        << error;
    joint.disturbance.kind = DisturbanceKind::Paper;
    joint.seed = 7;

    SineTrajectoryConfig wave;
    wave.amplitudeDeg = 30.0;
    wave.frequencyHz = 0.2;
    wave.durationS = 60.0;
    SineTrajectory trajectory(wave);
    joint.initialAngleDeg = trajectory.evaluate(0.0).positionDeg;
    SimulatedJointDevice device(joint);
    ASSERT_TRUE(device.configure(&error) && device.activate(&error)) << error;

    AstfcController astfc;
    ClosedLoopOptions options;
    ClosedLoopStepper stepper(astfc, trajectory, device, options);
    ClosedLoopSample sample;
    double maxWeightNorm = 0.0;
    double maxErrorLate = 0.0;
    double maxErrorEarly = 0.0;
    for (int k = 0; k < 60000; ++k) {
        ASSERT_TRUE(stepper.tick(sample));
        ASSERT_TRUE(std::isfinite(sample.controlBar) && std::isfinite(sample.angleDeg)) << k;
        maxWeightNorm = std::max(maxWeightNorm, astfc.diagnostics().faWeightNorm);
        const double e = std::abs(sample.errorDeg);
        (sample.timeS < 30.0 ? maxErrorEarly : maxErrorLate) =
            std::max(sample.timeS < 30.0 ? maxErrorEarly : maxErrorLate, e);
    }
    EXPECT_LE(maxWeightNorm, astfc.params().faWeightLimitDegPerS2 + 1e-9);
    EXPECT_LT(maxErrorLate, 4.0) << change.parameter << " x" << change.factor;
    // No divergence: the second half is no worse than the first (learning or steady).
    EXPECT_LE(maxErrorLate, maxErrorEarly * 1.2 + 0.2) << change.parameter << " x" << change.factor;
}

INSTANTIATE_TEST_SUITE_P(
    PlusMinus30Percent, RobustnessSweep,
    ::testing::Values(PlantChange{"link_mass_kg", 0.7}, PlantChange{"link_mass_kg", 1.3},
                      PlantChange{"viscous_friction_nm_s_per_rad", 0.7},
                      PlantChange{"viscous_friction_nm_s_per_rad", 1.3},
                      PlantChange{"coulomb_friction_nm", 0.7},
                      PlantChange{"coulomb_friction_nm", 1.3},
                      PlantChange{"valve_time_constant_s", 0.7},
                      PlantChange{"valve_time_constant_s", 1.3},
                      // Muscle force scales with the bladder area: r0 * sqrt(factor).
                      PlantChange{"muscle_inner_radius_m", 0.83666},
                      PlantChange{"muscle_inner_radius_m", 1.14018}),
    [](const ::testing::TestParamInfo<PlantChange>& info) {
        std::string name =
            std::string(info.param.parameter) + (info.param.factor < 1.0 ? "_minus" : "_plus");
        return name;
    });

TEST(ClosedLoop, TenMinutesOfContinuousCpmStayBounded) {
    CpmTrajectoryConfig cpm;
    cpm.lowerDeg = -30.0;
    cpm.upperDeg = 30.0;
    cpm.speedDegPerS = 15.0;
    cpm.accelerationDegPerS2 = 30.0;
    cpm.pauseLowerS = 2.0;
    cpm.pauseUpperS = 2.0;
    cpm.cycles = 0;
    cpm.durationS = 600.0;
    cpm.warmupCycles = 3;
    CpmTrajectory trajectory(cpm);

    SimulatedJointConfig joint;
    joint.disturbance.kind = DisturbanceKind::Random;
    joint.initialAngleDeg = trajectory.evaluate(0.0).positionDeg;
    SimulatedJointDevice device(joint);
    std::string error;
    ASSERT_TRUE(device.configure(&error) && device.activate(&error)) << error;
    AstfcController astfc;
    ClosedLoopStepper stepper(astfc, trajectory, device, ClosedLoopOptions{});
    ClosedLoopSample sample;
    double maxError = 0.0;
    double maxCommand = 0.0;
    const auto ticks = static_cast<int>(trajectory.duration() * 1000.0);
    for (int k = 0; k < ticks; ++k) {
        ASSERT_TRUE(stepper.tick(sample));
        ASSERT_TRUE(std::isfinite(sample.controlBar)) << k;
        if (sample.timeS > 120.0) {
            maxError = std::max(maxError, std::abs(sample.errorDeg));
        }
        maxCommand = std::max(maxCommand, std::abs(sample.controlBar));
    }
    EXPECT_GE(trajectory.duration(), 600.0);
    EXPECT_LT(maxError, 2.0);
    EXPECT_LE(maxCommand, 2.94 + 1e-12);
    EXPECT_LE(astfc.faWeights().norm(), astfc.params().faWeightLimitDegPerS2 + 1e-9);
    for (double c : astfc.fuzzyConsequents()) {
        EXPECT_LE(std::abs(c), astfc.params().fuzzyConsequentLimitDegPerS2 + 1e-9);
    }
}

TEST(ClosedLoop, StreamedRunGivesTheSamplesAndMetricsOfTheStoredRun) {
    Scenario s = paperScenario("ASTFC", true);
    s.durationS = 22.0;
    s.sine.durationS = 22.0;
    s.metricsStartS = 5.0;
    const RunResult stored = runScenario(s);
    std::vector<ClosedLoopSample> samples;
    const StreamedRunResult streamed = streamScenario(s, [&](const ClosedLoopSample& sample) {
        samples.push_back(sample);
        return true;
    });
    EXPECT_TRUE(streamed.end.deviceOk);
    EXPECT_TRUE(streamed.end.error.empty());
    ASSERT_EQ(streamed.end.sampleCount, static_cast<long long>(stored.run.samples.size()));
    ASSERT_EQ(samples.size(), stored.run.samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
        ASSERT_EQ(samples[i].angleDeg, stored.run.samples[i].angleDeg) << i;
        ASSERT_EQ(samples[i].controlBar, stored.run.samples[i].controlBar) << i;
    }
    ASSERT_EQ(streamed.metrics.cycles.size(), stored.metrics.cycles.size());
    EXPECT_EQ(streamed.metrics.analysedCycleCount, stored.metrics.analysedCycleCount);
    EXPECT_EQ(streamed.metrics.whole.peakToPeakErrorPct, stored.metrics.whole.peakToPeakErrorPct);
    EXPECT_EQ(streamed.metrics.whole.phaseLagDeg, stored.metrics.whole.phaseLagDeg);
    EXPECT_EQ(streamed.metrics.whole.rmsErrorDeg, stored.metrics.whole.rmsErrorDeg);
    EXPECT_EQ(streamed.metrics.wholeMean.phaseLagDeg, stored.metrics.wholeMean.phaseLagDeg);
}

TEST(ClosedLoop, StreamedRunKeepsNoMoreSamplesForALongerRun) {
    // What the run holds does not grow with its duration: the same at 20 s and at 120 s.
    const auto retained = [](double durationS) {
        Scenario s = paperScenario("ASTFC", false);
        s.durationS = durationS;
        s.sine.durationS = durationS;
        s.metricsStartS = 0.0;
        long long seen = 0;
        const StreamedRunResult r = streamScenario(s, [&](const ClosedLoopSample&) {
            ++seen;
            return true;
        });
        EXPECT_EQ(seen, r.end.sampleCount);
        return r.maxRetainedSamples;
    };
    const std::size_t shortRun = retained(20.0);
    const std::size_t longRun = retained(120.0);
    EXPECT_EQ(longRun, shortRun);
    EXPECT_LE(longRun, 2u * 5000u + 2048u);  // one 5 s period at 1 kHz and margins
}

TEST(ClosedLoop, StreamedRunStopsWhenItsSinkRefuses) {
    Scenario s = paperScenario("ASTFC", false);
    long long seen = 0;
    const StreamedRunResult r =
        streamScenario(s, [&](const ClosedLoopSample&) { return ++seen < 1500; });
    EXPECT_EQ(r.end.sampleCount, 1500);
    EXPECT_TRUE(r.end.deviceOk);
    EXPECT_FALSE(r.end.error.empty());
}
