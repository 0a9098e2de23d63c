#include "devices/CalibrationMode.h"

#include <algorithm>
#include <cmath>

namespace softcpm {

void CalibrationMode::begin(const std::array<double, 4>& args) noexcept {
    m_drive = args[0] != 0.0 && std::isfinite(args[1]) && std::isfinite(args[2]);
    m_target = {args[1], args[2]};
    m_holdKnown = m_drive;
}

ModeOutput CalibrationMode::update(const ModeInput& input) noexcept {
    if (input.rawOk) {
        m_raw.tryPush(input.raw);  // a full ring (wizard stalled) drops: it counts them
    }
    if (!m_holdKnown) {
        m_target = input.lastCommand;  // hold what the valves have
        m_holdKnown = true;
    }
    ModeOutput out;
    out.drive = ModeDrive::Valves;
    out.valves = m_target;
    return out;
}

}  // namespace softcpm
