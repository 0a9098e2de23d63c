#pragma once
/// @file EngineMode.h
/// Engine modes: everything that drives the valves outside a CPM session (calibration,
/// identification runs, commissioning) runs as a small mode object evaluated by the control
/// engine on its 1 kHz thread, under the same SafetySupervisor (machine range, pressure limits,
/// device errors and timeouts, the GUI heartbeat) as a session. The GUI never reads or writes
/// the device itself: it posts a ModeRequest through the engine's command channel and reads the
/// results from the engine's sample ring (and from rings the mode object owns).
///
/// Lifecycle: the owner constructs the mode off the loop (allocating whatever it needs, e.g. a
/// result ring) and keeps it alive while the engine may run it. ControlEngine::requestMode()
/// posts it; at the top of the next tick the engine enters it (only while the session is Idle,
/// else a CommandRefused event), calls begin() and then update() every tick until the mode
/// reports finished, another ModeRequest replaces it (nullptr: leave), or a fault puts the
/// session into SafeStop; then end() is called with the reason. ModeEntered / ModeLeft events
/// mark both edges. begin(), update() and end() run on the control thread: no allocation, lock,
/// log or wait. docs/engine.md shows an identification mode as an example.

#include <array>
#include <cstdint>
#include <limits>

#include "core/PressureMapping.h"
#include "core/Trajectory.h"
#include "devices/JointDevice.h"

namespace softcpm {

/// What the engine saw this tick, for the mode.
struct ModeInput {
    double timeS = 0.0;      ///< engine time of this tick
    double dtS = 0.001;      ///< tick period
    double modeTimeS = 0.0;  ///< time since the mode began (0 on its first update)
    JointReading reading;    ///< calibrated sensors (when readOk)
    bool readOk = false;
    JointRawReading raw;  ///< raw volts, when the mode wantsRaw() and rawOk
    bool rawOk = false;
    double velocityDegPerS = 0.0;     ///< the engine's estimate
    ValveCommand lastCommand;         ///< what the valves were given on the previous tick
    double supplyPressureBar = 0.0;   ///< the session config's supply: commands are kept below
    double nominalPressureBar = 0.0;  ///< the session config's p0
};

/// How the mode wants the valves driven this tick.
enum class ModeDrive : std::uint8_t {
    Valves,      ///< `valves` as given (clamped to [0, supply]): hold these pressures
    OpenLoop,    ///< p0 +/- `controlBar` around `nominalPressureBar`: an open-loop dp sequence
    ClosedLoop,  ///< the session's controller tracks `reference`, `controlBar` added to its dp
};

/// The mode's decision for one tick.
struct ModeOutput {
    ModeDrive drive = ModeDrive::Valves;
    ValveCommand valves;
    double nominalPressureBar = 0.0;  ///< p0 for OpenLoop and ClosedLoop (0: the config's)
    double controlBar = 0.0;          ///< dp (OpenLoop) or the dp added (ClosedLoop)
    ReferenceSample reference;        ///< ClosedLoop: where the controller holds the joint
    /// The joint is meant to move (range, velocity and stuck-sensor checks of a moving machine
    /// apply, as in a session's motion states). The pressure-following check always applies.
    bool motion = false;
    bool finished = false;  ///< the mode is done: the engine leaves it after this tick
};

/// Why the engine left a mode (ModeLeft event's value).
enum class ModeEndReason : std::uint8_t {
    Finished,  ///< the mode said so
    Left,      ///< a ModeRequest for another mode or for none
    Fault,     ///< the supervisor (or an emergency stop) put the session into SafeStop
};

class EngineMode {
public:
    virtual ~EngineMode() = default;

    /// Stable lower-case name for logs and the GUI, e.g. "calibration". Any thread.
    virtual const char* name() const noexcept = 0;

    /// True when the engine should also read the raw volts every tick (JointDevice::readRaw).
    /// Any thread.
    virtual bool wantsRaw() const noexcept { return false; }

    /// Entered with the request's arguments (their meaning is the mode's). Control thread.
    virtual void begin(const std::array<double, 4>& args) noexcept = 0;

    /// One tick. Control thread: no allocation, lock, log or wait.
    virtual ModeOutput update(const ModeInput& input) noexcept = 0;

    /// Left (after the last update()). Control thread.
    virtual void end(ModeEndReason reason) noexcept { (void)reason; }
};

}  // namespace softcpm
