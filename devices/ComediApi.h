#pragma once
/// @file ComediApi.h
/// The few libcomedi calls the Comedi backend needs, behind an interface, so that everything
/// above them (channel checks, unit conversion, calibration, safe outputs) is tested against a
/// fake without a DAQ card. LibComediApi is the only code that includes <comedilib.h>.

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>

// libcomedi's opaque device handle (comedi_t is a typedef of it); declared here so that this
// header does not pull <comedilib.h> into every user.
struct comedi_t_struct;

namespace softcpm {

/// Subdevice kinds, with the numeric values of libcomedi's enum comedi_subdevice_type.
enum class ComediSubdeviceType : int {
    Unused = 0,
    AnalogInput = 1,
    AnalogOutput = 2,
    DigitalInput = 3,
    DigitalOutput = 4,
    DigitalInputOutput = 5,
    Counter = 6,
    Timer = 7,
    Memory = 8,
    Calibration = 9,
    Processor = 10,
    Serial = 11,
    Pwm = 12,
};

/// Analog reference of a channel, with the values of libcomedi's AREF_GROUND/COMMON/DIFF.
enum class ComediAref : unsigned { Ground = 0, Common = 1, Differential = 2 };

/// Human-readable name of a subdevice type for messages ("analog input"). Any thread.
const char* comediSubdeviceTypeName(ComediSubdeviceType type) noexcept;
/// File spelling of an analog reference ("ground", "common", "diff"). Any thread.
const char* comediArefName(ComediAref aref) noexcept;

/// One range of a channel. Plain data.
struct ComediRange {
    double min = 0.0;
    double max = 0.0;
    bool volts = true;  ///< false for current (mA) or other units: refused by the backend
};

/// Counts -> volts, linear over the range (counts 0 = min, maxData = max). Unlike
/// comedi_to_phys() it never returns NaN at the rails: a railed input still has a value the
/// supervisor can judge. maxData must be > 0. Control thread.
inline double countsToVolts(std::uint32_t counts, const ComediRange& range,
                            std::uint32_t maxData) noexcept {
    return range.min +
           (range.max - range.min) * static_cast<double>(counts) / static_cast<double>(maxData);
}

/// Volts -> counts, clamped to the range and rounded to the nearest count (as
/// comedi_from_phys()). NaN gives the range minimum. Control thread.
inline std::uint32_t voltsToCounts(double volts, const ComediRange& range,
                                   std::uint32_t maxData) noexcept {
    if (!(volts > range.min)) {
        return 0;
    }
    if (volts >= range.max) {
        return maxData;
    }
    const double s = (volts - range.min) / (range.max - range.min) * static_cast<double>(maxData);
    const double rounded = std::floor(s + 0.5);
    return rounded >= static_cast<double>(maxData) ? maxData : static_cast<std::uint32_t>(rounded);
}

/// One instruction of a control tick's list: the part of comedi_insn the backend uses.
/// Plain data.
struct ComediInstruction {
    enum class Kind : std::uint8_t { ReadAnalog, WriteAnalog, ReadDigital, WriteDigital };
    Kind kind = Kind::ReadAnalog;
    unsigned subdevice = 0;
    unsigned channel = 0;
    unsigned range = 0;                    ///< analog only
    ComediAref aref = ComediAref::Ground;  ///< analog only
    unsigned settleNs = 0;                 ///< ReadAnalog: multiplexer settling before converting
    std::uint32_t value = 0;               ///< counts or bit written; counts or bit read
};

/// The libcomedi calls of the backend. One device at a time per instance. Setup calls are made
/// off the loop; readAnalog/writeAnalog/readDigital from the control thread, and an
/// implementation must keep them free of allocation, locks and exceptions. Not thread-safe:
/// one thread at a time.
class ComediApi {
public:
    virtual ~ComediApi() = default;

    /// Opens a device file (/dev/comedi0). False on failure; lastError() says why. Off the loop.
    virtual bool open(const std::string& deviceFile) = 0;
    /// Closes the device if open. Off the loop.
    virtual void close() noexcept = 0;
    virtual bool isOpen() const noexcept = 0;

    /// Driver and board name ("ni_pcimio", "pci-6221"), empty when unknown. Off the loop.
    virtual std::string boardName() = 0;
    /// Number of subdevices, -1 on error. Off the loop.
    virtual int subdeviceCount() = 0;
    /// Type of a subdevice; false on error. Off the loop.
    virtual bool subdeviceType(unsigned subdevice, ComediSubdeviceType& type) = 0;
    /// Bit (1 << aref) set for each analog reference the subdevice supports; 0 when the driver
    /// does not say (then no check is possible). Off the loop.
    virtual unsigned supportedArefs(unsigned subdevice) = 0;
    /// Number of channels, -1 on error. Off the loop.
    virtual int channelCount(unsigned subdevice) = 0;
    /// Number of ranges of a channel, -1 on error. Off the loop.
    virtual int rangeCount(unsigned subdevice, unsigned channel) = 0;
    /// One range of a channel; false on error. Off the loop.
    virtual bool range(unsigned subdevice, unsigned channel, unsigned rangeIndex,
                       ComediRange& out) = 0;
    /// Largest raw value of a channel (65535 for 16 bits), 0 on error. Off the loop.
    virtual std::uint32_t maxData(unsigned subdevice, unsigned channel) = 0;
    /// Makes a channel of a digital input/output subdevice an input. Off the loop.
    virtual bool configureDigitalInput(unsigned subdevice, unsigned channel) = 0;
    /// Makes a channel of a digital input/output subdevice an output (the heartbeat). Off the
    /// loop.
    virtual bool configureDigitalOutput(unsigned subdevice, unsigned channel) = 0;

