#include "devices/ControlEngine.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "core/PressureMapping.h"

namespace softcpm {

namespace {

/// How fast an engine mode may change a valve command it gives directly. A step from empty
/// muscles (or from p0) to a calibration pressure swings the free limb past the supervisor's
/// speed limit; at 2 bar/s the limb follows the pressures instead.
constexpr double kModeValveSlewBarPerS = 2.0;

ValveCommand slewValves(ValveCommand target, double lastABar, double lastBBar,
                        double dtS) noexcept {
    const double step = kModeValveSlewBarPerS * dtS;
    target.pressureABar = std::clamp(target.pressureABar, lastABar - step, lastABar + step);
    target.pressureBBar = std::clamp(target.pressureBBar, lastBBar - step, lastBBar + step);
    return target;
}

using Clock = std::chrono::steady_clock;

double microsecondsBetween(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::micro>(b - a).count();
}

/// Histogram of microsecond values, 1 us bins up to 20 ms, the last bin catching the rest.
/// Written by the control thread, read by any thread: relaxed atomics, no locks.
class MicrosecondHistogram {
public:
    static constexpr std::size_t kBins = 20000;

    void add(double us) noexcept {
        const auto bin = static_cast<std::size_t>(std::clamp(us, 0.0, double(kBins - 1)));
        m_bins[bin].fetch_add(1, std::memory_order_relaxed);
        m_count.fetch_add(1, std::memory_order_relaxed);
        double max = m_max.load(std::memory_order_relaxed);
        while (us > max && !m_max.compare_exchange_weak(max, us, std::memory_order_relaxed)) {
        }
    }
    /// The q-quantile (0..1) in us, resolution 1 us. Any thread.
    double quantile(double q) const noexcept {
        const std::uint64_t count = m_count.load(std::memory_order_relaxed);
        if (count == 0) {
            return 0.0;
        }
        const auto rank = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(count)));
        std::uint64_t seen = 0;
        for (std::size_t i = 0; i < kBins; ++i) {
            seen += m_bins[i].load(std::memory_order_relaxed);
            if (seen >= rank) {
                return static_cast<double>(i) + 0.5;
            }
        }
        return static_cast<double>(kBins);
    }
    double max() const noexcept { return m_max.load(std::memory_order_relaxed); }

private:
    std::array<std::atomic<std::uint32_t>, kBins> m_bins{};
    std::atomic<std::uint64_t> m_count{0};
    std::atomic<double> m_max{0.0};
};

}  // namespace

struct ControlEngine::Timing {
    MicrosecondHistogram latency;
    MicrosecondHistogram compute;
    std::atomic<std::uint64_t> overruns{0};
    std::atomic<std::uint64_t> missedDeadlines{0};
    std::atomic<std::uint64_t> readErrors{0};
    std::atomic<std::uint64_t> writeErrors{0};
    std::atomic<int> consecutiveOverruns{0};
    std::atomic<bool> realtimeScheduling{false};
    // Tick-local state, control thread only.
    std::uint64_t heartbeatTick = 0;
    double lastCommandABar = 0.0;
    double lastCommandBBar = 0.0;
    bool lastWriteOk = true;
    bool commandsKnown = false;
    Clock::time_point lastReadAt{};
    bool haveLastRead = false;
    double velocityDegPerS = 0.0;
    bool velocityInitialised = false;
    SessionState lastState = SessionState::Idle;
};

