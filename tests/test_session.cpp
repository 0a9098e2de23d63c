// Unit tests of the CPM session state machine and its online reference generator: every
// transition and every refusal, the checks, the approach, the profile (cycles, range, pauses,
// speed, warm-up, duration), pause/resume, finishing, the safe state, the clinical reactions
// (reverse-on-load, comfort zone, patient stop), validation and live parameter changes, and
// real-time safety. The joint is a fake: it tracks the reference perfectly (the measured angle
// is the previous tick's reference) and the measured pressures are the previous commands. While
// the session has the controller active, the fake controller's commands are the session's mean
// pressure (SessionOutput::nominalPressureBar) +/- a constant dp; otherwise they are the
// session's valve commands.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "AllocationCounter.h"
#include "core/CpmSession.h"
#include "core/MotionGenerator.h"

namespace softcpm {
// Readable gtest output (found by ADL).
void PrintTo(SessionState s, std::ostream* os) { *os << sessionStateName(s); }
void PrintTo(SessionCommand c, std::ostream* os) { *os << sessionCommandName(c); }
void PrintTo(FaultKind f, std::ostream* os) { *os << faultKindName(f); }
void PrintTo(EventKind k, std::ostream* os) { *os << eventKindName(k); }
}  // namespace softcpm

using namespace softcpm;

namespace {

constexpr double kDt = 0.001;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

constexpr std::array<SessionState, 8> kAllStates = {
    SessionState::Idle,   SessionState::Checks,    SessionState::Approach, SessionState::Running,
    SessionState::Paused, SessionState::Finishing, SessionState::Done,     SessionState::SafeStop,
};
constexpr std::array<SessionCommand, 6> kAllCommands = {
    SessionCommand::Start, SessionCommand::Pause,         SessionCommand::Resume,
    SessionCommand::Stop,  SessionCommand::EmergencyStop, SessionCommand::Acknowledge,
};

/// A short profile so that whole sessions take a few simulated seconds: 30 deg strokes of
/// 2 s (cruise 20 deg/s, 0.5 s ramps), 0.2 s pauses, period 4.4 s.
CpmSessionConfig fastConfig() {
    CpmSessionConfig c;
    c.lowerDeg = -10.0;
    c.upperDeg = 20.0;
    c.speedDegPerS = 20.0;
    c.accelerationDegPerS2 = 40.0;
    c.pauseLowerS = 0.2;
    c.pauseUpperS = 0.2;
    c.cycles = 2;
    c.restAngleDeg = 0.0;
    c.approachSpeedDegPerS = 10.0;
    c.approachAccelerationDegPerS2 = 20.0;
    c.checksDurationS = 0.2;
    c.rampDownS = 0.2;
    return c;
}

/// The session driven by an ideal joint and a fake controller that always asks for a
/// constant control pressure dp (so that "the last commands" are recognisable): what the
/// engine sends is nominalPressureBar + dp on A and - dp on B while the controller is active,
/// the session's valves otherwise.
struct Rig {
    CpmSession session;
    double t = 0.0;
    double angle = 0.0;
    ValveCommand last{0.5, 0.5};  // commands sent on the previous tick
    ValveCommand fed{0.5, 0.5};   // the lastCommand the latest update() was given
    bool trackReference = true;
    bool pressuresFollow = true;
    double stuckPressureBar = 0.0;
    double pressureOffsetABar = 0.0;  // measured = last command + offset (pressuresFollow)
    double pressureOffsetBBar = 0.0;
    bool patientStop = false;
    double torqueNm = 0.0;
    double controllerDp = 0.3;
    SessionOutput out;
    std::vector<SessionEvent> events;       // everything polled so far
    std::vector<CpmSessionConfig> changes;  // accepted, applied at the top of the next tick

    explicit Rig(const CpmSessionConfig& c = fastConfig(), double startAngle = 0.0)
        : session(c), angle(startAngle) {}

    SessionInput input() const {
        SessionInput in;
        in.timeS = t;
        in.dtS = kDt;
        in.angleDeg = angle;
        in.pressureABar =
            pressuresFollow ? last.pressureABar + pressureOffsetABar : stuckPressureBar;
        in.pressureBBar =
            pressuresFollow ? last.pressureBBar + pressureOffsetBBar : stuckPressureBar;
        in.patientStop = patientStop;
        in.loadTorqueNm = torqueNm;
        in.lastCommandABar = last.pressureABar;
        in.lastCommandBBar = last.pressureBBar;
        return in;
    }

    /// What the engine sends for @p o: the controller's output mapped around the session's
    /// mean pressure while the controller is active, the session's valves otherwise.
    ValveCommand commandsFor(const SessionOutput& o) const {
        return o.controllerActive ? ValveCommand{o.nominalPressureBar + controllerDp,
                                                 o.nominalPressureBar - controllerDp}
                                  : o.valves;
    }

    /// What the engine does with a live settings change: accepted off the loop, applied at
    /// the top of the next tick, in order.
    std::string change(const CpmSessionConfig& c) {
        std::string refused = session.acceptConfigChange(c);
        if (refused.empty()) {
            changes.push_back(c);
        }
        return refused;
    }

    /// One engine tick without allocating (events stay queued in the session).
    const SessionOutput& tickQuiet() {
        for (const CpmSessionConfig& c : changes) {
            session.applyConfig(c, t);
        }
        changes.clear();  // keeps its capacity: no allocation
        fed = last;
        out = session.update(input());
        last = commandsFor(out);
        if (trackReference) {
            angle = out.reference.positionDeg;
        }
        t += kDt;
        return out;
    }

    const SessionOutput& tick() {
        tickQuiet();
        drain();
        return out;
    }

    void drain() {
        SessionEvent e;
        while (session.pollEvent(e)) {
            events.push_back(e);
        }
    }

    bool command(SessionCommand c) {
        const bool ok = session.command(c, t);
        drain();
        return ok;
    }

    SessionState state() const { return session.state(); }

    /// Ticks until @p done (checked after each tick) or @p maxTicks; true when done.
    bool runUntil(const std::function<bool(const SessionOutput&)>& done, int maxTicks = 400000) {
        for (int i = 0; i < maxTicks; ++i) {
            if (done(tick())) {
                return true;
            }
        }
        return false;
    }
    bool runUntilState(SessionState s, int maxTicks = 400000) {
        return runUntil([s](const SessionOutput& o) { return o.state == s; }, maxTicks);
    }
    void run(int ticks) {
        for (int i = 0; i < ticks; ++i) {
            tick();
        }
    }

    int count(EventKind kind) const {
        return static_cast<int>(
            std::count_if(events.begin(), events.end(),
                          [kind](const SessionEvent& e) { return e.kind == kind; }));
    }
    std::optional<SessionEvent> first(EventKind kind) const {
        for (const SessionEvent& e : events) {
            if (e.kind == kind) {
                return e;
            }
        }
        return std::nullopt;
    }
    std::vector<std::pair<SessionState, SessionState>> transitions() const {
        std::vector<std::pair<SessionState, SessionState>> r;
        for (const SessionEvent& e : events) {
            if (e.kind == EventKind::StateChanged) {
                r.emplace_back(e.fromState, e.toState);
            }
        }
        return r;
    }
};

/// Brings a fresh rig into @p target through legal commands (the joint starts at 5 deg so
/// that the approach to -10 deg takes a while).
void driveTo(Rig& rig, SessionState target) {
    rig.angle = 5.0;
    rig.tick();
    if (target == SessionState::Idle) {
        return;
    }
    ASSERT_TRUE(rig.command(SessionCommand::Start));
    rig.tick();
    if (target == SessionState::Checks) {
        return;
    }
    ASSERT_TRUE(rig.runUntilState(SessionState::Approach));
    rig.run(100);
    if (target == SessionState::Approach) {
        return;
    }
    if (target == SessionState::SafeStop) {
        ASSERT_TRUE(rig.command(SessionCommand::EmergencyStop));
        rig.tick();
        return;
    }
    ASSERT_TRUE(rig.runUntilState(SessionState::Running));
    rig.run(700);  // into the first up-stroke
    if (target == SessionState::Running) {
        return;
    }
    if (target == SessionState::Paused) {
        ASSERT_TRUE(rig.command(SessionCommand::Pause));
        rig.tick();
        return;
    }
    if (target == SessionState::Finishing) {
        ASSERT_TRUE(rig.command(SessionCommand::Stop));
        rig.tick();
        return;
    }
    ASSERT_TRUE(rig.runUntilState(SessionState::Done));
    rig.tick();
}

/// The state a legal command leads to from @p s; nullopt when the command must be refused.
std::optional<SessionState> expectedResult(SessionState s, SessionCommand c) {
    using S = SessionState;
    using C = SessionCommand;
    switch (c) {
        case C::Start:
            return s == S::Idle ? std::optional(S::Checks) : std::nullopt;
        case C::Pause:
            return s == S::Approach || s == S::Running ? std::optional(S::Paused) : std::nullopt;
        case C::Resume:
            return s == S::Paused ? std::optional(S::Running)
                                  : std::nullopt;  // paused from Running
        case C::Stop:
            return s == S::Checks || s == S::Approach || s == S::Running || s == S::Paused
                       ? std::optional(S::Finishing)
                       : std::nullopt;
        case C::EmergencyStop:
            return s == S::Idle || s == S::Done ? std::nullopt : std::optional(S::SafeStop);
        case C::Acknowledge:
            return s == S::SafeStop || s == S::Done ? std::optional(S::Idle) : std::nullopt;
    }
    return std::nullopt;
}

double maxAbs(const std::vector<double>& v) {
    double m = 0.0;
    for (double x : v) {
        m = std::max(m, std::abs(x));
    }
    return m;
}

}  // namespace

// --- MotionGenerator ------------------------------------------------------------------------

TEST(MotionGenerator, ReachesTheTargetExactlyWithinTheLimitsAndWithoutOvershoot) {
    for (double dt : {0.001, 0.0037, 0.05}) {
        MotionGenerator g;
        g.reset(-12.0);
        g.setTarget(33.0, 20.0, 40.0);
        double t = 0.0;
        double maxPos = -1e9;
        double prevV = 0.0;
        while (!g.atTarget() && t < 100.0) {
            const ReferenceSample r = g.step(dt);
            t += dt;
            EXPECT_LE(r.velocityDegPerS, 20.0 + 1e-9);
            EXPECT_GE(r.velocityDegPerS, 0.0);  // never backs up, so never overshoots
            EXPECT_LE(std::abs(r.accelerationDegPerS2), 40.0 * (1 + 1e-9));
            EXPECT_LE(std::abs(r.velocityDegPerS - prevV), 40.0 * dt * (1 + 1e-9));
            prevV = r.velocityDegPerS;
            maxPos = std::max(maxPos, r.positionDeg);
        }
        EXPECT_EQ(g.sample().positionDeg, 33.0) << "dt " << dt;
        EXPECT_LE(maxPos, 33.0);
        // Time-optimal trapezoid: 45 / 20 + 20 / 40 = 2.75 s, whatever the step.
        EXPECT_NEAR(t - g.timeAtTargetS(), 2.75, 1e-9) << "dt " << dt;
    }
}

TEST(MotionGenerator, ShortMoveIsATriangleAtTheAccelerationLimit) {
    MotionGenerator g;
    g.reset(0.0);
    g.setTarget(-1.0, 20.0, 40.0);  // too short for 20 deg/s: peak sqrt(40 * 1) deg/s
    double peak = 0.0;
    double t = 0.0;
    while (!g.atTarget()) {
        peak = std::max(peak, std::abs(g.step(kDt).velocityDegPerS));
        t += kDt;
    }
    EXPECT_NEAR(peak, std::sqrt(40.0), 0.05);
    EXPECT_NEAR(t - g.timeAtTargetS(), 2.0 * std::sqrt(1.0 / 40.0), 1e-9);
    EXPECT_EQ(g.sample().positionDeg, -1.0);
}

