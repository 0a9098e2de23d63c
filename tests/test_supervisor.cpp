// Unit tests of the per-tick safety supervisor: one fault injection per fault kind, the
// priority between simultaneous faults, the motion gating, the absence of false positives on
// a realistic CPM stream, reset(), validate() and real-time safety.
#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "AllocationCounter.h"
#include "core/SafetySupervisor.h"

namespace softcpm {
// Readable gtest output for the fault kinds (found by ADL).
// NOLINTNEXTLINE(readability-identifier-naming): the name gtest looks for
void PrintTo(FaultKind kind, std::ostream* os) { *os << faultKindName(kind); }
}  // namespace softcpm

using namespace softcpm;

namespace {

constexpr double kDt = 0.001;  // 1 kHz
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The healthy motion: a 30 deg sine at 0.2 Hz, the joint lagging 20 ms behind it, read
// through an encoder with 0.0052 deg steps; muscle pressures around 3 bar with noise.
constexpr double kAmplitudeDeg = 30.0;
constexpr double kFrequencyHz = 0.2;
constexpr double kQuantumDeg = 0.0052;
constexpr double kLagS = 0.02;
constexpr double kPressureNoiseBar = 0.03;

// Where the fault injections start: t = 2 s, the joint at about 17 deg moving at about
// -30 deg/s, so the reference is "moving" for the stuck check for well over 0.5 s.
constexpr int kInject = 2000;

SupervisorLimits testLimits() {
    SupervisorLimits limits;
    limits.prescribedLowerDeg = -30.0;  // the motion uses the whole prescription
    limits.prescribedUpperDeg = 30.0;
    limits.heartbeatRequired = true;  // a GUI session: every check is live
    limits.stuckTimeS = 0.5;          // the timings below are written for a 0.5 s debounce ...
    limits.stuckBandDeg = 1.0;        // ... without the early rule (20 bands at 30 deg/s: 0.67 s)
    return limits;
}

// Deterministic noise in [-1, 1] per tick and channel (splitmix64), so that the input of any
// tick can be recomputed.
double noise(int tick, int channel) {
    std::uint64_t z = static_cast<std::uint64_t>(tick) * 3u + static_cast<std::uint64_t>(channel) +
                      0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) / static_cast<double>(1ull << 53) * 2.0 - 1.0;
}

double quantise(double angleDeg) { return std::round(angleDeg / kQuantumDeg) * kQuantumDeg; }

double commandA(double t) { return 3.0 + 1.5 * std::sin(2.0 * M_PI * kFrequencyHz * t); }
double commandB(double t) { return 3.0 - 1.5 * std::sin(2.0 * M_PI * kFrequencyHz * t); }

// The healthy input of tick k: what a well-behaved engine would pass in Running.
SupervisorInput healthyInput(int k) {
    const double t = k * kDt;
    const double w = 2.0 * M_PI * kFrequencyHz;
    SupervisorInput in;
    in.timeS = t;
    in.dtS = kDt;
    in.readOk = true;
    in.lastWriteOk = true;
    in.deviceCallS = 0.0002 + 0.0001 * noise(k, 3);
    in.angleDeg = quantise(kAmplitudeDeg * std::sin(w * (t - kLagS)));
    in.velocityDegPerS = kAmplitudeDeg * w * std::cos(w * (t - kLagS)) + 0.5 * noise(k, 4);
    in.referenceSpeedDegPerS = std::fabs(kAmplitudeDeg * w * std::cos(w * t));
    in.referenceDeg = kAmplitudeDeg * std::sin(w * (t - kDt));  // the previous tick's x_d
    in.controllerActive = true;
    in.commandSaturated = false;
    // The valve commands of the previous tick; the measured pressures track them.
    in.commandABar = commandA(t - kDt);
    in.commandBBar = commandB(t - kDt);
    in.pressureABar = commandA(t - kDt) + kPressureNoiseBar * noise(k, 1);
    in.pressureBBar = commandB(t - kDt) + kPressureNoiseBar * noise(k, 2);
    in.patientStop = false;
    in.motionActive = true;
    in.pressureCheckActive = true;
    in.consecutiveOverruns = 0;
    in.heartbeatAgeS = (k % 100) * kDt;  // the GUI beats at 10 Hz
    return in;
}

using Injector = std::function<void(SupervisorInput&, int tick)>;

struct Outcome {
    int tick = -1;  // first tick with a fault; -1: none within the run
    FaultReport report;
    SupervisorInput input;  // what the supervisor saw on that tick
};

// Feeds the healthy stream from tick 0, applying @p inject from @p injectTick on, until the
// first fault (or @p lastTick). Ticks before the returned one all reported None.
Outcome runUntilFault(SafetySupervisor& supervisor, int injectTick, const Injector& inject,
                      int lastTick = 20000) {
    for (int k = 0; k <= lastTick; ++k) {
        SupervisorInput in = healthyInput(k);
        if (k >= injectTick) {
            inject(in, k);
        }
        const FaultReport report = supervisor.check(in);
        if (report.kind != FaultKind::None) {
            return {k, report, in};
        }
    }
    return {};
}

Outcome runUntilFault(int injectTick, const Injector& inject, int lastTick = 20000,
                      const SupervisorLimits& limits = testLimits()) {
    SafetySupervisor supervisor(limits);
    return runUntilFault(supervisor, injectTick, inject, lastTick);
}

}  // namespace

// ---- one fault injection per kind ----------------------------------------------------------

TEST(FaultInjection, DeviceReadErrorOnTheThirdFailedReadInARow) {
    const Outcome o = runUntilFault(kInject, [](SupervisorInput& in, int) { in.readOk = false; });
    // Reads kInject, +1, +2 failed: the third is the limit.
    EXPECT_EQ(o.tick, kInject + 2);
    EXPECT_EQ(o.report.kind, FaultKind::DeviceReadError);
    EXPECT_EQ(o.report.value, 3.0);
    EXPECT_EQ(o.report.limit, 3.0);
    EXPECT_EQ(o.report.channel, 0);
}

TEST(FaultInjection, ReadErrorsMustBeConsecutiveAndFailedReadsAreNotTrusted) {
    // Two failed reads out of every three for 5 s, each carrying garbage that would be a
    // sensor fault if it were checked: never a fault.
    const Outcome o = runUntilFault(
        kInject,
        [](SupervisorInput& in, int k) {
            if ((k - kInject) % 3 != 2) {
                in.readOk = false;
                in.angleDeg = kNaN;
                in.pressureABar = 99.0;
                in.pressureBBar = -99.0;
                in.velocityDegPerS = 1e6;
            }
        },
        kInject + 5000);
    EXPECT_EQ(o.tick, -1) << faultKindName(o.report.kind) << " at tick " << o.tick;
}

TEST(FaultInjection, DeviceWriteErrorImmediately) {
    const Outcome o =
        runUntilFault(kInject, [](SupervisorInput& in, int) { in.lastWriteOk = false; });
    EXPECT_EQ(o.tick, kInject);
    EXPECT_EQ(o.report.kind, FaultKind::DeviceWriteError);
    EXPECT_EQ(o.report.value, 1.0);  // one failed write, the default limit
    EXPECT_EQ(o.report.limit, 1.0);
    EXPECT_EQ(o.report.channel, 0);
}

