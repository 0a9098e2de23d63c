// Unit tests of the control laws, their safeguards, and their real-time safety.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "AllocationCounter.h"
#include "core/AstfcController.h"
#include "core/ControllerFactory.h"
#include "core/FsmcController.h"
#include "core/PidController.h"
#include "core/PressureMapping.h"
#include "core/ValveLead.h"
#include "core/VelocityEstimator.h"

using namespace softcpm;

namespace {

ControllerContext context(double periodS = 5.0) {
    ControllerContext c;
    c.samplePeriodS = 0.001;
    c.referencePeriodS = periodS;
    c.outputMinBar = -2.94;
    c.outputMaxBar = 2.94;
    return c;
}

ControlInput input(double t, double angle, double ref, double refVel = 0.0, double refAcc = 0.0) {
    ControlInput in;
    in.timeS = t;
    in.dtS = 0.001;
    in.angleDeg = angle;
    in.reference = {ref, refVel, refAcc};
    return in;
}

// Drives a controller for n ticks against a fictitious joint that follows the reference
// with an error pattern; returns the allocations seen during the ticks.
std::size_t allocationsDuringUpdates(Controller& controller, int ticks) {
    controller.configure(context());
    softcpm::testing::AllocationScope scope;
    double sink = 0.0;
    for (int k = 0; k < ticks; ++k) {
        const double t = k * 0.001;
        const double ref = 30.0 * std::sin(2.0 * M_PI * 0.2 * t);
        // Error large enough to saturate now and then, so every branch runs.
        sink += controller.update(input(t, ref + 3.0 * std::sin(7.0 * t), ref));
    }
    EXPECT_TRUE(std::isfinite(sink));
    return scope.count();
}

}  // namespace

TEST(AllocationCounter, DetectsAnAllocation) {
    softcpm::testing::AllocationScope scope;
    auto* v = new std::vector<int>(10);
    delete v;
    EXPECT_GE(scope.count(), 2u);
}

TEST(RealTimeSafety, UpdateNeverAllocates) {
    for (const auto kind : controllerKinds()) {
        auto controller = makeController(kind);
        EXPECT_EQ(allocationsDuringUpdates(*controller, 20000), 0u) << kind;
        ASSERT_EQ(controller->setParameter("valve_lead_time_s", 0.02), "") << kind;
        EXPECT_EQ(allocationsDuringUpdates(*controller, 20000), 0u) << kind << " with the lead";
    }
}

TEST(ControllerFactory, RejectsUnknownKindListingTheValidOnes) {
    try {
        makeController("LQR");
        FAIL() << "expected an exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("ASTFC, FSMC, PID"), std::string::npos);
    }
}

TEST(Parameters, EverySpecIsDescribedAndDefaultsAreInRange) {
    for (const auto kind : controllerKinds()) {
        auto controller = makeController(kind);
        for (const auto& spec : controller->parameterSpecs()) {
            EXPECT_FALSE(spec.unit.empty()) << spec.name;
            EXPECT_FALSE(spec.description.empty()) << spec.name;
            EXPECT_FALSE(spec.source.empty()) << spec.name;
            EXPECT_TRUE(isWithinRange(spec, spec.defaultValue)) << spec.name;
            EXPECT_DOUBLE_EQ(controller->parameter(spec.name), spec.defaultValue) << spec.name;
        }
    }
}

TEST(Parameters, OutOfRangeValueIsRefusedWithNameAndRange) {
    AstfcController astfc;
    const std::string error = astfc.setParameter("slope_per_s", -5.0);
    EXPECT_NE(error.find("slope_per_s"), std::string::npos) << error;
    EXPECT_NE(error.find("between 0.1 and 1000"), std::string::npos) << error;
    EXPECT_DOUBLE_EQ(astfc.parameter("slope_per_s"), 60.0);         // unchanged
    EXPECT_FALSE(astfc.setParameter("fa_harmonics", 2.5).empty());  // whole numbers only
    EXPECT_FALSE(astfc.setParameter("no_such_gain", 1.0).empty());
    EXPECT_FALSE(astfc.setParameter("slope_per_s", std::nan("")).empty());
    EXPECT_TRUE(astfc.setParameter("slope_per_s", 50.0).empty());
    EXPECT_DOUBLE_EQ(astfc.parameter("slope_per_s"), 50.0);
}