TEST(MotionGenerator, RetargetMidMotionTurnsAroundSmoothly) {
    MotionGenerator g;
    g.reset(0.0);
    g.setTarget(30.0, 20.0, 40.0);
    for (int i = 0; i < 1000; ++i) {
        g.step(kDt);  // cruising up at 20 deg/s around 15 deg
    }
    ASSERT_NEAR(g.sample().velocityDegPerS, 20.0, 1e-9);
    const double x0 = g.sample().positionDeg;
    g.setTarget(0.0, 20.0, 40.0);
    double prevV = g.sample().velocityDegPerS;
    double maxPos = x0;
    for (int i = 0; i < 10000 && !g.atTarget(); ++i) {
        const ReferenceSample r = g.step(kDt);
        EXPECT_LE(std::abs(r.velocityDegPerS - prevV), 40.0 * kDt * (1 + 1e-9));
        EXPECT_LE(std::abs(r.velocityDegPerS), 20.0 + 1e-9);
        prevV = r.velocityDegPerS;
        maxPos = std::max(maxPos, r.positionDeg);
    }
    EXPECT_TRUE(g.atTarget());
    EXPECT_EQ(g.sample().positionDeg, 0.0);
    EXPECT_NEAR(maxPos, x0 + 20.0 * 20.0 / (2.0 * 40.0), 0.03);  // braked at the limit
}

TEST(MotionGenerator, LowerAccelerationMidMotionNeverPassesThePreviousTarget) {
    MotionGenerator g;
    g.reset(0.0);
    g.setTarget(30.0, 20.0, 40.0);
    while (g.sample().positionDeg < 29.0) {
        g.step(kDt);  // braking onto 30 now
    }
    g.setTarget(0.0, 5.0, 10.0);  // e.g. Finishing at the gentler approach limits
    double maxPos = 0.0;
    for (int i = 0; i < 20000 && !g.atTarget(); ++i) {
        maxPos = std::max(maxPos, g.step(kDt).positionDeg);
    }
    EXPECT_LE(maxPos, 30.0);
    EXPECT_EQ(g.sample().positionDeg, 0.0);
}

TEST(MotionGenerator, StopBrakesAtTheGivenDecelerationAndHolds) {
    MotionGenerator g;
    g.reset(0.0);
    g.setTarget(40.0, 20.0, 40.0);
    for (int i = 0; i < 1000; ++i) {
        g.step(kDt);
    }
    const double x0 = g.sample().positionDeg;
    g.stop(10.0);
    for (int i = 0; i < 3000; ++i) {
        const ReferenceSample r = g.step(kDt);
        EXPECT_LE(std::abs(r.accelerationDegPerS2), 10.0 * (1 + 1e-6));
    }
    EXPECT_TRUE(g.atTarget());
    EXPECT_NEAR(g.sample().positionDeg, x0 + 400.0 / 20.0, 1e-9);
}

TEST(MotionGenerator, InvalidArgumentsAreIgnored) {
    MotionGenerator g;
    g.reset(3.0);
    g.setTarget(kNaN, 10.0, 10.0);
    g.setTarget(10.0, 0.0, 10.0);
    g.setTarget(10.0, 10.0, -1.0);
    g.step(kNaN);
    g.step(1.0);
    EXPECT_TRUE(g.atTarget());
    EXPECT_EQ(g.sample().positionDeg, 3.0);
}

// --- transitions ----------------------------------------------------------------------------

TEST(CpmSession, NormalSessionGoesThroughEveryStateInOrder) {
    Rig rig;
    EXPECT_EQ(rig.state(), SessionState::Idle);
    rig.run(10);
    ASSERT_TRUE(rig.command(SessionCommand::Start));
    ASSERT_TRUE(rig.runUntilState(SessionState::Done));
    ASSERT_TRUE(rig.command(SessionCommand::Acknowledge));
    rig.tick();
    using S = SessionState;
    const std::vector<std::pair<S, S>> expected = {
        {S::Idle, S::Checks},       {S::Checks, S::Approach}, {S::Approach, S::Running},
        {S::Running, S::Finishing}, {S::Finishing, S::Done},  {S::Done, S::Idle},
    };
    EXPECT_EQ(rig.transitions(), expected);
    EXPECT_EQ(rig.out.state, S::Idle);
    EXPECT_EQ(rig.count(EventKind::CommandRefused), 0);
    EXPECT_EQ(rig.count(EventKind::Acknowledged), 1);
}

TEST(CpmSession, EveryCommandInEveryStateIsAppliedOrRefused) {
    for (SessionState from : kAllStates) {
        for (SessionCommand c : kAllCommands) {
            SCOPED_TRACE(std::string(sessionStateName(from)) + " x " + sessionCommandName(c));
            Rig rig;
            driveTo(rig, from);
            ASSERT_EQ(rig.state(), from);
            rig.events.clear();
            const bool ok = rig.command(c);
            const std::optional<SessionState> expected = expectedResult(from, c);
            if (!expected) {
                EXPECT_FALSE(ok);
                EXPECT_EQ(rig.state(), from);
                ASSERT_EQ(rig.events.size(), 1u);
                EXPECT_EQ(rig.events[0].kind, EventKind::CommandRefused);
                EXPECT_EQ(rig.events[0].fromState, from);
                EXPECT_EQ(rig.events[0].value, static_cast<double>(c));
                continue;
            }
            EXPECT_TRUE(ok);
            EXPECT_EQ(rig.state(), *expected);
            EXPECT_EQ(rig.count(EventKind::CommandRefused), 0);
            if (*expected != from) {
                EXPECT_EQ(rig.transitions(),
                          (std::vector<std::pair<SessionState, SessionState>>{{from, *expected}}));
            } else {
                EXPECT_TRUE(rig.transitions().empty());  // e-stop in SafeStop: stays, no event
            }
            rig.tick();  // the output agrees on the same tick
            EXPECT_EQ(rig.out.state, *expected);
        }
    }
}

TEST(CpmSession, PauseAndResumeFromApproachReturnToApproach) {
    Rig rig(fastConfig(), 5.0);
    ASSERT_TRUE(rig.command(SessionCommand::Start));
    ASSERT_TRUE(rig.runUntilState(SessionState::Approach));
    rig.run(300);
    ASSERT_TRUE(rig.command(SessionCommand::Pause));
    rig.run(2000);
    const double held = rig.out.reference.positionDeg;
    rig.run(500);
    EXPECT_EQ(rig.out.state, SessionState::Paused);
    EXPECT_TRUE(rig.out.controllerActive);
    EXPECT_EQ(rig.out.reference.positionDeg, held);
    EXPECT_EQ(rig.out.reference.velocityDegPerS, 0.0);
    ASSERT_TRUE(rig.command(SessionCommand::Resume));
    EXPECT_EQ(rig.state(), SessionState::Approach);
    ASSERT_TRUE(rig.runUntilState(SessionState::Running));
    EXPECT_EQ(rig.out.reference.positionDeg, -10.0);
    EXPECT_EQ(rig.count(EventKind::Paused), 1);
    EXPECT_EQ(rig.count(EventKind::Resumed), 1);
}

TEST(CpmSession, FaultFromEveryStateIsSafeStopOnTheSameTick) {
    for (SessionState from : kAllStates) {
        SCOPED_TRACE(sessionStateName(from));
        Rig rig;
        driveTo(rig, from);
        rig.events.clear();
        const ValveCommand before = rig.out.valves;  // held already when from is SafeStop
        rig.last = {3.7, 2.1};                       // what was sent last, whatever the state
        FaultReport f;
        f.kind = FaultKind::VelocityLimit;
        f.value = 95.0;
        f.limit = 90.0;
        f.channel = 0;
        rig.session.fault(f, rig.t);
        EXPECT_EQ(rig.state(), SessionState::SafeStop);
        rig.tick();
        EXPECT_EQ(rig.out.state, SessionState::SafeStop);
        EXPECT_FALSE(rig.out.controllerActive);
        // A second fault keeps what the first one captured.
        const ValveCommand held = from == SessionState::SafeStop ? before : ValveCommand{3.7, 2.1};
        EXPECT_EQ(rig.out.valves.pressureABar, held.pressureABar);
        EXPECT_EQ(rig.out.valves.pressureBBar, held.pressureBBar);
        const auto fault = rig.first(EventKind::Fault);
        ASSERT_TRUE(fault);
        EXPECT_EQ(fault->fault, FaultKind::VelocityLimit);
        EXPECT_EQ(fault->value, 95.0);
        EXPECT_EQ(fault->limit, 90.0);
        if (from != SessionState::SafeStop) {
            EXPECT_EQ(rig.transitions(), (std::vector<std::pair<SessionState, SessionState>>{
                                             {from, SessionState::SafeStop}}));
        }
    }
}

TEST(CpmSession, FaultOfKindNoneIsIgnored) {
    Rig rig;
    rig.session.fault(FaultReport{}, 0.0);
    rig.tick();
    EXPECT_EQ(rig.state(), SessionState::Idle);
    EXPECT_TRUE(rig.events.empty());
}

// --- checks ---------------------------------------------------------------------------------

TEST(CpmSession, ChecksHoldTheLimbWhileTheMeanPressureRampsToNominalThenPass) {
    const CpmSessionConfig c = fastConfig();
    Rig rig(c, 12.0);
    rig.last = {1.5, 0.3};  // what the valves have before the start (Idle holds it)
    rig.run(5);
    ASSERT_TRUE(rig.command(SessionCommand::Start));
    // The fake controller holds with dp = 0.6: its first Checks commands continue the Idle ones
    // (mean 0.9), and at the end they are 0.6 bar from p0, further than the tolerance (0.4):
    // the check must compare the pressures with their commands, not with p0.
    rig.controllerDp = 0.6;
    const double startMean = 0.5 * (1.5 + 0.3);
    // The limb has moved since the last Idle tick, and sags on during the checks: the
    // reference stays at the angle the first Checks update measured.
    rig.trackReference = false;
    rig.angle = 12.5;
    int checksTicks = 0;
    double prevMean = startMean;
    double maxStep = 0.0;
    while (rig.state() == SessionState::Checks && checksTicks < 10000) {
        rig.tick();
        rig.angle -= 0.002;
        if (rig.out.state != SessionState::Checks) {
            break;
        }
        ++checksTicks;
        EXPECT_TRUE(rig.out.controllerActive);
        EXPECT_EQ(rig.out.reference.positionDeg, 12.5);
        EXPECT_EQ(rig.out.reference.velocityDegPerS, 0.0);
        EXPECT_EQ(rig.out.reference.accelerationDegPerS2, 0.0);
        // Linear from the mean of the last commands to p0 over the first half, then p0.
        const double f = std::min(1.0, (checksTicks - 1) * kDt / (0.5 * c.checksDurationS));
        EXPECT_NEAR(rig.out.nominalPressureBar, startMean + (c.nominalPressureBar - startMean) * f,
                    1e-9)
            << "tick " << checksTicks;
        if (f == 1.0) {
            EXPECT_DOUBLE_EQ(rig.out.nominalPressureBar, c.nominalPressureBar);
        }
        maxStep = std::max(maxStep, std::abs(rig.out.nominalPressureBar - prevMean));
        prevMean = rig.out.nominalPressureBar;
    }
    EXPECT_EQ(rig.out.state, SessionState::Approach);
    EXPECT_EQ(rig.count(EventKind::Fault), 0);
    EXPECT_NEAR(checksTicks * kDt, c.checksDurationS, 1.5 * kDt);
    EXPECT_DOUBLE_EQ(prevMean, c.nominalPressureBar);
    // Ramped, not stepped: (2.94 - 0.9) bar over 0.1 s is 0.0204 bar per tick.
    EXPECT_LT(maxStep, 0.025);
    // The commands the check compared with were p0 +/- 0.6, outside p0 +/- tolerance.
    EXPECT_DOUBLE_EQ(rig.fed.pressureABar, c.nominalPressureBar + 0.6);
    EXPECT_DOUBLE_EQ(rig.fed.pressureBBar, c.nominalPressureBar - 0.6);
    EXPECT_GT(rig.fed.pressureABar - c.nominalPressureBar, c.checksPressureToleranceBar);
}

