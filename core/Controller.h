#pragma once
/// @file Controller.h
/// The one interface every joint controller (ASTFC, FSMC, PID) implements.

#include <string>
#include <string_view>
#include <vector>

#include "core/ControlTypes.h"
#include "core/ParameterSpec.h"

namespace softcpm {

/// A position controller for the PAM joint. Its output is the control pressure dp in bar
/// (muscle a gets p0 + dp, muscle b gets p0 - dp; see PressureMapping).
///
/// Lifecycle: setParameter()/configure() off the loop, then update() every tick on the
/// control thread, reset() off the loop (or between sessions) to forget what it learnt.
class Controller {
public:
    virtual ~Controller() = default;

    /// "ASTFC", "FSMC" or "PID". Any thread.
    virtual std::string_view kind() const noexcept = 0;

    /// Every tunable parameter with unit, range and meaning. Any thread.
    virtual const std::vector<ParameterSpec>& parameterSpecs() const = 0;

    /// Sets one parameter by name; empty string on success, else a message naming the
    /// parameter and the allowed range. Takes effect at the next configure(). Off the loop.
    virtual std::string setParameter(std::string_view name, double value) = 0;

    /// Applies a value already checked against parameterSpecs()[index] (range and
    /// liveTunable) during a session: the control engine validates off the loop and calls this
    /// at the top of a tick. Control thread: no allocation; out-of-range indices are ignored.
    virtual void applyLiveParameter(std::size_t index, double value) noexcept = 0;

    /// Current value of parameterSpecs()[index] (NaN for an out-of-range index), for the
    /// engine's gain-change event. Control thread: no allocation.
    virtual double liveParameter(std::size_t index) const noexcept = 0;

    /// Current value of a parameter; throws std::out_of_range for an unknown name. Off the loop.
    virtual double parameter(std::string_view name) const = 0;

    /// Validates the parameters against the context, sizes buffers, precomputes, resets.
    /// Throws std::invalid_argument naming the offending parameter. Off the loop.
    virtual void configure(const ControllerContext& context) = 0;

    /// Forgets adapted weights, integrators and filter states. Off the loop, or on the control
    /// thread at a session start (no allocation).
    virtual void reset() noexcept = 0;

    /// Bumpless start: sets the controller's integrating state so that, with zero error, its
    /// first output equals @p controlBar (the dp the valves hold now, e.g. against gravity).
    /// Without it a fresh controller outputs dp = 0 and the limb sags until it has learnt.
    /// Controllers without an integrating state ignore it. Control thread.
    virtual void presetOutput(double controlBar) noexcept { (void)controlBar; }

    /// One control tick: returns dp in bar within the context's output limits.
    /// Control thread: no allocation, lock, exception or I/O.
    virtual double update(const ControlInput& input) noexcept = 0;

    /// What the last update() computed. Control thread (or after the loop stopped).
    virtual const ControllerDiagnostics& diagnostics() const noexcept = 0;
};

}  // namespace softcpm