TEST(Astfc, ControlLawMatchesTheEquationBeforeAdaptation) {
    AstfcController astfc;
    astfc.configure(context());
    const auto& p = astfc.params();
    // First tick: the observer starts at the measurement with zero velocity, so e' = -x_d'.
    const double e = 0.5;
    const double refVel = 2.0;
    const double refAcc = 10.0;
    const double u = astfc.update(input(0.0, 10.5, 10.0, refVel, refAcc));
    const double eDot = -refVel;
    const double s = eDot + p.slopePerS * e;
    const double robust = p.robustGainDegPerS2 * std::clamp(s / p.boundaryLayerDegPerS, -1.0, 1.0);
    // The integral surface (mode 1) adds -sigma_i*e to the equivalent control; its integral
    // starts at 0, so it is not yet in s.
    const double expected = (refAcc - p.slopePerS * eDot - p.integralGainPerS2 * e - robust) /
                            p.nominalGainDegPerS2PerBar;
    EXPECT_NEAR(u, expected, 1e-12);
    EXPECT_NEAR(astfc.diagnostics().slidingVariable, s, 1e-12);
}

TEST(Astfc, JointAheadOfTheReferenceGetsANegativeCommand) {
    AstfcController astfc;
    astfc.configure(context());
    EXPECT_LT(astfc.update(input(0.0, 5.0, 0.0)), 0.0);
    astfc.reset();
    EXPECT_GT(astfc.update(input(0.0, -5.0, 0.0)), 0.0);
}

TEST(Astfc, FourierWeightsLearnAlongTheBasisWithTheSignOfS) {
    AstfcController astfc;
    astfc.setParameter("anti_windup", 0.0);
    astfc.setParameter("fa_max_frequency_hz", 0.0);  // all six harmonics of the 1 s period
    astfc.configure(context(1.0));
    // Constant positive error: s > 0 everywhere, so f_hat grows and pulls u down over time.
    double first = 0.0;
    double last = 0.0;
    for (int k = 0; k < 1000; ++k) {
        const double u = astfc.update(input(k * 0.001, 0.01, 0.0));
        (k == 0 ? first : last) = u;
    }
    EXPECT_GT(astfc.faWeights()[0], 0.0);  // the constant term integrates s
    EXPECT_LT(last, first);
    EXPECT_EQ(astfc.faWeights().size(), 13);
}

TEST(Astfc, WeightsStayInsideTheProjectionBound) {
    AstfcController astfc;
    astfc.setParameter("anti_windup", 0.0);
    astfc.setParameter("fa_weight_limit_deg_per_s2", 500.0);
    astfc.setParameter("fuzzy_consequent_limit_deg_per_s2", 100.0);
    astfc.setParameter("fa_gain_per_s", 1000.0);
    astfc.configure(context(1.0));
    for (int k = 0; k < 20000; ++k) {
        astfc.update(input(k * 0.001, 20.0, 0.0));  // huge persistent error
    }
    EXPECT_LE(astfc.faWeights().norm(), 500.0 + 1e-9);
    for (double c : astfc.fuzzyConsequents()) {
        EXPECT_LE(std::abs(c), 100.0 + 1e-9);
    }
    EXPECT_NEAR(astfc.faWeights().norm(), 500.0, 1e-6);  // it did hit the bound
}