TEST(FaultInjection, DeviceWriteErrorAfterTheConfiguredRunOfFailures) {
    SupervisorLimits limits = testLimits();
    limits.maxConsecutiveWriteErrors = 3;
    SafetySupervisor supervisor(limits);
    // Isolated failures (a lost reply on a network) are tolerated...
    Outcome o = runUntilFault(supervisor, kInject, [](SupervisorInput& in, int k) {
        in.lastWriteOk = (k - kInject) % 3 != 0;
    });
    EXPECT_EQ(o.tick, -1);
    // ... a run of three is not.
    supervisor.reset();
    o = runUntilFault(supervisor, kInject,
                      [](SupervisorInput& in, int) { in.lastWriteOk = false; });
    EXPECT_EQ(o.tick, kInject + 2);
    EXPECT_EQ(o.report.kind, FaultKind::DeviceWriteError);
    EXPECT_EQ(o.report.value, 3.0);
}

TEST(FaultInjection, DeviceTimeoutImmediately) {
    const Outcome o = runUntilFault(kInject - 10, [](SupervisorInput& in, int k) {
        // Exactly the timeout is still acceptable; just beyond it is not.
        in.deviceCallS = k < kInject ? 0.01 : 0.0125;
    });
    EXPECT_EQ(o.tick, kInject);
    EXPECT_EQ(o.report.kind, FaultKind::DeviceTimeout);
    EXPECT_EQ(o.report.value, 0.0125);
    EXPECT_EQ(o.report.limit, 0.01);
    EXPECT_EQ(o.report.channel, 0);
}

TEST(FaultInjection, SensorNotFiniteOnEachChannel) {
    const double badValues[] = {kNaN, kInf, -kInf};
    for (int channel = 0; channel < 3; ++channel) {
        for (const double bad : badValues) {
            const Outcome o = runUntilFault(kInject, [&](SupervisorInput& in, int) {
                double* fields[] = {&in.angleDeg, &in.pressureABar, &in.pressureBBar};
                *fields[channel] = bad;
            });
            SCOPED_TRACE(::testing::Message() << "channel " << channel << ", value " << bad);
            EXPECT_EQ(o.tick, kInject);
            EXPECT_EQ(o.report.kind, FaultKind::SensorNotFinite);
            EXPECT_EQ(o.report.channel, channel);
            EXPECT_EQ(std::isnan(o.report.value), std::isnan(bad));
            if (!std::isnan(bad)) {
                EXPECT_EQ(o.report.value, bad);
            }
            EXPECT_TRUE(std::isnan(o.report.limit));
        }
    }
}

TEST(FaultInjection, SensorOutOfRangeOnEachChannel) {
    struct Case {
        int channel;
        double value;
        double limit;
    };
    const Case cases[] = {{0, 170.5, 170.0}, {0, -171.0, -170.0}, {1, 10.6, 10.5},
                          {1, -0.6, -0.5},   {2, 11.0, 10.5},     {2, -0.51, -0.5}};
    for (const Case& c : cases) {
        const Outcome o = runUntilFault(kInject, [&](SupervisorInput& in, int) {
            double* fields[] = {&in.angleDeg, &in.pressureABar, &in.pressureBBar};
            *fields[c.channel] = c.value;
        });
        SCOPED_TRACE(::testing::Message() << "channel " << c.channel << ", value " << c.value);
        EXPECT_EQ(o.tick, kInject);
        EXPECT_EQ(o.report.kind, FaultKind::SensorOutOfRange);
        EXPECT_EQ(o.report.channel, c.channel);
        EXPECT_EQ(o.report.value, c.value);
        EXPECT_EQ(o.report.limit, c.limit);
    }
}

TEST(FaultInjection, PressureLimitOnEachValve) {
    struct Case {
        int channel;
        double value;
        double limit;
    };
    const Case cases[] = {{1, 6.4, 6.3}, {1, -0.35, -0.3}, {2, 6.31, 6.3}, {2, -0.4, -0.3}};
    for (const Case& c : cases) {
        const Outcome o = runUntilFault(kInject, [&](SupervisorInput& in, int) {
            (c.channel == 1 ? in.pressureABar : in.pressureBBar) = c.value;
        });
        SCOPED_TRACE(::testing::Message() << "channel " << c.channel << ", value " << c.value);
        EXPECT_EQ(o.tick, kInject);
        EXPECT_EQ(o.report.kind, FaultKind::PressureLimit);
        EXPECT_EQ(o.report.channel, c.channel);
        EXPECT_EQ(o.report.value, c.value);
        EXPECT_EQ(o.report.limit, c.limit);
    }
}

TEST(FaultInjection, AngleOutsideMachineRangeBothSides) {
    for (const double angle : {41.6, -41.6}) {
        const Outcome o =
            runUntilFault(kInject, [&](SupervisorInput& in, int) { in.angleDeg = angle; });
        SCOPED_TRACE(::testing::Message() << "angle " << angle);
        EXPECT_EQ(o.tick, kInject);
        EXPECT_EQ(o.report.kind, FaultKind::AngleOutsideMachineRange);
        EXPECT_EQ(o.report.value, angle);
        EXPECT_EQ(o.report.limit, std::copysign(41.5, angle));  // 40 + 1.5 margin
        EXPECT_EQ(o.report.channel, 0);
    }
}

TEST(FaultInjection, AngleOutsidePrescribedRangeBothSides) {
    for (const double angle : {33.1, -33.1}) {
        const Outcome o =
            runUntilFault(kInject, [&](SupervisorInput& in, int) { in.angleDeg = angle; });
        SCOPED_TRACE(::testing::Message() << "angle " << angle);
        EXPECT_EQ(o.tick, kInject);
        EXPECT_EQ(o.report.kind, FaultKind::AngleOutsidePrescribedRange);
        EXPECT_EQ(o.report.value, angle);
        EXPECT_EQ(o.report.limit, std::copysign(33.0, angle));  // 30 + 3 margin
        EXPECT_EQ(o.report.channel, 0);
    }
}

TEST(FaultInjection, VelocityLimitBothSides) {
    for (const double velocity : {90.5, -95.0}) {
        const Outcome o = runUntilFault(
            kInject, [&](SupervisorInput& in, int) { in.velocityDegPerS = velocity; });
        SCOPED_TRACE(::testing::Message() << "velocity " << velocity);
        EXPECT_EQ(o.tick, kInject);
        EXPECT_EQ(o.report.kind, FaultKind::VelocityLimit);
        EXPECT_EQ(o.report.value, velocity);
        EXPECT_EQ(o.report.limit, std::copysign(90.0, velocity));
        EXPECT_EQ(o.report.channel, 0);
    }
    // A broken estimate is not a safe one.
    const Outcome o =
        runUntilFault(kInject, [](SupervisorInput& in, int) { in.velocityDegPerS = kNaN; });
    EXPECT_EQ(o.tick, kInject);
    EXPECT_EQ(o.report.kind, FaultKind::VelocityLimit);
}

