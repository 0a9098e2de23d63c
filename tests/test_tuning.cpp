// Tuning with margins (issue 9, item 3): the loop model's margins on loops with a known answer,
// the tuning rule meets its targets, and the predicted gain margin holds on the simulator
// (the tuned PID is stable on the plant, the same PID beyond its predicted gain margin is not).
#include <gtest/gtest.h>

#include <cmath>

#include "core/LoopModel.h"
#include "core/PidController.h"
#include "core/SineTrajectory.h"
#include "devices/ClosedLoop.h"
#include "devices/IdentificationRun.h"
#include "devices/SimulatedJointDevice.h"
#include "sim/PlantParameters.h"

using namespace softcpm;

namespace {

TEST(LoopModel, IntegratorLoopHasItsTextbookCrossoverAndPhaseMargin) {
    // L ~ kd*b/s with negligible lags: crossover at kd*b rad/s, 90 deg of phase margin.
    LoopPlant p;
    p.gainDegPerS2PerBar = 1000.0;
    p.dampingPerS = 0.0;
    p.springPerS2 = 0.0;
    p.valveTimeConstantS = 1e-5;
    p.valveDeadTimeS = 0.0;
    p.samplePeriodS = 1e-6;
    const LinearController c = linearisePid(0.0, 0.0, 2.0 * M_PI * 10.0 / 1000.0, 5000.0);
    const LoopMargins m = loopMargins(p, c);
    EXPECT_NEAR(m.crossoverHz, 10.0, 0.1);
    EXPECT_NEAR(m.phaseMarginDeg, 90.0, 1.0);
    EXPECT_GT(m.gainMarginDb, 20.0);
    // A pure delay D takes omega_c*D of phase: 10 ms at 10 Hz is 36 deg.
    p.valveDeadTimeS = 0.01;
    EXPECT_NEAR(loopMargins(p, c).phaseMarginDeg, 90.0 - 36.0, 1.0);
}

LoopPlant referenceLoop(double tau = 0.025, double dead = 0.001) {
    LoopPlant p;
    p.gainDegPerS2PerBar = 3327.0;
    p.dampingPerS = -5.0;
    p.springPerS2 = -160.0;
    p.valveTimeConstantS = tau;
    p.valveDeadTimeS = dead;
    return p;
}

TEST(Tuning, EveryControllerMeetsTheTargetsAndSlowerValvesGetALowerCrossover) {
    const TuningTargets targets;
    const auto fast = tuneControllers(referenceLoop(0.010, 0.001), targets);
    const auto slow = tuneControllers(referenceLoop(0.050, 0.008), targets);
    ASSERT_EQ(fast.size(), 3U);
    for (std::size_t i = 0; i < 3; ++i) {
        for (const auto* g : {&fast[i], &slow[i]}) {
            EXPECT_GE(g->margins.phaseMarginDeg, 35.0) << g->kind;
            EXPECT_GE(g->margins.gainMarginDb, 6.0) << g->kind;
            EXPECT_GT(g->margins.crossoverHz, 0.2) << g->kind;
        }
        EXPECT_GT(fast[i].margins.crossoverHz, slow[i].margins.crossoverHz) << fast[i].kind;
    }
    EXPECT_EQ(fast[0].kind, "ASTFC");
    // Stricter targets give slower gains.
    TuningTargets strict;
    strict.minPhaseMarginDeg = 60.0;
    const auto calm = tuneControllers(referenceLoop(), strict);
    const auto normal = tuneControllers(referenceLoop(), targets);
    EXPECT_LT(calm[1].margins.crossoverHz, normal[1].margins.crossoverHz);
}

TEST(Tuning, CancelReturnsNothing) {
    int calls = 0;
    const auto gains =
        tuneControllers(referenceLoop(), TuningTargets{}, [&](double) { return ++calls < 10; });
    EXPECT_TRUE(gains.empty());
    EXPECT_EQ(calls, 10);
}

TEST(Tuning, RefusesAPlantWithoutGain) {
    LoopPlant p = referenceLoop();
    p.gainDegPerS2PerBar = 0.0;
    EXPECT_THROW(tuneControllers(p, TuningTargets{}), std::invalid_argument);
}

/// RMS tracking error of a PID on the simulated plant, after the first 3 s.
double pidRmsError(const PlantParameters& plant, const LinearController& c, double scale) {
    SimulatedJointConfig joint;
    joint.plant = plant;
    SineTrajectoryConfig wave;
    wave.amplitudeDeg = 10.0;
    wave.frequencyHz = 0.2;
    wave.durationS = 15.0;
    wave.rampInS = 2.0;
    const SineTrajectory trajectory(wave);
    SimulatedJointDevice device(joint);
    std::string error;
    EXPECT_TRUE(device.configure(&error) && device.activate(&error)) << error;
    PidController pid;
    EXPECT_EQ(pid.setParameter("kp_bar_per_deg", scale * c.kpBarPerDeg), "");
    EXPECT_EQ(pid.setParameter("ki_bar_per_deg_s", scale * c.kiBarPerDegS), "");
    EXPECT_EQ(pid.setParameter("kd_bar_s_per_deg", scale * c.kdBarSPerDeg), "");
    const ClosedLoopRun run = runClosedLoop(pid, trajectory, device, 15.0, ClosedLoopOptions{});
    double sum = 0.0;
    int n = 0;
    for (const ClosedLoopSample& s : run.samples) {
        if (s.timeS >= 3.0) {
            sum += s.errorDeg * s.errorDeg;
            ++n;
        }
    }
    return std::sqrt(sum / n);
}

TEST(Tuning, PredictedGainMarginHoldsOnTheSimulator) {
    // Identify the reference plant, tune on the identified model, then check on the plant.
    const PlantParameters plant = referencePlantParameters();
    SimulatedJointConfig sc;
    sc.plant = plant;
    SimulatedJointDevice sim(sc);
    std::string error;
    ASSERT_TRUE(sim.configure(&error) && sim.activate(&error)) << error;
    const IdentificationRunOutcome o = runIdentification(sim, IdentificationRunConfig{});
    ASSERT_EQ(o.status, IdentificationStatus::Identified) << o.message;
    const auto gains = tuneControllers(loopPlantFrom(o.result.model), TuningTargets{});
    const TunedGains& pid = gains[1];
    ASSERT_EQ(pid.kind, "PID");
    const double edge = std::pow(10.0, pid.margins.gainMarginDb / 20.0);
    const double nominal = pidRmsError(plant, pid.linear, 1.0);
    const double inside = pidRmsError(plant, pid.linear, 0.7 * edge);
    const double beyond = pidRmsError(plant, pid.linear, 1.4 * edge);
    std::printf(
        "PID GM %.1f dB (x%.2f), PM %.1f deg at %.2f Hz: RMS error %.3f deg nominal, "
        "%.3f at 0.7x the edge, %.3f at 1.4x\n",
        pid.margins.gainMarginDb, edge, pid.margins.phaseMarginDeg, pid.margins.crossoverHz,
        nominal, inside, beyond);
    // Bounded at the tuned gains and well inside the predicted edge; beyond it, the loop rings
    // (the valves' limits turn the instability into a large oscillation).
    EXPECT_LT(nominal, 2.0);
    EXPECT_LT(inside, 1.0);
    EXPECT_GT(beyond, 5.0 * inside);
}

}  // namespace
