// Identification (issue 9, item 1): the excitation plan, the estimators on synthetic data with
// a known answer, and whole runs through the ControlEngine on simulated plants whose truth is
// known from their parameters (valve time constant and dead time, b from
// nominalControlGainDegPerS2PerBar).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <ostream>
#include <random>

#include "core/Identification.h"
#include "core/IdentificationController.h"
#include "core/IdentificationPlan.h"
#include "devices/FaultInjectingDevice.h"
#include "devices/IdentificationRun.h"
#include "devices/SimulatedJointDevice.h"
#include "sim/PlantParameters.h"

using namespace softcpm;

namespace {

TEST(IdentificationPlan, LaysOutEveryAngleThenASweepAndEndsWhereItBegan) {
    const IdentificationPlan plan(IdentificationPlanConfig{});
    int excitations = 0;
    bool down = false;
    bool up = false;
    for (const IdentificationSegment& s : plan.segments()) {
        excitations += s.phase == IdentificationPhase::Excite ? 1 : 0;
        down = down || s.phase == IdentificationPhase::SweepDown;
        up = up || s.phase == IdentificationPhase::SweepUp;
    }
    EXPECT_EQ(excitations, 3);
    EXPECT_TRUE(down && up);
    EXPECT_LE(plan.durationS(), 50.0);  // with checks, approach and finishing within 60 s
    // The set-point is continuous and the excitation bounded by its amplitude.
    double previous = plan.at(0.0).setpointDeg;
    double maxExcitation = 0.0;
    for (double t = 0.0; t < plan.durationS() + 1.0; t += 0.001) {
        const IdentificationPoint p = plan.at(t);
        EXPECT_LT(std::abs(p.setpointDeg - previous), 0.02) << "at " << t << " s";
        previous = p.setpointDeg;
        maxExcitation = std::max(maxExcitation, std::abs(p.excitationBar));
        if (p.phase != IdentificationPhase::Excite) {
            EXPECT_EQ(p.excitationBar, 0.0);
        }
    }
    EXPECT_DOUBLE_EQ(maxExcitation, 0.45);  // the most; the controller scales it down
    EXPECT_DOUBLE_EQ(plan.at(plan.durationS() + 5.0).setpointDeg, 0.0);
    EXPECT_DOUBLE_EQ(plan.at(0.0).setpointDeg, 0.0);
}

TEST(IdentificationPlan, RefusesBadConfigurationsNamingTheField) {
    IdentificationPlanConfig c;
    c.anglesDeg = {0.0, 10.0};
    EXPECT_NE(c.validate().find("angles_deg"), std::string::npos);
    c.anglesDeg = {10.0, 0.0, -10.0};
    EXPECT_NE(c.validate().find("ascend"), std::string::npos);
    c = {};
    c.prbsAmplitudeBar = 2.0;
    EXPECT_NE(c.validate().find("prbs_amplitude_bar"), std::string::npos);
    EXPECT_THROW(IdentificationPlan{c}, std::invalid_argument);
    c = {};
    c.prbsStartFraction = 0.0;
    EXPECT_EQ(c.validate(), "'prbs_start_fraction' must be between 0.01 and 1 (got 0)");
    c = {};
    c.targetSpeedDegPerS = 45.0;
    EXPECT_EQ(c.validate(), "'target_speed_deg_per_s' must be between 1 and 30 deg/s (got 45)");
}

/// First-order lag with a fractional dead time, simulated finely (100 substeps a sample) so the
/// estimator's exact discretisation is checked against an independent integration.
void synthesiseValve(double tau, double dead, double noise, std::vector<double>& u,
                     std::vector<double>& y) {
    const double h = 0.001;
    const int n = 4000;
    std::mt19937_64 rng(7);
    std::normal_distribution<double> normal;
    u.assign(n, 3.0);
    for (int k = 200; k < n; ++k) {
        u[k] = 3.0 + ((k / 10 + (k / 37) % 3) % 2 == 0 ? 0.15 : -0.15);
    }
    y.assign(n, 3.0);
    double p = 3.0;
    const int sub = 100;
    for (int k = 0; k + 1 < n; ++k) {
        y[k] = p + noise * normal(rng);
        for (int j = 0; j < sub; ++j) {
            const double t = (k + (j + 0.5) / sub) * h - dead;
            const int idx = std::max(0, static_cast<int>(std::floor(t / h)));
            p += (u[idx] - p) * (1.0 - std::exp(-h / sub / tau));
        }
    }
    y[n - 1] = p;
}

TEST(ValveFit, RecoversTimeConstantAndFractionalDeadTime) {
    for (const auto& [tau, dead] :
         {std::pair{0.010, 0.0013}, std::pair{0.025, 0.001}, std::pair{0.050, 0.0075}}) {
        std::vector<double> u, y;
        synthesiseValve(tau, dead, 0.005, u, y);
        const ValveFit fit = fitValve(u, y, 300, 2900, 4000, 0.001);
        EXPECT_NEAR(fit.timeConstantS, tau, 0.03 * tau) << tau;
        EXPECT_NEAR(fit.deadTimeS, dead, 0.1e-3) << dead;
        EXPECT_NEAR(fit.gain, 1.0, 0.02);
        EXPECT_GT(fit.vafPercent, 80.0);
    }
}

TEST(ValveFit, NoiseOnlyGivesALowVaf) {
    std::vector<double> u(4000, 3.0), y(4000);
    std::mt19937_64 rng(3);
    std::normal_distribution<double> normal;
    for (std::size_t k = 0; k < u.size(); ++k) {
        u[k] += k % 20 < 10 ? 0.1 : -0.1;
        y[k] = 3.0 + 0.1 * normal(rng);
    }
    EXPECT_LT(fitValve(u, y, 300, 2900, 4000, 0.001).vafPercent, 50.0);
}

TEST(ControlGainFit, RecoversBOfAKnownSecondOrderSystem) {
    // x'' = b*dp - 8*x' - 40*x - 30*tanh(x'/2): b = 2000 deg/s^2/bar, driven by a PRBS.
    const double h = 0.001;
    const int n = 5000;
    std::vector<double> x(n, 0.0), dp(n, 0.0);
    std::mt19937_64 rng(5);
    std::normal_distribution<double> normal;
    double pos = 0.0, vel = 0.0, level = 0.1;
    for (int k = 0; k < n; ++k) {
        if (k % 10 == 0) {
            level = (rng() & 1U) != 0U ? 0.1 : -0.1;
        }
        dp[k] = level;
        x[k] = pos + 0.005 * normal(rng);
        for (int j = 0; j < 10; ++j) {
            const double acc = 2000.0 * level - 8.0 * vel - 40.0 * pos - 30.0 * std::tanh(vel / 2);
            vel += acc * h / 10;
            pos += vel * h / 10;
        }
    }
    const ControlGainFit fit = fitControlGain(x, dp, 0, 3500, 5000, h);
    EXPECT_NEAR(fit.gain.value, 2000.0, 0.05 * 2000.0);
    EXPECT_GT(fit.gain.uncertainty, 0.0);
    EXPECT_LT(fit.gain.uncertainty, 0.05 * 2000.0);
    EXPECT_GT(fit.vafPercent, 90.0);
}

TEST(ControlGainFit, IgnoresTheSamplesWhereStictionHoldsTheJoint) {
    // x'' = b*dp - 3*x' - 150*x - F*sign(x') while sliding; stuck while |b*dp - 150*x| stays
    // below the static friction F. A slow PRBS lets the joint stick for part of its bits, as
    // a rough joint does: a fit over every sample would read the stuck parts as b = 0.
    const double h = 0.001;
    const double b = 2500.0;
    const double friction = 160.0;
    const int n = 8000;
    std::vector<double> x(n, 0.0), dp(n, 0.0);
    std::mt19937_64 rng(11);
    std::normal_distribution<double> normal;
    double pos = 0.0, vel = 0.0, level = 0.1;
    int stuck = 0;
    for (int k = 0; k < n; ++k) {
        if (k % 150 == 0) {
            level = (rng() & 1U) != 0U ? 0.1 : -0.1;
        }
        dp[k] = level + 0.002 * normal(rng);  // measured pressures are noisy too
        x[k] = pos + 0.003 * normal(rng);
        for (int j = 0; j < 10; ++j) {
            const double drive = b * level - 150.0 * pos;
            if (vel == 0.0 && std::abs(drive) <= friction) {
                continue;  // stiction
            }
            const double direction = vel != 0.0 ? (vel > 0 ? 1.0 : -1.0) : (drive > 0 ? 1.0 : -1.0);
            const double next = vel + (drive - 3.0 * vel - friction * direction) * h / 10;
            vel = (next > 0) != (vel > 0) && vel != 0.0 ? 0.0 : next;  // friction stops it
            pos += vel * h / 10;
        }
        stuck += vel == 0.0 ? 1 : 0;
    }
    ASSERT_GT(stuck, n / 10) << "the synthetic joint must stick for part of the record";
    FitTrace trace;
    const ControlGainFit fit = fitControlGain(x, dp, 0, 5600, 8000, h, &trace);
    EXPECT_NEAR(fit.gain.value, b, 0.05 * b);
    EXPECT_NEAR(fit.dampingPerS, -3.0, 1.5);
    EXPECT_GT(fit.vafPercent, 90.0);
    EXPECT_LT(fit.slidingPercent, 90.0);
    EXPECT_GT(fit.slidingPercent, 20.0);
    // The trace holds the sliding samples only, the fitted ones first.
    EXPECT_EQ(trace.timeS.size(), trace.model.size());
    EXPECT_LT(trace.timeS.size(), std::size_t(n));
    EXPECT_GT(trace.heldOutFrom, 0U);
    EXPECT_LT(trace.heldOutFrom, trace.timeS.size());
}

TEST(ControlGainFit, AJointThatNeverSlidesGivesNoGain) {
    const double h = 0.001;
    std::vector<double> x(4000, 1.0), dp(4000, 0.0);
    for (std::size_t k = 0; k < dp.size(); ++k) {
        dp[k] = k % 60 < 30 ? 0.05 : -0.05;
    }
    const ControlGainFit fit = fitControlGain(x, dp, 0, 2800, 4000, h);
    EXPECT_FALSE(std::isfinite(fit.gain.value));
    EXPECT_EQ(fit.slidingPercent, 0.0);
    EXPECT_EQ(fit.vafPercent, 0.0);
}

TEST(IdentificationController, TheExcitationLevelRisesOnAStuckJointAndFallsOnAFastOne) {
    // Driven open loop: the angle is whatever the test says, the plan's first excitation
    // (at 0 deg) starts after its 1 s settle. Stuck joint: the level climbs from 10 % of the
    // 0.45 bar to all of it, by at most e^2 per second. Then the joint swings fast (RMS
    // 140 deg/s): the level falls, by at most e per second.
    IdentificationController c(IdentificationPlanConfig{});
    ControllerContext context;
    c.configure(context);
    const IdentificationPlan& plan = c.plan();
    const IdentificationSegment* excite = nullptr;
    for (const IdentificationSegment& s : plan.segments()) {
        if (s.phase == IdentificationPhase::Excite) {
            excite = &s;
            break;
        }
    }
    ASSERT_NE(excite, nullptr);
    ControlInput in;
    auto runUntil = [&](double endS, auto angleAt) {
        for (; in.timeS < endS; in.timeS += in.dtS) {
            in.angleDeg = angleAt(in.timeS);
            c.update(in);
        }
    };
    const double start = excite->startS;
    runUntil(start + 0.001, [](double) { return 0.0; });
    EXPECT_NEAR(c.excitationLevelBar(), 0.045, 0.002);
    // The speed average starts at the target and needs about 0.2 s to leave the dead band.
    runUntil(start + 1.0, [](double) { return 0.0; });
    EXPECT_GT(c.excitationLevelBar(), 0.045 * std::exp(1.0));
    EXPECT_LT(c.excitationLevelBar(), 0.045 * std::exp(2.0 * 1.0));  // at most e^2 per second
    runUntil(start + 2.9, [](double) { return 0.0; });
    EXPECT_DOUBLE_EQ(c.excitationLevelBar(), 0.45);
    const double top = c.excitationLevelBar();
    runUntil(start + 3.9, [](double t) { return 2.0 * std::sin(2.0 * M_PI * 16.0 * t); });
    EXPECT_LT(c.excitationLevelBar(), 0.7 * top);                    // falling
    EXPECT_GT(c.excitationLevelBar(), top * std::exp(-1.0) * 0.99);  // at most e per second
}

TEST(IdentificationController, HoldingLoopIsStableOnTheFamilysLowestControlGain) {
    // Without the valve, b*(kd s^2 + kp s + ki)/s^3 closes stably only for b > ki/(kp*kd)
    // (Routh). The family's lowest b is about 2000 deg/s^2/bar; keep a factor of two.
    const PidParams p = IdentificationController::holdingPidDefaults();
    EXPECT_LT(p.kiBarPerDegS / (p.kpBarPerDeg * p.kdBarSPerDeg), 1000.0);
}

/// A plant of the test family: the reference with some parameters changed.
struct FamilyPlant {
    const char* name;
    std::vector<std::pair<const char*, double>> changes;
};

PlantParameters makePlant(const FamilyPlant& f) {
    PlantParameters p = referencePlantParameters();
    for (const auto& [name, value] : f.changes) {
        std::string error;
        EXPECT_TRUE(setPlantParameter(p, name, value, &error)) << error;
    }
    return p;
}

std::unique_ptr<SimulatedJointDevice> activeSimulation(const PlantParameters& plant) {
    SimulatedJointConfig sc;
    sc.plant = plant;
    sc.nominalPressureBar = 0.5 * plant.supplyPressureBar;
    auto sim = std::make_unique<SimulatedJointDevice>(sc);
    std::string error;
    EXPECT_TRUE(sim->configure(&error) && sim->activate(&error)) << error;
    return sim;
}

IdentificationRunConfig runConfigFor(const PlantParameters& plant) {
    IdentificationRunConfig rc;
    rc.nominalPressureBar = 0.5 * plant.supplyPressureBar;
    rc.supplyPressureBar = plant.supplyPressureBar;
    return rc;
}

void PrintTo(const FamilyPlant& p, std::ostream* os) { *os << p.name; }

IdentificationRunOutcome identifyOn(const PlantParameters& plant) {
    const auto sim = activeSimulation(plant);
    return runIdentification(*sim, runConfigFor(plant));
}

/// RMS joint speed over the last half of each excitation segment, deg/s (central differences
/// of the recorded angle).
std::vector<double> excitationSpeeds(const IdentificationRunOutcome& o) {
    const IdentificationPlan plan(IdentificationPlanConfig{});
    const IdentificationRecord& r = o.record;
    std::vector<double> speeds;
    for (const IdentificationSegment& s : plan.segments()) {
        if (s.phase != IdentificationPhase::Excite) {
            continue;
        }
        double sum = 0.0;
        int n = 0;
        for (std::size_t k = 1; k + 1 < r.size(); ++k) {
            if (r.planTimeS[k] >= 0.5 * (s.startS + s.endS) && r.planTimeS[k] < s.endS) {
                const double v = (r.angleDeg[k + 1] - r.angleDeg[k - 1]) / (2.0 * r.samplePeriodS);
                sum += v * v;
                ++n;
            }
        }
        speeds.push_back(n > 0 ? std::sqrt(sum / n) : 0.0);
    }
    return speeds;
}

/// The dp command's swing (max - min) over the last half of each excitation segment, bar,
/// averaged over the segments: what the excitation needed to move the joint.
double excitationSwing(const IdentificationRunOutcome& o) {
    const IdentificationPlan plan(IdentificationPlanConfig{});
    const IdentificationRecord& r = o.record;
    double total = 0.0;
    int segments = 0;
    for (const IdentificationSegment& s : plan.segments()) {
        if (s.phase != IdentificationPhase::Excite) {
            continue;
        }
        double lo = 1e9, hi = -1e9;
        for (std::size_t k = 0; k < r.size(); ++k) {
            if (r.planTimeS[k] >= 0.5 * (s.startS + s.endS) && r.planTimeS[k] < s.endS) {
                const double dpCommand = 0.5 * (r.commandABar[k] - r.commandBBar[k]);
                lo = std::min(lo, dpCommand);
                hi = std::max(hi, dpCommand);
            }
        }
        total += hi - lo;
        ++segments;
    }
    return total / segments;
}

TEST(IdentificationRun, TheExcitationLevelFollowsTheJoint) {
    // A light, smooth limb and a heavy, rough one: the same plan moves both at about the
    // target speed, with a far larger dp swing on the rough one.
    PlantParameters light = referencePlantParameters();
    light.linkMassKg = 0.5;
    PlantParameters rough = referencePlantParameters();
    rough.coulombFrictionNm *= 4.0;
    rough.viscousFrictionNmsPerRad *= 4.0;
    const IdentificationRunOutcome a = identifyOn(light);
    const IdentificationRunOutcome b = identifyOn(rough);
    ASSERT_EQ(a.status, IdentificationStatus::Identified) << a.message;
    ASSERT_EQ(b.status, IdentificationStatus::Identified) << b.message;
    for (const auto* o : {&a, &b}) {
        for (double v : excitationSpeeds(*o)) {
            EXPECT_GT(v, 5.0);
            EXPECT_LT(v, 20.0);
        }
    }
    std::printf("dp swing: light limb %.3f bar, four times the friction %.3f bar\n",
                excitationSwing(a), excitationSwing(b));
    EXPECT_GT(excitationSwing(b), 1.5 * excitationSwing(a));
}

class IdentifiesFamilyPlant : public ::testing::TestWithParam<FamilyPlant> {};

TEST_P(IdentifiesFamilyPlant, ValveAndGainWithin15PercentOfTheTruth) {
    const PlantParameters plant = makePlant(GetParam());
    const IdentificationRunOutcome o = identifyOn(plant);
    const IdentifiedModel& m = o.result.model;
    for (const ControlGainFit& g : m.controlGainFits) {
        std::printf(
            "  at %.2f deg: b %.0f +/- %.0f, damping %.2f, spring %.1f, friction %.1f, "
            "VAF %.1f\n",
            g.angleDeg, g.gain.value, g.gain.uncertainty, g.dampingPerS, g.springPerS2,
            g.frictionDegPerS2, g.vafPercent);
    }
    ASSERT_EQ(o.status, IdentificationStatus::Identified) << o.message;
    const double bTrue = nominalControlGainDegPerS2PerBar(plant, 0.5 * plant.supplyPressureBar);
    EXPECT_NEAR(m.valveTimeConstantS.value, plant.valveTimeConstantS,
                0.15 * plant.valveTimeConstantS);
    EXPECT_NEAR(m.valveDeadTimeS.value, plant.valveDeadTimeS, 0.15 * plant.valveDeadTimeS);
    EXPECT_NEAR(m.controlGain.value, bTrue, 0.15 * bTrue);
    EXPECT_GT(m.valveTimeConstantS.uncertainty, 0.0);
    EXPECT_GT(m.controlGain.uncertainty, 0.0);
    EXPECT_LE(o.machineTimeS, 60.0);
    RecordProperty("tau_s", std::to_string(m.valveTimeConstantS.value));
    std::printf(
        "%s: tau %.4f (true %.4f) dead %.5f (true %.5f) b %.0f +/- %.0f (true %.0f) "
        "friction %.3f bar, VAF valve %.1f gain %.1f static %.1f, %.1f s\n",
        GetParam().name, m.valveTimeConstantS.value, plant.valveTimeConstantS,
        m.valveDeadTimeS.value, plant.valveDeadTimeS, m.controlGain.value,
        m.controlGain.uncertainty, bTrue, m.staticMap.frictionBar.value, m.valveVafPercent,
        m.controlGainVafPercent, m.staticMap.vafPercent, o.machineTimeS);
}

INSTANTIATE_TEST_SUITE_P(
    Family, IdentifiesFamilyPlant,
    ::testing::Values(
        FamilyPlant{"reference", {}},
        FamilyPlant{"fast_valve", {{"valve_time_constant_s", 0.010}, {"valve_dead_time_s", 0.001}}},
        FamilyPlant{"slow_valve_long_dead_time",
                    {{"valve_time_constant_s", 0.050}, {"valve_dead_time_s", 0.008}}},
        FamilyPlant{"light_limb", {{"link_mass_kg", 0.5}, {"valve_dead_time_s", 0.003}}},
        FamilyPlant{"heavy_limb", {{"link_mass_kg", 4.0}}},
        FamilyPlant{"friction_x2",
                    {{"coulomb_friction_nm", 0.6}, {"viscous_friction_nm_s_per_rad", 0.4}}},
        FamilyPlant{"low_supply_12_bit_angle",
                    {{"supply_pressure_bar", 4.0},
                     {"angle_adc_bits", 12.0},
                     {"valve_time_constant_s", 0.035},
                     {"valve_dead_time_s", 0.004}}}),
    [](const ::testing::TestParamInfo<FamilyPlant>& info) { return std::string(info.param.name); });

TEST(IdentificationRun, RefusesAnglesOutsideTheMachineRange) {
    IdentificationRunConfig rc;
    rc.plan.anglesDeg = {-20.0, 0.0, 39.0};
    const std::string why = checkIdentificationRun(rc);
    EXPECT_NE(why.find("outside the machine range"), std::string::npos) << why;
    const auto sim = activeSimulation(referencePlantParameters());
    EXPECT_THROW(runIdentification(*sim, rc), std::invalid_argument);
}

TEST(IdentificationRun, AFaultMidRunEndsInTheSafeStateWithNothingIdentified) {
    const auto sim = activeSimulation(referencePlantParameters());
    FaultInjectingDevice faults(*sim);
    bool injected = false;
    const IdentificationRunOutcome o =
        runIdentification(faults, runConfigFor(referencePlantParameters()), [&](double f) {
            if (f > 0.3 && !injected) {
                injected = true;
                faults.inject(InjectedFault::AngleOutOfRange);
            }
        });
    ASSERT_TRUE(injected);
    EXPECT_EQ(o.status, IdentificationStatus::Fault);
    EXPECT_NE(o.message.find("sensor_out_of_range"), std::string::npos) << o.message;
    EXPECT_NE(o.message.find("safe state"), std::string::npos) << o.message;
    EXPECT_FALSE(o.result.accepted);
    bool safeStop = false;
    for (const SessionEvent& e : o.events) {
        safeStop =
            safeStop || (e.kind == EventKind::StateChanged && e.toState == SessionState::SafeStop);
    }
    EXPECT_TRUE(safeStop);
}

TEST(IdentificationRun, CancelFinishesTheSessionWithNothingIdentified) {
    const auto sim = activeSimulation(referencePlantParameters());
    std::atomic<bool> cancel{false};
    const IdentificationRunOutcome o = runIdentification(
        *sim, runConfigFor(referencePlantParameters()),
        [&](double f) { cancel = cancel || f > 0.2; }, &cancel);
    EXPECT_EQ(o.status, IdentificationStatus::Cancelled);
    EXPECT_LT(o.machineTimeS, 40.0);
}

TEST(IdentificationRun, NoisyPressureSensorsAreRefusedWithTheReason) {
    PlantParameters plant = referencePlantParameters();
    plant.pressureNoiseSigmaBar = 0.2;  // the upper end of its range: the valve fit fails
    const IdentificationRunOutcome o = identifyOn(plant);
    EXPECT_EQ(o.status, IdentificationStatus::Refused);
    EXPECT_NE(o.message.find("VAF"), std::string::npos) << o.message;
    EXPECT_NE(o.message.find("nothing stored"), std::string::npos) << o.message;
}

}  // namespace
