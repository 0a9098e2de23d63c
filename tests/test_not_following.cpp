// The not-following supervision (stuck reading, saturated but not moving, tracking error) on
// whole sessions: the shipped session scenarios on every simulated patient and with every
// controller run to the end without a fault, and a joint blocked mid-stroke stops each of
// them within 0.5 s. Lock-step, deterministic.
#include <gtest/gtest.h>

#include <QDir>
#include <QFileInfo>
#include <QStringList>
#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

#include "app/AppRigFactory.h"
#include "app/SessionCommandLine.h"
#include "core/CpmSession.h"
#include "core/SafetySupervisor.h"
#include "devices/ControlEngine.h"
#include "devices/FaultInjectingDevice.h"
#include "ui/session/RigFactory.h"

using namespace softcpm;

namespace {

QStringList shippedSessionScenarios() {
    const QDir dir(QStringLiteral(SOFTCPM_SOURCE_DIR "/app/scenarios"));
    QStringList paths;
    for (const QString& name :
         dir.entryList({QStringLiteral("session-*.json")}, QDir::Files, QDir::Name)) {
        paths << dir.filePath(name);
    }
    return paths;
}

/// One GUI-assembled session (AppRigFactory, as the main window builds it) in lock-step.
struct SessionRun {
    SessionRun(const SessionScenario& scenario, const QString& patient, const QString& controller)
        : session(scenario.session) {
        SessionRequest request;
        request.session = scenario.session;
        request.controllerKind = controller;
        request.simulatedPatient = patient;
        request.seed = scenario.seed;
        rig = AppRigFactory(QStringLiteral("sim")).makeRig(request);
        // The scenario's own supervisor section (CLI) on top of what the GUI would use.
        SupervisorLimits limits = scenario.supervisor;
        limits.maxConsecutiveWriteErrors = rig.limits.maxConsecutiveWriteErrors;
        // Lock-step: the simulator's reads take no time that matters, but on a loaded machine
        // the thread can be preempted inside one; the wall clock is not under test here.
        limits.deviceTimeoutS = 1.0;
        supervisor = std::make_unique<SafetySupervisor>(limits);
        std::string error;
        EXPECT_TRUE(rig.device->configure(&error) && rig.device->activate(&error)) << error;
        EngineConfig config;
        config.tryRealtimeScheduling = false;
        // The handle's own fault injector, armed through the engine (injectFault()).
        engine = std::make_unique<ControlEngine>(*rig.device, *rig.controller, session, *supervisor,
                                                 *rig.load, config);
    }

    /// Runs until Done or SafeStop (or @p maxS); returns the first fault event (kind None if
    /// there was none). Drains the rings as a consumer would. A pause for the therapist
    /// (reverse-on-load limit) is answered as a therapist may: stop.
    SessionEvent runToEnd(double maxS) {
        SessionEvent firstFault;
        firstFault.fault = FaultKind::None;
        const auto ticks = static_cast<std::uint64_t>(maxS * 1000.0);
        for (std::uint64_t done = 0; done < ticks;) {
            done += engine->runTicks(1000, true);
            drain(firstFault);
            const SessionState s = session.state();
            if (s == SessionState::Done || s == SessionState::SafeStop) {
                break;
            }
            if (s == SessionState::Paused) {
                ++therapistStops;
                engine->post(SessionCommand::Stop);
            }
        }
        return firstFault;
    }

    void drain(SessionEvent& firstFault) {
        EngineSample sample;
        while (engine->loggerRing().tryPop(sample)) {
        }
        while (engine->guiRing().tryPop(sample)) {
        }
        SessionEvent e;
        while (engine->eventRing().tryPop(e)) {
            if (e.kind == EventKind::Fault && firstFault.fault == FaultKind::None) {
                firstFault = e;
            }
        }
        while (engine->guiEventRing().tryPop(e)) {
        }
    }

    CpmSession session;
    int therapistStops = 0;  ///< pauses answered with a stop
    SessionRig rig;
    std::unique_ptr<SafetySupervisor> supervisor;
    std::unique_ptr<ControlEngine> engine;
};

const QStringList kControllers = {QStringLiteral("ASTFC"), QStringLiteral("FSMC"),
                                  QStringLiteral("PID")};

}  // namespace