TEST(Astfc, AntiWindupFreezesAdaptationWhileSaturatedOutward) {
    AstfcController astfc;
    astfc.setParameter("robust_gain_deg_per_s2", 1.0e5);
    astfc.configure(context(1.0));
    // Joint far behind the reference: u wants far more than the valves give, s < 0.
    for (int k = 0; k < 2000; ++k) {
        astfc.update(input(k * 0.001, -30.0, 0.0));
        ASSERT_TRUE(astfc.diagnostics().saturated);
        ASSERT_TRUE(astfc.diagnostics().adaptationFrozen);
    }
    EXPECT_DOUBLE_EQ(astfc.faWeights().norm(), 0.0);
    EXPECT_DOUBLE_EQ(astfc.diagnostics().commandBar, 2.94);

    AstfcController windup;
    windup.setParameter("robust_gain_deg_per_s2", 1.0e5);
    windup.setParameter("anti_windup", 0.0);
    windup.configure(context(1.0));
    for (int k = 0; k < 2000; ++k) {
        windup.update(input(k * 0.001, -30.0, 0.0));
    }
    EXPECT_GT(windup.faWeights().norm(), 100.0);  // without it the weights wind up
}

TEST(Astfc, ResetForgetsWhatItLearnt) {
    AstfcController astfc;
    astfc.setParameter("anti_windup", 0.0);
    astfc.configure(context(1.0));
    for (int k = 0; k < 500; ++k) {
        astfc.update(input(k * 0.001, 1.0, 0.0));
    }
    ASSERT_GT(astfc.faWeights().norm(), 0.0);
    astfc.reset();
    EXPECT_DOUBLE_EQ(astfc.faWeights().norm(), 0.0);
    for (double c : astfc.fuzzyConsequents()) {
        EXPECT_DOUBLE_EQ(c, 0.0);
    }
}

TEST(Astfc, NeedsABasePeriodForAnAperiodicMotion) {
    AstfcController astfc;
    auto c = context();
    c.referencePeriodS = 0.0;
    EXPECT_THROW(astfc.configure(c), std::invalid_argument);
    astfc.setParameter("fa_base_period_s", 10.0);
    EXPECT_NO_THROW(astfc.configure(c));
}

TEST(Astfc, PaperModeIgnoresTheExtensions) {
    // mode 0 is the paper's law even when the extended gains are set.
    AstfcController paper;
    paper.setParameter("mode", 0.0);
    paper.setParameter("integral_gain_per_s2", 900.0);
    paper.setParameter("fa_phase_lead_s", 0.03);
    paper.setParameter("valve_lead_time_s", 0.025);
    paper.configure(context());
    AstfcController plain;
    plain.setParameter("mode", 0.0);
    plain.setParameter("integral_gain_per_s2", 0.0);
    plain.configure(context());
    for (int k = 0; k < 3000; ++k) {
        const double t = k * 0.001;
        const ControlInput in = input(t, 0.3 + 0.1 * std::sin(3.0 * t), 0.0);
        ASSERT_EQ(paper.update(in), plain.update(in)) << "tick " << k;
    }
}

TEST(Astfc, IntegralSurfaceGrowsWithAPersistentErrorAndStaysBounded) {
    AstfcController astfc;
    astfc.setParameter("mode", 1.0);
    astfc.setParameter("integral_gain_per_s2", 400.0);
    astfc.setParameter("integral_limit_deg_per_s", 20.0);
    astfc.setParameter("fa_gain_per_s", 0.0);
    astfc.setParameter("fuzzy_gain_per_s2", 0.0);
    astfc.setParameter("anti_windup", 0.0);
    astfc.configure(context());
    const auto& p = astfc.params();
    // A constant 0.01 deg error: s = sigma*e + sigma_i*int(e) rises by sigma_i*e per second.
    astfc.update(input(0.0, 0.01, 0.0));
    const double s0 = astfc.diagnostics().slidingVariable;
    for (int k = 1; k <= 1000; ++k) {
        astfc.update(input(k * 0.001, 0.01, 0.0));
    }
    EXPECT_NEAR(astfc.diagnostics().slidingVariable - s0, 400.0 * 0.01 * 1.0, 0.05);
    // A large error saturates the integral part at its limit.
    for (int k = 0; k < 20000; ++k) {
        astfc.update(input(1.0 + k * 0.001, 5.0, 0.0));
    }
    const double e = astfc.diagnostics().errorDeg;
    EXPECT_NEAR(astfc.diagnostics().slidingVariable,
                astfc.diagnostics().errorRateDegPerS + p.slopePerS * e + 20.0, 1e-6);
}

