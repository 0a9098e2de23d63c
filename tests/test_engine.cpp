// The control engine end to end against the simulated joint: the tick is real-time safe, every
// supervised fault reaches the safe state within 2 ms of sim time, no sample is lost on the
// way to the GUI and the logger, and the real-time clock keeps its period.
#include <gtest/gtest.h>

#include <algorithm>

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "AllocationCounter.h"
#include "core/AstfcController.h"
#include "core/CpmSession.h"
#include "core/SafetySupervisor.h"
#include "devices/CalibrationMode.h"
#include "devices/ControlEngine.h"
#include "devices/DeviceHandle.h"
#include "devices/FaultInjectingDevice.h"
#include "devices/MuscleLoadEstimator.h"
#include "devices/SimulatedJointDevice.h"

using namespace softcpm;

namespace {

CpmSessionConfig shortSession() {
    CpmSessionConfig c;
    c.lowerDeg = -15.0;
    c.upperDeg = 15.0;
    c.speedDegPerS = 15.0;
    c.pauseLowerS = 0.3;
    c.pauseUpperS = 0.3;
    c.cycles = 3;
    c.prescribedLowerDeg = -25.0;
    c.prescribedUpperDeg = 25.0;
    c.prescribedMaxSpeedDegPerS = 30.0;
    c.checksDurationS = 0.5;
    c.rampDownS = 0.5;
    return c;
}

/// Limits for lock-step runs: the simulator's calls take no time that matters there, and a
/// preemption of this thread on a loaded machine is not a slow device, so the device timeout
/// is out of the way (it has its own test, slow_read, which sleeps beyond a 4 ms limit).
SupervisorLimits lockStepLimits() {
    SupervisorLimits l;
    l.deviceTimeoutS = 1.0;
    return l;
}

/// One simulated machine with everything the engine borrows.
struct Rig {
    explicit Rig(const CpmSessionConfig& sessionConfig = shortSession(),
                 SupervisorLimits limits = lockStepLimits(), EngineConfig engineConfig = {})
        : joint(jointConfig()),
          device(joint),
          session(sessionConfig),
          supervisor(mergeLimits(limits, sessionConfig)),
          load(referencePlantParameters()) {
        std::string error;
        EXPECT_TRUE(device.configure(&error) && device.activate(&error)) << error;
        engine = std::make_unique<ControlEngine>(device, controller, session, supervisor, load,
                                                 engineConfig);
    }
    static SimulatedJointConfig jointConfig() {
        SimulatedJointConfig c;
        c.initialAngleDeg = 0.0;
        return c;
    }
    static SupervisorLimits mergeLimits(SupervisorLimits l, const CpmSessionConfig& c) {
        l.prescribedLowerDeg = c.prescribedLowerDeg;
        l.prescribedUpperDeg = c.prescribedUpperDeg;
        return l;
    }
    /// Runs until the session is Running (or a limit of ticks).
    void startAndRunUntilRunning() {
        engine->post(SessionCommand::Start);
        for (int k = 0; k < 20000 && session.state() != SessionState::Running; ++k) {
            engine->runTicks(1);
        }
        if (session.state() != SessionState::Running) {
            for (const auto& e : drainEvents()) {
                ADD_FAILURE() << "event " << eventKindName(e.kind) << " " << faultKindName(e.fault)
                              << " at " << e.timeS << " value " << e.value << " limit " << e.limit;
            }
        }
        ASSERT_EQ(session.state(), SessionState::Running);
    }
    /// Drains every sample; returns them.
    std::vector<EngineSample> drainLogger() {
        std::vector<EngineSample> out;
        EngineSample s;
        while (engine->loggerRing().tryPop(s)) {
            out.push_back(s);
        }
        return out;
    }
    std::vector<SessionEvent> drainEvents() {
        std::vector<SessionEvent> out;
        SessionEvent e;
        while (engine->eventRing().tryPop(e)) {
            out.push_back(e);
        }
        return out;
    }

    SimulatedJointDevice joint;
    FaultInjectingDevice device;
    AstfcController controller;
    CpmSession session;
    SafetySupervisor supervisor;
    MuscleLoadEstimator load;
    std::unique_ptr<ControlEngine> engine;
};

}  // namespace

TEST(ControlEngineHeartbeat, AFaultTellsTheDeviceToStopItsHeartbeatUntilAcknowledged) {
    Rig rig;
    rig.startAndRunUntilRunning();
    EXPECT_TRUE(rig.device.lastHealthy());
    rig.device.inject(InjectedFault::ReadError);
    rig.engine->runTicks(10);
    ASSERT_EQ(rig.session.state(), SessionState::SafeStop);
    EXPECT_FALSE(rig.device.lastHealthy()) << "the watchdog heartbeat must stop in the safe state";
    rig.device.inject(InjectedFault::None);
    rig.engine->post(SessionCommand::Acknowledge);
    rig.engine->runTicks(5);
    EXPECT_EQ(rig.session.state(), SessionState::Idle);
    EXPECT_TRUE(rig.device.lastHealthy());
}