ControlEngine::ControlEngine(JointDevice& device, Controller& controller, CpmSession& session,
                             SafetySupervisor& supervisor, const LoadEstimator& load,
                             const EngineConfig& config)
    : m_device(device),
      m_controller(controller),
      m_session(session),
      m_supervisor(supervisor),
      m_load(load),
      m_config(config),
      m_guiRing(config.ringCapacity),
      m_loggerRing(config.ringCapacity),
      m_eventRing(1024),
      m_guiEventRing(1024),
      m_commandRing(64),
      m_simulation(device.simulationHooks()),
      m_timing(std::make_unique<Timing>()) {
    if (!(config.periodS >= 1e-4 && config.periodS <= 0.1)) {
        throw std::invalid_argument("engine: 'period_s' must be between 0.0001 and 0.1 s");
    }
    if (config.ringCapacity < static_cast<std::size_t>(10.0 / config.periodS)) {
        throw std::invalid_argument("engine: 'ring_capacity' must hold at least 10 s of samples");
    }
    m_velocity.configure(config.velocityBandwidthHz, config.periodS);
    const CpmSessionConfig& sc = session.config();
    const PressureMapping mapping{sc.nominalPressureBar, sc.supplyPressureBar};
    ControllerContext context;
    context.samplePeriodS = config.periodS;
    context.referencePeriodS = session.nominalCyclePeriodS();
    context.outputMinBar = mapping.minControlBar();
    context.outputMaxBar = mapping.maxControlBar();
    m_controller.configure(context);
    m_timing->lastCommandABar = sc.nominalPressureBar;
    m_timing->lastCommandBBar = sc.nominalPressureBar;
}

ControlEngine::ControlEngine(DeviceHandle& device, Controller& controller, CpmSession& session,
                             SafetySupervisor& supervisor, const LoadEstimator& load,
                             const EngineConfig& config)
    : ControlEngine(device.m_engineSide, controller, session, supervisor, load, config) {
    if (device.lifecycle() != DeviceLifecycle::Active) {
        throw std::invalid_argument("engine: the device '" + device.name() +
                                    "' must be configured and activated first");
    }
    m_faultInjector = &device.m_engineSide;
}

ControlEngine::~ControlEngine() { stop(); }

bool ControlEngine::post(const EngineCommand& command) noexcept {
    return m_commandRing.tryPush(command);
}

bool ControlEngine::post(SessionCommand command) noexcept {
    EngineCommand c;
    c.kind = EngineCommandKind::Session;
    c.session = command;
    return post(c);
}

void ControlEngine::heartbeat() noexcept {
    if (m_commandRing.size() <= m_commandRing.capacity() / 2) {
        EngineCommand c;
        c.kind = EngineCommandKind::Heartbeat;
        post(c);
    }
}

std::string ControlEngine::requestParameterChange(std::string_view name, double value) {
    const std::vector<ParameterSpec>& specs = m_controller.parameterSpecs();
    for (std::size_t i = 0; i < specs.size(); ++i) {
        if (specs[i].name != name) {
            continue;
        }
        if (!specs[i].liveTunable) {
            return "'" + specs[i].name +
                   "' cannot change during a session (it sizes or filters the controller): "
                   "set it for the next session";
        }
        if (std::string error = checkParameterValue(specs[i], value); !error.empty()) {
            return error;
        }
        EngineCommand c;
        c.kind = EngineCommandKind::GainChange;
        c.parameterIndex = static_cast<std::uint16_t>(i);
        c.value = value;
        if (!post(c)) {
            return "too many changes queued; try again";
        }
        return {};
    }
    return "unknown " + std::string(m_controller.kind()) + " parameter '" + std::string(name) + "'";
}

std::string ControlEngine::requestSessionConfigChange(const CpmSessionConfig& config) {
    if (std::string refused = m_session.acceptConfigChange(config); !refused.empty()) {
        return refused;
    }
    EngineCommand c;
    c.kind = EngineCommandKind::SessionConfigChange;
    c.config = config;
    if (!post(c)) {
        return "too many changes queued; try again";
    }
    return {};
}

bool ControlEngine::injectTrainingTorque(double torqueNm) noexcept {
    if (m_simulation == nullptr) {
        return false;
    }
    EngineCommand c;
    c.kind = EngineCommandKind::TrainingTorque;
    c.value = torqueNm;
    return post(c);
}

