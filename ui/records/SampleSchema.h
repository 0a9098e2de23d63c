#pragma once
/// @file SampleSchema.h
/// The one description of a recorded 1 kHz sample: which channels it has, in which order,
/// with which unit, CSV column, database column, plot group, flag bits and resolution. The
/// recorder's binding, the CSV writer and importer, the database read, the plots, the replay
/// window and the PDF report all walk sampleChannels() instead of naming the fields again;
/// tests/test_sample_schema.cpp checks each of them against it.
///
/// Adding a channel: one row at the end of sampleChannels() (SampleSchema.cpp) and the field in
/// RecordedSample. Blocks stored before it decode with it NaN (or 0); a migration is needed
/// only to fill it in old blocks.
///
/// Everything here is constant data and pure functions: any thread.

#include <QByteArray>
#include <QString>
#include <QStringList>
#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "core/EngineSample.h"

namespace softcpm {

/// The bits of the flags channel, named only here.
enum SampleFlag : std::uint32_t {
    kSampleFlagControllerActive = 1u << 0,
    kSampleFlagSaturated = 1u << 1,
};

struct SampleFlagBit {
    std::uint32_t bit;
    std::string_view name;  ///< "controller_active"
};

/// Every flag bit with its name, lowest bit first.
inline constexpr std::array<SampleFlagBit, 2> kSampleFlagBits{{
    {kSampleFlagControllerActive, "controller_active"},
    {kSampleFlagSaturated, "saturated"},
}};

/// All defined flag bits together (the largest value the flags channel may hold).
constexpr std::uint32_t sampleFlagsMask() {
    std::uint32_t mask = 0;
    for (const SampleFlagBit& f : kSampleFlagBits) mask |= f.bit;
    return mask;
}

/// One recorded sample as read back (the columns of samples.csv, in sampleChannels() order).
struct RecordedSample {
    std::uint64_t sequence = 0;
    double timeS = 0.0;
    QString state;  ///< sessionStateName()
    double referenceDeg = 0.0, angleDeg = 0.0, errorDeg = 0.0;
    double pressureABar = 0.0, pressureBBar = 0.0, commandABar = 0.0, commandBBar = 0.0;
    double controlBar = 0.0, slidingVariable = 0.0, fHat = 0.0, loadNm = 0.0;
    std::uint32_t flags = 0;  ///< SampleFlag bits
};

/// How a channel's value is kept; decides its SQL binding, CSV text and parsing.
enum class SampleValueType {
    Sequence,  ///< the engine's tick index: whole number >= 0, strictly increasing
    Time,      ///< seconds since the session started, finite, >= 0, never going back
    State,     ///< SessionState: its number in the database, its name in CSV
    Real,      ///< a measurement or controller value; NaN/inf (a sensor fault) is SQL NULL
    Flags,     ///< SampleFlag bits
};

/// Which live/replay/report plot shows a channel.
enum class SamplePlotGroup { None, Angle, Error, Pressure, Control, Sliding, FHat };

/// One channel of the sample.
struct SampleChannel {
    std::string_view name;       ///< short name ("angle")
    std::string_view unit;       ///< SI-style unit text ("deg", "bar"); empty when none
    std::string_view csvColumn;  ///< samples.csv header
    std::string_view dbColumn;   ///< its column in schema 2's row table (the migration reads it)
    SampleValueType type;
    /// The step the value is kept at (> 0): the recorded value and what is read back differ
    /// by at most half of it.
    double resolution;
    /// Decimals in CSV (fixed notation); -1: 6 significant digits (general notation).
    int csvDecimals;
    SamplePlotGroup plotGroup;
    int plotSlot;                               ///< curve index within its plot group
    double (*fromEngine)(const EngineSample&);  ///< the value as the engine produced it
    double (*get)(const RecordedSample&);       ///< the value in a read-back sample
    void (*set)(RecordedSample&, double);       ///< stores a read-back value
};

/// Every channel, in CSV column order.
/// Stored blocks keep the channels in this order (SampleBlockCodec.h).
std::span<const SampleChannel> sampleChannels();

/// Indexes into sampleChannels(), for the few places that need one channel by name.
enum class SampleChannelId : std::size_t {
    Sequence,
    Time,
    State,
    Reference,
    Angle,
    Error,
    PressureA,
    PressureB,
    CommandA,
    CommandB,
    Control,
    SlidingVariable,
    FHat,
    Load,
    Flags,
    Count
};

/// The channel @p id. Any thread.
const SampleChannel& sampleChannel(SampleChannelId id);

/// How many channels plotGroup @p group has (its curve count). Any thread.
int samplePlotGroupSize(SamplePlotGroup group);

/// The flags of an engine tick (SampleFlag bits). Any thread.
std::uint32_t sampleFlagsOf(const EngineSample& sample);

/// The samples.csv header line (no line end), from the channels' csvColumns.
const QByteArray& samplesCsvHeader();

/// The name of SessionState @p value as a shared string ("unknown" when out of range).
QString sessionStateText(int value);
/// The number of the state named @p name, or -1.
int sessionStateNumber(QStringView name);
/// Every state name, for messages.
QStringList sessionStateTexts();

}  // namespace softcpm