    /// The most instructions runInstructions() takes.
    static constexpr int kMaxInstructions = 8;
    /// Runs @p count (1..kMaxInstructions) instructions in order in one comedi_do_insnlist call:
    /// one ioctl, and on a USB card one round trip, for all of a tick's reads and writes. Like
    /// the kernel, stops at the first instruction that fails. True when all ran; reads fill
    /// their value. Control thread: no allocation.
    virtual bool runInstructions(ComediInstruction* list, int count) noexcept = 0;

    /// One analog sample. @p settleNs > 0 lets the multiplexer settle after switching to the
    /// channel before converting (comedi_data_read_delayed). Control thread.
    virtual bool readAnalog(unsigned subdevice, unsigned channel, unsigned rangeIndex,
                            ComediAref aref, unsigned settleNs, std::uint32_t& counts) noexcept = 0;
    /// One analog output value. Control thread.
    virtual bool writeAnalog(unsigned subdevice, unsigned channel, unsigned rangeIndex,
                             ComediAref aref, std::uint32_t counts) noexcept = 0;
    /// One digital input bit. Control thread.
    virtual bool readDigital(unsigned subdevice, unsigned channel, bool& bit) noexcept = 0;

    /// Why the last failed call failed ("No such device"). Off the loop (builds a string).
    virtual std::string lastError() const = 0;
    /// The same words without building a string: a static or member text, valid until the
    /// next call. Control thread (no allocation).
    virtual const char* lastErrorText() const noexcept = 0;
    /// libcomedi's error number of the last failure, 0 when unknown or the failure was ours.
    /// Control thread.
    virtual int lastErrorNumber() const noexcept = 0;
};

/// ComediApi over the real libcomedi. Same threading rules as ComediApi.
class LibComediApi final : public ComediApi {
public:
    LibComediApi();
    ~LibComediApi() override;
    LibComediApi(const LibComediApi&) = delete;
    LibComediApi& operator=(const LibComediApi&) = delete;

    bool open(const std::string& deviceFile) override;
    void close() noexcept override;
    bool isOpen() const noexcept override { return m_device != nullptr; }
    std::string boardName() override;
    int subdeviceCount() override;
    bool subdeviceType(unsigned subdevice, ComediSubdeviceType& type) override;
    unsigned supportedArefs(unsigned subdevice) override;
    int channelCount(unsigned subdevice) override;
    int rangeCount(unsigned subdevice, unsigned channel) override;
    bool range(unsigned subdevice, unsigned channel, unsigned rangeIndex,
               ComediRange& out) override;
    std::uint32_t maxData(unsigned subdevice, unsigned channel) override;
    bool configureDigitalInput(unsigned subdevice, unsigned channel) override;
    bool configureDigitalOutput(unsigned subdevice, unsigned channel) override;
    bool runInstructions(ComediInstruction* list, int count) noexcept override;
    bool readAnalog(unsigned subdevice, unsigned channel, unsigned rangeIndex, ComediAref aref,
                    unsigned settleNs, std::uint32_t& counts) noexcept override;
    bool writeAnalog(unsigned subdevice, unsigned channel, unsigned rangeIndex, ComediAref aref,
                     std::uint32_t counts) noexcept override;
    bool readDigital(unsigned subdevice, unsigned channel, bool& bit) noexcept override;
    std::string lastError() const override;
    const char* lastErrorText() const noexcept override;
    int lastErrorNumber() const noexcept override { return m_ownError != nullptr ? 0 : m_errno; }

private:
    bool configureDigital(unsigned subdevice, unsigned channel, bool output);

    comedi_t_struct* m_device = nullptr;
    /// comedi_insn storage for runInstructions() (comedilib types stay out of this header),
    /// allocated once at construction so the loop never allocates.
    struct InstructionStorage;
    std::unique_ptr<InstructionStorage> m_storage;
    /// libcomedi's error number after the last failure (0 = none): kept here because its own
    /// comedi_errno() is process-wide and later calls may overwrite it.
    int m_errno = 0;
    /// Set instead of m_errno when the failure was ours (e.g. "not open").
    const char* m_ownError = nullptr;
};

}  // namespace softcpm