bool ControlEngine::requestMode(EngineMode* mode, const std::array<double, 4>& args) noexcept {
    EngineCommand c;
    c.kind = EngineCommandKind::ModeRequest;
    c.mode = mode;
    c.modeArgs = args;
    return post(c);
}

void ControlEngine::enterMode(EngineMode& mode, const std::array<double, 4>& args,
                              double t) noexcept {
    m_mode = &mode;
    m_modeStartS = t;
    m_modeMotion = false;
    // A closed-loop mode starts from the holding torque the valves give now, as a session does.
    m_controller.reset();
    m_controller.presetOutput(0.5 * (m_timing->lastCommandABar - m_timing->lastCommandBBar));
    mode.begin(args);
    SessionEvent e;
    e.timeS = t;
    e.kind = EventKind::ModeEntered;
    e.fromState = e.toState = m_session.state();
    e.value = e.limit = std::numeric_limits<double>::quiet_NaN();
    publishEvent(e);
}

void ControlEngine::leaveMode(ModeEndReason reason, FaultKind fault, double t) noexcept {
    if (m_mode == nullptr) {
        return;
    }
    m_mode->end(reason);
    m_mode = nullptr;
    m_modeMotion = false;
    m_lastReferenceSpeed = 0.0;
    SessionEvent e;
    e.timeS = t;
    e.kind = EventKind::ModeLeft;
    e.fault = fault;
    e.fromState = e.toState = m_session.state();
    e.value = static_cast<double>(static_cast<int>(reason));
    e.limit = std::numeric_limits<double>::quiet_NaN();
    publishEvent(e);
}

bool ControlEngine::injectFault(InjectedFault fault, double parameter) noexcept {
    if (m_faultInjector == nullptr) {
        return false;
    }
    EngineCommand c;
    c.kind = EngineCommandKind::TrainingFault;
    c.fault = fault;
    c.value = parameter;
    return post(c);
}

double ControlEngine::timeS() const noexcept {
    return static_cast<double>(m_tickCount.load(std::memory_order_relaxed)) * m_config.periodS;
}

void ControlEngine::publishEvent(const SessionEvent& event) noexcept {
    m_eventRing.tryPush(event);
    m_guiEventRing.tryPush(event);
}

void ControlEngine::applyCommands(double t, std::uint64_t tickIndex) noexcept {
    EngineCommand c;
    while (m_commandRing.tryPop(c)) {
        switch (c.kind) {
            case EngineCommandKind::Session:
                if (c.session == SessionCommand::EmergencyStop) {
                    m_session.fault({FaultKind::EmergencyStop, 0.0, 0.0, 0}, t);
                    leaveMode(ModeEndReason::Fault, FaultKind::EmergencyStop, t);
                } else {
                    leaveMode(ModeEndReason::Left, FaultKind::None, t);  // the session drives
                    m_session.command(c.session, t);
                }
                break;
            case EngineCommandKind::GainChange: {
                // Validated off the loop by requestParameterChange().
                SessionEvent e;
                e.timeS = t;
                e.kind = EventKind::ParameterChanged;
                e.fromState = e.toState = m_session.state();
                e.limit = m_controller.liveParameter(c.parameterIndex);
                m_controller.applyLiveParameter(c.parameterIndex, c.value);
                e.value = c.value;
                e.channel = static_cast<std::uint8_t>(c.parameterIndex);
                publishEvent(e);
                break;
            }
            case EngineCommandKind::SessionConfigChange:
                m_session.applyConfig(c.config, t);  // its event leaves with the session's
                break;
            case EngineCommandKind::TrainingTorque:
                if (m_simulation != nullptr) {
                    m_simulation->setTrainingTorqueNm(c.value);
                }
                break;
            case EngineCommandKind::TrainingFault:
                if (m_faultInjector != nullptr) {
                    m_faultInjector->inject(c.fault, c.value);
                }
                break;
            case EngineCommandKind::Heartbeat:
                m_timing->heartbeatTick = tickIndex;
                break;
            case EngineCommandKind::ModeRequest:
                if (c.mode != nullptr && m_session.state() != SessionState::Idle) {
                    SessionEvent e;
                    e.timeS = t;
                    e.kind = EventKind::CommandRefused;  // a mode never takes over a session
                    e.fromState = e.toState = m_session.state();
                    e.value = e.limit = std::numeric_limits<double>::quiet_NaN();
                    publishEvent(e);
                    break;
                }
                leaveMode(ModeEndReason::Left, FaultKind::None, t);
                if (c.mode != nullptr) {
                    enterMode(*c.mode, c.modeArgs, t);
                }
                break;
        }
    }
}

