#pragma once
/// @file ControlEngine.h
/// The 1 kHz control engine: per tick it applies queued commands, reads the device,
/// supervises, advances the session, runs the controller (or the session's safe command),
/// writes the device and publishes a sample. Two clocks: a real-time thread with absolute
/// deadlines, or lock-step virtual time run by the caller (deterministic tests, faster than
/// real time). The tick never allocates, locks, logs or waits: samples and events leave through
/// lock-free SPSC rings, commands arrive through one.

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <thread>

#include "core/Controller.h"
#include "core/CpmSession.h"
#include "core/EngineSample.h"
#include "core/SafetySupervisor.h"
#include "core/SpscRing.h"
#include "core/VelocityEstimator.h"
#include "devices/ClosedLoop.h"
#include "devices/DeviceHandle.h"
#include "devices/EngineCommand.h"
#include "devices/EngineMode.h"
#include "devices/FaultInjectingDevice.h"
#include "devices/JointDevice.h"
#include "devices/LoadEstimator.h"

namespace softcpm {

/// How the engine is scheduled. The clock is chosen by the caller: start() runs the real-time
/// thread, runTicks() lock-step virtual time.
struct EngineConfig {
    double periodS = 0.001;
    bool tryRealtimeScheduling = true;  ///< SCHED_FIFO, mlockall, CPU affinity when permitted
    int realtimePriority = 80;
    int cpu = -1;                        ///< pin to this CPU (-1: no affinity)
    std::size_t ringCapacity = 16384;    ///< per consumer ring; >= 10 s at 1 kHz
    double velocityBandwidthHz = 150.0;  ///< the supervisor's velocity estimate
};

/// Live statistics, read from any thread (relaxed atomics snapshot).
struct EngineStats {
    std::uint64_t ticks = 0;
    std::uint64_t overruns = 0;         ///< ticks whose work ended after the next deadline
    std::uint64_t missedDeadlines = 0;  ///< deadlines dropped after a stall, not run in a burst
    int consecutiveOverruns = 0;
    double latencyP50Us = 0.0;
    double latencyP99Us = 0.0;
    double latencyMaxUs = 0.0;
    double computeP50Us = 0.0;
    double computeMaxUs = 0.0;
    std::uint64_t guiDropped = 0;  ///< samples not published because the ring was full
    std::uint64_t loggerDropped = 0;
    std::uint64_t eventsDropped = 0;
    std::uint64_t readErrors = 0;     ///< device reads that failed, whole session
    std::uint64_t writeErrors = 0;    ///< device writes that failed, whole session
    bool realtimeScheduling = false;  ///< SCHED_FIFO obtained
};

class ControlEngine {
public:
    /// The engine borrows everything; all must outlive it. The device must be configured and
    /// activated. Throws std::invalid_argument on an inconsistent config. Off the loop.
    ControlEngine(JointDevice& device, Controller& controller, CpmSession& session,
                  SafetySupervisor& supervisor, const LoadEstimator& load,
                  const EngineConfig& config);
    /// The same on a DeviceHandle (what the GUI holds): the engine drives the handle's device
    /// and arms its training faults (injectFault()). Off the loop.
    ControlEngine(DeviceHandle& device, Controller& controller, CpmSession& session,
                  SafetySupervisor& supervisor, const LoadEstimator& load,
                  const EngineConfig& config);
    ~ControlEngine();

    /// Real-time mode: starts the thread. Returns false with a reason if already running.
    /// A warning (once) goes to @p warning when real-time scheduling was refused. GUI thread.
    bool start(std::string* warning = nullptr);
    /// Real-time mode: asks the thread to stop at its next tick and joins. GUI thread.
    void stop();
    bool isRunning() const noexcept { return m_running.load(std::memory_order_acquire); }

    /// Lock-step mode: runs @p ticks ticks on the calling thread, in virtual time. Returns the
    /// ticks actually run (stops early when @p untilIdle and the session is Done or SafeStop).
    std::uint64_t runTicks(std::uint64_t ticks, bool untilEnded = false);

    // --- the command channel -------------------------------------------------------------
    // Every request below becomes one EngineCommand in the single command ring and takes
    // effect at the top of the next tick, in the order posted. The ring has one producer: all
    // of these from one thread (the GUI's, or the CLI's main thread).

    /// Queues a raw command. False when the ring is full. Producer thread.
    bool post(const EngineCommand& command) noexcept;
    /// Queues a session command (EmergencyStop goes straight to SafeStop). False when the ring
    /// is full. Producer thread.
    bool post(SessionCommand command) noexcept;
    /// The GUI is alive. Queued only while the ring is at most half full, so heartbeats never
    /// crowd out a command. Producer thread.
    void heartbeat() noexcept;

