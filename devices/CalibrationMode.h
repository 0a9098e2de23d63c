#pragma once
/// @file CalibrationMode.h
/// The calibration wizard's engine mode: the engine holds the valves (at the pressures the
/// wizard asked for, or at what they held when the mode began) and publishes the raw volts of
/// every tick into a ring the wizard drains. The GUI thus calibrates without ever calling the
/// device, and the supervisor watches the machine throughout.

#include <array>

#include "core/SpscRing.h"
#include "devices/EngineMode.h"

namespace softcpm {

class CalibrationMode final : public EngineMode {
public:
    /// Arguments of a ModeRequest for this mode: drive the valves to given pressures, or hold
    /// what they have.
    static std::array<double, 4> holdArgs() noexcept { return {0.0, 0.0, 0.0, 0.0}; }
    static std::array<double, 4> driveArgs(double pressureABar, double pressureBBar) noexcept {
        return {1.0, pressureABar, pressureBBar, 0.0};
    }

    /// Allocates the raw ring (@p rawCapacity readings, a power of two). Off the loop.
    explicit CalibrationMode(std::size_t rawCapacity = 4096) : m_raw(rawCapacity) {}

    const char* name() const noexcept override { return "calibration"; }
    bool wantsRaw() const noexcept override { return true; }
    void begin(const std::array<double, 4>& args) noexcept override;
    ModeOutput update(const ModeInput& input) noexcept override;

    /// One raw reading per tick (a tick whose raw read failed is not pushed; the wizard
    /// counts what it expected). One consumer thread (the wizard's).
    SpscRing<JointRawReading>& rawRing() noexcept { return m_raw; }

private:
    bool m_drive = false;
    bool m_holdKnown = false;
    ValveCommand m_target;
    SpscRing<JointRawReading> m_raw;
};

}  // namespace softcpm