TEST(FaultInjection, SensorStuckAfterHalfASecondFrozen) {
    const double frozen = healthyInput(kInject - 1).angleDeg;
    ASSERT_NE(frozen, healthyInput(kInject - 2).angleDeg) << "the joint must be moving here";
    const Outcome o =
        runUntilFault(kInject, [&](SupervisorInput& in, int) { in.angleDeg = frozen; });
    // The band's anchor is the last reading that left it, at most 1 deg before the frozen
    // one: 34 ticks at the 30 deg/s here. 0.5 s after the anchor at 1 kHz is 500 ticks.
    EXPECT_GE(o.tick, kInject + 466);
    EXPECT_LE(o.tick, kInject + 500);
    EXPECT_EQ(o.report.kind, FaultKind::SensorStuck);
    EXPECT_NEAR(o.report.value, 0.5, 1.5 * kDt);
    EXPECT_EQ(o.report.limit, 0.5);
    EXPECT_EQ(o.report.channel, 0);
}

TEST(FaultInjection, SensorStuckEarlyOnAFastStroke) {
    // Default limits: frozen while the reference runs at about 30 deg/s, 2 deg (20 bands) of
    // reference motion take 0.067 s, so the third of stuck_time_s (0.1 s) applies.
    SupervisorLimits limits = testLimits();
    limits.stuckTimeS = SupervisorLimits{}.stuckTimeS;
    limits.stuckBandDeg = SupervisorLimits{}.stuckBandDeg;
    const double frozen = healthyInput(kInject - 1).angleDeg;
    const Outcome o = runUntilFault(
        kInject, [&](SupervisorInput& in, int) { in.angleDeg = frozen; }, 20000, limits);
    EXPECT_GE(o.tick, kInject + 95);
    EXPECT_LE(o.tick, kInject + 100);
    EXPECT_EQ(o.report.kind, FaultKind::SensorStuck);
    EXPECT_NEAR(o.report.limit, 0.1, 1e-12);
}

TEST(FaultInjection, SensorStuckOnANoisyReading) {
    // A stuck potentiometer still shows its noise: +-0.06 deg (six times the reference
    // sensor's sigma) around the frozen value never repeats a reading, and is still stuck.
    const double frozen = healthyInput(kInject - 1).angleDeg;
    int repeats = 0;
    double previous = kNaN;
    const Outcome o = runUntilFault(kInject, [&](SupervisorInput& in, int k) {
        in.angleDeg = frozen + 0.06 * noise(k, 5);
        repeats += in.angleDeg == previous ? 1 : 0;
        previous = in.angleDeg;
    });
    EXPECT_EQ(repeats, 0);
    EXPECT_GE(o.tick, kInject + 466);
    EXPECT_LE(o.tick, kInject + 500);
    EXPECT_EQ(o.report.kind, FaultKind::SensorStuck);
    EXPECT_NEAR(o.report.value, 0.5, 1.5 * kDt);
    EXPECT_EQ(o.report.limit, 0.5);

    // A reading that creeps by more than the band restarts the window: 2.5 deg/s of creep
    // (the way the joint moved) leaves a 1 deg band within 0.4 s, short of the 0.5 s.
    const Outcome creeping = runUntilFault(
        kInject,
        [&](SupervisorInput& in, int k) {
            in.angleDeg = frozen - 2.5 * (k - kInject) * kDt;
            in.referenceDeg = in.angleDeg;  // only the stuck check looks at this
        },
        kInject + 3000);
    EXPECT_EQ(creeping.tick, -1) << faultKindName(creeping.report.kind);
}

TEST(FaultInjection, SaturatedButNotMovingAfterItsTime) {
    // The controller at a valve limit, the joint still (a NaN velocity counts as still too).
    // (A NaN velocity would count as still, but the velocity limit reports it first.)
    for (const double velocity : {0.0, 0.99, -0.99}) {
        SCOPED_TRACE(::testing::Message() << "velocity " << velocity);
        const Outcome o = runUntilFault(kInject, [&](SupervisorInput& in, int) {
            in.commandSaturated = true;
            in.velocityDegPerS = velocity;
        });
        EXPECT_GE(o.tick, kInject + 299);
        EXPECT_LE(o.tick, kInject + 300);
        EXPECT_EQ(o.report.kind, FaultKind::SaturatedNotMoving);
        EXPECT_NEAR(o.report.value, 0.3, 1.5 * kDt);
        EXPECT_EQ(o.report.limit, 0.3);
        EXPECT_EQ(o.report.channel, 0);
    }
    // Saturated while moving (a fast stroke), or still while not saturated, or the controller
    // not driving: no fault.
    const std::vector<Injector> healthy = {
        [](SupervisorInput& in, int) { in.commandSaturated = true; },
        [](SupervisorInput& in, int) {
            in.commandSaturated = true;
            in.velocityDegPerS = 1.0;
        },
        [](SupervisorInput& in, int) { in.velocityDegPerS = 0.0; },
        [](SupervisorInput& in, int) {
            in.commandSaturated = true;
            in.velocityDegPerS = 0.0;
            in.controllerActive = false;
        },
    };
    for (std::size_t i = 0; i < healthy.size(); ++i) {
        // The sine's velocity passes zero: keep the first case's window away from that.
        const Outcome o = runUntilFault(kInject, healthy[i], kInject + 1500);
        EXPECT_EQ(o.tick, -1) << "case " << i << ": " << faultKindName(o.report.kind);
    }
    // A tick that moves restarts the time.
    const Outcome o = runUntilFault(kInject, [](SupervisorInput& in, int k) {
        in.commandSaturated = true;
        in.velocityDegPerS = k == kInject + 200 ? 5.0 : 0.0;
    });
    EXPECT_GE(o.tick, kInject + 200 + 299);
    EXPECT_LE(o.tick, kInject + 200 + 300);
    EXPECT_EQ(o.report.kind, FaultKind::SaturatedNotMoving);
}

TEST(FaultInjection, TrackingErrorBeyondItsBoundForItsTime) {
    for (const double error : {10.5, -10.5, kNaN}) {
        SCOPED_TRACE(::testing::Message() << "error " << error);
        const Outcome o = runUntilFault(
            kInject, [&](SupervisorInput& in, int) { in.referenceDeg = in.angleDeg - error; });
        EXPECT_GE(o.tick, kInject + 999);
        EXPECT_LE(o.tick, kInject + 1000);
        EXPECT_EQ(o.report.kind, FaultKind::TrackingErrorLimit);
        if (std::isnan(error)) {
            EXPECT_TRUE(std::isnan(o.report.value));
        } else {
            EXPECT_NEAR(o.report.value, error, 1e-9);
            EXPECT_EQ(o.report.limit, std::copysign(10.0, error));
        }
    }
    // Inside the bound, or beyond it with the controller off (checks, ramp-down): no fault.
    Outcome o = runUntilFault(
        kInject, [](SupervisorInput& in, int) { in.referenceDeg = in.angleDeg - 9.9; },
        kInject + 3000);
    EXPECT_EQ(o.tick, -1) << faultKindName(o.report.kind);
    o = runUntilFault(
        kInject,
        [](SupervisorInput& in, int) {
            in.referenceDeg = in.angleDeg - 20.0;
            in.controllerActive = false;
        },
        kInject + 3000);
    EXPECT_EQ(o.tick, -1) << faultKindName(o.report.kind);
    // One tick back inside restarts the time.
    o = runUntilFault(kInject, [](SupervisorInput& in, int k) {
        in.referenceDeg = in.angleDeg - (k == kInject + 500 ? 0.0 : 12.0);
    });
    EXPECT_GE(o.tick, kInject + 500 + 999);
    EXPECT_LE(o.tick, kInject + 500 + 1000);
    EXPECT_EQ(o.report.kind, FaultKind::TrackingErrorLimit);
}