TEST(Astfc, MaxFrequencyKeepsOnlyTheHarmonicsBelowIt) {
    // Base period 5 s: harmonics at 0.2, 0.4, ... 1.2 Hz. A 0.5 Hz cap keeps the constant and
    // the first two (5 terms), a cap exactly on a harmonic keeps it, 0 keeps all of
    // fa_harmonics, and the paper's law (mode 0) ignores the cap.
    auto terms = [](double mode, double capHz, double periodS = 5.0) {
        AstfcController astfc;
        astfc.setParameter("mode", mode);
        astfc.setParameter("fa_harmonics", 6.0);
        astfc.setParameter("fa_max_frequency_hz", capHz);
        astfc.configure(context(periodS));
        return static_cast<int>(astfc.faWeights().size());
    };
    EXPECT_EQ(terms(1.0, 0.5), 5);
    EXPECT_EQ(terms(1.0, 0.4), 5);
    EXPECT_EQ(terms(1.0, 0.39), 3);
    EXPECT_EQ(terms(1.0, 0.1), 1);
    EXPECT_EQ(terms(1.0, 0.0), 13);
    EXPECT_EQ(terms(1.0, 100.0), 13);
    EXPECT_EQ(terms(0.0, 0.5), 13);
    EXPECT_EQ(terms(1.0, 2.0, 1.25), 5);  // 0.8 Hz motion: 0.8 and 1.6 Hz
    // The harmonics left out never enter f_hat: a capped controller's command equals that of
    // one built with only those harmonics.
    AstfcController capped;
    capped.setParameter("fa_max_frequency_hz", 0.5);
    capped.configure(context());
    AstfcController two;
    two.setParameter("fa_max_frequency_hz", 0.0);
    two.setParameter("fa_harmonics", 2.0);
    two.configure(context());
    for (int k = 0; k < 3000; ++k) {
        const double t = k * 0.001;
        const ControlInput in = input(t, 0.3 + 0.1 * std::sin(3.0 * t), 0.0);
        ASSERT_EQ(capped.update(in), two.update(in)) << "tick " << k;
    }
}

TEST(Astfc, PhaseLeadShiftsWhatTheFourierWeightsLearn) {
    // Same error history, with and without a learning lead: the learnt weights differ, the
    // constant term (no phase) does not.
    auto learn = [](double lead) {
        AstfcController astfc;
        astfc.setParameter("mode", 1.0);
        astfc.setParameter("integral_gain_per_s2", 0.0);
        astfc.setParameter("fa_phase_lead_s", lead);
        astfc.setParameter("anti_windup", 0.0);
        astfc.configure(context(1.0));
        for (int k = 0; k < 2000; ++k) {
            const double t = k * 0.001;
            astfc.update(input(t, 0.05 * std::sin(2.0 * M_PI * t), 0.0));
        }
        return AstfcController::Basis(astfc.faWeights());
    };
    const auto none = learn(0.0);
    const auto lead = learn(0.05);
    EXPECT_GT((none - lead).norm(), 1e-3 * none.norm());
    EXPECT_NEAR(none[0], lead[0], 1e-9 * std::max(1.0, std::abs(none[0])));
}

TEST(Astfc, BasisByRotationMatchesSinAndCosOverALongRun) {
    // Consecutive ticks advance the Fourier basis by rotation (re-synchronised every 1000).
    // With the joint at rest at a constant error, s = sigma*e exactly, so the weights must be
    // q*s*dt times the sums of cos(k*w*t) and sin(k*w*t) over the ticks.
    AstfcController astfc;
    astfc.setParameter("anti_windup", 0.0);
    astfc.setParameter("fuzzy_gain_per_s2", 0.0);
    astfc.setParameter("integral_gain_per_s2", 0.0);  // keeps s = sigma*e constant
    astfc.setParameter("fa_max_frequency_hz", 0.0);   // all six harmonics of the 2 s period
    astfc.configure(context(2.0));
    const int ticks = 20000;
    for (int k = 0; k < ticks; ++k) {
        astfc.update(input(k * 0.001, 0.01, 0.0));
    }
    const auto& p = astfc.params();
    const double s = p.slopePerS * 0.01;
    const double w = 2.0 * M_PI / 2.0;
    const auto& weights = astfc.faWeights();
    for (int h = 1; h <= static_cast<int>(p.faHarmonics); ++h) {
        double sumCos = 0.0;
        double sumSin = 0.0;
        for (int k = 0; k < ticks; ++k) {
            sumCos += std::cos(h * w * std::fmod(k * 0.001, 2.0));
            sumSin += std::sin(h * w * std::fmod(k * 0.001, 2.0));
        }
        const double scale = p.faGainPerS * s * 0.001;
        EXPECT_NEAR(weights[2 * h - 1], scale * sumCos, 1e-9 * scale * ticks) << "harmonic " << h;
        EXPECT_NEAR(weights[2 * h], scale * sumSin, 1e-9 * scale * ticks) << "harmonic " << h;
    }
}

