#include "devices/IdentificationRun.h"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "core/CpmSession.h"
#include "core/IdentificationController.h"
#include "devices/ControlEngine.h"

namespace softcpm {

namespace {

/// The lock-step simulator's time advances per write, whatever the wall clock does.
bool advancesPerWrite(JointDevice& device) noexcept {
    const SimulationHooks* hooks = device.simulationHooks();
    return hooks != nullptr && hooks->advancesPerWrite();
}

/// No patient is attached during identification: there is no load to reverse on.
class NoLoad final : public LoadEstimator {
public:
    double loadTorqueNm(double, double, double) const noexcept override { return 0.0; }
};

/// The session around the plan: approach to the plan's start angle, a Running phase as long
/// as the plan, finishing at the rest angle. The session's own reference barely moves
/// (0.5 deg/s over 2 deg) so that the supervisor's stuck-sensor check, which looks at the
/// reference speed, is not armed by a motion the joint does not make.
CpmSessionConfig sessionFor(const IdentificationRunConfig& c, const IdentificationPlan& plan) {
    const double planDurationS = plan.durationS();
    CpmSessionConfig s;
    s.lowerDeg = plan.startDeg();
    s.upperDeg = s.lowerDeg + CpmSession::kMinSpanDeg;
    s.speedDegPerS = 0.5;
    s.pauseLowerS = 0.0;
    s.pauseUpperS = 0.0;
    s.durationS = std::ceil(planDurationS);
    s.cycles = 0;
    s.prescribedLowerDeg = -c.machineLimitDeg;
    s.prescribedUpperDeg = c.machineLimitDeg;
    s.prescribedMaxSpeedDegPerS = c.plan.moveSpeedDegPerS;
    s.machineLimitDeg = c.machineLimitDeg;
    s.restAngleDeg = c.restAngleDeg;
    s.approachSpeedDegPerS = std::min(5.0, c.plan.moveSpeedDegPerS);
    s.nominalPressureBar = c.nominalPressureBar;
    s.supplyPressureBar = c.supplyPressureBar;
    s.reverseOnLoadEnabled = false;
    s.comfortCycles = 0;
    return s;
}

std::string describeFault(const SessionEvent& e) {
    std::ostringstream s;
    s << "fault " << faultKindName(e.fault) << " at " << e.timeS << " s";
    if (std::isfinite(e.value)) {
        s << " (value " << e.value;
        if (std::isfinite(e.limit)) {
            s << ", limit " << e.limit;
        }
        s << ")";
    }
    s << ": the machine is in the safe state, nothing was identified";
    return s.str();
}

}  // namespace

std::string checkIdentificationRun(const IdentificationRunConfig& c) {
    if (const std::string e = c.plan.validate(); !e.empty()) {
        return "identification plan: " + e;
    }
    const double reach = c.machineLimitDeg - 2.0;
    for (double a : c.plan.anglesDeg) {
        if (std::abs(a) > reach) {
            std::ostringstream s;
            s << "identification angle " << a << " deg lies outside the machine range: at most "
              << reach << " deg from 0 (machine limit " << c.machineLimitDeg
              << " deg less 2 deg for the excitation)";
            return s.str();
        }
    }
    if (std::abs(c.restAngleDeg) > c.machineLimitDeg) {
        return "rest angle outside the machine range";
    }
    if (!(c.nominalPressureBar > 0.0) || !(c.nominalPressureBar < c.supplyPressureBar)) {
        return "nominal pressure p0 must lie between 0 and the supply pressure";
    }
    if (c.plan.prbsAmplitudeBar >
        std::min(c.nominalPressureBar, c.supplyPressureBar - c.nominalPressureBar) * 0.5) {
        return "prbs_amplitude_bar must leave half of the valves' range around p0 for holding";
    }
    return {};
}

IdentificationRunOutcome runIdentification(JointDevice& device,
                                           const IdentificationRunConfig& config,
                                           const std::function<void(double)>& progress,
                                           const std::atomic<bool>* cancel) {
    if (const std::string e = checkIdentificationRun(config); !e.empty()) {
        throw std::invalid_argument(e);
    }
    IdentificationController controller(config.plan);
    const IdentificationPlan& plan = controller.plan();
    CpmSession session(sessionFor(config, plan));
    SupervisorLimits limits = config.supervisor;
    limits.prescribedLowerDeg = -config.machineLimitDeg;
    limits.prescribedUpperDeg = config.machineLimitDeg;
    limits.machineLimitDeg = config.machineLimitDeg;
    limits.maxPressureBar = config.supplyPressureBar + 0.4;
    // The identification controller holds its own angles (and steps between them); the session's
    // reference, which the tracking check compares with, is not its target. The machine range,
    // velocity, pressure, stuck and saturation checks still watch every tick.
    limits.trackingErrorLimitDeg = 2.0 * config.machineLimitDeg;
    if (advancesPerWrite(device)) {
        // Lock-step virtual time: how long a call takes on a loaded computer says nothing about
        // the simulated machine, whose time advances by one period per write whatever happens.
        limits.deviceTimeoutS = 60.0;
    }
    SafetySupervisor supervisor(limits);
    NoLoad load;
    EngineConfig engineConfig;
    engineConfig.periodS = config.periodS;
    ControlEngine engine(device, controller, session, supervisor, load, engineConfig);

    IdentificationRunOutcome outcome;
    IdentificationRecord& record = outcome.record;
    record.samplePeriodS = config.periodS;
    const std::size_t expected = static_cast<std::size_t>(plan.durationS() / config.periodS) + 16;
    for (auto* v : {&record.planTimeS, &record.angleDeg, &record.pressureABar, &record.pressureBBar,
                    &record.commandABar, &record.commandBBar}) {
        v->reserve(expected);
    }
    std::uint64_t runningTicks = 0;
    SessionState lastState = SessionState::Idle;
    bool faulted = false;
    auto drain = [&] {
        EngineSample s;
        while (engine.loggerRing().tryPop(s)) {
            lastState = s.state;
            if (s.state == SessionState::Running) {
                // The session's profile time, which the controller uses as plan time.
                ++runningTicks;
                const ClosedLoopSample& l = s.loop;
                record.append(static_cast<double>(runningTicks) * config.periodS, l.angleDeg,
                              l.pressureABar, l.pressureBBar, l.commandABar, l.commandBBar);
            }
        }
        SessionEvent e;
        while (engine.eventRing().tryPop(e)) {
            outcome.events.push_back(e);
            if (e.kind == EventKind::Fault && !faulted) {
                faulted = true;
                outcome.message = describeFault(e);
            }
        }
        while (engine.guiRing().tryPop(s)) {  // nobody displays them here
        }
        while (engine.guiEventRing().tryPop(e)) {
        }
    };
    auto ended = [&] {
        return lastState == SessionState::Done || lastState == SessionState::SafeStop;
    };
    // Checks, approach and finishing at the approach speed, then the ramp-down: a generous cap.
    const double capS = plan.durationS() + 120.0;
    const double expectedS = plan.durationS() + 10.0;
    bool cancelled = false;
    engine.post(SessionCommand::Start);
    auto poll = [&] {
        if (progress) {
            progress(std::min(1.0, engine.timeS() / expectedS));
        }
        if (!cancelled && cancel != nullptr && cancel->load()) {
            cancelled = true;
            engine.post(SessionCommand::Stop);
        }
    };
    if (advancesPerWrite(device)) {
        while (!ended() && engine.timeS() < capS) {
            engine.runTicks(100, true);
            drain();
            poll();
        }
    } else {
        engine.start();
        while (!ended() && engine.timeS() < capS && engine.isRunning()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
            drain();
            poll();
        }
        engine.stop();
        drain();
    }
    outcome.machineTimeS = engine.timeS();
    if (faulted || lastState == SessionState::SafeStop) {
        outcome.status = IdentificationStatus::Fault;
        if (outcome.message.empty()) {
            outcome.message = "the session ended in the safe state; nothing was identified";
        }
        return outcome;
    }
    if (cancelled) {
        outcome.status = IdentificationStatus::Cancelled;
        outcome.message = "cancelled by the user; nothing was identified";
        return outcome;
    }
    if (!ended()) {
        outcome.status = IdentificationStatus::Fault;
        outcome.message = "the run did not end within its time cap; nothing was identified";
        return outcome;
    }
    outcome.result = identify(plan, record, config.nominalPressureBar, config.criteria);
    outcome.status =
        outcome.result.accepted ? IdentificationStatus::Identified : IdentificationStatus::Refused;
    outcome.message = outcome.result.accepted ? "identified" : outcome.result.refusal;
    return outcome;
}

const char* identificationStatusName(IdentificationStatus status) noexcept {
    switch (status) {
        case IdentificationStatus::Identified:
            return "identified";
        case IdentificationStatus::Refused:
            return "refused";
        case IdentificationStatus::Fault:
            return "fault";
        case IdentificationStatus::Cancelled:
            return "cancelled";
    }
    return "fault";
}

}  // namespace softcpm
