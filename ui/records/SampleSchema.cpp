#include "ui/records/SampleSchema.h"

#include <cassert>

namespace softcpm {

namespace {

constexpr int kLastSessionState = static_cast<int>(SessionState::SafeStop);

using Ch = SampleChannel;
using T = SampleValueType;
using G = SamplePlotGroup;

// One row per channel; only ever add rows at the end (stored blocks count on the order).
// A captureless lambda per accessor keeps the field named once here. Resolutions: the
// sensors' own steps are coarser (angle: 16-bit A/D over 340 deg = 0.0052 deg; pressures:
// 12-bit over 10 bar = 0.0024 bar; docs/plant.md), so nothing a sensor can tell is lost.
constexpr std::array<SampleChannel, static_cast<std::size_t>(SampleChannelId::Count)> kChannels{{
    {"sequence", "", "sequence", "sequence", T::Sequence, 1.0, 0, G::None, 0,
     [](const EngineSample& e) { return static_cast<double>(e.sequence); },
     [](const RecordedSample& s) { return static_cast<double>(s.sequence); },
     [](RecordedSample& s, double v) { s.sequence = static_cast<std::uint64_t>(v); }},
    {"time", "s", "time_s", "time_s", T::Time, 1e-6, 6, G::None, 0,
     [](const EngineSample& e) { return e.loop.timeS; },
     [](const RecordedSample& s) { return s.timeS; },
     [](RecordedSample& s, double v) { s.timeS = v; }},
    {"state", "", "state", "state", T::State, 1.0, 0, G::None, 0,
     [](const EngineSample& e) { return static_cast<double>(static_cast<int>(e.state)); },
     [](const RecordedSample& s) { return static_cast<double>(sessionStateNumber(s.state)); },
     [](RecordedSample& s, double v) { s.state = sessionStateText(static_cast<int>(v)); }},
    {"reference", "deg", "reference_deg", "reference_deg", T::Real, 1e-4, 4, G::Angle, 0,
     [](const EngineSample& e) { return e.loop.referenceDeg; },
     [](const RecordedSample& s) { return s.referenceDeg; },
     [](RecordedSample& s, double v) { s.referenceDeg = v; }},
    {"angle", "deg", "angle_deg", "angle_deg", T::Real, 1e-3, 3, G::Angle, 1,
     [](const EngineSample& e) { return e.loop.angleDeg; },
     [](const RecordedSample& s) { return s.angleDeg; },
     [](RecordedSample& s, double v) { s.angleDeg = v; }},
    {"error", "deg", "error_deg", "error_deg", T::Real, 1e-3, 3, G::Error, 0,
     [](const EngineSample& e) { return e.loop.errorDeg; },
     [](const RecordedSample& s) { return s.errorDeg; },
     [](RecordedSample& s, double v) { s.errorDeg = v; }},
    {"pressure_a", "bar", "pressure_a_bar", "pressure_a_bar", T::Real, 1e-3, 3, G::Pressure, 1,
     [](const EngineSample& e) { return e.loop.pressureABar; },
     [](const RecordedSample& s) { return s.pressureABar; },
     [](RecordedSample& s, double v) { s.pressureABar = v; }},
    {"pressure_b", "bar", "pressure_b_bar", "pressure_b_bar", T::Real, 1e-3, 3, G::Pressure, 3,
     [](const EngineSample& e) { return e.loop.pressureBBar; },
     [](const RecordedSample& s) { return s.pressureBBar; },
     [](RecordedSample& s, double v) { s.pressureBBar = v; }},
    {"command_a", "bar", "command_a_bar", "command_a_bar", T::Real, 1e-3, 3, G::Pressure, 0,
     [](const EngineSample& e) { return e.loop.commandABar; },
     [](const RecordedSample& s) { return s.commandABar; },
     [](RecordedSample& s, double v) { s.commandABar = v; }},
    {"command_b", "bar", "command_b_bar", "command_b_bar", T::Real, 1e-3, 3, G::Pressure, 2,
     [](const EngineSample& e) { return e.loop.commandBBar; },
     [](const RecordedSample& s) { return s.commandBBar; },
     [](RecordedSample& s, double v) { s.commandBBar = v; }},
    {"control", "bar", "control_bar", "control_bar", T::Real, 1e-3, 3, G::Control, 0,
     [](const EngineSample& e) { return e.loop.controlBar; },
     [](const RecordedSample& s) { return s.controlBar; },
     [](RecordedSample& s, double v) { s.controlBar = v; }},
    {"s", "deg/s", "s_deg_per_s", "s_deg_per_s", T::Real, 1e-3, 3, G::Sliding, 0,
     [](const EngineSample& e) { return e.loop.slidingVariable; },
     [](const RecordedSample& s) { return s.slidingVariable; },
     [](RecordedSample& s, double v) { s.slidingVariable = v; }},
    {"f_hat", "deg/s^2", "f_hat_deg_per_s2", "f_hat_deg_per_s2", T::Real, 1e-2, 2, G::FHat, 0,
     [](const EngineSample& e) { return e.loop.fHat; },
     [](const RecordedSample& s) { return s.fHat; },
     [](RecordedSample& s, double v) { s.fHat = v; }},
    {"load", "N m", "load_nm", "load_nm", T::Real, 1e-3, 3, G::None, 0,
     [](const EngineSample& e) { return e.loadTorqueNm; },
     [](const RecordedSample& s) { return s.loadNm; },
     [](RecordedSample& s, double v) { s.loadNm = v; }},
    {"flags", "", "flags", "flags", T::Flags, 1.0, 0, G::None, 0,
     [](const EngineSample& e) { return static_cast<double>(sampleFlagsOf(e)); },
     [](const RecordedSample& s) { return static_cast<double>(s.flags); },
     [](RecordedSample& s, double v) { s.flags = static_cast<std::uint32_t>(v); }},
}};

}  // namespace

std::span<const SampleChannel> sampleChannels() { return kChannels; }

const SampleChannel& sampleChannel(SampleChannelId id) {
    assert(id < SampleChannelId::Count);
    return kChannels[static_cast<std::size_t>(id)];
}

int samplePlotGroupSize(SamplePlotGroup group) {
    int size = 0;
    for (const SampleChannel& c : kChannels) {
        if (c.plotGroup == group) ++size;
    }
    return size;
}

std::uint32_t sampleFlagsOf(const EngineSample& sample) {
    return (sample.controllerActive ? kSampleFlagControllerActive : 0u) |
           (sample.loop.saturated ? kSampleFlagSaturated : 0u);
}

const QByteArray& samplesCsvHeader() {
    static const QByteArray header = [] {
        QByteArray h;
        for (const SampleChannel& c : kChannels) {
            if (!h.isEmpty()) h += ',';
            h.append(c.csvColumn.data(), static_cast<qsizetype>(c.csvColumn.size()));
        }
        return h;
    }();
    return header;
}

namespace {

/// The state names as shared QStrings, so a million samples share eight strings.
const std::array<QString, kLastSessionState + 1>& stateNames() {
    static const std::array<QString, kLastSessionState + 1> names = [] {
        std::array<QString, kLastSessionState + 1> n;
        for (int i = 0; i <= kLastSessionState; ++i) {
            n[static_cast<std::size_t>(i)] =
                QString::fromLatin1(sessionStateName(static_cast<SessionState>(i)));
        }
        return n;
    }();
    return names;
}

}  // namespace

QString sessionStateText(int value) {
    if (value < 0 || value > kLastSessionState) return QStringLiteral("unknown");
    return stateNames()[static_cast<std::size_t>(value)];
}

int sessionStateNumber(QStringView name) {
    for (int i = 0; i <= kLastSessionState; ++i) {
        if (stateNames()[static_cast<std::size_t>(i)] == name) return i;
    }
    return -1;
}

QStringList sessionStateTexts() {
    QStringList all;
    for (const QString& name : stateNames()) all << name;
    return all;
}

}  // namespace softcpm