TEST(Fsmc, IncrementalFormIntegratesTheFuzzyOutputWithinTheLimits) {
    FsmcController positional;
    positional.configure(context());
    FsmcController incremental;
    incremental.setParameter("incremental_gain_per_s", 5.0);
    incremental.configure(context());
    double first = 0.0;
    double last = 0.0;
    for (int k = 0; k < 1000; ++k) {
        const ControlInput in = input(k * 0.001, 0.05, 0.0);
        const double p = positional.update(in);
        last = incremental.update(in);
        if (k == 0) {
            first = last;
            EXPECT_DOUBLE_EQ(first, p);  // nothing integrated yet
        }
    }
    EXPECT_LT(last, first);  // joint ahead: the integral pushes further down
    for (int k = 0; k < 100000; ++k) {
        last = incremental.update(input(1.0 + k * 0.001, 30.0, 0.0));
    }
    EXPECT_GE(last, -2.94);  // held inside the limits
    EXPECT_NEAR(last, -2.94, 1e-9);
    incremental.reset();
    EXPECT_NEAR(incremental.update(input(0.0, 0.05, 0.0)), first, 1e-12);
}

TEST(Fsmc, OutputIsTheSaturatedSlidingVariableScaledByGu) {
    FsmcController fsmc;
    fsmc.configure(context());
    const auto& p = fsmc.params();
    const double u = fsmc.update(input(0.0, 0.2, 0.0));
    const double s = 0.0 + p.slopePerS * 0.2;
    EXPECT_NEAR(u, -p.outputScaleBar * std::clamp(p.inputScaleSPerDeg * s, -3.0, 3.0), 1e-12);
    fsmc.reset();
    EXPECT_NEAR(fsmc.update(input(0.0, 40.0, 0.0)), std::max(-3.0 * p.outputScaleBar, -2.94),
                1e-12);
}

TEST(Pid, BackCalculationKeepsTheIntegratorBoundedWhileSaturated) {
    PidController pid;
    pid.configure(context());
    for (int k = 0; k < 10000; ++k) {
        pid.update(input(k * 0.001, -30.0, 0.0));  // 10 s far behind: saturated
    }
    const double saturatedIntegral = pid.integralDegS();
    // Without anti-windup the integral would be 30 deg * 10 s = 300 deg*s.
    EXPECT_LT(std::abs(saturatedIntegral), 30.0);
    // Error gone: the output leaves saturation within a fraction of a second.
    int ticks = 0;
    while (pid.update(input(10.0 + ticks * 0.001, 0.0, 0.0)) >= 2.94 && ticks < 5000) {
        ++ticks;
    }
    EXPECT_LT(ticks, 500);
}

TEST(VelocityEstimator, FollowsARampWithoutLagAndFiltersQuantisation) {
    VelocityEstimator est;
    est.configure(30.0, 0.001);
    est.reset(0.0);
    const double lsb = 0.0052;
    double v = 0.0;
    double maxDeviation = 0.0;
    for (int k = 1; k <= 3000; ++k) {
        const double truth = 20.0 * k * 0.001;  // 20 deg/s ramp
        v = est.update(std::round(truth / lsb) * lsb, 0.001);
        if (k > 1000) {
            maxDeviation = std::max(maxDeviation, std::abs(v - 20.0));
        }
    }
    EXPECT_NEAR(v, 20.0, 0.3);
    EXPECT_LT(maxDeviation, 0.5);  // a raw difference would jump by lsb/dt = 5.2 deg/s
}