TEST(Priority, StuckBeforeSaturatedBeforeTrackingError) {
    // A blocked joint shows all three; with equal times the documented order decides.
    SupervisorLimits limits = testLimits();
    limits.stuckTimeS = 0.3;
    limits.saturatedStillTimeS = 0.3;
    limits.trackingErrorTimeS = 0.3;
    limits.trackingErrorLimitDeg = 1.0;
    const double frozen = healthyInput(kInject - 1).angleDeg;
    auto blocked = [&](SupervisorInput& in, int) {
        in.angleDeg = frozen;
        in.velocityDegPerS = 0.0;
        in.commandSaturated = true;
        in.referenceDeg = frozen + 5.0;
    };
    Outcome o = runUntilFault(kInject, blocked, 20000, limits);
    EXPECT_EQ(o.report.kind, FaultKind::SensorStuck);
    // Without the stuck check (reference below its speed), saturation comes next ...
    o = runUntilFault(
        kInject,
        [&](SupervisorInput& in, int k) {
            blocked(in, k);
            in.referenceSpeedDegPerS = 1.0;
        },
        20000, limits);
    EXPECT_EQ(o.tick, kInject + 299);
    EXPECT_EQ(o.report.kind, FaultKind::SaturatedNotMoving);
    // ... and the tracking error last.
    o = runUntilFault(
        kInject,
        [&](SupervisorInput& in, int k) {
            blocked(in, k);
            in.referenceSpeedDegPerS = 1.0;
            in.commandSaturated = false;
        },
        20000, limits);
    EXPECT_EQ(o.tick, kInject + 299);
    EXPECT_EQ(o.report.kind, FaultKind::TrackingErrorLimit);
}

TEST(FaultInjection, PressureNotFollowingOnEachValve) {
    // A leak on muscle A: 1.5 bar short of the command.
    Outcome o = runUntilFault(
        kInject, [](SupervisorInput& in, int) { in.pressureABar = in.commandABar - 1.5; });
    EXPECT_GE(o.tick, kInject + 299);  // 0.3 s of ticks, the first counting
    EXPECT_LE(o.tick, kInject + 300);
    EXPECT_EQ(o.report.kind, FaultKind::PressureNotFollowing);
    EXPECT_EQ(o.report.channel, 1);
    EXPECT_EQ(o.report.value, o.input.pressureABar - o.input.commandABar);
    EXPECT_EQ(o.report.limit, -1.0);

    // A valve stuck open on muscle B: 1.3 bar above the command.
    o = runUntilFault(kInject,
                      [](SupervisorInput& in, int) { in.pressureBBar = in.commandBBar + 1.3; });
    EXPECT_GE(o.tick, kInject + 299);
    EXPECT_LE(o.tick, kInject + 300);
    EXPECT_EQ(o.report.kind, FaultKind::PressureNotFollowing);
    EXPECT_EQ(o.report.channel, 2);
    EXPECT_EQ(o.report.value, o.input.pressureBBar - o.input.commandBBar);
    EXPECT_EQ(o.report.limit, 1.0);
}

TEST(FaultInjection, PressureNotFollowingNeedsAnUnbrokenError) {
    // One good tick 200 ms into the leak restarts the 0.3 s.
    const int goodTick = kInject + 200;
    const Outcome o = runUntilFault(kInject, [&](SupervisorInput& in, int k) {
        if (k != goodTick) {
            in.pressureABar = in.commandABar - 1.5;
        }
    });
    EXPECT_GE(o.tick, goodTick + 300);
    EXPECT_LE(o.tick, goodTick + 301);
    EXPECT_EQ(o.report.kind, FaultKind::PressureNotFollowing);
}

TEST(FaultInjection, ConsecutiveOverrunsOnTheTickTheCountReachesTheLimit) {
    // From kInject on every tick overruns; the engine counts them.
    const Outcome o = runUntilFault(
        kInject, [](SupervisorInput& in, int k) { in.consecutiveOverruns = k - kInject + 1; });
    EXPECT_EQ(o.tick, kInject + 49);
    EXPECT_EQ(o.report.kind, FaultKind::ConsecutiveOverruns);
    EXPECT_EQ(o.report.value, 50.0);
    EXPECT_EQ(o.report.limit, 50.0);
    EXPECT_EQ(o.report.channel, 0);
}

TEST(FaultInjection, GuiHeartbeatLostOnTheTickItsAgeExceedsTheTimeout) {
    // The last heartbeat arrives on kInject; the age exceeds 1 s on the 1001st tick after.
    const Injector silentGui = [](SupervisorInput& in, int k) {
        in.heartbeatAgeS = (k - kInject) / 1000.0;
    };
    const Outcome o = runUntilFault(kInject, silentGui);
    EXPECT_EQ(o.tick, kInject + 1001);
    EXPECT_EQ(o.report.kind, FaultKind::GuiHeartbeatLost);
    EXPECT_EQ(o.report.value, 1.001);
    EXPECT_EQ(o.report.limit, 1.0);
    EXPECT_EQ(o.report.channel, 0);

    // Without a GUI nobody sends heartbeats: no fault.
    SupervisorLimits cli = testLimits();
    cli.heartbeatRequired = false;
    EXPECT_EQ(runUntilFault(kInject, silentGui, kInject + 5000, cli).tick, -1);
}

TEST(FaultInjection, PatientStopImmediately) {
    const Outcome o =
        runUntilFault(kInject, [](SupervisorInput& in, int) { in.patientStop = true; });
    EXPECT_EQ(o.tick, kInject);
    EXPECT_EQ(o.report.kind, FaultKind::PatientStop);
    EXPECT_TRUE(std::isnan(o.report.value));
    EXPECT_TRUE(std::isnan(o.report.limit));
    EXPECT_EQ(o.report.channel, 0);
}

TEST(FaultInjection, HealthyTickReportsAnEmptyReport) {
    SafetySupervisor supervisor(testLimits());
    const FaultReport r = supervisor.check(healthyInput(kInject));
    EXPECT_EQ(r.kind, FaultKind::None);
    EXPECT_EQ(r.value, 0.0);
    EXPECT_EQ(r.limit, 0.0);
    EXPECT_EQ(r.channel, 0);
}