TEST(CpmSession, ChecksFailWhenThePressuresDoNotFollowTheirCommands) {
    const CpmSessionConfig c = fastConfig();
    struct Case {
        const char* what;
        double stuckBar;       // what both transducers read
        double dp;             // the controller's hold: commands p0 +/- dp
        double expectedLimit;  // command A -/+ tolerance
    };
    const Case cases[] = {
        {"leak or no supply", 0.0, 0.3, 2.94 + 0.3 - 0.4},
        {"stuck at p0, commands p0 +/- 0.6", 2.94, 0.6, 2.94 + 0.6 - 0.4},
        {"stuck high", 5.0, 0.3, 2.94 + 0.3 + 0.4},
    };
    for (const Case& k : cases) {
        SCOPED_TRACE(k.what);
        Rig rig(c);
        rig.pressuresFollow = false;
        rig.stuckPressureBar = k.stuckBar;
        rig.controllerDp = k.dp;
        ASSERT_TRUE(rig.command(SessionCommand::Start));
        ASSERT_TRUE(rig.runUntilState(SessionState::SafeStop, 1000));
        EXPECT_NEAR(rig.t, c.checksDurationS, 2.5 * kDt);
        // Compared with the commands sent, averaged over about a valve lag: they trail the
        // checks' ramp of the mean pressure by about 0.01 bar.
        EXPECT_DOUBLE_EQ(rig.fed.pressureABar, c.nominalPressureBar + k.dp);
        EXPECT_DOUBLE_EQ(rig.fed.pressureBBar, c.nominalPressureBar - k.dp);
        const auto f = rig.first(EventKind::Fault);
        ASSERT_TRUE(f);
        EXPECT_EQ(f->fault, FaultKind::ChecksFailed);
        EXPECT_EQ(f->channel, 1);
        EXPECT_EQ(f->value, k.stuckBar);
        EXPECT_NEAR(f->limit, k.expectedLimit, 0.02);
        EXPECT_EQ(rig.count(EventKind::StateChanged), 2);  // Idle->Checks->SafeStop, no Approach
        EXPECT_FALSE(rig.out.controllerActive);
        // The safe state holds those last commands.
        EXPECT_EQ(rig.out.valves.pressureABar, rig.fed.pressureABar);
        EXPECT_EQ(rig.out.valves.pressureBBar, rig.fed.pressureBBar);
    }
}

TEST(CpmSession, ChecksFailOnOneChannelOutsideTheTolerance) {
    Rig rig;
    rig.run(1);
    rig.pressureOffsetABar = -0.3;  // inside 0.4 of its command
    rig.pressureOffsetBBar = +0.5;  // outside
    ASSERT_TRUE(rig.command(SessionCommand::Start));
    ASSERT_TRUE(rig.runUntilState(SessionState::SafeStop, 1000));
    const auto f = rig.first(EventKind::Fault);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->fault, FaultKind::ChecksFailed);
    EXPECT_EQ(f->channel, 2);
    EXPECT_DOUBLE_EQ(f->value, rig.fed.pressureBBar + 0.5);
    EXPECT_NEAR(f->limit, rig.fed.pressureBBar + 0.4, 0.02);  // the averaged command's
    EXPECT_DOUBLE_EQ(rig.fed.pressureBBar, 2.94 - rig.controllerDp);
}

TEST(CpmSession, ChecksCompareThePressuresWithTheCommandsAveragedNotOneNoisyTick) {
    // A controller with a valve lead sends commands that jump by tenths of a bar from tick to
    // tick; the valves pass on their average. Checks must not call that a stuck valve.
    const CpmSessionConfig c = fastConfig();
    Rig rig(c);
    rig.pressuresFollow = false;
    rig.stuckPressureBar = c.nominalPressureBar;  // both muscles at p0: the commands' average
    ASSERT_TRUE(rig.command(SessionCommand::Start));
    for (int k = 0; k < 5000 && rig.out.state != SessionState::Approach &&
                    rig.out.state != SessionState::SafeStop;
         ++k) {
        rig.controllerDp = k % 2 == 0 ? 0.5 : -0.5;  // beyond the 0.4 bar tolerance each tick
        rig.tick();
    }
    EXPECT_EQ(rig.out.state, SessionState::Approach);
    EXPECT_FALSE(rig.first(EventKind::Fault));
}

// --- approach -------------------------------------------------------------------------------

TEST(CpmSession, ApproachFromAnyAngleWithinTheApproachLimits) {
    const CpmSessionConfig c = fastConfig();
    for (double start : {35.0, -38.0, 0.0, -10.0, -10.5}) {
        SCOPED_TRACE(start);
        Rig rig(c, start);
        ASSERT_TRUE(rig.command(SessionCommand::Start));
        ASSERT_TRUE(rig.runUntilState(SessionState::Approach));
        EXPECT_EQ(rig.out.reference.positionDeg, start);  // from the measured angle
        EXPECT_TRUE(rig.out.controllerActive);
        double prevV = 0.0;
        double prevX = start;
        double maxV = 0.0;
        int ticks = 0;
        while (rig.state() == SessionState::Approach && ticks < 100000) {
            rig.tick();
            ++ticks;
            const ReferenceSample& r = rig.out.reference;
            maxV = std::max(maxV, std::abs(r.velocityDegPerS));
            EXPECT_LE(std::abs(r.accelerationDegPerS2),
                      c.approachAccelerationDegPerS2 * (1 + 1e-9));
            EXPECT_LE(std::abs(r.velocityDegPerS - prevV),
                      c.approachAccelerationDegPerS2 * kDt * (1 + 1e-9));
            // Monotonic towards the start: no overshoot.
            EXPECT_GE((r.positionDeg - prevX) * (c.lowerDeg - start), -1e-12);
            prevV = r.velocityDegPerS;
            prevX = r.positionDeg;
        }
        EXPECT_EQ(rig.out.state, SessionState::Running);
        EXPECT_EQ(rig.out.reference.positionDeg, c.lowerDeg);
        EXPECT_LE(maxV, c.approachSpeedDegPerS + 1e-9);
        if (std::abs(start - c.lowerDeg) > 20.0) {
            EXPECT_NEAR(maxV, c.approachSpeedDegPerS, 1e-9);  // it does cruise at that speed
        }
    }
}

// --- running --------------------------------------------------------------------------------

TEST(CpmSession, RunningProfileReachesTheRangeCountsCyclesAndRespectsTheSpeed) {
    CpmSessionConfig c = fastConfig();
    c.cycles = 4;
    // Strokes and pauses that do not last whole ticks, so that the timing is tested too.
    c.speedDegPerS = 17.0;
    c.pauseLowerS = 0.2004;
    c.pauseUpperS = 0.1337;
    Rig rig(c, c.lowerDeg);
    ASSERT_TRUE(rig.command(SessionCommand::Start));
    ASSERT_TRUE(rig.runUntilState(SessionState::Running));
    std::vector<double> velocities;
    double minX = 1e9;
    double maxX = -1e9;
    std::vector<double> cycleEnds;
    std::vector<double> stillAtUpper;  // lengths of the rests at the upper end
    std::vector<double> stillAtLower;
    double stillS = 0.0;
    int lastCycles = 0;
    double prevProfile = rig.out.profileTimeS;
    while (rig.state() == SessionState::Running) {
        rig.tick();
        if (rig.out.state != SessionState::Running) {
            break;
        }
        const ReferenceSample& r = rig.out.reference;
        velocities.push_back(r.velocityDegPerS);
        minX = std::min(minX, r.positionDeg);
        maxX = std::max(maxX, r.positionDeg);
        EXPECT_NEAR(rig.out.profileTimeS - prevProfile, kDt, 1e-12);
        prevProfile = rig.out.profileTimeS;
        EXPECT_EQ(rig.out.rangeLowerDeg, c.lowerDeg);
        EXPECT_EQ(rig.out.rangeUpperDeg, c.upperDeg);
        if (r.velocityDegPerS == 0.0) {
            stillS += kDt;
        } else if (stillS > 0.0) {
            (r.positionDeg > 0.0 ? stillAtUpper : stillAtLower).push_back(stillS);
            stillS = 0.0;
        }
        if (rig.out.cyclesDone != lastCycles) {
            EXPECT_EQ(rig.out.cyclesDone, lastCycles + 1);
            lastCycles = rig.out.cyclesDone;
            cycleEnds.push_back(rig.out.profileTimeS);
        }
    }
    EXPECT_EQ(rig.out.state, SessionState::Finishing);
    EXPECT_EQ(rig.out.cyclesDone, 4);
    EXPECT_EQ(maxX, c.upperDeg);
    EXPECT_EQ(minX, c.lowerDeg);
    EXPECT_LE(maxAbs(velocities), c.speedDegPerS + 1e-9);
    EXPECT_NEAR(maxAbs(velocities), c.speedDegPerS, 1e-9);
    // Pauses: the reference rests for the configured time (to within the tick it lands in).
    ASSERT_EQ(stillAtUpper.size(), 4u);
    for (double s : stillAtUpper) {
        EXPECT_NEAR(s, c.pauseUpperS, 1.5 * kDt);
    }
    ASSERT_GE(stillAtLower.size(), 3u);
    for (double s : stillAtLower) {
        EXPECT_NEAR(s, c.pauseLowerS, 1.5 * kDt);
    }
    // The profile repeats with exactly the nominal period (Fourier base period).
    const double period = rig.session.nominalCyclePeriodS();
    EXPECT_NEAR(period, 0.2004 + 0.1337 + 2.0 * (30.0 / 17.0 + 17.0 / 40.0), 1e-12);
    ASSERT_EQ(cycleEnds.size(), 3u);  // the last one is reported in Finishing
    for (std::size_t i = 0; i < cycleEnds.size(); ++i) {
        EXPECT_NEAR(cycleEnds[i], (i + 1) * period, kDt + 1e-9);
    }
}

TEST(CpmSession, WarmupNarrowsTheFirstCyclesAroundTheMiddle) {
    CpmSessionConfig c = fastConfig();
    c.cycles = 4;
    c.warmupCycles = 2;
    Rig rig(c, 0.0);
    ASSERT_TRUE(rig.command(SessionCommand::Start));
    ASSERT_TRUE(rig.runUntilState(SessionState::Approach));
    std::vector<double> peaks(4, -1e9);
    std::vector<double> troughs(4, 1e9);
    std::vector<double> rangeUpper(4, 0.0);
    while (rig.state() != SessionState::Finishing) {
        rig.tick();
        if (rig.out.state == SessionState::Approach) {
            EXPECT_DOUBLE_EQ(rig.out.rangeLowerDeg, 5.0 - 15.0 / 3.0);
            continue;
        }
        const int k = std::min(rig.out.cyclesDone, 3);
        if (rig.out.state == SessionState::Running) {
            peaks[k] = std::max(peaks[k], rig.out.reference.positionDeg);
            troughs[k] = std::min(troughs[k], rig.out.reference.positionDeg);
            rangeUpper[k] = rig.out.rangeUpperDeg;
        }
    }
    const double centre = 5.0;
    const double half = 15.0;
    EXPECT_DOUBLE_EQ(peaks[0], centre + half / 3.0);
    EXPECT_DOUBLE_EQ(peaks[1], centre + half * 2.0 / 3.0);
    EXPECT_EQ(peaks[2], c.upperDeg);
    EXPECT_EQ(peaks[3], c.upperDeg);
    EXPECT_DOUBLE_EQ(troughs[0], centre - half / 3.0);
    EXPECT_DOUBLE_EQ(troughs[1], centre - half * 2.0 / 3.0);
    EXPECT_EQ(troughs[3], c.lowerDeg);
    EXPECT_DOUBLE_EQ(rangeUpper[0], centre + half / 3.0);
    EXPECT_EQ(rangeUpper[3], c.upperDeg);
}

TEST(CpmSession, DurationModeCompletesTheCycleInProgress) {
    CpmSessionConfig c = fastConfig();
    c.cycles = 0;
    c.durationS = 6.0;  // 1.36 periods: the second cycle is completed, no third
    Rig rig(c, c.lowerDeg);
    ASSERT_TRUE(rig.command(SessionCommand::Start));
    ASSERT_TRUE(rig.runUntilState(SessionState::Running));
    const double period = rig.session.nominalCyclePeriodS();
    EXPECT_NEAR(rig.out.remainingS, 2.0 * period, 1e-9);
    double prevRemaining = rig.out.remainingS;
    while (rig.state() == SessionState::Running) {
        rig.tick();
        if (rig.out.state == SessionState::Running) {
            EXPECT_LE(rig.out.remainingS, prevRemaining + 1e-9);
            prevRemaining = rig.out.remainingS;
        }
    }
    EXPECT_EQ(rig.out.state, SessionState::Finishing);
    EXPECT_EQ(rig.out.cyclesDone, 2);
    EXPECT_GE(rig.out.elapsedS, c.durationS);
    EXPECT_NEAR(rig.out.elapsedS, 2.0 * period, 1.5 * kDt);
    EXPECT_EQ(rig.out.remainingS, 0.0);
    ASSERT_TRUE(rig.runUntilState(SessionState::Done));
}

// --- pause ----------------------------------------------------------------------------------