TEST(ControlEngine, RunsAWholeSessionInLockStep) {
    Rig rig;
    rig.engine->post(SessionCommand::Start);
    std::uint64_t ran = 0;
    std::vector<EngineSample> samples;
    while (ran < 120000 && rig.session.state() != SessionState::Done &&
           rig.session.state() != SessionState::SafeStop) {
        ran += rig.engine->runTicks(1000, true);
        const auto chunk = rig.drainLogger();  // the logger keeps up, as the real one must
        samples.insert(samples.end(), chunk.begin(), chunk.end());
    }
    EXPECT_EQ(rig.session.state(), SessionState::Done);
    EXPECT_LT(ran, 120000u);
    ASSERT_EQ(samples.size(), ran);
    double worstRunningError = 0.0;
    for (const auto& s : samples) {
        if (s.state == SessionState::Running) {
            worstRunningError = std::max(worstRunningError, std::abs(s.loop.errorDeg));
        }
    }
    EXPECT_LT(worstRunningError, 3.0);
    bool sawApproach = false;
    bool sawFinishing = false;
    for (const auto& e : rig.drainEvents()) {
        sawApproach |= e.kind == EventKind::StateChanged && e.toState == SessionState::Approach;
        sawFinishing |= e.kind == EventKind::StateChanged && e.toState == SessionState::Finishing;
    }
    EXPECT_TRUE(sawApproach);
    EXPECT_TRUE(sawFinishing);
}

TEST(ControlEngine, TickNeverAllocates) {
    Rig rig;
    rig.engine->post(SessionCommand::Start);
    rig.engine->runTicks(
        10);  // first ticks outside the scope: nothing special happens there either
    softcpm::testing::AllocationScope scope;
    rig.engine->runTicks(8000);
    rig.engine->post(SessionCommand::Pause);
    rig.engine->runTicks(500);
    rig.engine->post(SessionCommand::Resume);
    rig.engine->runTicks(500);
    rig.engine->post(SessionCommand::EmergencyStop);
    rig.engine->runTicks(100);
    EXPECT_EQ(scope.count(), 0u);
    EXPECT_EQ(rig.session.state(), SessionState::SafeStop);
}

/// One supervised fault, how to provoke it, and when it should be detected.
struct FaultCase {
    const char* name;
    InjectedFault inject;
    double parameter;
    FaultKind expected;
    double detectWithinS;  ///< detection delay the supervisor documents (debounce) + 2 ms
};

class FaultInjection : public ::testing::TestWithParam<FaultCase> {};

