#include "core/IdentificationPlan.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace softcpm {

namespace {

std::string outOfRange(const char* field, double value, double lo, double hi, const char* unit) {
    std::ostringstream s;
    s << "'" << field << "' must be between " << lo << " and " << hi << (*unit != 0 ? " " : "")
      << unit << " (got " << value << ")";
    return s.str();
}

bool within(double v, double lo, double hi) { return v >= lo && v <= hi; }

/// splitmix64: a tiny seeded generator, so the PRBS does not depend on a library's engine.
std::uint64_t splitmix(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31U);
}

/// Smooth point-to-point move (smoothstep in position): zero speed at both ends, peak speed
/// 1.5 * distance / duration.
void smoothMove(double from, double to, double duration, double t, double& pos, double& vel) {
    const double x = std::clamp(t / duration, 0.0, 1.0);
    pos = from + (to - from) * x * x * (3.0 - 2.0 * x);
    vel = (to - from) * 6.0 * x * (1.0 - x) / duration;
}

}  // namespace

std::string IdentificationPlanConfig::validate() const {
    if (anglesDeg.size() < 3 || anglesDeg.size() > 9) {
        return "'angles_deg' must hold 3 to 9 angles (got " + std::to_string(anglesDeg.size()) +
               ")";
    }
    for (std::size_t i = 0; i < anglesDeg.size(); ++i) {
        if (!within(anglesDeg[i], -40.0, 40.0)) {
            return outOfRange("angles_deg", anglesDeg[i], -40, 40, "deg");
        }
        if (i > 0 && !(anglesDeg[i] >= anglesDeg[i - 1] + 2.0)) {
            return "'angles_deg' must ascend in steps of at least 2 deg";
        }
    }
    if (!within(settleS, 0.2, 10.0)) {
        return outOfRange("settle_s", settleS, 0.2, 10, "s");
    }
    if (!within(excitationS, 1.0, 20.0)) {
        return outOfRange("excitation_s", excitationS, 1, 20, "s");
    }
    if (!within(prbsAmplitudeBar, 0.02, 0.5)) {
        return outOfRange("prbs_amplitude_bar", prbsAmplitudeBar, 0.02, 0.5, "bar");
    }
    if (!within(prbsStartFraction, 0.01, 1.0)) {
        return outOfRange("prbs_start_fraction", prbsStartFraction, 0.01, 1, "");
    }
    if (!within(targetSpeedDegPerS, 1.0, 30.0)) {
        return outOfRange("target_speed_deg_per_s", targetSpeedDegPerS, 1, 30, "deg/s");
    }
    if (!within(prbsClockS, 0.004, 0.2)) {
        return outOfRange("prbs_clock_s", prbsClockS, 0.004, 0.2, "s");
    }
    if (!within(moveSpeedDegPerS, 1.0, 30.0)) {
        return outOfRange("move_speed_deg_per_s", moveSpeedDegPerS, 1, 30, "deg/s");
    }
    if (!within(sweepSpeedDegPerS, 0.5, 10.0)) {
        return outOfRange("sweep_speed_deg_per_s", sweepSpeedDegPerS, 0.5, 10, "deg/s");
    }
    if (!within(sweepEndHoldS, 0.0, 10.0)) {
        return outOfRange("sweep_end_hold_s", sweepEndHoldS, 0, 10, "s");
    }
    return {};
}