TEST(CpmSession, PauseFreezesProfileTimeAndReferenceAndResumeContinues) {
    CpmSessionConfig c = fastConfig();
    Rig rig(c, c.lowerDeg);
    ASSERT_TRUE(rig.command(SessionCommand::Start));
    ASSERT_TRUE(rig.runUntilState(SessionState::Running));
    ASSERT_TRUE(rig.runUntil([](const SessionOutput& o) {
        return o.reference.velocityDegPerS == 20.0 && o.reference.positionDeg > 0.0;
    }));
    const double profileAtPause = rig.out.profileTimeS;
    ASSERT_TRUE(rig.command(SessionCommand::Pause));
    double prevV = rig.out.reference.velocityDegPerS;
    double maxX = rig.out.reference.positionDeg;
    for (int i = 0; i < 3000; ++i) {  // braking at 20 deg/s^2 from 20 deg/s: 1 s, 10 deg
        rig.tick();
        EXPECT_EQ(rig.out.state, SessionState::Paused);
        EXPECT_EQ(rig.out.profileTimeS, profileAtPause);
        EXPECT_TRUE(rig.out.controllerActive);
        EXPECT_LE(rig.out.reference.velocityDegPerS, prevV);
        EXPECT_GE(rig.out.reference.velocityDegPerS, 0.0);
        EXPECT_LE(std::abs(rig.out.reference.accelerationDegPerS2),
                  c.approachAccelerationDegPerS2 * (1 + 1e-9));
        prevV = rig.out.reference.velocityDegPerS;
        maxX = std::max(maxX, rig.out.reference.positionDeg);
    }
    const ReferenceSample held = rig.out.reference;
    EXPECT_EQ(held.velocityDegPerS, 0.0);
    EXPECT_LE(maxX, c.upperDeg);
    rig.run(1000);
    EXPECT_EQ(rig.out.reference.positionDeg, held.positionDeg);
    EXPECT_EQ(rig.out.profileTimeS, profileAtPause);
    ASSERT_TRUE(rig.command(SessionCommand::Resume));
    rig.tick();
    EXPECT_EQ(rig.out.state, SessionState::Running);
    EXPECT_NEAR(rig.out.profileTimeS, profileAtPause + kDt, 1e-12);
    EXPECT_GT(rig.out.reference.velocityDegPerS, 0.0);  // on towards the upper end
    ASSERT_TRUE(rig.runUntilState(SessionState::Finishing));
    EXPECT_EQ(rig.out.cyclesDone, c.cycles);
}

TEST(CpmSession, PauseDuringARestKeepsTheRestTimer) {
    CpmSessionConfig c = fastConfig();
    c.pauseLowerS = 1.0;
    Rig rig(c, c.lowerDeg);
    ASSERT_TRUE(rig.command(SessionCommand::Start));
    ASSERT_TRUE(rig.runUntilState(SessionState::Running));
    rig.run(400);  // 0.4 s into the 1 s rest
    ASSERT_TRUE(rig.command(SessionCommand::Pause));
    rig.run(2000);
    ASSERT_TRUE(rig.command(SessionCommand::Resume));
    int still = 0;
    while (rig.tick().reference.velocityDegPerS == 0.0) {
        ++still;
    }
    EXPECT_NEAR(still * kDt, 0.6, 1.5 * kDt);
}

// --- finishing ------------------------------------------------------------------------------

TEST(CpmSession, FinishingReachesRestThenRampsTheMeanPressureDownThenDone) {
    CpmSessionConfig c = fastConfig();
    c.restAngleDeg = 7.0;
    c.rampDownS = 0.5;
    c.restPressureBar = 1.1;
    Rig rig(c, c.lowerDeg);
    ASSERT_TRUE(rig.command(SessionCommand::Start));
    ASSERT_TRUE(rig.runUntilState(SessionState::Finishing));
    // Motion phase: the controller tracks the reference to the rest angle around p0.
    int motionTicks = 0;
    do {
        EXPECT_EQ(rig.out.state, SessionState::Finishing);
        EXPECT_TRUE(rig.out.controllerActive);
        EXPECT_EQ(rig.out.nominalPressureBar, c.nominalPressureBar);
        EXPECT_LE(std::abs(rig.out.reference.velocityDegPerS), c.approachSpeedDegPerS + 1e-9);
        if (rig.out.reference.positionDeg == c.restAngleDeg &&
            rig.out.reference.velocityDegPerS == 0.0) {
            break;  // arrived
        }
        rig.tick();
        ++motionTicks;
    } while (motionTicks < 100000);
    ASSERT_EQ(rig.out.reference.positionDeg, c.restAngleDeg);
    EXPECT_GT(motionTicks * kDt, 1.5);  // from the lower end, -10 deg, at 10 deg/s
    // At rest: the controller keeps holding the rest angle while the mean pressure ramps
    // linearly from p0 to the rest pressure.
    int rampTicks = 0;
    double lastMean = rig.out.nominalPressureBar;
    while (rig.state() == SessionState::Finishing && rampTicks < 100000) {
        rig.tick();
        ++rampTicks;
        if (rig.out.state != SessionState::Finishing) {
            break;
        }
        EXPECT_TRUE(rig.out.controllerActive);
        EXPECT_EQ(rig.out.reference.positionDeg, c.restAngleDeg);
        EXPECT_EQ(rig.out.reference.velocityDegPerS, 0.0);
        EXPECT_EQ(rig.out.reference.accelerationDegPerS2, 0.0);
        const double f = rampTicks * kDt / c.rampDownS;
        EXPECT_NEAR(rig.out.nominalPressureBar,
                    c.nominalPressureBar + (c.restPressureBar - c.nominalPressureBar) * f, 1e-9)
            << "tick " << rampTicks;
        lastMean = rig.out.nominalPressureBar;
    }
    EXPECT_EQ(rig.out.state, SessionState::Done);
    EXPECT_NEAR(rampTicks * kDt, c.rampDownS, 1.5 * kDt);
    // The last mean the controller was given is the rest pressure (to within one tick's ramp).
    EXPECT_NEAR(lastMean, c.restPressureBar,
                (c.nominalPressureBar - c.restPressureBar) * kDt / c.rampDownS + 1e-9);
    EXPECT_FALSE(rig.out.controllerActive);
    // Done holds what the valves have.
    for (int i = 0; i < 100; ++i) {
        rig.tick();
        EXPECT_EQ(rig.out.state, SessionState::Done);
        EXPECT_FALSE(rig.out.controllerActive);
        EXPECT_EQ(rig.out.valves.pressureABar, rig.fed.pressureABar);
        EXPECT_EQ(rig.out.valves.pressureBBar, rig.fed.pressureBBar);
    }
}

TEST(CpmSession, StopDuringRunningFinishesAtRestWithoutLeavingTheRange) {
    CpmSessionConfig c = fastConfig();
    c.cycles = 5;
    Rig rig(c, c.lowerDeg);
    ASSERT_TRUE(rig.command(SessionCommand::Start));
    ASSERT_TRUE(rig.runUntilState(SessionState::Running));
    // Just before the upper end, braking at 40 deg/s^2: the gentler approach deceleration
    // (20 deg/s^2) must not carry the joint past the end.
    ASSERT_TRUE(
        rig.runUntil([](const SessionOutput& o) { return o.reference.positionDeg > 19.0; }));
    ASSERT_TRUE(rig.command(SessionCommand::Stop));
    double maxX = -1e9;
    while (rig.state() != SessionState::Done) {
        rig.tick();
        maxX = std::max(maxX, rig.out.reference.positionDeg);
    }
    EXPECT_LE(maxX, c.upperDeg);
    EXPECT_EQ(rig.out.reference.positionDeg, c.restAngleDeg);
    EXPECT_EQ(rig.out.cyclesDone, 0);
}

TEST(CpmSession, StopDuringChecksHoldsTheJointWhileTheMeanPressureRampsDown) {
    const CpmSessionConfig c = fastConfig();  // rest angle 0 deg, rest pressure 1.5 bar
    Rig rig(c, 12.0);
    ASSERT_TRUE(rig.command(SessionCommand::Start));
    rig.run(150);  // in the second half: the mean is at p0
    ASSERT_EQ(rig.out.state, SessionState::Checks);
    ASSERT_DOUBLE_EQ(rig.out.nominalPressureBar, c.nominalPressureBar);
    ASSERT_TRUE(rig.command(SessionCommand::Stop));
    EXPECT_EQ(rig.state(), SessionState::Finishing);
    // The joint drifts a little: the reference neither follows it nor heads for the rest angle.
    rig.trackReference = false;
    int ticks = 0;
    double prevMean = rig.out.nominalPressureBar;
    double maxStep = 0.0;
    while (rig.state() == SessionState::Finishing && ticks < 10000) {
        rig.tick();
        ++ticks;
        rig.angle += 0.001;
        if (rig.out.state != SessionState::Finishing) {
            break;
        }
        EXPECT_TRUE(rig.out.controllerActive);
        EXPECT_EQ(rig.out.reference.positionDeg, 12.0);
        EXPECT_EQ(rig.out.reference.velocityDegPerS, 0.0);
        EXPECT_EQ(rig.out.reference.accelerationDegPerS2, 0.0);
        const double f = (ticks - 1) * kDt / c.rampDownS;
        EXPECT_NEAR(rig.out.nominalPressureBar,
                    c.nominalPressureBar + (c.restPressureBar - c.nominalPressureBar) * f, 1e-9)
            << "tick " << ticks;
        maxStep = std::max(maxStep, std::abs(rig.out.nominalPressureBar - prevMean));
        prevMean = rig.out.nominalPressureBar;
    }
    EXPECT_EQ(rig.out.state, SessionState::Done);
    EXPECT_NEAR(ticks * kDt, c.rampDownS, 1.5 * kDt);
    // (2.94 - 1.5) bar over 0.2 s is 0.0072 bar per tick, no step at the stop.
    EXPECT_LT(maxStep, 0.008);
    using S = SessionState;
    EXPECT_EQ(rig.transitions(),
              (std::vector<std::pair<S, S>>{{S::Idle, S::Checks},
                                            {S::Checks, S::Finishing},
                                            {S::Finishing, S::Done}}));  // no Approach
}

// --- safe state -----------------------------------------------------------------------------

TEST(CpmSession, SafeStopHoldsTheLastCommands) {
    Rig rig(fastConfig(), -10.0);
    ASSERT_TRUE(rig.command(SessionCommand::Start));
    ASSERT_TRUE(rig.runUntilState(SessionState::Running));
    rig.run(1200);
    rig.controllerDp = 0.8;
    rig.tick();  // the controller sends p0 +/- 0.8
    FaultReport f{FaultKind::AngleOutsidePrescribedRange, 43.5, 43.0, 0};
    rig.session.fault(f, rig.t);
    rig.tick();  // the same tick's update already answers with the safe state
    EXPECT_EQ(rig.out.state, SessionState::SafeStop);
    EXPECT_FALSE(rig.out.controllerActive);
    EXPECT_DOUBLE_EQ(rig.out.valves.pressureABar, 2.94 + 0.8);
    EXPECT_DOUBLE_EQ(rig.out.valves.pressureBBar, 2.94 - 0.8);
    rig.last = {1.0, 1.0};  // whatever comes later is not what was held
    rig.run(500);
    EXPECT_DOUBLE_EQ(rig.out.valves.pressureABar, 2.94 + 0.8);
    EXPECT_DOUBLE_EQ(rig.out.valves.pressureBBar, 2.94 - 0.8);
    EXPECT_EQ(rig.out.remainingS, 0.0);
    ASSERT_TRUE(rig.command(SessionCommand::Acknowledge));
    rig.tick();
    EXPECT_EQ(rig.out.state, SessionState::Idle);
    EXPECT_FALSE(rig.out.controllerActive);
    // Idle goes on holding what the valves have (the held commands): no ramp to rest.
    EXPECT_DOUBLE_EQ(rig.out.valves.pressureABar, 2.94 + 0.8);
    EXPECT_DOUBLE_EQ(rig.out.valves.pressureBBar, 2.94 - 0.8);
    rig.run(300);
    EXPECT_DOUBLE_EQ(rig.out.valves.pressureABar, 2.94 + 0.8);
    EXPECT_DOUBLE_EQ(rig.out.valves.pressureBBar, 2.94 - 0.8);
}