TEST(FaultInjection, FailedReadsHoldTheTimersInsteadOfRestartingThem) {
    // A frozen sensor behind a flaky bus (one failed read in 50) is still caught: the failed
    // ticks are skipped, not counted as a change.
    const double frozen = healthyInput(kInject - 1).angleDeg;
    Outcome o = runUntilFault(kInject, [&](SupervisorInput& in, int k) {
        in.angleDeg = frozen;
        in.readOk = (k - kInject) % 50 != 25;
    });
    EXPECT_GE(o.tick, kInject + 466 + 9);  // 500 trusted ticks, 10 failed reads among them
    EXPECT_LE(o.tick, kInject + 500 + 10);
    EXPECT_EQ(o.report.kind, FaultKind::SensorStuck);

    // The same for a leak.
    o = runUntilFault(kInject, [&](SupervisorInput& in, int k) {
        in.pressureABar = in.commandABar - 1.5;
        in.readOk = (k - kInject) % 50 != 25;
    });
    EXPECT_GE(o.tick, kInject + 299 + 5);  // 300 trusted ticks, 6 failed reads among them
    EXPECT_LE(o.tick, kInject + 300 + 6);
    EXPECT_EQ(o.report.kind, FaultKind::PressureNotFollowing);
}

TEST(FaultInjection, BrokenInputsFailSafe) {
    // A NaN duration, heartbeat age or command is not evidence that all is well.
    Outcome o = runUntilFault(kInject, [](SupervisorInput& in, int) { in.deviceCallS = kNaN; });
    EXPECT_EQ(o.tick, kInject);
    EXPECT_EQ(o.report.kind, FaultKind::DeviceTimeout);

    o = runUntilFault(kInject, [](SupervisorInput& in, int) { in.heartbeatAgeS = kNaN; });
    EXPECT_EQ(o.tick, kInject);
    EXPECT_EQ(o.report.kind, FaultKind::GuiHeartbeatLost);

    o = runUntilFault(kInject, [](SupervisorInput& in, int) { in.commandBBar = kNaN; });
    EXPECT_GE(o.tick, kInject + 299);
    EXPECT_LE(o.tick, kInject + 300);
    EXPECT_EQ(o.report.kind, FaultKind::PressureNotFollowing);
    EXPECT_EQ(o.report.channel, 2);

    // A NaN tick period must not poison the stuck timer for good.
    const double frozen = healthyInput(kInject - 1).angleDeg;
    o = runUntilFault(kInject, [&](SupervisorInput& in, int k) {
        in.angleDeg = frozen;
        if (k == kInject + 10) {
            in.dtS = kNaN;
        }
    });
    EXPECT_GE(o.tick, kInject + 467);  // that tick added nothing
    EXPECT_LE(o.tick, kInject + 501);
    EXPECT_EQ(o.report.kind, FaultKind::SensorStuck);
}

// ---- priority --------------------------------------------------------------------------

TEST(Priority, HigherOfTwoSimultaneousThresholdFaultsWins) {
    struct Fault {
        const char* name;
        Injector inject;
    };
    // In the documented priority order; each touches its own input so that any two combine.
    const Fault faults[] = {
        {"write", [](SupervisorInput& in, int) { in.lastWriteOk = false; }},
        {"timeout", [](SupervisorInput& in, int) { in.deviceCallS = 0.02; }},
        {"not finite p_b", [](SupervisorInput& in, int) { in.pressureBBar = kNaN; }},
        {"p_a beyond its sensor", [](SupervisorInput& in, int) { in.pressureABar = 10.6; }},
        {"machine range", [](SupervisorInput& in, int) { in.angleDeg = 41.6; }},
        {"velocity", [](SupervisorInput& in, int) { in.velocityDegPerS = 95.0; }},
        {"overruns", [](SupervisorInput& in, int) { in.consecutiveOverruns = 50; }},
        {"heartbeat", [](SupervisorInput& in, int) { in.heartbeatAgeS = 2.0; }},
        {"patient stop", [](SupervisorInput& in, int) { in.patientStop = true; }},
    };
    const FaultKind expected[] = {FaultKind::DeviceWriteError,
                                  FaultKind::DeviceTimeout,
                                  FaultKind::SensorNotFinite,
                                  FaultKind::SensorOutOfRange,
                                  FaultKind::AngleOutsideMachineRange,
                                  FaultKind::VelocityLimit,
                                  FaultKind::ConsecutiveOverruns,
                                  FaultKind::GuiHeartbeatLost,
                                  FaultKind::PatientStop};
    const int n = static_cast<int>(std::size(faults));
    for (int high = 0; high < n; ++high) {
        for (int low = high + 1; low < n; ++low) {
            const Outcome o = runUntilFault(kInject, [&](SupervisorInput& in, int k) {
                faults[low].inject(in, k);
                faults[high].inject(in, k);
            });
            SCOPED_TRACE(::testing::Message() << faults[high].name << " + " << faults[low].name);
            EXPECT_EQ(o.tick, kInject);
            EXPECT_EQ(o.report.kind, expected[high]);
        }
    }
}

TEST(Priority, WithinTheSensorGroups) {
    struct Case {
        const char* name;
        Injector inject;
        FaultKind kind;
        int channel;
    };
    const Case cases[] = {
        // A non-finite reading on a later channel outranks a span violation on an earlier one.
        {"p_b NaN, angle beyond its sensor",
         [](SupervisorInput& in, int) {
             in.pressureBBar = kNaN;
             in.angleDeg = 175.0;
         },
         FaultKind::SensorNotFinite, 2},
        {"p_b beyond its sensor, p_a beyond its limit",
         [](SupervisorInput& in, int) {
             in.pressureBBar = 11.0;
             in.pressureABar = 6.5;
         },
         FaultKind::SensorOutOfRange, 2},
        {"p_b beyond its limit, angle beyond the machine",
         [](SupervisorInput& in, int) {
             in.pressureBBar = 6.5;
             in.angleDeg = -42.0;
         },
         FaultKind::PressureLimit, 2},
        // Beyond the machine is beyond the prescription too.
        {"angle beyond machine and prescription",
         [](SupervisorInput& in, int) { in.angleDeg = 42.0; }, FaultKind::AngleOutsideMachineRange,
         0},
        {"angle beyond the prescription, velocity",
         [](SupervisorInput& in, int) {
             in.angleDeg = 34.0;
             in.velocityDegPerS = 100.0;
         },
         FaultKind::AngleOutsidePrescribedRange, 0},
        {"both pressures beyond the limit: p_a first",
         [](SupervisorInput& in, int) {
             in.pressureABar = 6.5;
             in.pressureBBar = 7.0;
         },
         FaultKind::PressureLimit, 1},
    };
    for (const Case& c : cases) {
        const Outcome o = runUntilFault(kInject, c.inject);
        SCOPED_TRACE(c.name);
        EXPECT_EQ(o.tick, kInject);
        EXPECT_EQ(o.report.kind, c.kind);
        EXPECT_EQ(o.report.channel, c.channel);
    }
}

