#pragma once
/// @file ClosedLoop.h
/// One controller, one reference and one joint device in a loop, tick by tick. Used in
/// lock-step by the CLI's scenario runs, the tests and the benchmarks. ControlEngine does not
/// use it: its tick adds the session state machine, the safety supervisor and the rings around
/// the same read, control, write sequence.

#include <functional>
#include <string>
#include <vector>

#include "core/Controller.h"
#include "core/EngineSample.h"
#include "core/PressureMapping.h"
#include "core/Trajectory.h"
#include "devices/JointDevice.h"

namespace softcpm {

/// Timing and pressure mapping of a loop.
struct ClosedLoopOptions {
    double samplePeriodS = 0.001;
    PressureMapping mapping;
    /// Before the first update, preset the controller with the dp the valves hold at the start
    /// ((p_a - p_b)/2 as measured), as the session engine does, so the limb does not sag while
    /// the controller's holding term starts from zero.
    bool bumplessStart = false;
};

/// Runs single ticks: read, reference, control, write. Construct off the loop (configures the
/// controller for this trajectory and the mapping's limits); tick() on the control thread.
class ClosedLoopStepper {
public:
    /// Throws std::invalid_argument if the controller refuses its configuration.
    ClosedLoopStepper(Controller& controller, const Trajectory& trajectory, JointDevice& device,
                      const ClosedLoopOptions& options);

    /// One tick at the current loop time; fills @p sample. False when the device failed to
    /// read or write (the sample then holds what was known). Control thread: no allocation.
    bool tick(ClosedLoopSample& sample) noexcept;

    /// Loop time of the next tick in seconds. Control thread.
    double timeS() const noexcept { return m_tick * m_options.samplePeriodS; }

private:
    Controller& m_controller;
    const Trajectory& m_trajectory;
    JointDevice& m_device;
    ClosedLoopOptions m_options;
    long long m_tick = 0;
};

/// Result of a lock-step run.
struct ClosedLoopRun {
    std::vector<ClosedLoopSample> samples;
    bool deviceOk = true;
    std::string error;  ///< why the run ended early, empty when it completed
};

/// How a streamed lock-step run ended.
struct ClosedLoopEnd {
    long long sampleCount = 0;  ///< samples handed on
    bool deviceOk = true;
    std::string error;  ///< why the run ended early, empty when it completed
};

/// Receives each tick's sample as it is made; false stops the run (a full disk, say).
using ClosedLoopSampleSink = std::function<bool(const ClosedLoopSample&)>;

/// Runs durationS of closed loop in lock-step (the device must be configured and activated)
/// and hands every tick's sample to @p sink, keeping none: memory does not grow with the
/// duration. Off the loop; @p sink is called on the calling thread.
ClosedLoopEnd streamClosedLoop(Controller& controller, const Trajectory& trajectory,
                               JointDevice& device, double durationS,
                               const ClosedLoopOptions& options, const ClosedLoopSampleSink& sink);

/// Runs durationS of closed loop in lock-step (the device must be configured and activated)
/// and records every tick. Off the loop (allocates the sample buffer up front: for runs of
/// minutes; longer ones stream).
ClosedLoopRun runClosedLoop(Controller& controller, const Trajectory& trajectory,
                            JointDevice& device, double durationS,
                            const ClosedLoopOptions& options);

}  // namespace softcpm