IdentificationPlan::IdentificationPlan(const IdentificationPlanConfig& config) : m_config(config) {
    if (const std::string error = config.validate(); !error.empty()) {
        throw std::invalid_argument("identification plan: " + error);
    }
    const std::vector<double>& a = m_config.anglesDeg;
    double t = 0.0;
    auto add = [&](IdentificationPhase phase, double duration, double from, double to, int index) {
        m_segments.push_back({phase, t, t + duration, from, to, index});
        t += duration;
    };
    auto moveDuration = [&](double from, double to) {
        return std::max(0.2, 1.5 * std::abs(to - from) / m_config.moveSpeedDegPerS);
    };
    // Start (and end) at the angle nearest 0, where a machine usually rests, so that the
    // session's approach and finishing are short; then the angles below it, then above.
    std::size_t start = 0;
    for (std::size_t i = 1; i < a.size(); ++i) {
        if (std::abs(a[i]) < std::abs(a[start])) {
            start = i;
        }
    }
    m_order.push_back(start);
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (i != start) {
            m_order.push_back(i);
        }
    }
    std::uint64_t state = m_config.seed;
    const auto clocks =
        static_cast<std::size_t>(std::ceil(m_config.excitationS / m_config.prbsClockS));
    m_prbs.resize(a.size());
    double at = a[start];
    for (std::size_t i : m_order) {
        const int index = static_cast<int>(i);
        if (a[i] != at) {
            add(IdentificationPhase::Move, moveDuration(at, a[i]), at, a[i], -1);
            at = a[i];
        }
        add(IdentificationPhase::Settle, m_config.settleS, a[i], a[i], index);
        add(IdentificationPhase::Excite, m_config.excitationS, a[i], a[i], index);
        std::vector<signed char> bits(clocks);
        for (auto& b : bits) {
            b = (splitmix(state) & 1U) != 0U ? 1 : -1;
        }
        m_prbs[i] = std::move(bits);
    }
    const double sweepS = (a.back() - a.front()) / m_config.sweepSpeedDegPerS;
    if (at != a.back()) {
        add(IdentificationPhase::Move, moveDuration(at, a.back()), at, a.back(), -1);
    }
    add(IdentificationPhase::Settle, m_config.sweepEndHoldS, a.back(), a.back(), -1);
    add(IdentificationPhase::SweepDown, sweepS, a.back(), a.front(), -1);
    add(IdentificationPhase::Settle, m_config.sweepEndHoldS, a.front(), a.front(), -1);
    add(IdentificationPhase::SweepUp, sweepS, a.front(), a.back(), -1);
    add(IdentificationPhase::Move, moveDuration(a.back(), a[start]), a.back(), a[start], -1);
    add(IdentificationPhase::Settle, m_config.settleS, a[start], a[start], -1);
    m_durationS = t;
}

double IdentificationPlan::prbsLevel(const IdentificationSegment& segment,
                                     double tS) const noexcept {
    const std::vector<signed char>& bits = m_prbs[static_cast<std::size_t>(segment.angleIndex)];
    // Each bit is a doublet (+level for the first half of its clock, -level for the second):
    // no low-frequency content, so the joint's speed cannot random-walk into the velocity limit.
    const auto half = static_cast<std::size_t>(2.0 * (tS - segment.startS) / m_config.prbsClockS);
    const double sign = half % 2 == 0 ? 1.0 : -1.0;
    return sign * m_config.prbsAmplitudeBar * bits[std::min(half / 2, bits.size() - 1)];
}

IdentificationPoint IdentificationPlan::at(double tS) const noexcept {
    IdentificationPoint p;
    if (!(tS >= 0.0)) {
        tS = 0.0;
    }
    if (tS >= m_durationS) {
        p.setpointDeg = startDeg();
        return p;
    }
    // Few segments (about 20): a linear scan costs less than the bookkeeping of a search.
    for (const IdentificationSegment& s : m_segments) {
        if (tS >= s.endS) {
            continue;
        }
        p.phase = s.phase;
        p.angleIndex = s.angleIndex;
        const double local = tS - s.startS;
        const double length = s.endS - s.startS;
        switch (s.phase) {
            case IdentificationPhase::Move:
                smoothMove(s.fromDeg, s.toDeg, length, local, p.setpointDeg,
                           p.setpointVelocityDegPerS);
                break;
            case IdentificationPhase::SweepDown:
            case IdentificationPhase::SweepUp:
                p.setpointVelocityDegPerS = (s.toDeg - s.fromDeg) / length;
                p.setpointDeg = s.fromDeg + p.setpointVelocityDegPerS * local;
                break;
            case IdentificationPhase::Excite:
                p.setpointDeg = s.fromDeg;
                p.excitationBar = prbsLevel(s, tS);
                break;
            default:
                p.setpointDeg = s.fromDeg;
                break;
        }
        return p;
    }
    return p;
}

const char* identificationPhaseName(IdentificationPhase phase) noexcept {
    switch (phase) {
        case IdentificationPhase::Settle:
            return "settle";
        case IdentificationPhase::Excite:
            return "excite";
        case IdentificationPhase::Move:
            return "move";
        case IdentificationPhase::SweepDown:
            return "sweep_down";
        case IdentificationPhase::SweepUp:
            return "sweep_up";
        case IdentificationPhase::Done:
            return "done";
    }
    return "done";
}

}  // namespace softcpm