TEST(PressureMapping, KeepsBothMusclesInsideSupply) {
    PressureMapping m{2.0, 5.88};
    EXPECT_DOUBLE_EQ(m.minControlBar(), -2.0);
    EXPECT_DOUBLE_EQ(m.maxControlBar(), 2.0);
    const auto v = m.toValves(10.0);
    EXPECT_DOUBLE_EQ(v.pressureABar, 4.0);
    EXPECT_DOUBLE_EQ(v.pressureBBar, 0.0);
    PressureMapping high{4.0, 5.88};
    EXPECT_NEAR(high.maxControlBar(), 1.88, 1e-12);
    EXPECT_NEAR(high.toValves(-10.0).pressureBBar, 5.88, 1e-12);
}

TEST(BumplessStart, PresetOutputIsTheFirstCommandAtZeroError) {
    AstfcController astfc;
    astfc.configure(context());
    astfc.presetOutput(0.74);
    EXPECT_NEAR(astfc.update(input(0.0, 10.0, 10.0)), 0.74, 1e-9);
    PidController pid;
    pid.configure(context());
    pid.presetOutput(-0.5);
    EXPECT_NEAR(pid.update(input(0.0, 10.0, 10.0)), -0.5, 1e-9);
    FsmcController fsmc;  // no integrating state: nothing to preset
    fsmc.configure(context());
    fsmc.presetOutput(1.0);
    EXPECT_NEAR(fsmc.update(input(0.0, 10.0, 10.0)), 0.0, 1e-12);
}

TEST(Parameters, StructuralParametersWaitForTheNextSession) {
    AstfcController astfc;
    const auto& specs = astfc.parameterSpecs();
    EXPECT_FALSE(findParameterSpec(specs, "fa_harmonics")->liveTunable);
    EXPECT_FALSE(findParameterSpec(specs, "fa_base_period_s")->liveTunable);
    EXPECT_FALSE(findParameterSpec(specs, "velocity_bandwidth_hz")->liveTunable);
    EXPECT_TRUE(findParameterSpec(specs, "slope_per_s")->liveTunable);
    EXPECT_TRUE(findParameterSpec(specs, "robust_gain_deg_per_s2")->liveTunable);
    // A live change takes effect on the next update without configure().
    astfc.configure(context());
    const double before = astfc.update(input(0.0, 1.0, 0.0));
    astfc.reset();
    for (std::size_t i = 0; i < specs.size(); ++i) {
        if (specs[i].name == "robust_gain_deg_per_s2") {
            astfc.applyLiveParameter(i, 2.0 * specs[i].defaultValue);
        }
    }
    EXPECT_DOUBLE_EQ(astfc.parameter("robust_gain_deg_per_s2"), 1600.0);
    EXPECT_LT(astfc.update(input(0.0, 1.0, 0.0)), before);  // stronger push back
}

TEST(ValveLead, OffPassesTheCommandThroughUnchanged) {
    ValveLead off;
    off.configure(0.0, 3.0, 0.001);
    EXPECT_FALSE(off.active());
    ValveLead unity;
    unity.configure(0.025, 1.0, 0.001);
    EXPECT_FALSE(unity.active());
    for (int k = 0; k < 100; ++k) {
        const double u = std::sin(0.37 * k) + 0.1 * k;
        ASSERT_EQ(off.update(u), u);
        ASSERT_EQ(unity.update(u), u);
    }
}