TEST(Priority, TimedAndCountedFaults) {
    const double frozen = healthyInput(kInject - 1).angleDeg;
    SupervisorLimits limits = testLimits();
    limits.stuckTimeS = 0.3;  // stuck due at most 34 ticks before not-following

    // Stuck sensor and leak together: stuck wins.
    Outcome o = runUntilFault(
        kInject,
        [&](SupervisorInput& in, int) {
            in.angleDeg = frozen;
            in.pressureABar = in.commandABar - 2.0;
        },
        20000, limits);
    EXPECT_GE(o.tick, kInject + 266);
    EXPECT_LE(o.tick, kInject + 300);
    EXPECT_EQ(o.report.kind, FaultKind::SensorStuck);

    // Leak, and the overrun limit reached on the tick the leak becomes due: not following wins.
    SafetySupervisor supervisor(limits);
    int dueTick = -1;
    o = runUntilFault(supervisor, kInject, [&](SupervisorInput& in, int k) {
        in.pressureABar = in.commandABar - 2.0;
        if (k >= kInject + 299) {
            in.consecutiveOverruns = 100;
            dueTick = dueTick < 0 ? k : dueTick;
        }
    });
    EXPECT_EQ(o.tick, dueTick);
    EXPECT_EQ(o.report.kind, FaultKind::PressureNotFollowing);

    // Third failed read while the previous write failed too: the read error wins.
    o = runUntilFault(kInject, [&](SupervisorInput& in, int k) {
        in.readOk = false;
        in.lastWriteOk = k < kInject + 2;
    });
    EXPECT_EQ(o.tick, kInject + 2);
    EXPECT_EQ(o.report.kind, FaultKind::DeviceReadError);
}

TEST(Priority, AHigherFaultDoesNotHideTheStuckTimer) {
    // Sensor frozen; on the tick the stuck check becomes due the velocity estimate spikes.
    // The velocity fault is reported first, and the stuck timer kept running underneath.
    const double frozen = healthyInput(kInject - 1).angleDeg;
    const int dueTick =
        runUntilFault(kInject, [&](SupervisorInput& in, int) { in.angleDeg = frozen; }).tick;
    ASSERT_GT(dueTick, kInject);
    SafetySupervisor supervisor(testLimits());
    const Outcome o = runUntilFault(supervisor, kInject, [&](SupervisorInput& in, int k) {
        in.angleDeg = frozen;
        if (k == dueTick) {
            in.velocityDegPerS = 200.0;
        }
    });
    EXPECT_EQ(o.tick, dueTick);
    EXPECT_EQ(o.report.kind, FaultKind::VelocityLimit);
    SupervisorInput next = healthyInput(dueTick + 1);
    next.angleDeg = frozen;
    EXPECT_EQ(supervisor.check(next).kind, FaultKind::SensorStuck);
}

// ---- gating by the session state -------------------------------------------------------

TEST(MotionGating, PrescribedRangeOnlyInMotionMachineRangeAlways) {
    // Idle beyond the prescription (but inside the machine): no fault. (Idle: the controller
    // is off too, and with it the tracking check.)
    Outcome o = runUntilFault(
        kInject,
        [](SupervisorInput& in, int) {
            in.motionActive = false;
            in.controllerActive = false;
            in.angleDeg = 36.0;
        },
        kInject + 3000);
    EXPECT_EQ(o.tick, -1) << faultKindName(o.report.kind);

    // The same angle once the motion starts: at once.
    o = runUntilFault(kInject, [](SupervisorInput& in, int k) {
        in.motionActive = k >= kInject + 1000;
        in.controllerActive = in.motionActive;
        in.angleDeg = 36.0;
    });
    EXPECT_EQ(o.tick, kInject + 1000);
    EXPECT_EQ(o.report.kind, FaultKind::AngleOutsidePrescribedRange);

    // Idle beyond the machine's range: the hardware limit holds in every state.
    o = runUntilFault(kInject, [](SupervisorInput& in, int) {
        in.motionActive = false;
        in.angleDeg = -42.0;
    });
    EXPECT_EQ(o.tick, kInject);
    EXPECT_EQ(o.report.kind, FaultKind::AngleOutsideMachineRange);
    EXPECT_EQ(o.report.limit, -41.5);
}

TEST(MotionGating, StuckOnlyWhileTheReferenceMoves) {
    const double frozen = healthyInput(kInject - 1).angleDeg;
    // Not in motion: a resting joint is not a stuck sensor.
    Outcome o = runUntilFault(
        kInject,
        [&](SupervisorInput& in, int) {
            in.angleDeg = frozen;
            in.motionActive = false;
            in.controllerActive = false;
        },
        kInject + 3000);
    EXPECT_EQ(o.tick, -1) << faultKindName(o.report.kind);

    // In motion but the reference (nearly) at rest.
    o = runUntilFault(
        kInject,
        [&](SupervisorInput& in, int) {
            in.angleDeg = frozen;
            in.referenceSpeedDegPerS = 1.99;
            in.referenceDeg = frozen;  // a reference that barely moves stays near the joint
        },
        kInject + 3000);
    EXPECT_EQ(o.tick, -1) << faultKindName(o.report.kind);

    // A tick at rest 400 ms into the freeze restarts the 0.5 s.
    const int restTick = kInject + 400;
    o = runUntilFault(kInject, [&](SupervisorInput& in, int k) {
        in.angleDeg = frozen;
        if (k == restTick) {
            in.referenceSpeedDegPerS = 0.0;
        }
    });
    EXPECT_GE(o.tick, restTick + 500);
    EXPECT_LE(o.tick, restTick + 501);
    EXPECT_EQ(o.report.kind, FaultKind::SensorStuck);
}

TEST(MotionGating, FollowingOnlyWhenThePressureCheckIsActive) {
    const Outcome o = runUntilFault(
        kInject,
        [](SupervisorInput& in, int) {
            in.pressureCheckActive = false;
            in.pressureABar = in.commandABar - 1.5;  // inside [min, max] over the whole cycle
            in.pressureBBar = in.commandBBar + 1.5;
        },
        kInject + 3000);
    EXPECT_EQ(o.tick, -1) << faultKindName(o.report.kind);

    // Time spent with the check off does not count once it comes on: 0.3 s from then.
    const int activeTick = kInject + 1000;
    const Outcome late = runUntilFault(kInject, [&](SupervisorInput& in, int k) {
        in.pressureCheckActive = k >= activeTick;
        in.pressureABar = in.commandABar - 1.5;
    });
    EXPECT_GE(late.tick, activeTick + 299);
    EXPECT_LE(late.tick, activeTick + 300);
    EXPECT_EQ(late.report.kind, FaultKind::PressureNotFollowing);
}

// ---- no false positives ----------------------------------------------------------------

TEST(HealthyStream, SixtySecondsOfCpmMotionRaiseNoFault) {
    SafetySupervisor supervisor(testLimits());
    int faults = 0;
    int firstFaultTick = -1;
    FaultReport firstFault;
    int repeatsWhileMoving = 0;  // the stuck check must actually see repeated readings
    double minAngle = 0.0;
    double maxAngle = 0.0;
    double previousAngle = kNaN;
    for (int k = 0; k < 60000; ++k) {
        SupervisorInput in = healthyInput(k);
        // Real hardware hiccups: an isolated failed read now and then, short overrun bursts.
        if (k % 7001 == 7000) {
            in.readOk = false;
        }
        if (k % 5003 < 3) {
            in.consecutiveOverruns = k % 5003 + 1;
        }
        if (in.angleDeg == previousAngle && in.referenceSpeedDegPerS >= 2.0) {
            ++repeatsWhileMoving;
        }
        previousAngle = in.angleDeg;
        minAngle = std::min(minAngle, in.angleDeg);
        maxAngle = std::max(maxAngle, in.angleDeg);

        const FaultReport r = supervisor.check(in);
        if (r.kind != FaultKind::None) {
            if (faults == 0) {
                firstFaultTick = k;
                firstFault = r;
            }
            ++faults;
        }
    }
    EXPECT_EQ(faults, 0) << "first: " << faultKindName(firstFault.kind) << " at tick "
                         << firstFaultTick << " value " << firstFault.value << " limit "
                         << firstFault.limit << " channel " << int(firstFault.channel);
    EXPECT_GT(repeatsWhileMoving, 100);
    EXPECT_LT(minAngle, -29.9);
    EXPECT_GT(maxAngle, 29.9);
}