void ControlEngine::tick(double wakeLatencyUs) noexcept {
    const Clock::time_point tickStart = Clock::now();
    Timing& tm = *m_timing;
    const std::uint64_t tickIndex = m_tickCount.load(std::memory_order_relaxed);
    const double t = static_cast<double>(tickIndex) * m_config.periodS;
    const double dt = m_config.periodS;

    // 1. Commands queued by the GUI or the CLI take effect at the top of the tick.
    applyCommands(t, tickIndex);

    if (m_session.state() == SessionState::Idle && tm.lastState != SessionState::Idle) {
        // Acknowledged: start the estimate and the supervisor's timers afresh, so the jump or
        // the freeze that caused the fault does not fault the idle machine again.
        tm.velocityInitialised = false;
        m_supervisor.reset();
    }

    // 2. Sensors.
    JointReading reading;
    const Clock::time_point readStart = Clock::now();
    const bool readOk = m_device.read(reading);
    if (!readOk) {
        tm.readErrors.fetch_add(1, std::memory_order_relaxed);
    }
    const double readS = microsecondsBetween(readStart, Clock::now()) * 1e-6;
    JointRawReading raw;
    const bool rawOk = m_mode != nullptr && m_mode->wantsRaw() && m_device.readRaw(raw);
    if (readOk && std::isfinite(reading.angleDeg)) {
        if (!tm.velocityInitialised) {
            m_velocity.reset(reading.angleDeg);
            tm.velocityInitialised = true;
        }
        // The real time between two reads, not the nominal period: after a stall of the
        // machine the joint has moved further, and dividing by 1 ms would fake a runaway.
        // A lock-step simulator has moved exactly one period, however late the tick is.
        const double wallSinceLastReadS =
            tm.haveLastRead ? microsecondsBetween(tm.lastReadAt, readStart) * 1e-6 : dt;
        const double sinceLastReadS = (m_simulation != nullptr && m_simulation->advancesPerWrite())
                                          ? dt
                                          : std::max(0.1 * dt, wallSinceLastReadS);
        tm.lastReadAt = readStart;
        tm.haveLastRead = true;
        tm.velocityDegPerS = m_velocity.update(reading.angleDeg, sinceLastReadS);
        if (!tm.commandsKnown && std::isfinite(reading.pressureABar) &&
            std::isfinite(reading.pressureBBar)) {
            // Until the engine has written anything, "the last command" is what the valves hold.
            tm.lastCommandABar = reading.pressureABar;
            tm.lastCommandBBar = reading.pressureBBar;
        }
    }

    // 3. Supervision: a fault puts the session into its safe state on this very tick.
    const SessionState stateBefore = m_session.state();
    const bool motion =
        stateBefore == SessionState::Approach || stateBefore == SessionState::Running ||
        stateBefore == SessionState::Paused || stateBefore == SessionState::Finishing;
    SupervisorInput si;
    si.timeS = t;
    si.dtS = dt;
    si.readOk = readOk;
    si.lastWriteOk = tm.lastWriteOk;
    si.deviceCallS = readS;
    si.angleDeg = reading.angleDeg;
    si.pressureABar = reading.pressureABar;
    si.pressureBBar = reading.pressureBBar;
    si.patientStop = false;  // the session owns the patient stop reaction (stop or reverse)
    si.velocityDegPerS = tm.velocityDegPerS;
    si.commandABar = tm.lastCommandABar;
    si.commandBBar = tm.lastCommandBBar;
    si.motionActive = motion || (m_mode != nullptr && m_modeMotion);
    // A mode's commands are meaningful too: a leak or a stuck valve faults calibration as well.
    si.pressureCheckActive = m_mode != nullptr || (stateBefore != SessionState::Idle &&
                                                   stateBefore != SessionState::Done &&
                                                   stateBefore != SessionState::SafeStop);
    si.consecutiveOverruns = tm.consecutiveOverruns.load(std::memory_order_relaxed);
    si.heartbeatAgeS = static_cast<double>(tickIndex - std::min(tickIndex, tm.heartbeatTick)) * dt;
    si.referenceSpeedDegPerS = std::abs(m_lastReferenceSpeed);
    si.referenceDeg = m_lastReferenceDeg;
    si.controllerActive = m_lastControllerActive;
    si.commandSaturated = m_lastControlSaturated;
    FaultReport fault = m_supervisor.check(si);
    FaultDetail detail;  // the device's words, also when it names no cause
    if (fault.kind == FaultKind::DeviceReadError || fault.kind == FaultKind::DeviceWriteError) {
        // The supervisor knows that calls failed; the device may know why.
        const FaultKind cause = m_device.lastFailure(detail);
        if (cause != FaultKind::None) {
            fault.kind = cause;
        }
    }
    if (fault.kind != FaultKind::None && stateBefore != SessionState::SafeStop) {
        m_session.fault(fault, t, detail);
        leaveMode(ModeEndReason::Fault, fault.kind, t);  // the safe state, not the mode, now
    }

    // 4. Session: reference, mode, stiffness.
    SessionInput in;
    in.timeS = t;
    in.dtS = dt;
    in.angleDeg = reading.angleDeg;
    in.velocityDegPerS = tm.velocityDegPerS;
    in.pressureABar = reading.pressureABar;
    in.pressureBBar = reading.pressureBBar;
    in.patientStop = readOk && reading.patientStop;
    const double load =
        readOk ? m_load.loadTorqueNm(reading.angleDeg, reading.pressureABar, reading.pressureBBar)
               : 0.0;
    in.loadTorqueNm = load;
    in.lastCommandABar = tm.lastCommandABar;
    in.lastCommandBBar = tm.lastCommandBBar;
    const SessionOutput out = m_session.update(in);
    if (out.state == SessionState::Checks && tm.lastState != SessionState::Checks) {
        m_controller.reset();  // a new session: forget what the last one taught
        // ... but take over the holding torque the valves give now, so the limb does not sag.
        m_controller.presetOutput(0.5 * (tm.lastCommandABar - tm.lastCommandBBar));
    }
    tm.lastState = out.state;
    m_lastReferenceSpeed = out.reference.velocityDegPerS;
    m_lastReferenceDeg = out.reference.positionDeg;

    // 5. Control, or the session's own valve commands (checks, ramp-down, safe state).
    ValveCommand valves = out.valves;
    double control = 0.0;
    const bool active = out.controllerActive && readOk;
    if (active) {
        ControlInput ci;
        ci.timeS = out.profileTimeS;
        ci.dtS = dt;
        ci.angleDeg = reading.angleDeg;
        ci.reference = out.reference;
        ci.pressureABar = reading.pressureABar;
        ci.pressureBBar = reading.pressureBBar;
        control = m_controller.update(ci);
        const PressureMapping mapping{out.nominalPressureBar, m_session.config().supplyPressureBar};
        valves = mapping.toValves(control);
        // Cut by the controller's own limits or by the valves' range around this p0.
        m_lastControlSaturated =
            m_controller.diagnostics().saturated ||
            !(control > mapping.minControlBar() && control < mapping.maxControlBar());
    } else if (out.controllerActive) {
        valves = {tm.lastCommandABar,
                  tm.lastCommandBBar};  // no reading: hold until the fault lands
    }
    ReferenceSample reference = out.reference;
    bool modeActive = false;
    bool modeFinished = false;
    if (m_mode != nullptr && out.state == SessionState::Idle) {
        // 5b. An engine mode drives instead of the idle session, under the same supervision.
        const CpmSessionConfig& config = m_session.config();
        ModeInput mi;
        mi.timeS = t;
        mi.dtS = dt;
        mi.modeTimeS = t - m_modeStartS;
        mi.reading = reading;
        mi.readOk = readOk;
        mi.raw = raw;
        mi.rawOk = rawOk;
        mi.velocityDegPerS = tm.velocityDegPerS;
        mi.lastCommand = {tm.lastCommandABar, tm.lastCommandBBar};
        mi.supplyPressureBar = config.supplyPressureBar;
        mi.nominalPressureBar = config.nominalPressureBar;
        const ModeOutput mo = m_mode->update(mi);
        const PressureMapping mapping{
            mo.nominalPressureBar > 0.0 ? mo.nominalPressureBar : config.nominalPressureBar,
            config.supplyPressureBar};
        switch (mo.drive) {
            case ModeDrive::Valves:
                valves = {std::clamp(mo.valves.pressureABar, 0.0, config.supplyPressureBar),
                          std::clamp(mo.valves.pressureBBar, 0.0, config.supplyPressureBar)};
                if (!std::isfinite(valves.pressureABar) || !std::isfinite(valves.pressureBBar)) {
                    valves = {tm.lastCommandABar, tm.lastCommandBBar};
                }
                valves = slewValves(valves, tm.lastCommandABar, tm.lastCommandBBar, dt);
                break;
            case ModeDrive::OpenLoop:
                control = std::isfinite(mo.controlBar) ? mo.controlBar : 0.0;
                valves = slewValves(mapping.toValves(control), tm.lastCommandABar,
                                    tm.lastCommandBBar, dt);
                break;
            case ModeDrive::ClosedLoop:
                reference = mo.reference;
                if (readOk) {
                    ControlInput ci;
                    ci.timeS = mi.modeTimeS;
                    ci.dtS = dt;
                    ci.angleDeg = reading.angleDeg;
                    ci.reference = mo.reference;
                    ci.pressureABar = reading.pressureABar;
                    ci.pressureBBar = reading.pressureBBar;
                    control = m_controller.update(ci) +
                              (std::isfinite(mo.controlBar) ? mo.controlBar : 0.0);
                    valves = mapping.toValves(control);
                } else {
                    valves = {tm.lastCommandABar, tm.lastCommandBBar};
                }
                break;
        }
        m_modeMotion = mo.motion;
        m_lastReferenceSpeed =
            mo.drive == ModeDrive::ClosedLoop ? mo.reference.velocityDegPerS : 0.0;
        modeActive = mo.drive == ModeDrive::ClosedLoop && readOk;
        modeFinished = mo.finished;
    }

    m_lastControllerActive = active;
    if (!active) {
        m_lastControlSaturated = false;
    }

    // 6. Actuators. A fault stops the device's watchdog heartbeat, if it has one.
    m_device.setHealthy(out.state != SessionState::SafeStop);
    tm.lastWriteOk = m_device.write({valves.pressureABar, valves.pressureBBar});
    if (!tm.lastWriteOk) {
        tm.writeErrors.fetch_add(1, std::memory_order_relaxed);
    }
    tm.commandsKnown = true;
    tm.lastCommandABar = valves.pressureABar;
    tm.lastCommandBBar = valves.pressureBBar;
    if (modeFinished) {
        leaveMode(ModeEndReason::Finished, FaultKind::None, t);
    }

    // 7. Events and the sample, to every consumer; full rings count drops, never block.
    SessionEvent event;
    while (m_session.pollEvent(event)) {
        publishEvent(event);
    }
    EngineSample sample;
    sample.sequence = tickIndex;
    ClosedLoopSample& s = sample.loop;
    s.timeS = t;
    s.referenceDeg = reference.positionDeg;
    s.referenceVelocityDegPerS = reference.velocityDegPerS;
    s.angleDeg = reading.angleDeg;
    s.trueAngleDeg = reading.trueAngleDeg;
    s.errorDeg = reading.angleDeg - reference.positionDeg;
    s.pressureABar = reading.pressureABar;
    s.pressureBBar = reading.pressureBBar;
    s.commandABar = valves.pressureABar;
    s.commandBBar = valves.pressureBBar;
    s.controlBar = control;
    if (active || modeActive) {
        const ControllerDiagnostics& d = m_controller.diagnostics();
        s.slidingVariable = d.slidingVariable;
        s.fHat = d.fHat;
        s.fuzzyTerm = d.fuzzyTerm;
        s.saturated = d.saturated;
        ControllerInternals& ci = sample.internals;
        ci.boundaryLayer = d.boundaryLayer;
        ci.robustTerm = d.robustTerm;
        for (int i = 0; i < kFuzzySetCount; ++i) {
            ci.activations[static_cast<std::size_t>(i)] =
                static_cast<float>(d.activations[static_cast<std::size_t>(i)]);
            ci.consequents[static_cast<std::size_t>(i)] =
                static_cast<float>(d.consequents[static_cast<std::size_t>(i)]);
        }
    }
    s.disturbanceNm = reading.disturbanceNm;
    sample.state = out.state;
    sample.controllerActive = active || modeActive;
    sample.loadTorqueNm = load;
    sample.wakeLatencyUs = wakeLatencyUs;
    sample.cyclesDone = out.cyclesDone;
    const double computeUs = microsecondsBetween(tickStart, Clock::now());
    sample.computeUs = computeUs;
    m_guiRing.tryPush(sample);
    m_loggerRing.tryPush(sample);

    tm.compute.add(computeUs);
    m_tickCount.store(tickIndex + 1, std::memory_order_relaxed);
}