TEST(ValveLead, AStepJumpsByTheRatioAndSettlesWithTauOverN) {
    const double tau = 0.03;
    const double n = 3.0;
    ValveLead lead;
    lead.configure(tau, n, 0.001);
    lead.reset(0.2);
    EXPECT_DOUBLE_EQ(lead.update(0.2), 0.2);  // at rest: the command itself
    // A step of 1 bar: the output jumps by N, then decays to the step with tau/N.
    EXPECT_NEAR(lead.update(1.2), 0.2 + n, 1e-12);
    double y = 0.0;
    const int ticks = int(tau / n / 0.001);  // one time constant of the decay
    for (int k = 1; k < ticks; ++k) {
        y = lead.update(1.2);
    }
    y = lead.update(1.2);
    EXPECT_NEAR(y - 1.2, (n - 1.0) * std::exp(-1.0), 0.01);
    for (int k = 0; k < 200; ++k) {
        y = lead.update(1.2);
    }
    EXPECT_NEAR(y, 1.2, 1e-6);
}

TEST(ValveLead, ASinesGainAndPhaseAreTheContinuousLeads) {
    // (tau s + 1)/(tau/N s + 1) at 5 Hz, tau = 25 ms, N = 3: what the loop model counts.
    const double tau = 0.025;
    const double n = 3.0;
    const double f = 5.0;
    const double dt = 0.001;
    ValveLead lead;
    lead.configure(tau, n, dt);
    double inPhase = 0.0;
    double quadrature = 0.0;
    int count = 0;
    const double w = 2.0 * M_PI * f;
    for (int k = 0; k < 4000; ++k) {
        const double t = k * dt;
        const double y = lead.update(std::sin(w * t));
        if (k >= 2000) {  // whole cycles after the start has died out
            inPhase += y * std::sin(w * t);
            quadrature += y * std::cos(w * t);
            ++count;
        }
    }
    const std::complex<double> measured(2.0 * inPhase / count, 2.0 * quadrature / count);
    const std::complex<double> jw(0.0, w);
    const std::complex<double> expected = (tau * jw + 1.0) / (tau / n * jw + 1.0);
    EXPECT_NEAR(std::abs(measured), std::abs(expected), 0.02 * std::abs(expected));
    // The discrete low-pass is read a sample before it updates, which leads by at most one
    // sample more than the continuous filter.
    EXPECT_NEAR(std::arg(measured), std::arg(expected), w * dt);
    EXPECT_GT(std::arg(measured) * 180.0 / M_PI, 20.0);
}

TEST(ValveLead, EveryControllerStartsBumplessWithTheLeadOn) {
    // With the lead on, the preset hold still is the first command at zero error, and a
    // constant error gives no jump beyond what the law itself asks for.
    for (const auto kind : controllerKinds()) {
        auto led = makeController(kind);
        ASSERT_EQ(led->setParameter("valve_lead_time_s", 0.025), "") << kind;
        if (kind == "FSMC") {
            ASSERT_EQ(led->setParameter("incremental_gain_per_s", 10.0), "");
        }
        led->configure(context());
        led->presetOutput(0.6);
        EXPECT_NEAR(led->update(input(0.0, 10.0, 10.0)), 0.6, 1e-9) << kind;
        EXPECT_NEAR(led->update(input(0.001, 10.0, 10.0)), 0.6, 1e-6) << kind;
    }
}

TEST(ValveLead, ALiveChangeTakesEffectAtTheNextTick) {
    // A tuned gain set applied during a session brings its lead with its gains.
    PidController pid;
    ASSERT_EQ(pid.setParameter("kp_bar_per_deg", 1.0), "");
    ASSERT_EQ(pid.setParameter("ki_bar_per_deg_s", 0.0), "");
    ASSERT_EQ(pid.setParameter("kd_bar_s_per_deg", 0.0), "");
    pid.configure(context());
    EXPECT_DOUBLE_EQ(pid.update(input(0.0, 10.0, 10.0)), 0.0);
    const auto& specs = pid.parameterSpecs();
    for (std::size_t i = 0; i < specs.size(); ++i) {
        if (specs[i].name == "valve_lead_time_s") {
            ASSERT_TRUE(specs[i].liveTunable);
            pid.applyLiveParameter(i, 0.025);
        }
    }
    // Half a degree behind: Kp asks for 0.5 bar, the lead (N = 3) for 1.5 at the step.
    EXPECT_NEAR(pid.update(input(0.001, 9.5, 10.0)), 1.5, 1e-12);
}