// ---- reset -------------------------------------------------------------------------------

TEST(Reset, StuckTimerStartsFromZero) {
    const double frozen = healthyInput(kInject - 1).angleDeg;
    const int resetTick = kInject + 400;  // 0.4 s frozen: 0.1 s short of a fault
    SafetySupervisor supervisor(testLimits());
    int faultTick = -1;
    FaultKind kind = FaultKind::None;
    for (int k = 0; k < kInject + 2000 && faultTick < 0; ++k) {
        if (k == resetTick) {
            supervisor.reset();
        }
        SupervisorInput in = healthyInput(k);
        if (k >= kInject) {
            in.angleDeg = frozen;
        }
        kind = supervisor.check(in).kind;
        if (kind != FaultKind::None) {
            faultTick = k;
        }
    }
    // After the reset the first reading is the new reference; 500 repeats follow.
    EXPECT_GE(faultTick, resetTick + 499);
    EXPECT_LE(faultTick, resetTick + 501);
    EXPECT_EQ(kind, FaultKind::SensorStuck);
}

TEST(Reset, FollowingTimerStartsFromZero) {
    const int resetTick = kInject + 200;
    SafetySupervisor supervisor(testLimits());
    int faultTick = -1;
    for (int k = 0; k < kInject + 2000 && faultTick < 0; ++k) {
        if (k == resetTick) {
            supervisor.reset();
        }
        SupervisorInput in = healthyInput(k);
        if (k >= kInject) {
            in.pressureBBar = in.commandBBar - 1.5;
        }
        if (supervisor.check(in).kind != FaultKind::None) {
            faultTick = k;
        }
    }
    EXPECT_GE(faultTick, resetTick + 299);
    EXPECT_LE(faultTick, resetTick + 300);
}

TEST(Reset, ReadErrorCountStartsFromZero) {
    SafetySupervisor supervisor(testLimits());
    SupervisorInput failed = healthyInput(kInject);
    failed.readOk = false;
    EXPECT_EQ(supervisor.check(failed).kind, FaultKind::None);
    EXPECT_EQ(supervisor.check(failed).kind, FaultKind::None);
    supervisor.reset();
    EXPECT_EQ(supervisor.check(failed).kind, FaultKind::None);
    EXPECT_EQ(supervisor.check(failed).kind, FaultKind::None);
    EXPECT_EQ(supervisor.check(failed).kind, FaultKind::DeviceReadError);
}

// ---- validate ----------------------------------------------------------------------------

TEST(Validate, DefaultsAndBoundariesAreAccepted) {
    EXPECT_EQ(SafetySupervisor::validate(SupervisorLimits{}), "");
    EXPECT_EQ(SafetySupervisor::validate(testLimits()), "");
    SupervisorLimits l;
    l.prescribedMarginDeg = 0.0;
    l.machineMarginDeg = 0.0;
    l.prescribedLowerDeg = -40.0;
    l.prescribedUpperDeg = 40.0;
    l.maxConsecutiveOverruns = 1;
    l.maxConsecutiveReadErrors = 1;
    EXPECT_EQ(SafetySupervisor::validate(l), "");
}

TEST(Validate, MessagesNameTheFieldAndTheAllowedRange) {
    struct Case {
        std::function<void(SupervisorLimits&)> mutate;
        const char* field;
        const char* range;
    };
    const std::vector<Case> cases = {
        {[](auto& l) { l.prescribedLowerDeg = -45.0; }, "prescribed_lower_deg", "[-40, 40)"},
        {[](auto& l) { l.prescribedLowerDeg = kNaN; }, "prescribed_lower_deg", "[-40, 40)"},
        {[](auto& l) { l.prescribedLowerDeg = 40.0; }, "prescribed_lower_deg", "[-40, 40)"},
        {[](auto& l) { l.prescribedUpperDeg = 41.0; }, "prescribed_upper_deg", "(-40, 40]"},
        {[](auto& l) {
             l.prescribedLowerDeg = 10.0;
             l.prescribedUpperDeg = 10.0;
         },
         "prescribed_upper_deg", "(10, 40]"},
        {[](auto& l) { l.prescribedMarginDeg = -1.0; }, "prescribed_margin_deg", "at least 0 deg"},
        {[](auto& l) { l.machineLimitDeg = 0.0; }, "machine_limit_deg", "greater than 0 deg"},
        {[](auto& l) { l.machineLimitDeg = kInf; }, "machine_limit_deg", "greater than 0 deg"},
        {[](auto& l) { l.machineMarginDeg = -0.5; }, "machine_margin_deg", "at least 0 deg"},
        {[](auto& l) { l.maxVelocityDegPerS = 0.0; }, "max_velocity_deg_per_s",
         "greater than 0 deg/s"},
        {[](auto& l) { l.minPressureBar = kNaN; }, "min_pressure_bar", "finite"},
        {[](auto& l) { l.maxPressureBar = -0.3; }, "max_pressure_bar", "greater than -0.3 bar"},
        {[](auto& l) { l.maxPressureBar = kInf; }, "max_pressure_bar", "greater than -0.3 bar"},
        {[](auto& l) { l.angleSensorMinDeg = -41.5; }, "angle_sensor_min_deg",
         "less than -41.5 deg"},
        {[](auto& l) { l.angleSensorMaxDeg = 40.0; }, "angle_sensor_max_deg",
         "greater than 41.5 deg"},
        {[](auto& l) { l.pressureSensorMinBar = -0.3; }, "pressure_sensor_min_bar",
         "less than -0.3 bar"},
        {[](auto& l) { l.pressureSensorMaxBar = 6.0; }, "pressure_sensor_max_bar",
         "greater than 6.3 bar"},
        {[](auto& l) { l.stuckTimeS = 0.0; }, "stuck_time_s", "greater than 0 s"},
        {[](auto& l) { l.stuckMinReferenceSpeedDegPerS = -1.0; },
         "stuck_min_reference_speed_deg_per_s", "greater than 0 deg/s"},
        {[](auto& l) { l.stuckBandDeg = 0.0; }, "stuck_band_deg", "greater than 0 deg"},
        {[](auto& l) { l.trackingErrorLimitDeg = kNaN; }, "tracking_error_limit_deg",
         "greater than 0 deg"},
        {[](auto& l) { l.trackingErrorTimeS = 0.0; }, "tracking_error_time_s", "greater than 0 s"},
        {[](auto& l) { l.saturatedStillSpeedDegPerS = -1.0; }, "saturated_still_speed_deg_per_s",
         "greater than 0 deg/s"},
        {[](auto& l) { l.saturatedStillTimeS = kInf; }, "saturated_still_time_s",
         "greater than 0 s"},
        {[](auto& l) { l.pressureFollowErrorBar = 0.0; }, "pressure_follow_error_bar",
         "greater than 0 bar"},
        {[](auto& l) { l.pressureFollowTimeS = kNaN; }, "pressure_follow_time_s",
         "greater than 0 s"},
        {[](auto& l) { l.maxConsecutiveOverruns = 0; }, "max_consecutive_overruns", "at least 1"},
        {[](auto& l) { l.heartbeatTimeoutS = -1.0; }, "heartbeat_timeout_s", "greater than 0 s"},
        {[](auto& l) { l.maxConsecutiveReadErrors = 0; }, "max_consecutive_read_errors",
         "at least 1"},
        {[](auto& l) { l.deviceTimeoutS = kInf; }, "device_timeout_s", "greater than 0 s"},
    };
    for (const Case& c : cases) {
        SupervisorLimits limits;
        c.mutate(limits);
        const std::string message = SafetySupervisor::validate(limits);
        SCOPED_TRACE(c.field);
        EXPECT_NE(message.find(std::string("'") + c.field + "'"), std::string::npos) << message;
        EXPECT_NE(message.find(c.range), std::string::npos) << message;
        EXPECT_NE(message.find("(got "), std::string::npos) << message;

        // The constructor and setLimits() refuse the same limits with the same message.
        try {
            SafetySupervisor supervisor(limits);
            ADD_FAILURE() << "constructor accepted " << c.field;
        } catch (const std::invalid_argument& e) {
            EXPECT_EQ(e.what(), message);
        }
        SafetySupervisor supervisor{SupervisorLimits{}};
        EXPECT_THROW(supervisor.setLimits(limits), std::invalid_argument);
        EXPECT_EQ(SafetySupervisor::validate(supervisor.limits()), "") << "old limits kept";
    }
}