TEST(CpmSession, DoneTakesOverTheCommandsSentAveragedNotTheLastNoisyTick) {
    // A controller with a valve lead passes its share of sensor noise on to the commands (a few
    // tenths of a bar from tick to tick); Done holding one noisy tick dropped the limb. It takes
    // over the commands averaged over about a valve lag instead.
    Rig rig(fastConfig(), -10.0);
    ASSERT_TRUE(rig.command(SessionCommand::Start));
    ASSERT_TRUE(rig.runUntilState(SessionState::Running));
    ASSERT_TRUE(rig.command(SessionCommand::Stop));
    int k = 0;
    while (rig.out.state != SessionState::Done && k < 200000) {
        rig.controllerDp = k++ % 2 == 0 ? 0.2 : 1.0;  // 0.6 bar on average, +/- 0.4 each tick
        rig.tick();
    }
    ASSERT_EQ(rig.out.state, SessionState::Done);
    const double dp = 0.5 * (rig.out.valves.pressureABar - rig.out.valves.pressureBBar);
    EXPECT_NEAR(dp, 0.6, 0.03);
}

TEST(CpmSession, IdleAndDoneHoldTheLastCommands) {
    Rig rig;
    rig.last = {2.2, 1.3};
    rig.tick();
    EXPECT_EQ(rig.out.state, SessionState::Idle);
    EXPECT_FALSE(rig.out.controllerActive);
    EXPECT_EQ(rig.out.valves.pressureABar, 2.2);
    EXPECT_EQ(rig.out.valves.pressureBBar, 1.3);
    rig.run(500);  // longer than rampDownS: nothing ramps to the rest pressure
    EXPECT_EQ(rig.out.valves.pressureABar, 2.2);
    EXPECT_EQ(rig.out.valves.pressureBBar, 1.3);
    rig.last = {1.7, 0.9};  // the valves were set elsewhere (e.g. a manual test): follow them
    rig.tick();
    EXPECT_EQ(rig.out.valves.pressureABar, 1.7);
    EXPECT_EQ(rig.out.valves.pressureBBar, 0.9);
    rig.last = {kNaN, kNaN};  // unusable readings: keep the last usable commands
    rig.tick();
    EXPECT_EQ(rig.out.valves.pressureABar, 1.7);
    EXPECT_EQ(rig.out.valves.pressureBBar, 0.9);

    ASSERT_TRUE(rig.command(SessionCommand::Start));
    ASSERT_TRUE(rig.runUntilState(SessionState::Done));
    for (int i = 0; i < 500; ++i) {
        rig.tick();
        EXPECT_EQ(rig.out.state, SessionState::Done);
        EXPECT_FALSE(rig.out.controllerActive);
        EXPECT_EQ(rig.out.valves.pressureABar, rig.fed.pressureABar);
        EXPECT_EQ(rig.out.valves.pressureBBar, rig.fed.pressureBBar);
    }
    rig.last = {2.5, 0.7};
    rig.tick();
    EXPECT_EQ(rig.out.valves.pressureABar, 2.5);
    EXPECT_EQ(rig.out.valves.pressureBBar, 0.7);
    rig.last = {kNaN, kNaN};
    rig.tick();
    EXPECT_EQ(rig.out.valves.pressureABar, 2.5);
    EXPECT_EQ(rig.out.valves.pressureBBar, 0.7);
}

TEST(CpmSession, EmergencyStopHoldsTheLastCommandsOnTheSameTick) {
    Rig rig(fastConfig(), -10.0);
    ASSERT_TRUE(rig.command(SessionCommand::Start));
    ASSERT_TRUE(rig.runUntilState(SessionState::Running));
    rig.run(1000);
    const ValveCommand sent = rig.last;
    ASSERT_TRUE(rig.command(SessionCommand::EmergencyStop));
    rig.tick();
    EXPECT_EQ(rig.out.state, SessionState::SafeStop);
    EXPECT_EQ(rig.out.valves.pressureABar, sent.pressureABar);
    EXPECT_EQ(rig.out.valves.pressureBBar, sent.pressureBBar);
    const auto f = rig.first(EventKind::Fault);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->fault, FaultKind::EmergencyStop);
}

TEST(CpmSession, PressureLimitFaultEqualisesAtNominalPressure) {
    Rig rig(fastConfig(), -10.0);
    ASSERT_TRUE(rig.command(SessionCommand::Start));
    ASSERT_TRUE(rig.runUntilState(SessionState::Running));
    rig.run(1000);
    rig.session.fault({FaultKind::PressureLimit, 6.5, 6.3, 1}, rig.t);
    rig.tick();
    EXPECT_EQ(rig.out.state, SessionState::SafeStop);
    EXPECT_EQ(rig.out.valves.pressureABar, 2.94);
    EXPECT_EQ(rig.out.valves.pressureBBar, 2.94);
    EXPECT_EQ(rig.first(EventKind::Fault)->channel, 1);
}

TEST(CpmSession, PressureLimitAfterAnotherFaultStillEqualises) {
    Rig rig(fastConfig(), -10.0);
    ASSERT_TRUE(rig.command(SessionCommand::Start));
    ASSERT_TRUE(rig.runUntilState(SessionState::Running));
    rig.run(1000);
    rig.session.fault({FaultKind::VelocityLimit, 95.0, 90.0, 0}, rig.t);
    rig.tick();
    EXPECT_NE(rig.out.valves.pressureABar, 2.94);
    rig.session.fault({FaultKind::PressureLimit, 6.5, 6.3, 2}, rig.t);
    rig.tick();
    EXPECT_EQ(rig.out.valves.pressureABar, 2.94);
    EXPECT_EQ(rig.out.valves.pressureBBar, 2.94);
    EXPECT_EQ(rig.count(EventKind::StateChanged), 4);  // Idle..Running, then one SafeStop
}

// --- reverse-on-load and comfort zone -------------------------------------------------------

namespace {

/// Runs to the middle of the first up-stroke (cruising at 20 deg/s above 0 deg).
void runToUpStroke(Rig& rig) {
    ASSERT_TRUE(rig.command(SessionCommand::Start));
    ASSERT_TRUE(rig.runUntilState(SessionState::Running));
    ASSERT_TRUE(rig.runUntil([](const SessionOutput& o) {
        return o.reference.velocityDegPerS == 20.0 && o.reference.positionDeg > 0.0;
    }));
}

/// The highest reference of each cycle until the session leaves Running.
std::vector<double> peaksPerCycle(Rig& rig) {
    std::vector<double> peaks;
    while (rig.state() == SessionState::Running) {
        rig.tick();
        const auto k = static_cast<std::size_t>(rig.out.cyclesDone);
        if (peaks.size() <= k) {
            peaks.resize(k + 1, -1e9);
        }
        if (rig.out.state == SessionState::Running) {
            peaks[k] = std::max(peaks[k], rig.out.reference.positionDeg);
        }
    }
    return peaks;
}

}  // namespace

TEST(CpmSession, ResistingTorqueReversesTheStrokeAndOpensTheComfortZone) {
    CpmSessionConfig c = fastConfig();
    c.cycles = 10;
    Rig rig(c, c.lowerDeg);
    runToUpStroke(rig);
    const double onsetS = rig.t;
    const double xOnset = rig.out.reference.positionDeg;
    rig.torqueNm = -3.5;  // the patient resists the upward stroke
    bool reversed = false;
    double reverseTickS = 0.0;
    for (int i = 0; i < 200 && !reversed; ++i) {
        rig.tick();
        if (rig.out.reference.accelerationDegPerS2 < 0.0) {
            reversed = true;
            reverseTickS = rig.t - kDt;  // time of the input of that tick
        }
    }
    ASSERT_TRUE(reversed);
    EXPECT_LE(reverseTickS - onsetS, c.reverseOnLoadHoldS + kDt + 1e-9);
    EXPECT_GE(reverseTickS - onsetS, c.reverseOnLoadHoldS - kDt - 1e-9);
    const auto e = rig.first(EventKind::ReverseOnLoad);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->value, -3.5);
    EXPECT_EQ(e->limit, -3.0);
    EXPECT_LE(e->timeS - onsetS, c.reverseOnLoadHoldS + kDt + 1e-9);
    const auto zone = rig.first(EventKind::ComfortZoneEntered);
    ASSERT_TRUE(zone);
    EXPECT_EQ(zone->value, c.upperDeg - 5.0);
    EXPECT_EQ(zone->limit, c.upperDeg);
    rig.torqueNm = 0.0;
    // The stroke turns back down to where it came from; the cycle is counted there.
    double maxX = -1e9;
    while (rig.out.reference.velocityDegPerS >= 0.0) {
        rig.tick();
        maxX = std::max(maxX, rig.out.reference.positionDeg);
    }
    // Hold time at 20 deg/s, then braking at 40 deg/s^2: 1 + 5 deg past the onset, no more.
    EXPECT_LE(maxX, xOnset + 20.0 * c.reverseOnLoadHoldS + 20.0 * 20.0 / (2.0 * 40.0) + 0.03);
    const std::vector<double> peaks = peaksPerCycle(rig);
    // Cycle 0 was cut short; cycles 1-3 narrowed by 5 deg at the upper end; then 1 deg back
    // per cycle up to the full range.
    ASSERT_EQ(peaks.size(), 11u);  // the last entry is the Finishing tick
    EXPECT_LT(peaks[0], c.upperDeg - 5.0);
    const std::vector<double> expected = {15.0, 15.0, 15.0, 16.0, 17.0, 18.0, 19.0, 20.0, 20.0};
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_DOUBLE_EQ(peaks[i + 1], expected[i]) << "cycle " << i + 1;
    }
    EXPECT_EQ(rig.count(EventKind::ReverseOnLoad), 1);
    EXPECT_EQ(rig.out.cyclesDone, 10);
}

TEST(CpmSession, ASteadyPushPausesAfterTheLastAllowedReversal) {
    // The patient pushes against every upward stroke with a steady 5 N*m: without a limit the
    // session would turn around at every attempt for as long as it runs.
    CpmSessionConfig c = fastConfig();
    c.cycles = 1000;
    c.reverseOnLoadMaxCount = 3;
    c.reverseOnLoadWindowS = 60.0;
    Rig rig(c, c.lowerDeg);
    runToUpStroke(rig);
    rig.torqueNm = -5.0;
    ASSERT_TRUE(rig.runUntilState(SessionState::Paused, 60000));
    EXPECT_EQ(rig.count(EventKind::ReverseOnLoad), 3);
    const auto limit = rig.first(EventKind::ReverseOnLoadLimit);
    ASSERT_TRUE(limit);
    EXPECT_EQ(limit->value, 4.0);
    EXPECT_EQ(limit->limit, 3.0);
    EXPECT_EQ(limit->fromState, SessionState::Running);
    EXPECT_EQ(limit->toState, SessionState::Paused);
    EXPECT_EQ(rig.count(EventKind::Paused), 1);
    // Paused holds: the reference comes to rest and stays there.
    for (int i = 0; i < 2000; ++i) {
        rig.tick();
    }
    const double held = rig.out.reference.positionDeg;
    for (int i = 0; i < 2000; ++i) {
        rig.tick();
    }
    EXPECT_EQ(rig.out.reference.positionDeg, held);
    EXPECT_EQ(rig.out.reference.velocityDegPerS, 0.0);
    EXPECT_EQ(rig.state(), SessionState::Paused);

    // The therapist resumes: a fresh budget of three, then paused again.
    ASSERT_TRUE(rig.command(SessionCommand::Resume));
    ASSERT_TRUE(rig.runUntilState(SessionState::Paused, 60000));
    EXPECT_EQ(rig.count(EventKind::ReverseOnLoad), 6);
    EXPECT_EQ(rig.count(EventKind::ReverseOnLoadLimit), 2);
    // ... or stops: an orderly finish.
    ASSERT_TRUE(rig.command(SessionCommand::Stop));
    ASSERT_TRUE(rig.runUntilState(SessionState::Done, 60000));
}

TEST(CpmSession, ReversalsFurtherApartThanTheWindowNeverPause) {
    // One push per cycle, each cycle longer than the window: never more than one reversal in it.
    CpmSessionConfig c = fastConfig();
    c.cycles = 8;
    c.reverseOnLoadMaxCount = 1;
    c.reverseOnLoadWindowS = 1.0;
    Rig rig(c, c.lowerDeg);
    ASSERT_TRUE(rig.command(SessionCommand::Start));
    ASSERT_TRUE(rig.runUntilState(SessionState::Running));
    int lastCycle = -1;
    while (rig.state() == SessionState::Running) {
        // Resist once per cycle, late in the upward stroke: the way back down, the pause and
        // the next stroke up to there take longer than the window.
        const bool up =
            rig.out.reference.velocityDegPerS > 0.0 && rig.out.reference.positionDeg > 5.0;
        rig.torqueNm = up && rig.out.cyclesDone != lastCycle ? -5.0 : 0.0;
        const int before = rig.count(EventKind::ReverseOnLoad);
        const int cycle = rig.out.cyclesDone;
        rig.tick();
        if (rig.count(EventKind::ReverseOnLoad) > before) {
            lastCycle = cycle;
        }
    }
    EXPECT_EQ(rig.count(EventKind::ReverseOnLoadLimit), 0);
    EXPECT_GE(rig.count(EventKind::ReverseOnLoad), 7);
    EXPECT_EQ(rig.state(), SessionState::Finishing);
}