TEST_P(FaultInjection, ReachesTheSafeStateWithin2msOfDetection) {
    const FaultCase fc = GetParam();
    SupervisorLimits limits = lockStepLimits();
    if (fc.inject == InjectedFault::SlowRead) {
        limits.deviceTimeoutS = 0.004;  // the injected read sleeps 6 ms
    }
    Rig rig(shortSession(), limits);
    rig.startAndRunUntilRunning();
    rig.engine->runTicks(1500);  // well into the motion
    rig.drainLogger();
    rig.drainEvents();
    const double injectedAt = rig.engine->timeS();
    double parameter = fc.parameter;
    if (fc.inject == InjectedFault::AngleOffset) {
        // Make the reading jump to the absolute angle given, wherever the joint is now.
        parameter -= rig.joint.plant()->state().angleDeg;
    }
    rig.device.inject(fc.inject, parameter);
    rig.engine->runTicks(static_cast<std::uint64_t>(fc.detectWithinS * 1000.0) + 3);

    const auto events = rig.drainEvents();
    const SessionEvent* fault = nullptr;
    for (const auto& e : events) {
        if (e.kind == EventKind::Fault) {
            fault = &e;
            break;
        }
    }
    ASSERT_NE(fault, nullptr) << fc.name << ": no fault event";
    EXPECT_EQ(fault->fault, fc.expected) << fc.name << ": got " << faultKindName(fault->fault);
    EXPECT_LE(fault->timeS - injectedAt, fc.detectWithinS) << fc.name;

    // The first sample at or after detection that is in the safe state, and its valve commands.
    const auto samples = rig.drainLogger();
    const EngineSample* safe = nullptr;
    for (const auto& s : samples) {
        if (s.loop.timeS >= fault->timeS - 1e-9 && s.state == SessionState::SafeStop) {
            safe = &s;
            break;
        }
    }
    ASSERT_NE(safe, nullptr) << fc.name;
    EXPECT_LE(safe->loop.timeS - fault->timeS, 0.002) << fc.name;
    EXPECT_FALSE(safe->controllerActive) << fc.name;
    // Held: the commands no longer change (pressure limit equalises instead, also constant).
    const EngineSample& last = samples.back();
    EXPECT_EQ(last.state, SessionState::SafeStop);
    EXPECT_NEAR(last.loop.commandABar, safe->loop.commandABar, 1e-9) << fc.name;
    EXPECT_NEAR(last.loop.commandBBar, safe->loop.commandBBar, 1e-9) << fc.name;
    // And it stays there until acknowledged.
    rig.device.inject(InjectedFault::None);
    rig.engine->runTicks(200);
    EXPECT_EQ(rig.session.state(), SessionState::SafeStop);
    rig.drainEvents();
    rig.engine->post(SessionCommand::Acknowledge);
    rig.engine->runTicks(2);
    EXPECT_EQ(rig.session.state(), SessionState::Idle);
    for (const auto& e : rig.drainEvents()) {
        if (e.kind == EventKind::Fault || e.kind == EventKind::CommandRefused) {
            ADD_FAILURE() << fc.name << ": after acknowledge " << eventKindName(e.kind) << " "
                          << faultKindName(e.fault) << " value " << e.value;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(
    EverySupervisedFault, FaultInjection,
    ::testing::Values(
        FaultCase{"angle_nan", InjectedFault::AngleNotFinite, 0, FaultKind::SensorNotFinite, 0.002},
        FaultCase{"angle_out_of_span", InjectedFault::AngleOutOfRange, 0,
                  FaultKind::SensorOutOfRange, 0.002},
        FaultCase{"angle_beyond_prescription", InjectedFault::AngleOffset, 31.0,
                  FaultKind::AngleOutsidePrescribedRange, 0.002},
        FaultCase{"angle_beyond_machine", InjectedFault::AngleOffset, 45.0,
                  FaultKind::AngleOutsideMachineRange, 0.002},
        FaultCase{"angle_stuck", InjectedFault::AngleStuck, 0, FaultKind::SensorStuck, 0.302},
        FaultCase{"sensor_stuck_noisy", InjectedFault::AngleStuckNoisy, 0, FaultKind::SensorStuck,
                  0.302},
        FaultCase{"joint_blocked", InjectedFault::JointBlocked, 0, FaultKind::SensorStuck, 0.5},
        FaultCase{"sensor_slipped", InjectedFault::SensorSlipped, 0.0, FaultKind::SensorStuck,
                  0.302},
        FaultCase{"pressure_spike", InjectedFault::PressureSpike, 0, FaultKind::PressureLimit,
                  0.002},
        FaultCase{"leak", InjectedFault::PressureALeak, 0.3, FaultKind::PressureNotFollowing,
                  0.302},
        FaultCase{"stuck_valve", InjectedFault::PressureAStuckValve, 0,
                  FaultKind::PressureNotFollowing, 3.0},
        FaultCase{"read_error", InjectedFault::ReadError, 0, FaultKind::DeviceReadError, 0.004},
        FaultCase{"write_error", InjectedFault::WriteError, 0, FaultKind::DeviceWriteError, 0.002},
        FaultCase{"slow_read", InjectedFault::SlowRead, 0.006, FaultKind::DeviceTimeout, 0.002}),
    [](const ::testing::TestParamInfo<FaultCase>& info) { return std::string(info.param.name); });

TEST(ControlEngine, VelocityLimitStopsARunaway) {
    SupervisorLimits limits = lockStepLimits();
    limits.maxVelocityDegPerS = 40.0;  // well above the profile's 15 deg/s and its transients
    Rig rig(shortSession(), limits);
    rig.startAndRunUntilRunning();
    rig.engine->runTicks(1500);
    rig.drainEvents();
    // A slipping sensor ramps the reading away: the estimated velocity exceeds the limit.
    for (int k = 0; k < 200 && rig.session.state() != SessionState::SafeStop; ++k) {
        rig.device.inject(InjectedFault::AngleOffset, 0.05 * k);
        rig.engine->runTicks(1);
    }
    bool sawVelocity = false;
    for (const auto& e : rig.drainEvents()) {
        sawVelocity |= e.kind == EventKind::Fault && e.fault == FaultKind::VelocityLimit;
    }
    EXPECT_TRUE(sawVelocity);
    EXPECT_EQ(rig.session.state(), SessionState::SafeStop);
}

TEST(ControlEngine, LostGuiHeartbeatStopsTheSession) {
    SupervisorLimits limits = lockStepLimits();
    limits.heartbeatRequired = true;
    limits.heartbeatTimeoutS = 0.5;
    Rig rig(shortSession(), limits);
    rig.engine->post(SessionCommand::Start);
    for (int k = 0; k < 3000; ++k) {
        if (k < 1500 && k % 30 == 0) {
            rig.engine->heartbeat();  // the GUI is alive for 1.5 s, then freezes
        }
        rig.engine->runTicks(1);
    }
    EXPECT_EQ(rig.session.state(), SessionState::SafeStop);
    bool sawHeartbeat = false;
    double at = 0.0;
    for (const auto& e : rig.drainEvents()) {
        if (e.kind == EventKind::Fault) {
            sawHeartbeat = e.fault == FaultKind::GuiHeartbeatLost;
            at = e.timeS;
        }
    }
    EXPECT_TRUE(sawHeartbeat);
    EXPECT_NEAR(at, 1.47 + 0.5, 0.05);
}

TEST(ControlEngine, PatientStopEndsTheSessionInAnOrderlyWay) {
    Rig rig;
    rig.startAndRunUntilRunning();
    rig.engine->runTicks(1000);
    rig.device.inject(InjectedFault::PatientStop);
    rig.engine->runTicks(2);
    EXPECT_EQ(rig.session.state(), SessionState::Finishing);
    rig.device.inject(InjectedFault::None);
    rig.engine->runTicks(30000, true);
    EXPECT_EQ(rig.session.state(), SessionState::Done);
}

TEST(ControlEngine, EmergencyStopFromTheGuiIsTheNextTick) {
    Rig rig;
    rig.startAndRunUntilRunning();
    rig.engine->runTicks(700);
    rig.drainLogger();
    const double postedAt = rig.engine->timeS();
    rig.engine->post(SessionCommand::EmergencyStop);
    rig.engine->runTicks(3);
    const auto samples = rig.drainLogger();
    ASSERT_FALSE(samples.empty());
    EXPECT_EQ(samples.front().state, SessionState::SafeStop);
    EXPECT_NEAR(samples.front().loop.timeS, postedAt, 1e-9);
}

TEST(ControlEngine, TenMinuteSessionLosesNoSampleWithTheGuiDrainedAt30Hz) {
    CpmSessionConfig c = shortSession();
    c.cycles = 0;
    c.durationS = 600.0;
    Rig rig(c);
    rig.engine->post(SessionCommand::Start);
    std::uint64_t nextGui = 0;
    std::uint64_t nextLog = 0;
    std::uint64_t guiGaps = 0;
    std::uint64_t logGaps = 0;
    std::size_t highWater = 0;
    EngineSample s;
    const std::uint64_t total = 600 * 1000 + 10000;
    for (std::uint64_t k = 0; k < total && rig.session.state() != SessionState::Done; k += 33) {
        rig.engine->runTicks(33);  // the GUI timer fires every 33 ms of loop time
        highWater = std::max(highWater, rig.engine->guiRing().size());
        while (rig.engine->guiRing().tryPop(s)) {
            guiGaps += s.sequence - nextGui;
            nextGui = s.sequence + 1;
        }
        if (k % 990 == 0) {  // the logger drains ten times less often than the GUI
            while (rig.engine->loggerRing().tryPop(s)) {
                logGaps += s.sequence - nextLog;
                nextLog = s.sequence + 1;
            }
        }
    }
    while (rig.engine->loggerRing().tryPop(s)) {
        logGaps += s.sequence - nextLog;
        nextLog = s.sequence + 1;
    }
    const EngineStats st = rig.engine->stats();
    EXPECT_GE(st.ticks, 600000u);
    EXPECT_EQ(guiGaps, 0u);
    EXPECT_EQ(logGaps, 0u);
    EXPECT_EQ(st.guiDropped, 0u);
    EXPECT_EQ(st.loggerDropped, 0u);
    EXPECT_EQ(nextLog, st.ticks);
    EXPECT_LT(highWater, 16384u);
    EXPECT_NE(rig.session.state(), SessionState::SafeStop);
    for (const SessionEvent& e : rig.drainEvents()) {
        if (e.kind == EventKind::Fault) {
            ADD_FAILURE() << "fault " << faultKindName(e.fault) << " at " << e.timeS << " s, value "
                          << e.value << ", limit " << e.limit << ", channel " << int(e.channel);
        }
    }
}

TEST(ControlEngine, RealTimeThreadKeepsTheMillisecondPeriod) {
    EngineConfig config;
    CpmSessionConfig c = shortSession();
    SupervisorLimits limits;
    limits.maxConsecutiveOverruns = 100000;  // this shared VM stalls now and then
    limits.deviceTimeoutS = 0.5;
    Rig rig(c, limits, config);
    std::string warning;
    ASSERT_TRUE(rig.engine->start(&warning));
    rig.engine->post(SessionCommand::Start);
    const auto begin = std::chrono::steady_clock::now();
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    rig.engine->stop();
    const double wallS =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    const EngineStats st = rig.engine->stats();
    // Absolute deadlines: the tick count follows wall time even when single ticks are late.
    // Dropped deadlines after a stall make it fewer, never more; a shared VM stalls now and then.
    EXPECT_LE(static_cast<double>(st.ticks), wallS * 1000.0 + 2.0);
    EXPECT_GE(static_cast<double>(st.ticks), wallS * 1000.0 * 0.75);
    EXPECT_GT(st.latencyP99Us, 0.0);
    EXPECT_FALSE(rig.engine->isRunning());
    EXPECT_NE(rig.session.state(), SessionState::SafeStop) << "a fault in a healthy session";
}

TEST(ControlEngine, APatientResistingTheMotionMakesItReverse) {
    // The simulated patient pushes down with 5 N*m from 6 s on: upward strokes meet resistance
    // that the muscle model reads from the pressures, and the session turns back.
    CpmSessionConfig c = shortSession();
    c.cycles = 6;
    SimulatedJointConfig joint = Rig::jointConfig();
    joint.disturbance.kind = DisturbanceKind::Steps;
    joint.disturbance.steps = {{6.0, -5.0}};
    joint.disturbance.stepRiseTimeS = 0.2;
    SimulatedJointDevice simulated(joint);
    FaultInjectingDevice device(simulated);
    std::string error;
    ASSERT_TRUE(device.configure(&error) && device.activate(&error)) << error;
    AstfcController controller;
    CpmSession session(c);
    SafetySupervisor supervisor(Rig::mergeLimits(lockStepLimits(), c));
    MuscleLoadEstimator load(referencePlantParameters());
    ControlEngine engine(device, controller, session, supervisor, load, EngineConfig{});
    engine.post(SessionCommand::Start);
    std::vector<SessionEvent> events;
    SessionEvent e;
    EngineSample s;
    double reversedAt = -1.0;
    for (int chunk = 0; chunk < 60 && session.state() != SessionState::Done; ++chunk) {
        engine.runTicks(1000);
        while (engine.loggerRing().tryPop(s)) {
        }
        while (engine.eventRing().tryPop(e)) {
            events.push_back(e);
            if (e.kind == EventKind::ReverseOnLoad && reversedAt < 0.0) {
                reversedAt = e.timeS;
                EXPECT_LT(e.value, -c.reverseOnLoadThresholdNm);  // the estimate, N*m
            }
            EXPECT_NE(e.kind, EventKind::Fault) << faultKindName(e.fault) << " at " << e.timeS
                                                << " s, value " << e.value << ", limit " << e.limit;
        }
    }
    EXPECT_GT(reversedAt, 6.0);
    bool comfort = false;
    for (const auto& ev : events) {
        comfort |= ev.kind == EventKind::ComfortZoneEntered;
    }
    EXPECT_TRUE(comfort);
}

TEST(ControlEngine, NoReversalWithoutResistance) {
    Rig rig;
    rig.engine->post(SessionCommand::Start);
    rig.engine->runTicks(30000, true);
    for (const auto& e : rig.drainEvents()) {
        EXPECT_NE(e.kind, EventKind::ReverseOnLoad) << "at " << e.timeS << " estimate " << e.value;
    }
}

TEST(ControlEngine, ConsecutiveOverrunsStopTheRealTimeSession) {
    EngineConfig config;
    SupervisorLimits limits;
    limits.maxConsecutiveOverruns = 5;
    limits.deviceTimeoutS = 0.5;  // the slow reads below must count as overruns, not timeouts
    Rig rig(shortSession(), limits, config);
    ASSERT_TRUE(rig.engine->start());
    rig.engine->post(SessionCommand::Start);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    rig.device.inject(InjectedFault::SlowRead, 0.0015);  // every tick now takes 1.5 ms of 1 ms
    for (int i = 0; i < 200 && rig.session.state() != SessionState::SafeStop; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    rig.engine->stop();
    EXPECT_EQ(rig.session.state(), SessionState::SafeStop);
    bool sawOverruns = false;
    for (const auto& e : rig.drainEvents()) {
        if (e.kind == EventKind::Fault) {
            sawOverruns = e.fault == FaultKind::ConsecutiveOverruns;
            EXPECT_GE(e.value, 5.0);
        }
    }
    EXPECT_TRUE(sawOverruns);
    EXPECT_GE(rig.engine->stats().overruns, 5u);
}

TEST(ControlEngine, GainsChangeLiveAtATickBoundaryWithAnEvent) {
    Rig rig;
    rig.startAndRunUntilRunning();
    rig.drainEvents();
    EXPECT_EQ(rig.engine->requestParameterChange("slope_per_s", 50.0), "");
    EXPECT_DOUBLE_EQ(rig.controller.parameter("slope_per_s"), 60.0);  // not before the tick
    {
        softcpm::testing::AllocationScope scope;
        rig.engine->runTicks(1);
        EXPECT_EQ(scope.count(), 0u);
    }
    EXPECT_DOUBLE_EQ(rig.controller.parameter("slope_per_s"), 50.0);
    bool sawEvent = false;
    for (const auto& e : rig.drainEvents()) {
        if (e.kind == EventKind::ParameterChanged) {
            sawEvent = true;
            EXPECT_EQ(rig.controller.parameterSpecs()[e.channel].name, "slope_per_s");
            EXPECT_DOUBLE_EQ(e.value, 50.0);
            EXPECT_DOUBLE_EQ(e.limit, 60.0);  // the value it replaced, for the audit row
        }
    }
    EXPECT_TRUE(sawEvent);

    const std::string outOfRange = rig.engine->requestParameterChange("slope_per_s", -1.0);
    EXPECT_NE(outOfRange.find("between 0.1 and 1000"), std::string::npos) << outOfRange;
    const std::string structural = rig.engine->requestParameterChange("fa_harmonics", 4.0);
    EXPECT_NE(structural.find("next session"), std::string::npos) << structural;
    EXPECT_NE(rig.engine->requestParameterChange("gain", 1.0).find("unknown ASTFC parameter"),
              std::string::npos);
    rig.engine->runTicks(5);
    EXPECT_DOUBLE_EQ(rig.controller.parameter("slope_per_s"), 50.0);  // refusals changed nothing
    EXPECT_NE(rig.session.state(), SessionState::SafeStop);
}

// --- the one command channel ----------------------------------------------------------------

TEST(ControlEngine, SessionSettingsChangeLiveThroughTheCommandChannelWithTheirOwnEvent) {
    Rig rig;
    rig.startAndRunUntilRunning();
    rig.drainEvents();
    CpmSessionConfig faster = shortSession();
    faster.speedDegPerS = 20.0;
    EXPECT_EQ(rig.engine->requestSessionConfigChange(faster), "");
    EXPECT_EQ(rig.session.config().speedDegPerS, 15.0);  // not before the tick
    {
        softcpm::testing::AllocationScope scope;
        rig.engine->runTicks(1);
        EXPECT_EQ(scope.count(), 0u);
    }
    EXPECT_EQ(rig.session.config().speedDegPerS, 20.0);
    int configEvents = 0;
    for (const auto& e : rig.drainEvents()) {
        configEvents += e.kind == EventKind::SessionConfigChanged;
        EXPECT_NE(e.kind, EventKind::ParameterChanged) << "a settings change is not a gain change";
    }
    EXPECT_EQ(configEvents, 1);

    // The prescription cannot widen during a session: refused with the field, nothing queued.
    CpmSessionConfig wider = faster;
    wider.prescribedUpperDeg = 35.0;
    const std::string refused = rig.engine->requestSessionConfigChange(wider);
    EXPECT_NE(refused.find("prescribed_upper_deg cannot change"), std::string::npos) << refused;
    rig.engine->runTicks(5);
    for (const auto& e : rig.drainEvents()) {
        EXPECT_NE(e.kind, EventKind::SessionConfigChanged);
    }
    EXPECT_EQ(rig.session.config().prescribedUpperDeg, 25.0);
}

TEST(ControlEngine, CommandsApplyInTheOrderPostedAtTheTopOfTheNextTick) {
    Rig rig;
    rig.startAndRunUntilRunning();
    rig.drainEvents();
    // Pause, then a gain change, then resume: all three land on the same tick, in order.
    ASSERT_TRUE(rig.engine->post(SessionCommand::Pause));
    ASSERT_EQ(rig.engine->requestParameterChange("slope_per_s", 40.0), "");
    ASSERT_TRUE(rig.engine->post(SessionCommand::Resume));
    rig.engine->runTicks(1);
    std::vector<EventKind> kinds;
    double tickTime = -1.0;
    for (const auto& e : rig.drainEvents()) {
        if (e.kind == EventKind::Paused || e.kind == EventKind::ParameterChanged ||
            e.kind == EventKind::Resumed) {
            kinds.push_back(e.kind);
            if (tickTime < 0.0) {
                tickTime = e.timeS;
            }
            EXPECT_EQ(e.timeS, tickTime);
        }
    }
    // The session's own events leave after the tick's session step, the gain change's when it
    // is applied: all three on this tick, and the session commands in the order posted.
    ASSERT_EQ(kinds.size(), 3u);
    EXPECT_EQ(std::count(kinds.begin(), kinds.end(), EventKind::ParameterChanged), 1);
    const auto paused = std::find(kinds.begin(), kinds.end(), EventKind::Paused);
    const auto resumed = std::find(kinds.begin(), kinds.end(), EventKind::Resumed);
    ASSERT_NE(paused, kinds.end());
    ASSERT_NE(resumed, kinds.end());
    EXPECT_LT(paused, resumed);
}

TEST(ControlEngine, HeartbeatsNeverCrowdOutAnEmergencyStop) {
    Rig rig;
    rig.startAndRunUntilRunning();
    for (int i = 0; i < 1000; ++i) {
        rig.engine->heartbeat();  // a GUI that beats while the loop is stalled
    }
    EXPECT_TRUE(rig.engine->post(SessionCommand::EmergencyStop));
    rig.engine->runTicks(1);
    EXPECT_EQ(rig.session.state(), SessionState::SafeStop);
}

TEST(ControlEngine, TrainingInjectionsGoThroughTheCommandChannel) {
    Rig rig;
    rig.startAndRunUntilRunning();
    // Without a fault injector given to the engine, nothing can be armed.
    EXPECT_FALSE(rig.engine->injectFault(InjectedFault::AngleStuck));
    rig.engine->setFaultInjector(&rig.device);
    ASSERT_TRUE(rig.engine->injectTrainingTorque(2.0));
    rig.engine->runTicks(1);  // applied at the top of this tick, in the plant from its write
    rig.drainLogger();
    rig.engine->runTicks(1);
    std::vector<EngineSample> samples = rig.drainLogger();
    ASSERT_EQ(samples.size(), 1u);
    EXPECT_DOUBLE_EQ(samples[0].loop.disturbanceNm, 2.0);
    ASSERT_TRUE(rig.engine->injectTrainingTorque(0.0));

    ASSERT_TRUE(rig.engine->injectFault(InjectedFault::ReadError));
    EXPECT_EQ(rig.device.injected(), InjectedFault::None);  // not before the tick
    rig.engine->runTicks(1);
    EXPECT_EQ(rig.device.injected(), InjectedFault::ReadError);
    rig.engine->runTicks(5);
    EXPECT_EQ(rig.session.state(), SessionState::SafeStop);
}

TEST(ControlEngine, HardwareOffersNoTrainingTorque) {
    // A device without SimulationHooks: the engine refuses a training torque.
    struct Hardware final : JointDevice {
        std::string name() const override { return "HW"; }
        bool isSimulation() const noexcept override { return false; }
        bool configure(std::string*) override { return true; }
        bool activate(std::string*) override { return true; }
        bool read(JointReading& r) noexcept override {
            r = JointReading{};
            return true;
        }
        bool write(const JointCommand&) noexcept override { return true; }
        void deactivate() noexcept override {}
    } hardware;
    AstfcController controller;
    CpmSession session(shortSession());
    SafetySupervisor supervisor(SupervisorLimits{});
    MuscleLoadEstimator load(referencePlantParameters());
    ControlEngine engine(hardware, controller, session, supervisor, load, EngineConfig{});
    EXPECT_EQ(hardware.simulationHooks(), nullptr);
    EXPECT_FALSE(engine.injectTrainingTorque(1.0));
}

// --- engine modes ------------------------------------------------------------------------------

namespace {

/// An identification-style excitation as the commissioning issue needs it: a closed-loop hold
/// at an angle, then an added dp on top of the controller's; finished after 3.5 s.
class StepExcitation final : public EngineMode {
public:
    const char* name() const noexcept override { return "test-excitation"; }
    void begin(const std::array<double, 4>& args) noexcept override {
        m_dp = args[0];
        m_holdDeg = args[1];
        ++begun;
    }
    ModeOutput update(const ModeInput& in) noexcept override {
        ModeOutput out;
        // Closed loop throughout: open loop from the idle state lets the free limb fall past
        // the speed limit on the simulator (the supervisor stops it; that path is not tested).
        out.drive = ModeDrive::ClosedLoop;
        out.reference.positionDeg = m_holdDeg;
        out.controlBar = in.modeTimeS < 3.0 ? 0.0 : m_dp;  // the added dp
        out.motion = true;
        out.finished = in.modeTimeS >= 3.5;
        return out;
    }
    void end(ModeEndReason reason) noexcept override { ended = reason; }

    int begun = 0;
    std::optional<ModeEndReason> ended;

private:
    double m_dp = 0.0;
    double m_holdDeg = 0.0;
};

}  // namespace

TEST(ControlEngine, AnEngineModeDrivesTheValvesOnTheControlThreadAndEnds) {
    Rig rig;
    StepExcitation mode;
    // A gentle step: 0.3 bar open loop accelerates the free joint past the velocity limit.
    ASSERT_TRUE(rig.engine->requestMode(&mode, {0.05, 5.0, 0.0, 0.0}));
    {
        softcpm::testing::AllocationScope scope;
        rig.engine->runTicks(4000);
        EXPECT_EQ(scope.count(), 0u);
    }
    EXPECT_EQ(mode.begun, 1);
    ASSERT_TRUE(mode.ended.has_value());
    EXPECT_EQ(*mode.ended, ModeEndReason::Finished);
    EXPECT_EQ(rig.session.state(), SessionState::Idle);
    const std::vector<EngineSample> samples = rig.drainLogger();
    ASSERT_GT(samples.size(), 3600u);
    // Closed loop: the controller holds 5 deg.
    const EngineSample& held = samples[2950];
    EXPECT_TRUE(held.controllerActive);
    EXPECT_EQ(held.loop.referenceDeg, 5.0);
    EXPECT_NEAR(held.loop.angleDeg, 5.0, 1.5);
    int entered = 0;
    int left = 0;
    for (const auto& e : rig.drainEvents()) {
        entered += e.kind == EventKind::ModeEntered;
        if (e.kind == EventKind::ModeLeft) {
            ++left;
            EXPECT_EQ(e.value, static_cast<double>(ModeEndReason::Finished));
        }
        EXPECT_NE(e.kind, EventKind::Fault) << faultKindName(e.fault);
    }
    EXPECT_EQ(entered, 1);
    EXPECT_EQ(left, 1);
}

TEST(ControlEngine, AFaultDuringAModeEndsItInTheSafeStateWithTheCause) {
    Rig rig;
    CalibrationMode mode;
    ASSERT_TRUE(rig.engine->requestMode(&mode, CalibrationMode::holdArgs()));
    rig.engine->runTicks(100);
    JointRawReading raw;
    int raws = 0;
    while (mode.rawRing().tryPop(raw)) {
        ++raws;
    }
    EXPECT_EQ(raws, 100) << "one raw reading per tick";
    rig.device.inject(InjectedFault::AngleOutOfRange);  // the sensor reads 400 deg
    rig.engine->runTicks(2);
    EXPECT_EQ(rig.session.state(), SessionState::SafeStop);
    bool sawFault = false;
    bool sawLeft = false;
    for (const auto& e : rig.drainEvents()) {
        sawFault |= e.kind == EventKind::Fault && e.fault == FaultKind::SensorOutOfRange;
        if (e.kind == EventKind::ModeLeft) {
            sawLeft = true;
            EXPECT_EQ(e.value, static_cast<double>(ModeEndReason::Fault));
            EXPECT_EQ(e.fault, FaultKind::SensorOutOfRange);
        }
    }
    EXPECT_TRUE(sawFault);
    EXPECT_TRUE(sawLeft);
    // The mode cannot come back before the operator acknowledged.
    ASSERT_TRUE(rig.engine->requestMode(&mode, CalibrationMode::holdArgs()));
    rig.engine->runTicks(1);
    bool refused = false;
    for (const auto& e : rig.drainEvents()) {
        refused |= e.kind == EventKind::CommandRefused;
        EXPECT_NE(e.kind, EventKind::ModeEntered);
    }
    EXPECT_TRUE(refused);
}

TEST(ControlEngine, CalibrationHoldsThePressuresAskedForUnderTheSupervisor) {
    SupervisorLimits limits = lockStepLimits();
    limits.heartbeatRequired = true;  // as in the wizard on hardware
    limits.heartbeatTimeoutS = 0.5;
    Rig rig(shortSession(), limits);
    CalibrationMode mode;
    rig.engine->heartbeat();
    ASSERT_TRUE(rig.engine->requestMode(&mode, CalibrationMode::driveArgs(3.5, 2.5)));
    for (int k = 0; k < 10; ++k) {
        rig.engine->heartbeat();
        rig.engine->runTicks(100);
    }
    std::vector<EngineSample> samples = rig.drainLogger();
    ASSERT_FALSE(samples.empty());
    EXPECT_EQ(samples.back().loop.commandABar, 3.5);
    EXPECT_EQ(samples.back().loop.commandBBar, 2.5);
    EXPECT_NEAR(samples.back().loop.pressureABar, 3.5, 0.3);
    // A command beyond the supply is held at the supply.
    ASSERT_TRUE(rig.engine->requestMode(&mode, CalibrationMode::driveArgs(9.0, 2.5)));
    for (int k = 0; k < 15; ++k) {  // the engine slews a mode's valve commands at 2 bar/s
        rig.engine->heartbeat();
        rig.engine->runTicks(100);
    }
    samples = rig.drainLogger();
    EXPECT_EQ(samples.back().loop.commandABar, shortSession().supplyPressureBar);
    // The GUI stops beating: the supervisor ends the calibration in the safe state.
    rig.engine->runTicks(700);
    EXPECT_EQ(rig.session.state(), SessionState::SafeStop);
    bool lost = false;
    for (const auto& e : rig.drainEvents()) {
        lost |= e.kind == EventKind::Fault && e.fault == FaultKind::GuiHeartbeatLost;
    }
    EXPECT_TRUE(lost);
}

TEST(ControlEngine, AModeNeverTakesOverARunningSession) {
    Rig rig;
    rig.startAndRunUntilRunning();
    rig.drainEvents();
    CalibrationMode mode;
    ASSERT_TRUE(rig.engine->requestMode(&mode, CalibrationMode::driveArgs(5.0, 0.5)));
    rig.engine->runTicks(1);
    bool refused = false;
    for (const auto& e : rig.drainEvents()) {
        refused |= e.kind == EventKind::CommandRefused;
        EXPECT_NE(e.kind, EventKind::ModeEntered);
    }
    EXPECT_TRUE(refused);
    EXPECT_EQ(rig.session.state(), SessionState::Running);
    JointRawReading raw;
    EXPECT_FALSE(mode.rawRing().tryPop(raw));
}

// --- the device handle ---------------------------------------------------------------------------

TEST(DeviceHandle, EnforcesTheLifecycleAndTheEngineNeedsAnActiveDevice) {
    DeviceHandle handle(std::make_unique<SimulatedJointDevice>(Rig::jointConfig()));
    EXPECT_EQ(handle.lifecycle(), DeviceLifecycle::Unconfigured);
    std::string error;
    EXPECT_FALSE(handle.activate(&error));
    EXPECT_NE(error.find("configured"), std::string::npos) << error;
    AstfcController controller;
    CpmSession session(shortSession());
    SafetySupervisor supervisor(SupervisorLimits{});
    MuscleLoadEstimator load(referencePlantParameters());
    EXPECT_THROW(
        { ControlEngine engine(handle, controller, session, supervisor, load, EngineConfig{}); },
        std::invalid_argument);
    ASSERT_TRUE(handle.configure(&error)) << error;
    EXPECT_FALSE(handle.configure(&error)) << "configured twice";
    ASSERT_TRUE(handle.activate(&error)) << error;
    EXPECT_EQ(handle.lifecycle(), DeviceLifecycle::Active);
    {
        ControlEngine engine(handle, controller, session, supervisor, load, EngineConfig{});
        EXPECT_TRUE(engine.injectTrainingTorque(0.5)) << "a simulator offers the hooks";
        engine.post(SessionCommand::Start);
        engine.runTicks(20);
        // The engine on a handle arms the handle's fault injector.
        ASSERT_TRUE(engine.injectFault(InjectedFault::ReadError));
        engine.runTicks(5);
        EXPECT_EQ(session.state(), SessionState::SafeStop);
    }
    handle.deactivate();
    EXPECT_EQ(handle.lifecycle(), DeviceLifecycle::Configured);
    handle.cleanup();
    EXPECT_EQ(handle.lifecycle(), DeviceLifecycle::Unconfigured);
    ASSERT_TRUE(handle.configure(&error)) << "configure again after cleanup";

    struct NoCard final : JointDevice {
        std::string name() const override { return "NOCARD"; }
        bool isSimulation() const noexcept override { return false; }
        bool configure(std::string* why) override {
            *why = "no DAQ card at /dev/comedi9";
            return false;
        }
        bool activate(std::string*) override { return true; }
        bool read(JointReading&) noexcept override { return false; }
        bool write(const JointCommand&) noexcept override { return false; }
        void deactivate() noexcept override {}
    };
    DeviceHandle broken(std::make_unique<NoCard>());
    EXPECT_FALSE(broken.configure(&error));
    EXPECT_EQ(broken.lifecycle(), DeviceLifecycle::Error);
    EXPECT_EQ(broken.error(), "no DAQ card at /dev/comedi9");
    EXPECT_FALSE(broken.activate(&error));
    broken.cleanup();
    EXPECT_EQ(broken.lifecycle(), DeviceLifecycle::Unconfigured);
}