TEST(Validate, SetLimitsAppliesANewPrescription) {
    SafetySupervisor supervisor{SupervisorLimits{}};
    SupervisorInput in = healthyInput(kInject);
    in.angleDeg = 25.0;
    EXPECT_EQ(supervisor.check(in).kind, FaultKind::None);
    SupervisorLimits narrow;
    narrow.prescribedLowerDeg = 0.0;
    narrow.prescribedUpperDeg = 20.0;
    supervisor.setLimits(narrow);
    EXPECT_EQ(supervisor.limits().prescribedUpperDeg, 20.0);
    const FaultReport r = supervisor.check(in);
    EXPECT_EQ(r.kind, FaultKind::AngleOutsidePrescribedRange);
    EXPECT_EQ(r.limit, 23.0);
}

// ---- real-time safety --------------------------------------------------------------------

TEST(RealTimeSafety, CheckNeverAllocates) {
    SafetySupervisor supervisor(testLimits());
    static_assert(noexcept(supervisor.check(SupervisorInput{})));
    // A mix of healthy ticks and every kind of fault, built before the count starts.
    std::vector<SupervisorInput> inputs;
    for (int k = 0; k < 1000; ++k) {
        SupervisorInput in = healthyInput(k);
        switch (k % 20) {
            case 1:
                in.readOk = false;
                break;
            case 2:
                in.lastWriteOk = false;
                break;
            case 3:
                in.deviceCallS = 1.0;
                break;
            case 4:
                in.angleDeg = kNaN;
                break;
            case 5:
                in.pressureBBar = 20.0;
                break;
            case 6:
                in.pressureABar = 7.0;
                break;
            case 7:
                in.angleDeg = 45.0;
                break;
            case 8:
                in.angleDeg = 35.0;
                break;
            case 9:
                in.velocityDegPerS = -100.0;
                break;
            case 10:
                in.consecutiveOverruns = 60;
                break;
            case 11:
                in.heartbeatAgeS = 3.0;
                break;
            case 12:
                in.patientStop = true;
                break;
            default:
                break;
        }
        if (k >= 500) {  // the timed checks too
            in.angleDeg = 10.0;
            in.pressureABar = in.commandABar - 2.0;
        }
        inputs.push_back(in);
    }
    int faults = 0;
    std::size_t allocations = 0;
    {
        softcpm::testing::AllocationScope scope;
        for (int i = 0; i < 100000; ++i) {
            if (i % 1000 == 0) {
                supervisor.reset();
            }
            faults += supervisor.check(inputs[i % inputs.size()]).kind != FaultKind::None;
        }
        allocations = scope.count();
    }
    EXPECT_EQ(allocations, 0u);
    EXPECT_GT(faults, 0);
}

// --- device failures named in words (issue 12) ----------------------------------------------

TEST(FaultDetail, EachDeviceFailureKindHasItsNameAndItsWords) {
    EXPECT_STREQ(faultKindName(FaultKind::DeviceModbusException), "device_modbus_exception");
    EXPECT_STREQ(faultKindName(FaultKind::DeviceReplyTimeout), "device_reply_timeout");
    EXPECT_STREQ(faultKindName(FaultKind::DeviceConnectionLost), "device_connection_lost");
    EXPECT_STREQ(faultKindName(FaultKind::DeviceFaultBit), "device_fault_bit");
    EXPECT_STREQ(faultKindName(FaultKind::DeviceComediError), "device_comedi_error");

    FaultDetail d;
    setFaultDetailText(d, "read");
    d.code = 2;
    EXPECT_EQ(faultDetailText(FaultKind::DeviceModbusException, d),
              "Modbus exception 02 (illegal data address) on read");
    d.code = 0x0B;
    EXPECT_EQ(faultDetailText(FaultKind::DeviceModbusException, d),
              "Modbus exception 0B (gateway target device failed to respond) on read");
    d.code = 0;
    d.number = 5.0;
    EXPECT_EQ(faultDetailText(FaultKind::DeviceReplyTimeout, d), "no reply within 5 ms on read");
    d.code = ECONNRESET;
    EXPECT_EQ(faultDetailText(FaultKind::DeviceConnectionLost, d),
              std::string("connection lost on read (") + std::strerror(ECONNRESET) + ")");
    d.code = 0x000B;
    EXPECT_EQ(faultDetailText(FaultKind::DeviceFaultBit, d),
              "the device reports a fault (status word 0x000B) on read");
    // Without a detail, the supervisor's own faults have no words to add.
    EXPECT_EQ(faultDetailText(FaultKind::VelocityLimit, FaultDetail{}), "");
}

TEST(FaultDetail, TextIsCutToFitAndAlwaysTerminated) {
    FaultDetail d;
    const std::string longText(200, 'x');
    setFaultDetailText(d, longText.c_str());
    EXPECT_EQ(std::strlen(d.text), static_cast<std::size_t>(FaultDetail::kTextSize - 1));
    setFaultDetailText(d, nullptr);
    EXPECT_STREQ(d.text, "");
    std::size_t allocations = 0;
    {
        softcpm::testing::AllocationScope scope;
        for (int i = 0; i < 1000; ++i) {
            setFaultDetailText(d, "Connection reset by peer");
        }
        allocations = scope.count();
    }
    EXPECT_EQ(allocations, 0u);
}