TEST(CpmSession, ResistingTheDownStrokeNarrowsTheLowerEnd) {
    CpmSessionConfig c = fastConfig();
    c.cycles = 3;
    c.comfortCycles = 1;
    Rig rig(c, c.lowerDeg);
    ASSERT_TRUE(rig.command(SessionCommand::Start));
    ASSERT_TRUE(rig.runUntilState(SessionState::Running));
    ASSERT_TRUE(rig.runUntil([](const SessionOutput& o) {
        return o.reference.velocityDegPerS == -20.0 && o.reference.positionDeg < 10.0;
    }));
    rig.torqueNm = 4.0;  // positive: resisting a downward stroke
    // The patient keeps resisting while the stroke brakes and turns: that is the reversal
    // being carried out, not a new one.
    ASSERT_TRUE(rig.runUntil(
        [](const SessionOutput& o) { return o.reference.velocityDegPerS > 0.0; }, 1000));
    rig.torqueNm = 0.0;
    std::vector<double> troughs;
    while (rig.state() == SessionState::Running) {
        rig.tick();
        const auto k = static_cast<std::size_t>(rig.out.cyclesDone);
        if (troughs.size() <= k) {
            troughs.resize(k + 1, 1e9);
        }
        if (rig.out.reference.velocityDegPerS != 0.0 || rig.out.state == SessionState::Running) {
            troughs[k] = std::min(troughs[k], rig.out.reference.positionDeg);
        }
    }
    // Back up to the upper end, rest, then down only to -10 + 5 in this cycle and the next.
    EXPECT_DOUBLE_EQ(troughs[0], -5.0);
    EXPECT_DOUBLE_EQ(troughs[1], -5.0);
    EXPECT_DOUBLE_EQ(troughs[2], -6.0);  // the last down-stroke, climbing back
    EXPECT_EQ(rig.count(EventKind::ReverseOnLoad), 1);
}

TEST(CpmSession, TorqueBelowTheThresholdOrTooShortOrDisabledDoesNothing) {
    struct Case {
        const char* name;
        double torque;
        int ticks;
        bool enabled;
    };
    for (const Case& k : {Case{"below threshold", -2.9, 3000, true},
                          Case{"shorter than the hold time", -10.0, 48, true},
                          Case{"assisting, not resisting", +10.0, 3000, true},
                          Case{"disabled", -10.0, 3000, false}}) {
        SCOPED_TRACE(k.name);
        CpmSessionConfig c = fastConfig();
        c.reverseOnLoadEnabled = k.enabled;
        Rig rig(c, c.lowerDeg);
        runToUpStroke(rig);
        rig.torqueNm = k.torque;
        for (int i = 0; i < k.ticks && rig.out.reference.velocityDegPerS > 0.0; ++i) {
            rig.tick();
            if (rig.out.reference.positionDeg < 14.9) {  // normal braking starts at 15 deg
                EXPECT_GE(rig.out.reference.accelerationDegPerS2, 0.0);
            }
        }
        rig.torqueNm = 0.0;
        const std::vector<double> peaks = peaksPerCycle(rig);
        EXPECT_EQ(rig.count(EventKind::ReverseOnLoad), 0);
        EXPECT_EQ(rig.count(EventKind::ComfortZoneEntered), 0);
        for (std::size_t i = 0; i + 1 < peaks.size(); ++i) {
            EXPECT_EQ(peaks[i], c.upperDeg);
        }
    }
}

// --- patient stop ---------------------------------------------------------------------------

TEST(CpmSession, PatientStopWithStopReactionFinishes) {
    Rig rig(fastConfig(), -10.0);
    runToUpStroke(rig);
    rig.patientStop = true;
    rig.tick();
    EXPECT_EQ(rig.out.state, SessionState::Finishing);
    const auto e = rig.first(EventKind::PatientStop);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->fault, FaultKind::PatientStop);
    ASSERT_TRUE(rig.runUntilState(SessionState::Done));
    EXPECT_EQ(rig.out.reference.positionDeg, 0.0);
    EXPECT_EQ(rig.count(EventKind::PatientStop), 1);  // the level, not the edge, is held
}

TEST(CpmSession, PatientStopWithReverseReactionReverses) {
    CpmSessionConfig c = fastConfig();
    c.patientStopReaction = PatientStopReaction::Reverse;
    c.cycles = 3;
    Rig rig(c, c.lowerDeg);
    runToUpStroke(rig);
    rig.patientStop = true;
    rig.tick();
    EXPECT_EQ(rig.out.state, SessionState::Running);
    EXPECT_LT(rig.out.reference.accelerationDegPerS2, 0.0);  // braking on this very tick
    EXPECT_EQ(rig.count(EventKind::PatientStop), 1);
    EXPECT_EQ(rig.count(EventKind::ComfortZoneEntered), 1);
    EXPECT_EQ(rig.count(EventKind::ReverseOnLoad), 0);
    // Holding the button down changes nothing more: only its rising edge counts.
    const std::vector<double> peaks = peaksPerCycle(rig);
    EXPECT_LT(peaks[0], c.upperDeg - 5.0);
    EXPECT_DOUBLE_EQ(peaks[1], c.upperDeg - 5.0);
    EXPECT_EQ(rig.count(EventKind::PatientStop), 1);
}

TEST(CpmSession, PatientStopDuringApproachFinishes) {
    CpmSessionConfig c = fastConfig();
    c.patientStopReaction = PatientStopReaction::Reverse;  // nothing to reverse yet
    Rig rig(c, 30.0);
    ASSERT_TRUE(rig.command(SessionCommand::Start));
    ASSERT_TRUE(rig.runUntilState(SessionState::Approach));
    rig.run(500);
    rig.patientStop = true;
    rig.tick();
    EXPECT_EQ(rig.out.state, SessionState::Finishing);
    EXPECT_EQ(rig.count(EventKind::PatientStop), 1);
}

// --- validation and live changes ------------------------------------------------------------

TEST(CpmSession, ValidateNamesTheFieldAndTheRange) {
    EXPECT_EQ(CpmSession::validate(CpmSessionConfig{}), "");
    EXPECT_EQ(CpmSession::validate(fastConfig()), "");
    struct Case {
        const char* name;
        std::function<void(CpmSessionConfig&)> change;
        std::vector<std::string> expected;  // substrings of the message
    };
    const std::vector<Case> cases = {
        {"outside the machine",
         [](CpmSessionConfig& c) { c.upperDeg = 45.0; },
         {"upper_deg", "[-40, 40] deg", "got 45"}},
        {"outside the machine, lower",
         [](CpmSessionConfig& c) {
             c.machineLimitDeg = 30.0;
             c.prescribedLowerDeg = -30.0;
             c.prescribedUpperDeg = 30.0;
             c.lowerDeg = -35.0;
         },
         {"lower_deg", "[-30, 30] deg", "machine range -30..+30"}},
        {"outside the prescription",
         [](CpmSessionConfig& c) {
             c.prescribedUpperDeg = 25.0;
             c.upperDeg = 28.0;
         },
         {"upper_deg", "[-40, 25] deg", "prescribed -40..25"}},
        {"rest outside the prescription",
         [](CpmSessionConfig& c) {
             c.prescribedLowerDeg = 5.0;
             c.lowerDeg = 10.0;
         },
         {"rest_angle_deg", "[5, 40] deg"}},
        {"no reversal allowed",
         [](CpmSessionConfig& c) { c.reverseOnLoadMaxCount = 0; },
         {"reverse_on_load_max_count", "[1, 100]", "got 0"}},
        {"reversal window too long",
         [](CpmSessionConfig& c) { c.reverseOnLoadWindowS = 4000.0; },
         {"reverse_on_load_window_s", "[1, 3600] s", "got 4000"}},
        {"speed above the prescription",
         [](CpmSessionConfig& c) { c.speedDegPerS = 35.0; },
         {"speed_deg_per_s", "[0.5, 30] deg/s", "prescribed maximum 30"}},
        {"approach speed above the prescription",
         [](CpmSessionConfig& c) {
             c.prescribedMaxSpeedDegPerS = 4.0;
             c.speedDegPerS = 4.0;
         },
         {"approach_speed_deg_per_s", "[0.5, 4] deg/s"}},
        {"lower equals upper",
         [](CpmSessionConfig& c) { c.lowerDeg = c.upperDeg = 10.0; },
         {"upper_deg must exceed lower_deg", "2 deg"}},
        {"lower above upper",
         [](CpmSessionConfig& c) {
             c.lowerDeg = 20.0;
             c.upperDeg = -20.0;
         },
         {"upper_deg must exceed lower_deg"}},
        {"NaN", [](CpmSessionConfig& c) { c.lowerDeg = kNaN; }, {"lower_deg", "got nan"}},
        {"NaN speed", [](CpmSessionConfig& c) { c.speedDegPerS = kNaN; }, {"speed_deg_per_s"}},
        {"infinite pressure",
         [](CpmSessionConfig& c) {
             c.nominalPressureBar = std::numeric_limits<double>::infinity();
         },
         {"nominal_pressure_bar"}},
        {"both cycles and duration",
         [](CpmSessionConfig& c) { c.durationS = 60.0; },
         {"exactly one of cycles", "duration_s", "got cycles 10, duration_s 60"}},
        {"neither cycles nor duration",
         [](CpmSessionConfig& c) { c.cycles = 0; },
         {"exactly one of cycles", "got cycles 0, duration_s 0"}},
        {"negative cycles", [](CpmSessionConfig& c) { c.cycles = -1; }, {"cycles", "[0, 100000]"}},
        {"prescription outside the machine",
         [](CpmSessionConfig& c) { c.prescribedUpperDeg = 50.0; },
         {"prescribed_upper_deg", "[-40, 40] deg"}},
        {"prescribed speed",
         [](CpmSessionConfig& c) { c.prescribedMaxSpeedDegPerS = 0.0; },
         {"prescribed_max_speed_deg_per_s", "[0.5, 60]"}},
        {"p0 above supply",
         [](CpmSessionConfig& c) { c.nominalPressureBar = 6.0; },
         {"nominal_pressure_bar", "[0.1, 5.88] bar"}},
        {"checks tolerance",
         [](CpmSessionConfig& c) { c.checksPressureToleranceBar = 0.0; },
         {"checks_pressure_tolerance_bar"}},
        {"warm-up", [](CpmSessionConfig& c) { c.warmupCycles = 51; }, {"warmup_cycles", "[0, 50]"}},
        {"threshold",
         [](CpmSessionConfig& c) { c.reverseOnLoadThresholdNm = -1.0; },
         {"reverse_on_load_threshold_nm"}},
        {"climb",
         [](CpmSessionConfig& c) { c.comfortClimbDegPerCycle = 0.0; },
         {"comfort_climb_deg_per_cycle"}},
        {"reaction",
         [](CpmSessionConfig& c) { c.patientStopReaction = static_cast<PatientStopReaction>(7); },
         {"patient_stop_reaction"}},
    };
    for (const Case& k : cases) {
        SCOPED_TRACE(k.name);
        CpmSessionConfig c;
        k.change(c);
        const std::string message = CpmSession::validate(c);
        for (const std::string& part : k.expected) {
            EXPECT_NE(message.find(part), std::string::npos) << "message: " << message;
        }
        EXPECT_THROW(CpmSession{c}, std::invalid_argument);
    }
}

/// An issue check() is expected to report (NaN value or other: expected NaN).
struct ExpectedIssue {
    CpmSessionField field;
    CpmSessionRule rule;
    double value;
    double min;
    double max;
    CpmSessionLimit minFrom = CpmSessionLimit::Fixed;
    CpmSessionLimit maxFrom = CpmSessionLimit::Fixed;
    double other = kNaN;
};

