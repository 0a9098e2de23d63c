// Tests of the simulated PAM joint: parameter registry, muscle model, statics, valves, stops,
// the nominal control gain, sensors, disturbances, stability, determinism and real-time rules.

#include <gtest/gtest.h>

#include <array>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/Units.h"
#include "sim/Disturbance.h"
#include "sim/PamJointPlant.h"
#include "sim/PlantParameters.h"

// --- allocation counter: proves the real-time calls never reach the heap -------------------
// GCC cannot see that the replaced new and delete below pair malloc with free.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

namespace {
std::atomic<long> g_allocationCount{0};
}  // namespace

void* operator new(std::size_t size) {
    g_allocationCount.fetch_add(1, std::memory_order_relaxed);
    if (void* memory = std::malloc(size == 0 ? 1 : size)) {
        return memory;
    }
    throw std::bad_alloc();
}
void operator delete(void* memory) noexcept { std::free(memory); }
void operator delete(void* memory, std::size_t) noexcept { std::free(memory); }

namespace softcpm {
namespace {

constexpr double kControlPeriodS = 0.001;

std::string formatNumber(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

/// Runs the plant with constant commands for durationS and returns the final state.
PlantState runHolding(PamJointPlant& plant, double commandABar, double commandBBar,
                      double durationS) {
    const int steps = static_cast<int>(std::lround(durationS / kControlPeriodS));
    for (int i = 0; i < steps; ++i) {
        plant.setValveCommands(commandABar, commandBBar);
        plant.step(kControlPeriodS);
    }
    return plant.state();
}

// --- parameter registry ---------------------------------------------------------------------

TEST(PlantParameterRegistry, EverySpecIsCompleteConsistentAndUnique) {
    const auto& specs = plantParameterSpecs();
    ASSERT_GE(specs.size(), 30u);
    std::set<std::string> names;
    for (const ParameterSpec& spec : specs) {
        SCOPED_TRACE(spec.name);
        EXPECT_FALSE(spec.unit.empty());
        EXPECT_FALSE(spec.source.empty());
        EXPECT_FALSE(spec.description.empty());
        EXPECT_LE(spec.minValue, spec.defaultValue);
        EXPECT_GE(spec.maxValue, spec.defaultValue);
        EXPECT_TRUE(std::all_of(spec.name.begin(), spec.name.end(), [](char c) {
            return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
        }));
        EXPECT_TRUE(names.insert(spec.name).second) << "duplicate name";
    }
    for (const char* expected : {"link_mass_kg", "valve_time_constant_s", "supply_pressure_bar",
                                 "muscle_braid_angle_deg", "integration_substeps"}) {
        EXPECT_EQ(names.count(expected), 1u) << expected;
    }
}

TEST(PlantParameterRegistry, ReferenceAndStructDefaultsMatchTheSpecs) {
    const PlantParameters reference = referencePlantParameters();
    const PlantParameters structDefaults{};
    for (const ParameterSpec& spec : plantParameterSpecs()) {
        SCOPED_TRACE(spec.name);
        EXPECT_EQ(plantParameter(reference, spec.name), spec.defaultValue);
        EXPECT_EQ(plantParameter(structDefaults, spec.name), spec.defaultValue);
    }
    std::string error;
    EXPECT_TRUE(validatePlantParameters(reference, &error)) << error;
}

TEST(PlantParameterRegistry, SetRejectsUnknownOutOfRangeNanAndFractionalCounts) {
    PlantParameters params = referencePlantParameters();
    std::string error;

    EXPECT_FALSE(setPlantParameter(params, "link_mass_lb", 3.0, &error));
    EXPECT_NE(error.find("link_mass_lb"), std::string::npos) << error;
    EXPECT_THROW(plantParameter(params, "link_mass_lb"), std::out_of_range);

    const ParameterSpec* mass = findParameterSpec(plantParameterSpecs(), "link_mass_kg");
    ASSERT_NE(mass, nullptr);
    for (double bad : {mass->maxValue * 1.5, -1.0, std::nan("")}) {
        error.clear();
        EXPECT_FALSE(setPlantParameter(params, "link_mass_kg", bad, &error));
        EXPECT_NE(error.find("link_mass_kg"), std::string::npos) << error;
        EXPECT_NE(error.find(formatNumber(mass->minValue)), std::string::npos) << error;
        EXPECT_NE(error.find(formatNumber(mass->maxValue)), std::string::npos) << error;
        EXPECT_EQ(params.linkMassKg, mass->defaultValue);  // unchanged
    }

    EXPECT_FALSE(setPlantParameter(params, "angle_adc_bits", 12.5, &error));
    EXPECT_NE(error.find("angle_adc_bits"), std::string::npos) << error;

    EXPECT_TRUE(setPlantParameter(params, "link_mass_kg", 3.5, &error)) << error;
    EXPECT_EQ(params.linkMassKg, 3.5);
    EXPECT_EQ(plantParameter(params, "link_mass_kg"), 3.5);
}

TEST(PlantParameterRegistry, PlantConstructorRejectsBadParametersNamingTheField) {
    PlantParameters params = referencePlantParameters();
    params.valveTimeConstantS = -0.1;
    try {
        PamJointPlant plant(params, DisturbanceConfig{}, 1);
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("valve_time_constant_s"), std::string::npos)
            << e.what();
    }
    DisturbanceConfig disturbance;
    disturbance.kind = DisturbanceKind::Random;
    disturbance.randomBandwidthHz = 0.0;
    EXPECT_THROW(PamJointPlant(referencePlantParameters(), disturbance, 1), std::invalid_argument);
}

// --- muscle force ---------------------------------------------------------------------------

TEST(MuscleForce, MatchesDatasheetNeverPushesAndGrowsWithPressure) {
    const PlantParameters params = referencePlantParameters();
    const double atSixBar = muscleStaticForceN(params, 6.0, 0.0);
    EXPECT_GT(atSixBar, 600.0);
    EXPECT_LT(atSixBar, 700.0);

    const double maxContraction = muscleMaxContraction(params);
    EXPECT_NEAR(maxContraction, 0.25, 0.02);  // datasheet: about 25 %
    for (double eps : {maxContraction, maxContraction + 0.01, 0.5, 0.9, 1.5}) {
        EXPECT_EQ(muscleStaticForceN(params, 6.0, eps), 0.0) << eps;
    }
    for (double eps = -0.05; eps < 1.0; eps += 0.01) {
        for (double p = -1.0; p <= 8.0; p += 0.5) {
            EXPECT_GE(muscleStaticForceN(params, p, eps), 0.0);
            EXPECT_GE(muscleTensionN(params, p, eps, 1.0), 0.0);
        }
    }
    double previous = 0.0;
    for (double p = 0.5; p <= 6.0; p += 0.5) {
        const double force = muscleStaticForceN(params, p, params.musclePreContraction);
        EXPECT_GT(force, previous) << p;
        previous = force;
    }
    // Shorter muscle, less force: the spring-like behaviour the joint stiffness comes from.
    EXPECT_GT(muscleStaticForceN(params, 3.0, 0.05), muscleStaticForceN(params, 3.0, 0.15));
}

// --- statics --------------------------------------------------------------------------------

TEST(PlantStatics, EqualPressuresWithoutGravitySettleAtZero) {
    PlantParameters params = referencePlantParameters();
    params.linkMassKg = 0.0;
    PamJointPlant plant(params, DisturbanceConfig{}, 7);
    plant.reset(10.0, 3.0, 3.0);
    const PlantState end = runHolding(plant, 3.0, 3.0, 20.0);
    EXPECT_NEAR(end.angleDeg, 0.0, 0.2);
    EXPECT_NEAR(end.velocityDegPerS, 0.0, 0.1);
}

TEST(PlantStatics, GravityEquilibriumMatchesTorqueBalance) {
    const PlantParameters params = referencePlantParameters();
    PamJointPlant plant(params, DisturbanceConfig{}, 7);
    const double p0 = 3.0;

    // At theta = 0 both muscles are taut and linear in pressure, so dp has a closed form.
    const double eps0 = params.musclePreContraction;
    const double tensionPerBar =
        muscleStaticForceN(params, 1.0, eps0) -
        params.muscleStiffnessK1NPerMPerBar * params.muscleRestLengthM * eps0;
    const double gravityNm = params.linkMassKg * kGravity * params.linkComDistanceM;
    const double expectedDpAtZero = gravityNm / (2.0 * params.pulleyRadiusM * tensionPerBar);
    EXPECT_NEAR(plant.equilibriumPressureDifferenceBar(0.0, p0), expectedDpAtZero, 1e-6);

    const double targetDeg = 20.0;
    const double dp = plant.equilibriumPressureDifferenceBar(targetDeg, p0);
    EXPECT_GT(dp, 0.0);
    plant.reset(8.0, p0 + dp, p0 - dp);  // released below the target; must rise to it
    const PlantState end = runHolding(plant, p0 + dp, p0 - dp, 30.0);
    EXPECT_NEAR(end.angleDeg, targetDeg, 0.1);
    const double muscleTorque = (end.muscleForceAN - end.muscleForceBN) * params.pulleyRadiusM;
    EXPECT_NEAR(muscleTorque, gravityNm * std::cos(degToRad(end.angleDeg)), 0.01 * gravityNm);

    EXPECT_THROW(plant.equilibriumPressureDifferenceBar(0.0, 0.1), std::domain_error);
    EXPECT_THROW(plant.equilibriumPressureDifferenceBar(0.0, 7.0), std::invalid_argument);
}

// --- valves ---------------------------------------------------------------------------------

TEST(PlantValves, SmallStepReaches63PercentAfterTimeConstantPlusDeadTime) {
    const PlantParameters params = referencePlantParameters();
    PamJointPlant plant(params, DisturbanceConfig{}, 3);
    plant.reset(0.0, 2.0, 2.0);
    const double target = 2.5;  // initial slope 20 bar/s: inside the 40 bar/s flow limit

    plant.setValveCommands(target, 2.0);
    plant.step(0.5 * params.valveDeadTimeS);
    EXPECT_EQ(plant.state().pressureABar, 2.0) << "valve moved inside the dead time";

    const double threshold = 2.0 + 0.632 * (target - 2.0);
    const double stepS = 1.0e-4;
    double crossingS = -1.0;
    double peak = 0.0;
    for (int i = 0; i < 5000; ++i) {
        plant.setValveCommands(target, 2.0);
        plant.step(stepS);
        peak = std::max(peak, plant.state().pressureABar);
        if (crossingS < 0.0 && plant.state().pressureABar >= threshold) {
            crossingS = plant.state().timeS;
        }
    }
    EXPECT_NEAR(crossingS, params.valveTimeConstantS + params.valveDeadTimeS, 0.001);
    EXPECT_LE(peak, target + 1e-12);
    EXPECT_NEAR(plant.state().pressureABar, target, 1e-6);
    EXPECT_EQ(plant.state().pressureBBar, 2.0);
}

TEST(PlantValves, LargeStepIsRateLimitedAndNeverExceedsSupply) {
    const PlantParameters params = referencePlantParameters();
    PamJointPlant plant(params, DisturbanceConfig{}, 3);
    plant.reset(0.0, 0.0, 0.0);
    double previous = 0.0;
    double peak = 0.0;
    double halfwayS = -1.0;
    const double supply = params.supplyPressureBar;
    for (int i = 0; i < 1000; ++i) {
        plant.setValveCommands(supply, 0.0);
        plant.step(kControlPeriodS);
        const double pressure = plant.state().pressureABar;
        EXPECT_LE(pressure - previous, params.valveRateLimitBarPerS * kControlPeriodS + 1e-9);
        if (halfwayS < 0.0 && pressure >= 0.5 * supply) {
            halfwayS = plant.state().timeS;
        }
        peak = std::max(peak, pressure);
        previous = pressure;
    }
    // Pure lag would reach half way in tau*ln2 = 17 ms; the flow limit needs >= 73 ms.
    EXPECT_GE(halfwayS, 0.5 * supply / params.valveRateLimitBarPerS);
    EXPECT_LE(peak, supply);
    EXPECT_NEAR(plant.state().pressureABar, supply, 1e-6);
}

TEST(PlantValves, CommandsAreClampedToSupplyAndNanIsIgnored) {
    const PlantParameters params = referencePlantParameters();
    PamJointPlant plant(params, DisturbanceConfig{}, 3);
    plant.reset(0.0, 3.0, 3.0);
    plant.setValveCommands(9.0, -3.0);
    EXPECT_EQ(plant.state().commandABar, params.supplyPressureBar);
    EXPECT_EQ(plant.state().commandBBar, 0.0);
    plant.setValveCommands(std::nan(""), 1.0);
    EXPECT_EQ(plant.state().commandABar, params.supplyPressureBar);
    EXPECT_EQ(plant.state().commandBBar, 1.0);

    double peak = 0.0;
    for (int i = 0; i < 1000; ++i) {
        plant.setValveCommands(20.0, -1.0);
        plant.step(kControlPeriodS);
        peak = std::max(peak, plant.state().pressureABar);
        EXPECT_GE(plant.state().pressureBBar, 0.0);
    }
    EXPECT_LE(peak, params.supplyPressureBar);
    EXPECT_NEAR(plant.state().pressureABar, params.supplyPressureBar, 1e-6);
    EXPECT_NEAR(plant.state().pressureBBar, 0.0, 1e-6);
}

// --- hard stops -----------------------------------------------------------------------------

TEST(PlantHardStops, FullPressureDifferenceEndsAtTheStopNotFarBeyond) {
    const PlantParameters params = referencePlantParameters();
    const double supply = params.supplyPressureBar;
    for (int direction : {+1, -1}) {
        SCOPED_TRACE(direction);
        PamJointPlant plant(params, DisturbanceConfig{}, 5);
        plant.reset(0.0, supply / 2, supply / 2);
        const double commandA = direction > 0 ? supply : 0.0;
        const double commandB = direction > 0 ? 0.0 : supply;
        double extreme = 0.0;
        for (int i = 0; i < 5000; ++i) {
            plant.setValveCommands(commandA, commandB);
            plant.step(kControlPeriodS);
            extreme = std::max(extreme, direction * plant.state().angleDeg);
        }
        EXPECT_GT(extreme, params.hardStopAngleDeg);
        EXPECT_LT(extreme, params.hardStopAngleDeg + 2.5);  // even for a full-supply slam
        EXPECT_TRUE(plant.state().atHardStop);
        EXPECT_NEAR(plant.state().velocityDegPerS, 0.0, 0.5);
    }
}

// --- nominal control gain -------------------------------------------------------------------

TEST(PlantNominalGain, MatchesNumericalDerivativeOfTheSimulatedPlant) {
    const PlantParameters params = referencePlantParameters();
    PamJointPlant plant(params, DisturbanceConfig{}, 11);
    const double tinyS = 1.0e-6;
    const double dp = 0.05;
    for (double p0 : {1.5, 3.0, 4.5}) {
        SCOPED_TRACE(p0);
        auto accelerationDegPerS2 = [&](double deltaBar) {
            plant.reset(0.0, p0 + deltaBar, p0 - deltaBar);
            plant.step(tinyS);
            return plant.state().velocityDegPerS / tinyS;
        };
        const double numerical =
            (accelerationDegPerS2(dp) - accelerationDegPerS2(-dp)) / (2.0 * dp);
        const double model = nominalControlGainDegPerS2PerBar(params, p0);
        EXPECT_NEAR(numerical / model, 1.0, 0.01) << numerical << " vs " << model;
    }
    // The reference number quoted in docs/plant.md and used for the ASTFC's b_m.
    EXPECT_NEAR(nominalControlGainDegPerS2PerBar(params, 3.0), 3326.75, 0.5);
}

// --- sensors --------------------------------------------------------------------------------

TEST(PlantSensors, QuantisationStepIsSpanOverTwoToTheBits) {
    PlantParameters params = referencePlantParameters();
    params.angleAdcBits = 10;
    params.angleNoiseSigmaDeg = 0.0;
    params.pressureNoiseSigmaBar = 0.0;
    PamJointPlant plant(params, DisturbanceConfig{}, 2);
    const double angleStep = params.angleSensorSpanDeg / 1024.0;
    const double pressureStep = params.pressureSensorRangeBar / 4096.0;

    std::vector<double> angles;
    std::vector<double> pressures;
    for (int i = 0; i <= 1000; ++i) {
        const double angle = -5.0 + 0.01 * i;
        const double pressure = 0.2 * i / 1000.0 + 1.0;
        plant.reset(angle, pressure, 0.0);
        const PlantMeasurement m = plant.measure();
        EXPECT_LE(std::abs(m.angleDeg - angle), 0.5 * angleStep + 1e-9);
        EXPECT_LE(std::abs(m.pressureABar - pressure), 0.5 * pressureStep + 1e-9);
        EXPECT_EQ(m.pressureBBar, 0.0);
        angles.push_back(m.angleDeg);
        pressures.push_back(m.pressureABar);
    }
    auto checkLevels = [](std::vector<double> values, double step) {
        std::sort(values.begin(), values.end());
        values.erase(std::unique(values.begin(), values.end()), values.end());
        ASSERT_GE(values.size(), 5u);
        for (std::size_t i = 1; i < values.size(); ++i) {
            EXPECT_NEAR(values[i] - values[i - 1], step, 1e-9);
        }
    };
    checkLevels(angles, angleStep);
    checkLevels(pressures, pressureStep);
}

TEST(PlantSensors, NoisyReadingsAreUnbiasedWithTheConfiguredSpread) {
    const PlantParameters params = referencePlantParameters();
    PamJointPlant plant(params, DisturbanceConfig{}, 42);
    const double angle = 12.345;
    plant.reset(angle, 2.5, 1.25);
    const int samples = 20000;
    double sum = 0.0;
    double sumSquares = 0.0;
    double pressureSum = 0.0;
    for (int i = 0; i < samples; ++i) {
        const PlantMeasurement m = plant.measure();
        sum += m.angleDeg;
        sumSquares += m.angleDeg * m.angleDeg;
        pressureSum += m.pressureABar;
    }
    const double mean = sum / samples;
    const double spread = std::sqrt(sumSquares / samples - mean * mean);
    const double sigma = params.angleNoiseSigmaDeg;
    EXPECT_NEAR(mean, angle, 5.0 * sigma / std::sqrt(samples));
    EXPECT_NEAR(spread, sigma, 0.15 * sigma);
    EXPECT_NEAR(pressureSum / samples, 2.5, 5.0 * params.pressureNoiseSigmaBar / 100.0);
}

// --- disturbances ---------------------------------------------------------------------------

TEST(Disturbance, KindNamesRoundTrip) {
    for (DisturbanceKind kind :
         {DisturbanceKind::None, DisturbanceKind::Steps, DisturbanceKind::Sine,
          DisturbanceKind::Random, DisturbanceKind::Paper}) {
        EXPECT_EQ(parseDisturbanceKind(disturbanceKindName(kind)), kind);
    }
    EXPECT_EQ(disturbanceKindName(DisturbanceKind::Paper), "paper");
    EXPECT_EQ(parseDisturbanceKind("sine"), DisturbanceKind::Sine);
    EXPECT_FALSE(parseDisturbanceKind("Sine").has_value());
    EXPECT_FALSE(parseDisturbanceKind("cylinder").has_value());
}

TEST(Disturbance, StepsHoldTheirLevelsAndChangeContinuously) {
    DisturbanceConfig config;
    config.kind = DisturbanceKind::Steps;
    config.steps = {{1.0, 1.0}, {3.0, -0.5}, {5.0, 0.0}};
    config.stepRiseTimeS = 0.1;
    DisturbanceSource source(config, 1);
    EXPECT_EQ(source.torqueNm(0.5), 0.0);
    EXPECT_EQ(source.torqueNm(1.0), 0.0);
    EXPECT_NEAR(source.torqueNm(1.05), 0.5, 1e-12);  // half way through the smooth rise
    EXPECT_EQ(source.torqueNm(1.2), 1.0);
    EXPECT_EQ(source.torqueNm(2.99), 1.0);
    EXPECT_EQ(source.torqueNm(3.5), -0.5);
    EXPECT_EQ(source.torqueNm(6.0), 0.0);
    double previous = 0.0;
    for (double t = 0.0; t < 7.0; t += 0.001) {
        const double torque = source.torqueNm(t);
        EXPECT_LT(std::abs(torque - previous), 0.03) << t;  // max slope 1.5*1.5 N*m / 0.1 s
        previous = torque;
    }
    config.steps = {{2.0, 1.0}, {1.0, 0.0}};
    try {
        DisturbanceSource unsorted(config, 1);
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("steps[1]"), std::string::npos) << e.what();
    }
}

TEST(Disturbance, SineHasTheConfiguredAmplitudeOffsetAndPhase) {
    DisturbanceConfig config;
    config.kind = DisturbanceKind::Sine;
    config.sineAmplitudeNm = 1.5;
    config.sineFrequencyHz = 0.5;
    config.sinePhaseDeg = 90.0;
    config.sineOffsetNm = 0.25;
    DisturbanceSource source(config, 1);
    EXPECT_NEAR(source.torqueNm(0.0), 1.75, 1e-12);
    double low = 1e9;
    double high = -1e9;
    for (double t = 0.0; t < 2.0; t += 0.001) {
        low = std::min(low, source.torqueNm(t));
        high = std::max(high, source.torqueNm(t));
    }
    EXPECT_NEAR(high, 1.75, 1e-4);
    EXPECT_NEAR(low, -1.25, 1e-4);
    EXPECT_NEAR(source.torqueNm(1.0), 0.25 - 1.5, 1e-12);  // half a period later
}

TEST(Disturbance, RandomHasRequestedSigmaAndBandwidthAndIsSeeded) {
    DisturbanceConfig config;
    config.kind = DisturbanceKind::Random;
    config.randomSigmaNm = 0.8;
    config.randomBandwidthHz = 2.0;
    const double stepS = 1.0e-3;
    const int samples = 500000;  // 500 s, about 6000 correlation times
    const int lag = static_cast<int>(std::lround(1.0 / (2.0 * kPi * 2.0) / stepS));

    DisturbanceSource source(config, 99);
    DisturbanceSource twin(config, 99);
    DisturbanceSource other(config, 100);
    std::vector<double> values(samples);
    bool differsFromOther = false;
    for (int i = 0; i < samples; ++i) {
        const double t = i * stepS;
        values[i] = source.torqueNm(t);
        ASSERT_EQ(values[i], twin.torqueNm(t));
        differsFromOther = differsFromOther || values[i] != other.torqueNm(t);
    }
    EXPECT_TRUE(differsFromOther);
    double sum = 0.0;
    double sumSquares = 0.0;
    double lagProducts = 0.0;
    for (int i = 0; i < samples; ++i) {
        sum += values[i];
        sumSquares += values[i] * values[i];
        if (i >= lag) {
            lagProducts += values[i] * values[i - lag];
        }
    }
    const double mean = sum / samples;
    const double variance = sumSquares / samples - mean * mean;
    EXPECT_NEAR(std::sqrt(variance), 0.8, 0.08);
    EXPECT_NEAR(mean, 0.0, 0.1);
    // First-order process: correlation exp(-1) one correlation time 1/(2*pi*f) apart.
    const double correlation = (lagProducts / (samples - lag) - mean * mean) / variance;
    EXPECT_NEAR(correlation, std::exp(-1.0), 0.08);

    source.reset();
    EXPECT_EQ(source.torqueNm(0.0), 0.0);
    EXPECT_EQ(source.torqueNm(stepS), values[1]);  // reset replays the same sequence
}

TEST(Disturbance, BatchedSubstepTorquesEqualSingleQueries) {
    // The plant asks for a whole step's substep torques at once; sinusoids then advance by
    // rotation, which may differ from a sin per time only by rounding.
    DisturbanceConfig sine;
    sine.kind = DisturbanceKind::Sine;
    sine.sineAmplitudeNm = 1.5;
    sine.sineFrequencyHz = 0.7;
    sine.sinePhaseDeg = 30.0;
    sine.sineOffsetNm = 0.2;
    DisturbanceConfig paper;
    paper.kind = DisturbanceKind::Paper;
    DisturbanceConfig random;
    random.kind = DisturbanceKind::Random;
    DisturbanceConfig steps;
    steps.kind = DisturbanceKind::Steps;
    steps.steps = {{0.5, 1.0}, {1.2, -0.5}};
    for (const DisturbanceConfig& config : {sine, paper, random, steps}) {
        SCOPED_TRACE(std::string(disturbanceKindName(config.kind)));
        DisturbanceSource batched(config, 7);
        DisturbanceSource single(config, 7);
        std::array<double, 10> torques{};
        for (int step = 0; step < 20000; ++step) {
            const double start = step * 1.0e-3;
            batched.torquesNm(start, 1.0e-4, 10, torques.data());
            for (int i = 0; i < 10; ++i) {
                ASSERT_NEAR(torques[i], single.torqueNm(start + i * 1.0e-4), 1e-12)
                    << "t = " << start + i * 1.0e-4;
            }
        }
    }
}

TEST(Disturbance, PaperProfileHasSmoothPulsesOnASlowWave) {
    DisturbanceConfig config;
    config.kind = DisturbanceKind::Paper;
    DisturbanceSource source(config, 1);
    auto wave = [&](double t) {
        return config.paperWaveAmplitudeNm * std::sin(2.0 * kPi * config.paperWaveFrequencyHz * t);
    };
    auto pulse = [&](double t) { return source.torqueNm(t) - wave(t); };
    const double first = config.paperFirstPulseS;
    const double amplitude = config.paperPulseAmplitudeNm;
    EXPECT_NEAR(pulse(first - 0.01), 0.0, 1e-12);
    EXPECT_NEAR(pulse(first + 0.5 * config.paperPulseRiseS), 0.5 * amplitude, 1e-9);
    for (int k = 0; k < 5; ++k) {
        const double start = first + k * config.paperPulsePeriodS;
        SCOPED_TRACE(start);
        EXPECT_NEAR(pulse(start + config.paperPulseRiseS + 0.01), amplitude, 1e-9);
        EXPECT_NEAR(pulse(start + 0.5 * config.paperPulseDurationS), amplitude, 1e-9);
        EXPECT_NEAR(pulse(start + config.paperPulseDurationS - config.paperPulseRiseS - 0.01),
                    amplitude, 1e-9);
        EXPECT_NEAR(pulse(start + config.paperPulseDurationS + 0.01), 0.0, 1e-9);
        EXPECT_NEAR(pulse(start + config.paperPulsePeriodS - 0.01), 0.0, 1e-9);
    }
    // Before the first pulse only the slow wave acts: 1 N*m at 0.05 Hz.
    for (double t = 0.0; t < first; t += 0.1) {
        EXPECT_NEAR(source.torqueNm(t), std::sin(2.0 * kPi * 0.05 * t), 1e-12) << t;
    }
    EXPECT_EQ(config.paperPulseAmplitudeNm, 2.0);
    EXPECT_EQ(config.paperPulsePeriodS, 10.0);
    EXPECT_EQ(config.paperPulseDurationS, 4.0);
    EXPECT_EQ(config.paperPulseRiseS, 0.3);
}

TEST(PlantDisturbance, ConstantTorqueIsAppliedToTheJoint) {
    const PlantParameters params = referencePlantParameters();
    DisturbanceConfig config;
    config.kind = DisturbanceKind::Sine;
    config.sineAmplitudeNm = 0.0;
    config.sineOffsetNm = 1.0;
    PamJointPlant plant(params, config, 1);
    const double p0 = 3.0;
    const double dp = plant.equilibriumPressureDifferenceBar(0.0, p0);
    plant.reset(0.0, p0 + dp, p0 - dp);
    const PlantState end = runHolding(plant, p0 + dp, p0 - dp, 10.0);
    EXPECT_EQ(end.disturbanceNm, 1.0);
    // Pushed up by roughly 1 N*m over a joint stiffness of tens of N*m/rad.
    EXPECT_GT(end.angleDeg, 0.5);
    EXPECT_LT(end.angleDeg, 5.0);
}

// --- stability, determinism, real-time rules ------------------------------------------------

TEST(PlantStability, ZeroCommandDoesNotBlowUpOverOneMinute) {
    const PlantParameters params = referencePlantParameters();
    for (DisturbanceKind kind :
         {DisturbanceKind::None, DisturbanceKind::Paper, DisturbanceKind::Random}) {
        SCOPED_TRACE(std::string(disturbanceKindName(kind)));
        DisturbanceConfig config;
        config.kind = kind;
        PamJointPlant plant(params, config, 8);
        plant.reset(0.0, 0.0, 0.0);
        double extremeAngle = 0.0;
        double extremeVelocity = 0.0;
        for (int i = 0; i < 60000; ++i) {
            plant.setValveCommands(0.0, 0.0);
            plant.step(kControlPeriodS);
            const PlantState& s = plant.state();
            ASSERT_TRUE(std::isfinite(s.angleDeg) && std::isfinite(s.velocityDegPerS));
            extremeAngle = std::max(extremeAngle, std::abs(s.angleDeg));
            extremeVelocity = std::max(extremeVelocity, std::abs(s.velocityDegPerS));
        }
        EXPECT_LT(extremeAngle, params.hardStopAngleDeg + 3.0);
        EXPECT_LT(extremeVelocity, 1000.0);
        if (kind == DisturbanceKind::None) {
            // Empty muscles: the limb falls onto the lower stop and rests there.
            EXPECT_LT(plant.state().angleDeg, -params.hardStopAngleDeg);
            EXPECT_NEAR(plant.state().velocityDegPerS, 0.0, 0.01);
        }
    }
}

/// A CPM-like command sequence shared by the determinism tests.
std::vector<PlantMeasurement> runScripted(PamJointPlant& plant, int steps) {
    std::vector<PlantMeasurement> readings;
    readings.reserve(steps);
    plant.reset(0.0, 3.0, 3.0);
    for (int i = 0; i < steps; ++i) {
        const double dp = 1.5 * std::sin(2.0 * kPi * 0.5 * i * kControlPeriodS);
        plant.setValveCommands(3.0 + dp, 3.0 - dp);
        plant.step(kControlPeriodS);
        readings.push_back(plant.measure());
    }
    return readings;
}

TEST(PlantDeterminism, SameSeedIsBitIdenticalAndDifferentSeedsDiffer) {
    const PlantParameters params = referencePlantParameters();
    DisturbanceConfig config;
    config.kind = DisturbanceKind::Random;
    PamJointPlant first(params, config, 1234);
    PamJointPlant second(params, config, 1234);
    PamJointPlant third(params, config, 1235);
    const auto a = runScripted(first, 3000);
    const auto b = runScripted(second, 3000);
    const auto c = runScripted(third, 3000);
    bool anyDifference = false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].angleDeg, b[i].angleDeg) << i;
        ASSERT_EQ(a[i].pressureABar, b[i].pressureABar) << i;
        ASSERT_EQ(a[i].pressureBBar, b[i].pressureBBar) << i;
        anyDifference = anyDifference || a[i].angleDeg != c[i].angleDeg;
    }
    EXPECT_EQ(first.state().angleDeg, second.state().angleDeg);
    EXPECT_NE(first.state().angleDeg, third.state().angleDeg);  // disturbance differs too
    EXPECT_TRUE(anyDifference);

    const auto replay = runScripted(first, 3000);  // reset() re-seeds everything
    for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].angleDeg, replay[i].angleDeg) << i;
    }
}

TEST(PlantRealTime, StepMeasureAndCommandsNeverAllocate) {
    const PlantParameters params = referencePlantParameters();
    for (DisturbanceKind kind : {DisturbanceKind::Steps, DisturbanceKind::Sine,
                                 DisturbanceKind::Random, DisturbanceKind::Paper}) {
        SCOPED_TRACE(std::string(disturbanceKindName(kind)));
        DisturbanceConfig config;
        config.kind = kind;
        config.steps = {{0.1, 0.5}, {0.3, -0.5}};
        PamJointPlant plant(params, config, 5);
        plant.reset(0.0, 3.0, 3.0);
        double sink = 0.0;
        const long before = g_allocationCount.load();
        for (int i = 0; i < 2000; ++i) {
            plant.setValveCommands(3.0 + std::sin(i * 0.01), 3.0 - std::sin(i * 0.01));
            plant.step(kControlPeriodS);
            sink += plant.measure().angleDeg + plant.state().muscleForceAN;
        }
        EXPECT_EQ(g_allocationCount.load(), before);
        EXPECT_TRUE(std::isfinite(sink));
    }
}

}  // namespace
}  // namespace softcpm