    /// Changes a controller gain during a session: validated here (name, range, whether it can
    /// change live), applied at the top of the next tick with a ParameterChanged event
    /// (channel = the parameter's index in parameterSpecs(), value = new, limit = old). Empty
    /// string when queued, else why not. Producer thread.
    std::string requestParameterChange(std::string_view name, double value);

    /// Changes the session's settings live: checked by CpmSession::acceptConfigChange (machine
    /// range, prescription), applied at the top of the next tick with a SessionConfigChanged
    /// event. Empty string when queued, else why not. Producer thread.
    std::string requestSessionConfigChange(const CpmSessionConfig& config);

    /// Training: an extra torque on the simulated joint from the next tick on. False when the
    /// device has no SimulationHooks (hardware) or the ring is full. Producer thread.
    bool injectTrainingTorque(double torqueNm) noexcept;
    /// Training and fault-injection tests: arms @p fault on the FaultInjectingDevice given to
    /// setFaultInjector() at the next tick. False without one or when the ring is full.
    /// Producer thread.
    bool injectFault(InjectedFault fault, double parameter = 0.0) noexcept;
    /// Enters @p mode with @p args at the top of the next tick, or leaves the present mode
    /// (@p mode nullptr); see EngineMode. Refused with a CommandRefused event unless the session
    /// is Idle. @p mode must outlive its use by the engine. False when the ring is full.
    /// Producer thread.
    bool requestMode(EngineMode* mode, const std::array<double, 4>& args = {}) noexcept;

    /// The fault injector wrapped around the engine's device (nullptr: none). Off the loop,
    /// before start() or runTicks().
    void setFaultInjector(FaultInjectingDevice* injector) noexcept { m_faultInjector = injector; }

    /// The consumers' rings. Each has exactly one consumer thread. Every event goes to both
    /// event rings: eventRing() is the logger's (the records), guiEventRing() the display's.
    SpscRing<EngineSample>& guiRing() noexcept { return m_guiRing; }
    SpscRing<EngineSample>& loggerRing() noexcept { return m_loggerRing; }
    SpscRing<SessionEvent>& eventRing() noexcept { return m_eventRing; }
    SpscRing<SessionEvent>& guiEventRing() noexcept { return m_guiEventRing; }

    EngineStats stats() const noexcept;
    double timeS() const noexcept;  ///< engine time of the next tick

    /// One tick (public for the benchmarks). Control thread only.
    void tick(double wakeLatencyUs) noexcept;

private:
    void threadMain();
    void publishEvent(const SessionEvent& event) noexcept;
    void applyCommands(double timeS, std::uint64_t tickIndex) noexcept;
    void enterMode(EngineMode& mode, const std::array<double, 4>& args, double timeS) noexcept;
    void leaveMode(ModeEndReason reason, FaultKind fault, double timeS) noexcept;

    JointDevice& m_device;
    Controller& m_controller;
    CpmSession& m_session;
    SafetySupervisor& m_supervisor;
    const LoadEstimator& m_load;
    EngineConfig m_config;

    SpscRing<EngineSample> m_guiRing;
    SpscRing<EngineSample> m_loggerRing;
    SpscRing<SessionEvent> m_eventRing;
    SpscRing<SessionEvent> m_guiEventRing;
    SpscRing<EngineCommand> m_commandRing;
    FaultInjectingDevice* m_faultInjector = nullptr;
    SimulationHooks* m_simulation = nullptr;
    EngineMode* m_mode = nullptr;  // control thread only
    double m_modeStartS = 0.0;
    bool m_modeMotion = false;
    VelocityEstimator m_velocity;

    std::thread m_thread;
    std::atomic<bool> m_running{false};
    std::atomic<bool> m_stopRequested{false};
    std::atomic<std::uint64_t> m_tickCount{0};

    std::atomic<bool> m_schedulingKnown{false};
    std::string m_schedulingWarning;      // written by the thread before m_schedulingKnown
    double m_lastReferenceSpeed = 0.0;    // control thread only
    double m_lastReferenceDeg = 0.0;      // control thread only: x_d of the previous tick
    bool m_lastControllerActive = false;  // control thread only: the controller drove ...
    bool m_lastControlSaturated = false;  // ... and the valve limits cut its command

    struct Timing;  // latency histograms, tick-local state
    std::unique_ptr<Timing> m_timing;
};

}  // namespace softcpm
