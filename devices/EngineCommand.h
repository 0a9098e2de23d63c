#pragma once
/// @file EngineCommand.h
/// The one way into the control thread: every request of the GUI or the CLI is an
/// EngineCommand pushed into the engine's single SPSC command ring and applied at the top of the
/// next tick, in the order it was posted. Plain data (trivially copyable, no allocation).

#include <array>
#include <cstdint>
#include <type_traits>

#include "core/CpmSession.h"
#include "core/SafetyTypes.h"
#include "devices/FaultInjectingDevice.h"

namespace softcpm {

class EngineMode;

enum class EngineCommandKind : std::uint8_t {
    Session,              ///< `session`: start, pause, resume, stop, emergency stop, acknowledge
    GainChange,           ///< `parameterIndex` into parameterSpecs() takes `value` (validated)
    SessionConfigChange,  ///< `config` (accepted by CpmSession::acceptConfigChange) in force
    TrainingTorque,       ///< `value` N*m on the simulated joint (SimulationHooks)
    TrainingFault,        ///< `fault` with parameter `value` on the FaultInjectingDevice
    Heartbeat,            ///< the GUI is alive
    ModeRequest,          ///< `mode` (nullptr: leave the mode) with `modeArgs`; see EngineMode
};

/// One command. Only the fields of its kind are read.
struct EngineCommand {
    EngineCommandKind kind = EngineCommandKind::Heartbeat;
    SessionCommand session = SessionCommand::Start;
    std::uint16_t parameterIndex = 0;
    InjectedFault fault = InjectedFault::None;
    double value = 0.0;
    EngineMode* mode = nullptr;
    std::array<double, 4> modeArgs{};
    CpmSessionConfig config{};
};

static_assert(std::is_trivially_copyable_v<EngineCommand>,
              "commands cross into the control thread by copy: they must not allocate");

}  // namespace softcpm