bool sameOrBothNaN(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

void expectIssue(const CpmSessionIssue& got, const ExpectedIssue& want) {
    EXPECT_EQ(static_cast<int>(got.field), static_cast<int>(want.field));
    EXPECT_EQ(static_cast<int>(got.rule), static_cast<int>(want.rule));
    EXPECT_TRUE(sameOrBothNaN(got.value, want.value)) << got.value << " vs " << want.value;
    EXPECT_EQ(got.min, want.min);
    EXPECT_EQ(got.max, want.max);
    EXPECT_EQ(static_cast<int>(got.minFrom), static_cast<int>(want.minFrom));
    EXPECT_EQ(static_cast<int>(got.maxFrom), static_cast<int>(want.maxFrom));
    EXPECT_TRUE(sameOrBothNaN(got.other, want.other)) << got.other << " vs " << want.other;
}

TEST(CpmSession, CheckReportsEachRuleWithItsFieldValueAndLimits) {
    using F = CpmSessionField;
    using R = CpmSessionRule;
    using L = CpmSessionLimit;
    EXPECT_TRUE(CpmSession::check(CpmSessionConfig{}).empty());
    EXPECT_TRUE(CpmSession::check(fastConfig()).empty());
    struct Case {
        const char* name;
        std::function<void(CpmSessionConfig&)> change;
        ExpectedIssue issue;  // the only one
    };
    // Defaults: machine and prescription -40..40 (the machine's limit where they coincide),
    // prescribed maximum speed 30, supply 5.88 bar, 10 cycles.
    const std::vector<Case> cases = {
        {"machine",
         [](CpmSessionConfig& c) { c.machineLimitDeg = 45.0; },
         {F::MachineLimit, R::Range, 45.0, 1.0, 40.0}},
        {"prescribed lower beyond the machine",
         [](CpmSessionConfig& c) { c.prescribedLowerDeg = -45.0; },
         {F::PrescribedLower, R::Range, -45.0, -40.0, 40.0, L::Machine, L::Machine}},
        {"prescribed upper beyond the machine",
         [](CpmSessionConfig& c) { c.prescribedUpperDeg = 50.0; },
         {F::PrescribedUpper, R::Range, 50.0, -40.0, 40.0, L::Machine, L::Machine}},
        // The speeds' limit derives from it and is empty: their checks are left out.
        {"prescribed speed",
         [](CpmSessionConfig& c) { c.prescribedMaxSpeedDegPerS = 0.0; },
         {F::PrescribedMaxSpeed, R::Range, 0.0, 0.5, 60.0}},
        {"lower beyond the machine",
         [](CpmSessionConfig& c) { c.lowerDeg = -45.0; },
         {F::Lower, R::Range, -45.0, -40.0, 40.0, L::Machine, L::Machine}},
        {"lower below the prescription",
         [](CpmSessionConfig& c) { c.prescribedLowerDeg = -20.0; },
         {F::Lower, R::Range, -30.0, -20.0, 40.0, L::Prescription, L::Machine}},
        {"NaN lower",
         [](CpmSessionConfig& c) { c.lowerDeg = kNaN; },
         {F::Lower, R::Range, kNaN, -40.0, 40.0, L::Machine, L::Machine}},
        {"upper above the prescription",
         [](CpmSessionConfig& c) {
             c.prescribedUpperDeg = 30.0;
             c.upperDeg = 35.0;
         },
         {F::Upper, R::Range, 35.0, -40.0, 30.0, L::Machine, L::Prescription}},
        {"span",
         [](CpmSessionConfig& c) {
             c.lowerDeg = 10.0;
             c.upperDeg = 11.0;
         },
         {F::Upper, R::MinSpan, 11.0, -40.0, 40.0, L::Machine, L::Machine, 10.0}},
        {"speed above the prescription",
         [](CpmSessionConfig& c) { c.speedDegPerS = 35.0; },
         {F::Speed, R::Range, 35.0, 0.5, 30.0, L::Fixed, L::Prescription}},
        {"speed above the fixed maximum",
         [](CpmSessionConfig& c) {
             c.prescribedMaxSpeedDegPerS = 60.0;
             c.speedDegPerS = 70.0;
         },
         {F::Speed, R::Range, 70.0, 0.5, 60.0}},
        {"acceleration",
         [](CpmSessionConfig& c) { c.accelerationDegPerS2 = 0.0; },
         {F::Acceleration, R::Range, 0.0, 1.0, 500.0}},
        {"pause lower",
         [](CpmSessionConfig& c) { c.pauseLowerS = 601.0; },
         {F::PauseLower, R::Range, 601.0, 0.0, 600.0}},
        {"pause upper",
         [](CpmSessionConfig& c) { c.pauseUpperS = -1.0; },
         {F::PauseUpper, R::Range, -1.0, 0.0, 600.0}},
        // Its own problem: not also "exactly one of cycles and duration".
        {"negative cycles",
         [](CpmSessionConfig& c) { c.cycles = -1; },
         {F::Cycles, R::Range, -1.0, 0.0, 100000.0}},
        {"duration",
         [](CpmSessionConfig& c) {
             c.cycles = 0;
             c.durationS = 90000.0;
         },
         {F::Duration, R::Range, 90000.0, 0.0, 86400.0}},
        {"neither cycles nor duration",
         [](CpmSessionConfig& c) { c.cycles = 0; },
         {F::Duration, R::CyclesOrDuration, 0.0, 0.0, 86400.0, L::Fixed, L::Fixed, 0.0}},
        {"both cycles and duration",
         [](CpmSessionConfig& c) { c.durationS = 60.0; },
         {F::Duration, R::CyclesOrDuration, 60.0, 0.0, 86400.0, L::Fixed, L::Fixed, 10.0}},
        {"warm-up",
         [](CpmSessionConfig& c) { c.warmupCycles = 51; },
         {F::Warmup, R::Range, 51.0, 0.0, 50.0}},
        {"rest",
         [](CpmSessionConfig& c) { c.restAngleDeg = 45.0; },
         {F::RestAngle, R::Range, 45.0, -40.0, 40.0, L::Machine, L::Machine}},
        {"approach speed",
         [](CpmSessionConfig& c) { c.approachSpeedDegPerS = 0.1; },
         {F::ApproachSpeed, R::Range, 0.1, 0.5, 30.0, L::Fixed, L::Prescription}},
        {"approach acceleration",
         [](CpmSessionConfig& c) { c.approachAccelerationDegPerS2 = 600.0; },
         {F::ApproachAcceleration, R::Range, 600.0, 1.0, 500.0}},
        {"supply",
         [](CpmSessionConfig& c) { c.supplyPressureBar = 11.0; },
         {F::SupplyPressure, R::Range, 11.0, 0.5, 10.0}},
        {"p0 above supply",
         [](CpmSessionConfig& c) { c.nominalPressureBar = 6.0; },
         {F::NominalPressure, R::Range, 6.0, 0.1, 5.88, L::Fixed, L::Supply}},
        {"checks duration",
         [](CpmSessionConfig& c) { c.checksDurationS = 0.1; },
         {F::ChecksDuration, R::Range, 0.1, 0.2, 60.0}},
        {"checks tolerance",
         [](CpmSessionConfig& c) { c.checksPressureToleranceBar = 0.0; },
         {F::ChecksPressureTolerance, R::Range, 0.0, 0.01, 2.0}},
        {"ramp down",
         [](CpmSessionConfig& c) { c.rampDownS = 61.0; },
         {F::RampDown, R::Range, 61.0, 0.0, 60.0}},
        {"rest pressure",
         [](CpmSessionConfig& c) { c.restPressureBar = 6.0; },
         {F::RestPressure, R::Range, 6.0, 0.0, 5.88, L::Fixed, L::Supply}},
        {"threshold",
         [](CpmSessionConfig& c) { c.reverseOnLoadThresholdNm = 0.0; },
         {F::ReverseOnLoadThreshold, R::Range, 0.0, 0.1, 100.0}},
        {"hold",
         [](CpmSessionConfig& c) { c.reverseOnLoadHoldS = 6.0; },
         {F::ReverseOnLoadHold, R::Range, 6.0, 0.0, 5.0}},
        {"reversals",
         [](CpmSessionConfig& c) { c.reverseOnLoadMaxCount = 0; },
         {F::ReverseOnLoadMaxCount, R::Range, 0.0, 1.0, 100.0}},
        {"window",
         [](CpmSessionConfig& c) { c.reverseOnLoadWindowS = 0.5; },
         {F::ReverseOnLoadWindow, R::Range, 0.5, 1.0, 3600.0}},
        {"shrink",
         [](CpmSessionConfig& c) { c.comfortShrinkDeg = 41.0; },
         {F::ComfortShrink, R::Range, 41.0, 0.0, 40.0}},
        {"comfort cycles",
         [](CpmSessionConfig& c) { c.comfortCycles = 1001; },
         {F::ComfortCycles, R::Range, 1001.0, 0.0, 1000.0}},
        {"climb",
         [](CpmSessionConfig& c) { c.comfortClimbDegPerCycle = 0.0; },
         {F::ComfortClimb, R::Range, 0.0, 0.01, 40.0}},
        {"reaction",
         [](CpmSessionConfig& c) { c.patientStopReaction = static_cast<PatientStopReaction>(7); },
         {F::PatientStopReaction, R::Choice, 7.0, 0.0, 1.0}},
    };
    std::vector<bool> covered(static_cast<std::size_t>(F::PatientStopReaction) + 1, false);
    for (const Case& k : cases) {
        SCOPED_TRACE(k.name);
        CpmSessionConfig c;
        k.change(c);
        const std::vector<CpmSessionIssue> issues = CpmSession::check(c);
        ASSERT_EQ(issues.size(), 1u) << CpmSession::validate(c);
        expectIssue(issues[0], k.issue);
        EXPECT_EQ(CpmSession::validate(c), CpmSession::message(issues[0], c));
        covered[static_cast<std::size_t>(k.issue.field)] = true;
    }
    for (std::size_t f = 0; f < covered.size(); ++f) {
        EXPECT_TRUE(covered[f]) << "no case for field " << f;
    }
}

TEST(CpmSession, CheckReportsEveryProblemOncePerFieldInFieldOrder) {
    using F = CpmSessionField;
    using R = CpmSessionRule;
    using L = CpmSessionLimit;
    CpmSessionConfig c;
    c.prescribedUpperDeg = 25.0;
    c.lowerDeg = 28.0;  // above the prescription's upper angle, and so is upper_deg: no span
    c.speedDegPerS = 40.0;
    c.pauseUpperS = 700.0;
    c.warmupCycles = 60;
    c.restPressureBar = 7.0;
    const std::vector<CpmSessionIssue> issues = CpmSession::check(c);
    ASSERT_EQ(issues.size(), 6u);
    expectIssue(issues[0], {F::Lower, R::Range, 28.0, -40.0, 25.0, L::Machine, L::Prescription});
    expectIssue(issues[1], {F::Upper, R::Range, 30.0, -40.0, 25.0, L::Machine, L::Prescription});
    expectIssue(issues[2], {F::Speed, R::Range, 40.0, 0.5, 30.0, L::Fixed, L::Prescription});
    expectIssue(issues[3], {F::PauseUpper, R::Range, 700.0, 0.0, 600.0});
    expectIssue(issues[4], {F::Warmup, R::Range, 60.0, 0.0, 50.0});
    expectIssue(issues[5], {F::RestPressure, R::Range, 7.0, 0.0, 5.88, L::Fixed, L::Supply});
    // validate() still names only the first, in the words it always had.
    EXPECT_EQ(CpmSession::validate(c),
              "lower_deg must be in [-40, 25] deg (machine range -40..+40 deg, prescribed "
              "-40..25 deg), got 28");
    EXPECT_EQ(CpmSession::message(issues[5], c),
              "rest_pressure_bar must be in [0, 5.88] bar (at most supply_pressure_bar), got 7");
    // describe() names every one, in check()'s order; a live change is refused with all six,
    // so the engineer who fixes one field learns of the other five at once.
    std::string all;
    for (const CpmSessionIssue& issue : issues) {
        all += (all.empty() ? "" : "; ") + CpmSession::message(issue, c);
    }
    EXPECT_EQ(CpmSession::describe(c), all);
    EXPECT_EQ(CpmSession(CpmSessionConfig{}).acceptConfigChange(c), all);
    EXPECT_EQ(CpmSession::describe(CpmSessionConfig{}), "");

    // A lower end beyond its limit still has its span checked; a NaN one does not.
    c = CpmSessionConfig{};
    c.prescribedUpperDeg = 30.0;
    c.lowerDeg = 35.0;
    c.upperDeg = 30.0;
    std::vector<CpmSessionIssue> spans = CpmSession::check(c);
    ASSERT_EQ(spans.size(), 2u);
    expectIssue(spans[1],
                {F::Upper, R::MinSpan, 30.0, -40.0, 30.0, L::Machine, L::Prescription, 35.0});
    c.lowerDeg = kNaN;
    spans = CpmSession::check(c);
    ASSERT_EQ(spans.size(), 1u);
    EXPECT_EQ(spans[0].field, F::Lower);
}

TEST(CpmSession, CheckKeepsLimitsThatStillMeanSomethingAndLeavesOutTheRest) {
    using F = CpmSessionField;
    using L = CpmSessionLimit;
    // A prescription wider than this machine: the profile is still checked, against the
    // machine's range.
    CpmSessionConfig c;
    c.machineLimitDeg = 35.0;
    c.upperDeg = 38.0;
    std::vector<CpmSessionIssue> issues = CpmSession::check(c);
    ASSERT_EQ(issues.size(), 3u);
    EXPECT_EQ(issues[0].field, F::PrescribedLower);
    EXPECT_EQ(issues[1].field, F::PrescribedUpper);
    expectIssue(issues[2],
                {F::Upper, CpmSessionRule::Range, 38.0, -35.0, 35.0, L::Machine, L::Machine});
    EXPECT_EQ(CpmSession::validate(c),
              "prescribed_lower_deg must be in [-35, 35] deg (machine range -35..+35), got -40");

    // No machine range at all: nothing can be checked against it.
    for (const double machine : {kNaN, -5.0}) {
        SCOPED_TRACE(machine);
        c = CpmSessionConfig{};
        c.machineLimitDeg = machine;
        c.lowerDeg = -100.0;
        issues = CpmSession::check(c);
        ASSERT_EQ(issues.size(), 1u) << CpmSession::validate(c);
        EXPECT_EQ(issues[0].field, F::MachineLimit);
    }
    // A NaN prescription leaves the angles unchecked (the limits derive from it).
    c = CpmSessionConfig{};
    c.prescribedUpperDeg = kNaN;
    c.upperDeg = 100.0;
    issues = CpmSession::check(c);
    ASSERT_EQ(issues.size(), 1u) << CpmSession::validate(c);
    EXPECT_EQ(issues[0].field, F::PrescribedUpper);
    // The span needs no limit: still checked, the message without the range.
    c.lowerDeg = 120.0;
    issues = CpmSession::check(c);
    ASSERT_EQ(issues.size(), 2u) << CpmSession::validate(c);
    EXPECT_EQ(CpmSession::message(issues[1], c),
              "upper_deg must exceed lower_deg by at least 2 deg, got lower_deg 120, upper_deg "
              "100");
}

TEST(CpmSession, ValidateMessagesAreUnchanged) {
    // The CLI and scenario readers show and match these; check() must not change a word.
    const auto with = [](const std::function<void(CpmSessionConfig&)>& change) {
        CpmSessionConfig c;
        change(c);
        return CpmSession::validate(c);
    };
    EXPECT_EQ(with([](CpmSessionConfig& c) { c.upperDeg = 45.0; }),
              "upper_deg must be in [-40, 40] deg (machine range -40..+40 deg, prescribed "
              "-40..40 deg), got 45");
    EXPECT_EQ(with([](CpmSessionConfig& c) { c.speedDegPerS = 35.0; }),
              "speed_deg_per_s must be in [0.5, 30] deg/s (prescribed maximum 30 deg/s), got 35");
    EXPECT_EQ(with([](CpmSessionConfig& c) { c.cycles = 0; }),
              "exactly one of cycles (1..100000) and duration_s (0..86400 s) must be > 0, got "
              "cycles 0, duration_s 0");
    EXPECT_EQ(with([](CpmSessionConfig& c) {
                  c.lowerDeg = 10.0;
                  c.upperDeg = 11.0;
              }),
              "upper_deg must exceed lower_deg by at least 2 deg (both in [-40, 40] deg), got "
              "lower_deg 10, upper_deg 11");
    EXPECT_EQ(with([](CpmSessionConfig& c) {
                  c.prescribedLowerDeg = 10.0;
                  c.prescribedUpperDeg = 11.0;
              }),
              "prescribed_upper_deg must exceed prescribed_lower_deg by at least 2 deg, got "
              "prescribed_lower_deg 10, prescribed_upper_deg 11");
    EXPECT_EQ(with([](CpmSessionConfig& c) {
                  c.patientStopReaction = static_cast<PatientStopReaction>(7);
              }),
              "patient_stop_reaction must be stop (0) or reverse (1), got 7");
    EXPECT_EQ(with([](CpmSessionConfig& c) { c.nominalPressureBar = 6.0; }),
              "nominal_pressure_bar must be in [0.1, 5.88] bar (at most supply_pressure_bar), "
              "got 6");
    EXPECT_EQ(with([](CpmSessionConfig& c) { c.cycles = -1; }),
              "cycles must be in [0, 100000] (0: run for duration_s), got -1");
    EXPECT_EQ(with([](CpmSessionConfig& c) { c.warmupCycles = 51; }),
              "warmup_cycles must be in [0, 50], got 51");
    EXPECT_EQ(with([](CpmSessionConfig& c) { c.lowerDeg = kNaN; }),
              "lower_deg must be in [-40, 40] deg (machine range -40..+40 deg, prescribed "
              "-40..40 deg), got nan");
}

TEST(CpmSession, ChangeConfigDuringRunningAppliesAtTheNextTick) {
    CpmSessionConfig c = fastConfig();
    c.cycles = 4;
    Rig rig(c, c.lowerDeg);
    runToUpStroke(rig);
    CpmSessionConfig faster = c;
    faster.speedDegPerS = 25.0;
    faster.upperDeg = 15.0;
    EXPECT_EQ(rig.change(faster), "");
    EXPECT_EQ(rig.session.config().speedDegPerS, 20.0);  // not before the next tick
    EXPECT_EQ(rig.count(EventKind::SessionConfigChanged), 0);
    rig.tick();
    EXPECT_EQ(rig.session.config().speedDegPerS, 25.0);
    EXPECT_EQ(rig.count(EventKind::SessionConfigChanged), 1);
    EXPECT_EQ(rig.out.rangeUpperDeg, 15.0);
    EXPECT_DOUBLE_EQ(rig.session.nominalCyclePeriodS(), 0.4 + 2.0 * (25.0 / 25.0 + 25.0 / 40.0));
    std::vector<double> v;
    double maxX = -1e9;
    double prevV = rig.out.reference.velocityDegPerS;
    while (rig.state() == SessionState::Running) {
        rig.tick();
        v.push_back(rig.out.reference.velocityDegPerS);
        maxX = std::max(maxX, rig.out.reference.positionDeg);
        EXPECT_LE(std::abs(rig.out.reference.velocityDegPerS - prevV), 40.0 * kDt * (1 + 1e-9));
        prevV = rig.out.reference.velocityDegPerS;
    }
    EXPECT_EQ(maxX, 15.0);  // the stroke in progress already heads for the new end
    EXPECT_NEAR(maxAbs(v), 25.0, 1e-9);
    EXPECT_LE(maxAbs(v), 25.0 + 1e-9);
}

TEST(CpmSession, ChangeConfigOutsideMachineOrPrescriptionIsRefusedWithTheReason) {
    CpmSessionConfig c = fastConfig();
    c.prescribedUpperDeg = 25.0;
    Rig rig(c, c.lowerDeg);
    runToUpStroke(rig);
    CpmSessionConfig wide = c;
    wide.upperDeg = 30.0;
    std::string reason = rig.change(wide);
    EXPECT_NE(reason.find("upper_deg"), std::string::npos) << reason;
    EXPECT_NE(reason.find("[-40, 25]"), std::string::npos) << reason;
    CpmSessionConfig fast = c;
    fast.speedDegPerS = 31.0;
    reason = rig.change(fast);
    EXPECT_NE(reason.find("speed_deg_per_s"), std::string::npos) << reason;
    // Widening the prescription together with the range does not get round the check.
    CpmSessionConfig both = wide;
    both.prescribedUpperDeg = 35.0;
    reason = rig.change(both);
    EXPECT_NE(reason.find("prescribed_upper_deg cannot change"), std::string::npos) << reason;
    rig.run(10);
    EXPECT_EQ(rig.count(EventKind::SessionConfigChanged), 0);
    EXPECT_EQ(rig.session.config().upperDeg, 20.0);
    EXPECT_EQ(rig.session.config().prescribedUpperDeg, 25.0);
    double maxX = -1e9;
    while (rig.state() == SessionState::Running) {
        maxX = std::max(maxX, rig.tick().reference.positionDeg);
    }
    EXPECT_EQ(maxX, 20.0);
    // Between sessions a new prescription is fine.
    ASSERT_TRUE(rig.runUntilState(SessionState::Done));
    EXPECT_EQ(rig.change(both), "");
    rig.tick();
    EXPECT_EQ(rig.session.config().prescribedUpperDeg, 35.0);
}

TEST(CpmSession, ChangesApplyInTheOrderGivenAndTheLastWins) {
    Rig rig;
    CpmSessionConfig a = fastConfig();
    a.speedDegPerS = 11.0;
    CpmSessionConfig b = fastConfig();
    b.speedDegPerS = 12.0;
    ASSERT_EQ(rig.change(a), "");
    ASSERT_EQ(rig.change(b), "");
    rig.tick();
    EXPECT_EQ(rig.session.config().speedDegPerS, 12.0);
    EXPECT_EQ(rig.count(EventKind::SessionConfigChanged), 2);
}

// --- events and real-time safety ------------------------------------------------------------

TEST(CpmSession, EventQueueKeepsTheOldestAndCountsDrops) {
    Rig rig;
    for (int i = 0; i < 100; ++i) {
        EXPECT_FALSE(rig.session.command(SessionCommand::Resume, i * 0.1));
    }
    EXPECT_EQ(rig.session.droppedEvents(), 100u - CpmSession::kEventCapacity);
    SessionEvent e;
    ASSERT_TRUE(rig.session.pollEvent(e));
    EXPECT_EQ(e.timeS, 0.0);
    int n = 1;
    while (rig.session.pollEvent(e)) {
        ++n;
    }
    EXPECT_EQ(n, static_cast<int>(CpmSession::kEventCapacity));
    EXPECT_NEAR(e.timeS, 6.3, 1e-9);
}

TEST(CpmSession, UpdateAndCommandsAllocateNothingOverAWholeSession) {
    CpmSessionConfig c = fastConfig();
    c.cycles = 6;
    c.warmupCycles = 1;
    Rig rig(c, 25.0);
    std::size_t allocations = 0;
    int ticks = 0;
    {
        softcpm::testing::AllocationScope scope;
        SessionEvent e;
        auto poll = [&] {
            while (rig.session.pollEvent(e)) {
            }
        };
        rig.session.command(SessionCommand::Resume, rig.t);  // refused
        rig.session.command(SessionCommand::Start, rig.t);
        while (rig.state() != SessionState::Done && ticks < 200000) {
            if (ticks == 3000) {
                rig.session.command(SessionCommand::Pause, rig.t);
            }
            if (ticks == 4000) {
                rig.session.command(SessionCommand::Resume, rig.t);
            }
            rig.torqueNm = ticks > 9000 && ticks < 9100 ? -5.0 : 0.0;  // a reversal
            rig.patientStop = ticks > 20000 && ticks < 20010;          // a patient stop: Finishing
            rig.tickQuiet();
            poll();
            ++ticks;
        }
        rig.session.command(SessionCommand::Acknowledge, rig.t);
        rig.session.command(SessionCommand::Start, rig.t);
        for (int i = 0; i < 2000; ++i) {
            rig.tickQuiet();
        }
        rig.session.command(SessionCommand::EmergencyStop, rig.t);
        rig.session.fault({FaultKind::PressureLimit, 7.0, 6.3, 2}, rig.t);
        for (int i = 0; i < 100; ++i) {
            rig.tickQuiet();
        }
        poll();
        allocations = scope.count();
    }
    EXPECT_EQ(rig.state(), SessionState::SafeStop);
    EXPECT_GT(ticks, 15000);
    EXPECT_EQ(allocations, 0u);
}

TEST(CpmSession, ConfigAppliedOnTheControlThreadAllocatesNothing) {
    CpmSessionConfig c = fastConfig();
    Rig rig(c, c.lowerDeg);
    runToUpStroke(rig);
    c.speedDegPerS = 15.0;
    ASSERT_EQ(rig.change(c), "");  // off the loop: may allocate
    std::size_t allocations = 0;
    {
        softcpm::testing::AllocationScope scope;
        rig.tickQuiet();
        allocations = scope.count();
    }
    EXPECT_EQ(allocations, 0u);
    EXPECT_EQ(rig.session.config().speedDegPerS, 15.0);
}