std::uint64_t ControlEngine::runTicks(std::uint64_t ticks, bool untilEnded) {
    std::uint64_t done = 0;
    for (; done < ticks; ++done) {
        tick(0.0);
        const SessionState s = m_session.state();
        if (untilEnded && (s == SessionState::Done || s == SessionState::SafeStop)) {
            ++done;
            break;
        }
    }
    return done;
}

bool ControlEngine::start(std::string* warning) {
    if (m_running.load()) {
        return false;
    }
    m_stopRequested.store(false);
    m_running.store(true, std::memory_order_release);
    m_thread = std::thread([this] { threadMain(); });
    // Wait for the thread to report how scheduling went, so the warning is printed once here.
    for (int i = 0; i < 1000 && !m_schedulingKnown.load(std::memory_order_acquire); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (warning != nullptr && m_config.tryRealtimeScheduling &&
        !m_timing->realtimeScheduling.load()) {
        *warning = m_schedulingWarning;
    }
    return true;
}

void ControlEngine::stop() {
    m_stopRequested.store(true, std::memory_order_release);
    if (m_thread.joinable()) {
        m_thread.join();
    }
    m_running.store(false, std::memory_order_release);
}

void ControlEngine::threadMain() {
    // Optional real-time setup; each refusal is explained once, the loop runs either way.
    std::string problems;
    if (m_config.tryRealtimeScheduling) {
        if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
            problems += std::string("mlockall: ") + std::strerror(errno) + "; ";
        }
        sched_param param{};
        param.sched_priority = m_config.realtimePriority;
        if (pthread_setschedparam(pthread_self(), SCHED_FIFO, &param) == 0) {
            m_timing->realtimeScheduling.store(true);
        } else {
            problems += "SCHED_FIFO refused (needs CAP_SYS_NICE or an rtprio limit); ";
        }
        if (m_config.cpu >= 0) {
            cpu_set_t set;
            CPU_ZERO(&set);
            CPU_SET(m_config.cpu, &set);
            if (pthread_setaffinity_np(pthread_self(), sizeof(set), &set) != 0) {
                problems += "CPU affinity refused; ";
            }
        }
    }
    m_schedulingWarning = problems.empty()
                              ? std::string()
                              : "real-time scheduling not available (" + problems +
                                    "): the loop runs with normal priority, expect larger latency";
    m_schedulingKnown.store(true, std::memory_order_release);

    const auto periodNs = static_cast<long>(std::llround(m_config.periodS * 1e9));
    timespec next{};
    clock_gettime(CLOCK_MONOTONIC, &next);
    auto advance = [periodNs](timespec& ts) {
        ts.tv_nsec += periodNs;
        while (ts.tv_nsec >= 1000000000L) {
            ts.tv_nsec -= 1000000000L;
            ++ts.tv_sec;
        }
    };
    auto toNs = [](const timespec& ts) { return ts.tv_sec * 1000000000LL + ts.tv_nsec; };
    while (!m_stopRequested.load(std::memory_order_acquire)) {
        advance(next);
        while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr) == EINTR) {
        }
        timespec woke{};
        clock_gettime(CLOCK_MONOTONIC, &woke);
        const double latencyUs = static_cast<double>(toNs(woke) - toNs(next)) * 1e-3;
        m_timing->latency.add(latencyUs);
        tick(latencyUs);
        timespec done{};
        clock_gettime(CLOCK_MONOTONIC, &done);
        if (toNs(done) > toNs(next) + periodNs) {
            m_timing->overruns.fetch_add(1, std::memory_order_relaxed);
            m_timing->consecutiveOverruns.fetch_add(1, std::memory_order_relaxed);
            // Deadlines that already passed are dropped, not run in a burst: a burst of ticks
            // on stale readings helps no one. The motion (tick-based time) simply pauses for
            // the length of the stall.
            while (toNs(next) + periodNs < toNs(done)) {
                advance(next);
                m_timing->missedDeadlines.fetch_add(1, std::memory_order_relaxed);
            }
        } else {
            m_timing->consecutiveOverruns.store(0, std::memory_order_relaxed);
        }
    }
    m_running.store(false, std::memory_order_release);
}

EngineStats ControlEngine::stats() const noexcept {
    EngineStats s;
    s.ticks = m_tickCount.load(std::memory_order_relaxed);
    s.overruns = m_timing->overruns.load(std::memory_order_relaxed);
    s.missedDeadlines = m_timing->missedDeadlines.load(std::memory_order_relaxed);
    s.consecutiveOverruns = m_timing->consecutiveOverruns.load(std::memory_order_relaxed);
    s.latencyP50Us = m_timing->latency.quantile(0.50);
    s.latencyP99Us = m_timing->latency.quantile(0.99);
    s.latencyMaxUs = m_timing->latency.max();
    s.computeP50Us = m_timing->compute.quantile(0.50);
    s.computeMaxUs = m_timing->compute.max();
    s.guiDropped = m_guiRing.dropped();
    s.loggerDropped = m_loggerRing.dropped();
    s.eventsDropped = m_eventRing.dropped();
    s.readErrors = m_timing->readErrors.load(std::memory_order_relaxed);
    s.writeErrors = m_timing->writeErrors.load(std::memory_order_relaxed);
    s.realtimeScheduling = m_timing->realtimeScheduling.load(std::memory_order_relaxed);
    return s;
}

}  // namespace softcpm