TEST(NotFollowing, ShippedSessionsOnEveryPatientAndControllerRunWithoutAFault) {
    const QStringList scenarios = shippedSessionScenarios();
    ASSERT_FALSE(scenarios.isEmpty());
    SupervisorHighWater worst;
    const SupervisorLimits defaults;
    for (const QString& path : scenarios) {
        const SessionScenario scenario = loadSessionScenario(path);
        for (const QString& patient : kSimulatedPatients) {
            for (const QString& controller : kControllers) {
                SCOPED_TRACE(
                    (QDir(path).dirName() + " " + patient + " " + controller).toStdString());
                SessionRun run(scenario, patient, controller);
                run.engine->post(SessionCommand::Start);
                const SessionEvent fault = run.runToEnd(600.0);
                EXPECT_EQ(fault.fault, FaultKind::None)
                    << faultKindName(fault.fault) << " at " << fault.timeS << " s, value "
                    << fault.value << ", limit " << fault.limit;
                EXPECT_EQ(run.session.state(), SessionState::Done);
                const SupervisorHighWater& h = run.supervisor->highWater();
                std::printf(
                    "%-24s %-9s %-5s stuck %.3f s  saturated-still %.3f s  "
                    "tracking %.2f deg (%.3f s beyond)%s\n",
                    qPrintable(QFileInfo(path).fileName()), qPrintable(patient),
                    qPrintable(controller), h.stuckForS, h.saturatedStillForS, h.trackingErrorDeg,
                    h.trackingErrorForS,
                    run.therapistStops > 0 ? "  paused by reverse-on-load, stopped" : "");
                // Only the patient who resists every stroke may wear out the reversals.
                if (run.therapistStops > 0) {
                    EXPECT_EQ(patient, QStringLiteral("resisting"));
                }
                worst.stuckForS = std::max(worst.stuckForS, h.stuckForS);
                worst.saturatedStillForS = std::max(worst.saturatedStillForS, h.saturatedStillForS);
                worst.trackingErrorDeg = std::max(worst.trackingErrorDeg, h.trackingErrorDeg);
                worst.trackingErrorForS = std::max(worst.trackingErrorForS, h.trackingErrorForS);
            }
        }
    }
    std::printf(
        "worst: stuck %.3f s of %.3f, saturated-still %.3f s of %.3f, tracking error "
        "%.2f deg of %.2f\n",
        worst.stuckForS, defaults.stuckTimeS, worst.saturatedStillForS,
        defaults.saturatedStillTimeS, worst.trackingErrorDeg, defaults.trackingErrorLimitDeg);
}

TEST(NotFollowing, AJointBlockedMidStrokeStopsEverySessionWithinHalfASecond) {
    const SessionScenario scenario = loadSessionScenario(
        QStringLiteral(SOFTCPM_SOURCE_DIR "/app/scenarios/session-knee-cpm.json"));
    double slowest = 0.0;
    for (const QString& patient : kSimulatedPatients) {
        if (patient == QLatin1String("resisting")) {
            continue;  // reverse-on-load turns every stroke of this one before it is at speed
        }
        for (const QString& controller : kControllers) {
            SCOPED_TRACE((patient + " " + controller).toStdString());
            SessionRun run(scenario, patient, controller);
            run.engine->post(SessionCommand::Start);
            // Into a stroke of the profile, where the reference moves at full speed.
            EngineSample sample;
            bool midStroke = false;
            double runningForS = 0.0;
            for (int k = 0; k < 120000 && !midStroke; ++k) {
                run.engine->runTicks(1);
                while (run.engine->loggerRing().tryPop(sample)) {
                }
                runningForS += sample.state == SessionState::Running ? 0.001 : 0.0;
                midStroke = runningForS > 1.0 && std::abs(sample.loop.referenceVelocityDegPerS) >=
                                                     0.99 * scenario.session.speedDegPerS;
            }
            ASSERT_TRUE(midStroke);
            SessionEvent ignored;
            run.drain(ignored);
            const double blockedAt = run.engine->timeS();
            ASSERT_TRUE(run.engine->injectFault(InjectedFault::JointBlocked));
            const SessionEvent fault = run.runToEnd(2.0);
            ASSERT_NE(fault.fault, FaultKind::None);
            EXPECT_EQ(fault.fault, FaultKind::SensorStuck) << faultKindName(fault.fault);
            EXPECT_LE(fault.timeS - blockedAt, 0.5);
            EXPECT_EQ(run.session.state(), SessionState::SafeStop);
            slowest = std::max(slowest, fault.timeS - blockedAt);
        }
    }
    std::printf("blocked joint: slowest detection %.3f s\n", slowest);
}
