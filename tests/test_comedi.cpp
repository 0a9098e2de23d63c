// Unit tests of the Comedi backend against a fake card (no DAQ hardware on the test machine),
// and of LibComediApi where it can be exercised without one (a device that does not exist).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include "devices/ComediApi.h"
#include "devices/ComediJointDevice.h"

using namespace softcpm;

// --- a tiny allocation counter ---------------------------------------------------------------
// Replaces the global operator new of this test executable so that read()/write() can be
// shown not to allocate. (Local rather than tests/AllocationCounter.cpp so test_comedi needs
// no CMake change; do not add AllocationCounter.cpp to this target as well.)
namespace {
thread_local bool t_countAllocations = false;
thread_local std::size_t t_allocations = 0;
}  // namespace

void* operator new(std::size_t size) {
    if (t_countAllocations) {
        ++t_allocations;
    }
    void* p = std::malloc(size == 0 ? 1 : size);
    if (p == nullptr) {
        throw std::bad_alloc();
    }
    return p;
}
// GCC pairs the inlined malloc() above with these free()s and warns of a mismatch it made up.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace {

/// Counts this thread's allocations while alive.
class CountAllocations {
public:
    CountAllocations() : m_start(t_allocations) { t_countAllocations = true; }
    ~CountAllocations() { t_countAllocations = false; }
    std::size_t count() const { return t_allocations - m_start; }

private:
    std::size_t m_start;
};

// --- the fake card ---------------------------------------------------------------------------

constexpr std::uint32_t k16Bit = 65535;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct FakeSubdevice {
    ComediSubdeviceType type = ComediSubdeviceType::Unused;
    int channels = 0;
    std::vector<ComediRange> ranges;
    std::uint32_t maxData = 1;
    unsigned arefs = 0;  ///< as ComediApi::supportedArefs
};

/// State of the fake card, owned by the test and shared with the FakeComediApi it gives the
/// device, so the test can set readings and inspect writes while the device owns the API.
struct FakeCard {
    static constexpr std::size_t kChannels = 64;
    static constexpr std::size_t kMaxWrites = 1 << 16;

    struct Write {
        unsigned subdevice, channel, range;
        ComediAref aref;
        std::uint32_t counts;
    };

    // What the card is.
    std::vector<FakeSubdevice> subdevices;
    std::string boardName = "fake-6221 (fake_pcimio)";

    // What it does.
    bool failOpen = false;
    bool failSubdeviceCount = false;
    bool failAnalogReads = false;
    int failAnalogReadChannel = -1;  ///< fail reads of this channel only
    bool failDigitalReads = false;
    bool failWrites = false;
    int failWriteChannel = -1;  ///< fail writes to this channel only
    bool failDioConfig = false;
    int errorNumber = 0;  ///< what lastErrorNumber() reports
    std::string error = "No such file or directory";

    // Inputs, per subdevice and channel.
    std::array<std::array<std::uint32_t, kChannels>, 8> counts{};
    std::array<std::array<bool, kChannels>, 8> bits{};

    // What happened.
    bool open = false;
    std::string openedFile;
    int opens = 0;
    int closes = 0;
    int analogReads = 0;
    int digitalReads = 0;
    unsigned lastReadRange = 99;
    ComediAref lastReadAref = ComediAref::Ground;
    unsigned lastReadSettleNs = 99;
    std::vector<std::pair<unsigned, unsigned>> dioInputs;
    std::vector<std::pair<unsigned, unsigned>> dioOutputs;
    int instructionLists = 0;  ///< runInstructions() calls: comedi_do_insnlist on a real card
    int digitalWrites = 0;
    std::array<Write, kMaxWrites> writes{};  // fixed: recording must not allocate
    std::size_t writeCount = 0;

    /// A typical multifunction card: 16-bit AI with 8 channels, 16-bit AO with 2, DIO, DI,
    /// and a counter.
    FakeCard() {
        subdevices = {
            {ComediSubdeviceType::AnalogInput,
             8,
             {{0.0, 10.0, true}, {-10.0, 10.0, true}, {0.0, 5.0, true}, {4.0, 20.0, false}},
             k16Bit,
             (1u << 0) | (1u << 1) | (1u << 2)},
            {ComediSubdeviceType::AnalogOutput,
             2,
             {{0.0, 10.0, true}, {-10.0, 10.0, true}, {0.0, 5.0, true}},
             k16Bit,
             1u << 0},
            {ComediSubdeviceType::DigitalInputOutput, 8, {{0.0, 1.0, true}}, 1, 0},
            {ComediSubdeviceType::DigitalInput, 4, {{0.0, 1.0, true}}, 1, 0},
            {ComediSubdeviceType::Counter, 2, {{0.0, 1.0, true}}, 0xffffff, 0},
        };
    }

    std::vector<Write> writesTo(unsigned subdevice, unsigned channel) const {
        std::vector<Write> out;
        for (std::size_t i = 0; i < writeCount; ++i) {
            if (writes[i].subdevice == subdevice && writes[i].channel == channel) {
                out.push_back(writes[i]);
            }
        }
        return out;
    }
    std::uint32_t lastCounts(unsigned subdevice, unsigned channel) const {
        const auto w = writesTo(subdevice, channel);
        return w.empty() ? 0xdeadbeef : w.back().counts;
    }
};

class FakeComediApi final : public ComediApi {
public:
    explicit FakeComediApi(FakeCard& card) : m_card(card) {}

    bool open(const std::string& deviceFile) override {
        ++m_card.opens;
        if (m_card.failOpen) {
            return false;
        }
        m_card.open = true;
        m_card.openedFile = deviceFile;
        return true;
    }
    void close() noexcept override {
        if (m_card.open) {
            ++m_card.closes;
        }
        m_card.open = false;
    }
    bool isOpen() const noexcept override { return m_card.open; }
    std::string boardName() override { return m_card.boardName; }
    int subdeviceCount() override {
        return m_card.open && !m_card.failSubdeviceCount
                   ? static_cast<int>(m_card.subdevices.size())
                   : -1;
    }
    bool subdeviceType(unsigned s, ComediSubdeviceType& type) override {
        if (!valid(s)) {
            return false;
        }
        type = m_card.subdevices[s].type;
        return true;
    }
    unsigned supportedArefs(unsigned s) override {
        return valid(s) ? m_card.subdevices[s].arefs : 0;
    }
    int channelCount(unsigned s) override { return valid(s) ? m_card.subdevices[s].channels : -1; }
    int rangeCount(unsigned s, unsigned c) override {
        return valid(s, c) ? static_cast<int>(m_card.subdevices[s].ranges.size()) : -1;
    }
    bool range(unsigned s, unsigned c, unsigned r, ComediRange& out) override {
        if (!valid(s, c) || r >= m_card.subdevices[s].ranges.size()) {
            return false;
        }
        out = m_card.subdevices[s].ranges[r];
        return true;
    }
    std::uint32_t maxData(unsigned s, unsigned c) override {
        return valid(s, c) ? m_card.subdevices[s].maxData : 0;
    }
    bool configureDigitalInput(unsigned s, unsigned c) override {
        if (!valid(s, c) || m_card.failDioConfig ||
            m_card.subdevices[s].type != ComediSubdeviceType::DigitalInputOutput) {
            return false;
        }
        m_card.dioInputs.emplace_back(s, c);
        return true;
    }
    bool configureDigitalOutput(unsigned s, unsigned c) override {
        if (!valid(s, c) || m_card.failDioConfig ||
            m_card.subdevices[s].type != ComediSubdeviceType::DigitalInputOutput) {
            return false;
        }
        m_card.dioOutputs.emplace_back(s, c);
        return true;
    }
    /// As the kernel runs a list: in order, stopping at the first failing instruction.
    bool runInstructions(ComediInstruction* list, int count) noexcept override {
        ++m_card.instructionLists;
        if (count < 1 || count > kMaxInstructions) {
            return false;
        }
        for (int i = 0; i < count; ++i) {
            ComediInstruction& in = list[i];
            bool ok = false;
            switch (in.kind) {
                case ComediInstruction::Kind::ReadAnalog:
                    ok = readAnalog(in.subdevice, in.channel, in.range, in.aref, in.settleNs,
                                    in.value);
                    break;
                case ComediInstruction::Kind::WriteAnalog:
                    ok = writeAnalog(in.subdevice, in.channel, in.range, in.aref, in.value);
                    break;
                case ComediInstruction::Kind::ReadDigital: {
                    bool bit = false;
                    ok = readDigital(in.subdevice, in.channel, bit);
                    in.value = bit ? 1u : 0u;
                    break;
                }
                case ComediInstruction::Kind::WriteDigital:
                    ok = valid(in.subdevice, in.channel) && !m_card.failWrites;
                    if (ok) {
                        m_card.bits[in.subdevice][in.channel] = in.value != 0;
                        ++m_card.digitalWrites;
                    }
                    break;
            }
            if (!ok) {
                return false;
            }
        }
        return true;
    }
    bool readAnalog(unsigned s, unsigned c, unsigned r, ComediAref aref, unsigned settleNs,
                    std::uint32_t& counts) noexcept override {
        ++m_card.analogReads;
        if (!valid(s, c) || m_card.failAnalogReads ||
            static_cast<int>(c) == m_card.failAnalogReadChannel ||
            m_card.subdevices[s].type != ComediSubdeviceType::AnalogInput) {
            return false;
        }
        m_card.lastReadRange = r;
        m_card.lastReadAref = aref;
        m_card.lastReadSettleNs = settleNs;
        counts = m_card.counts[s][c];
        return true;
    }
    bool writeAnalog(unsigned s, unsigned c, unsigned r, ComediAref aref,
                     std::uint32_t counts) noexcept override {
        if (!valid(s, c) || m_card.failWrites || static_cast<int>(c) == m_card.failWriteChannel ||
            m_card.subdevices[s].type != ComediSubdeviceType::AnalogOutput ||
            counts > m_card.subdevices[s].maxData) {
            return false;
        }
        if (m_card.writeCount < FakeCard::kMaxWrites) {
            m_card.writes[m_card.writeCount++] = {s, c, r, aref, counts};
        }
        return true;
    }
    bool readDigital(unsigned s, unsigned c, bool& bit) noexcept override {
        ++m_card.digitalReads;
        if (!valid(s, c) || m_card.failDigitalReads) {
            return false;
        }
        bit = m_card.bits[s][c];
        return true;
    }
    std::string lastError() const override { return m_card.error; }
    const char* lastErrorText() const noexcept override { return m_card.error.c_str(); }
    int lastErrorNumber() const noexcept override { return m_card.errorNumber; }

private:
    bool valid(unsigned s) const noexcept { return m_card.open && s < m_card.subdevices.size(); }
    bool valid(unsigned s, unsigned c) const noexcept {
        return valid(s) && static_cast<int>(c) < m_card.subdevices[s].channels &&
               c < FakeCard::kChannels;
    }

    FakeCard& m_card;
};

// --- helpers ---------------------------------------------------------------------------------

/// The wiring of the tests: AI 0 (channels 0..2), AO 1 (channels 0, 1), stop button on DIO 2
/// channel 3, 0..10 V ranges.
ComediDeviceConfig wiredConfig() {
    ComediDeviceConfig c;
    c.analogInputSubdevice = 0;
    c.analogOutputSubdevice = 1;
    c.digitalInputSubdevice = 2;
    c.stopButtonChannel = 3;
    return c;
}

/// Counts of a 16-bit 0..10 V output for @p volts, computed independently of the backend.
std::uint32_t expectedCounts(double volts) {
    return static_cast<std::uint32_t>(std::lround(volts / 10.0 * 65535.0));
}

class ComediDeviceTest : public ::testing::Test {
protected:
    void SetUp() override {
        // Button not pressed: an active-low button reads 1 when released.
        card.bits[2][3] = true;
    }

    ComediJointDevice& make(const ComediDeviceConfig& config = wiredConfig()) {
        device = std::make_unique<ComediJointDevice>(config, std::make_unique<FakeComediApi>(card));
        return *device;
    }

    /// configure + activate; "" on success, else the message.
    std::string start(const ComediDeviceConfig& config = wiredConfig()) {
        ComediJointDevice& d = make(config);
        std::string error;
        if (!d.configure(&error) || !d.activate(&error)) {
            return error.empty() ? "(failed without a message)" : error;
        }
        return {};
    }

    /// Message of configure() for @p config ("" when it succeeds).
    std::string configureError(const ComediDeviceConfig& config) {
        std::string error;
        return make(config).configure(&error) ? std::string() : error;
    }

    FakeCard card;
    std::unique_ptr<ComediJointDevice> device;  // after card: destroyed first
};

#define EXPECT_CONTAINS(text, part) \
    EXPECT_NE(std::string(text).find(part), std::string::npos) << "message: " << (text)

}  // namespace

// --- conversions -----------------------------------------------------------------------------

TEST(ComediConversion, CountsToVoltsOver16Bit0To10V) {
    const ComediRange r{0.0, 10.0, true};
    EXPECT_DOUBLE_EQ(countsToVolts(0, r, k16Bit), 0.0);
    EXPECT_DOUBLE_EQ(countsToVolts(k16Bit, r, k16Bit), 10.0);
    EXPECT_DOUBLE_EQ(countsToVolts(13107, r, k16Bit), 2.0);  // 65535 / 5
    EXPECT_DOUBLE_EQ(countsToVolts(32768, r, k16Bit), 10.0 * 32768.0 / 65535.0);
    const ComediRange bipolar{-10.0, 10.0, true};
    EXPECT_DOUBLE_EQ(countsToVolts(0, bipolar, k16Bit), -10.0);
    EXPECT_DOUBLE_EQ(countsToVolts(k16Bit, bipolar, k16Bit), 10.0);
}

TEST(ComediConversion, VoltsToCountsRoundsAndClamps) {
    const ComediRange r{0.0, 10.0, true};
    EXPECT_EQ(voltsToCounts(0.0, r, k16Bit), 0u);
    EXPECT_EQ(voltsToCounts(10.0, r, k16Bit), k16Bit);
    EXPECT_EQ(voltsToCounts(2.0, r, k16Bit), 13107u);
    EXPECT_EQ(voltsToCounts(4.9, r, k16Bit), 32112u);         // 32112.15
    EXPECT_EQ(voltsToCounts(5.0, r, k16Bit), 32768u);         // 32767.5 rounds up
    EXPECT_EQ(voltsToCounts(-3.0, r, k16Bit), 0u);            // below the range
    EXPECT_EQ(voltsToCounts(12.0, r, k16Bit), k16Bit);        // above the range
    EXPECT_EQ(voltsToCounts(kNaN, r, k16Bit), 0u);            // never garbage
    EXPECT_EQ(voltsToCounts(9.99999999, r, k16Bit), k16Bit);  // rounding cannot exceed maxdata
    for (std::uint32_t counts : {0u, 1u, 13107u, 32767u, 32768u, 65534u, k16Bit}) {
        EXPECT_EQ(voltsToCounts(countsToVolts(counts, r, k16Bit), r, k16Bit), counts);
    }
}

// --- configure -------------------------------------------------------------------------------

TEST_F(ComediDeviceTest, DefaultAndWiredConfigurationsAreValid) {
    EXPECT_EQ(ComediJointDevice::validate(ComediDeviceConfig{}), "");
    EXPECT_EQ(ComediJointDevice::validate(wiredConfig()), "");
    EXPECT_EQ(configureError(wiredConfig()), "");
    EXPECT_EQ(card.opens, 0) << "configure() opens nothing";
}

TEST_F(ComediDeviceTest, ConfigureNamesTheFieldAndItsRange) {
    struct Case {
        void (*edit)(ComediDeviceConfig&);
        const char* expected;
    };
    const Case cases[] = {
        {[](ComediDeviceConfig& c) { c.deviceFile = ""; }, "device must be the absolute path"},
        {[](ComediDeviceConfig& c) { c.deviceFile = "comedi0"; }, "e.g. /dev/comedi0"},
        {[](ComediDeviceConfig& c) { c.analogInputSubdevice = -1; },
         "analog_input_subdevice -1 is out of range (0..31)"},
        {[](ComediDeviceConfig& c) { c.analogOutputSubdevice = 32; },
         "analog_output_subdevice 32 is out of range (0..31)"},
        {[](ComediDeviceConfig& c) { c.digitalInputSubdevice = -2; },
         "digital_input_subdevice -2 is out of range (-1 = no stop button, or 0..31)"},
        {[](ComediDeviceConfig& c) { c.analogOutputSubdevice = 0; },
         "analog_output_subdevice 0 is the same subdevice as analog_input_subdevice"},
        {[](ComediDeviceConfig& c) { c.angleChannel = 300; },
         "angle_channel 300 is out of range (0..255)"},
        {[](ComediDeviceConfig& c) { c.stopButtonChannel = -1; },
         "stop_button_channel -1 is out of range (0..255)"},
        {[](ComediDeviceConfig& c) { c.pressureAChannel = c.angleChannel; },
         "pressure_a_channel 0 is the same channel as angle_channel"},
        {[](ComediDeviceConfig& c) { c.pressureBChannel = c.pressureAChannel; },
         "pressure_b_channel 1 is the same channel as pressure_a_channel"},
        {[](ComediDeviceConfig& c) { c.valveBChannel = c.valveAChannel; },
         "valve_b_channel 0 is the same channel as valve_a_channel"},
        {[](ComediDeviceConfig& c) { c.outputRange = 64; },
         "output_range 64 is out of range (0..63)"},
        {[](ComediDeviceConfig& c) { c.aref = static_cast<ComediAref>(7); },
         "aref must be one of ground, common, diff"},
        {[](ComediDeviceConfig& c) { c.inputSettleNs = 100000; },
         "input_settle_ns 100000 is out of range (0..50000 ns)"},
        {[](ComediDeviceConfig& c) { c.safePressureBar = kNaN; },
         "safe_pressure_bar must be between 0 and 10 bar (got nan)"},
        {[](ComediDeviceConfig& c) { c.safePressureBar = -0.5; },
         "safe_pressure_bar must be between 0 and 10 bar (got -0.5)"},
        {[](ComediDeviceConfig& c) { c.calibration.valveA.gain = 0.0; },
         "calibration.valve_a.gain must not be 0"},
        {[](ComediDeviceConfig& c) { c.calibration.angle.offset = kNaN; },
         "calibration.angle must have a finite gain and offset"},
    };
    for (const Case& k : cases) {
        ComediDeviceConfig c = wiredConfig();
        k.edit(c);
        const std::string error = configureError(c);
        EXPECT_CONTAINS(error, k.expected);
        EXPECT_EQ(ComediJointDevice::validate(c), error);
    }
}

TEST_F(ComediDeviceTest, LifecycleOrderIsEnforced) {
    ComediJointDevice& d = make();
    std::string error;
    EXPECT_FALSE(d.activate(&error));
    EXPECT_CONTAINS(error, "activate() before configure()");
    JointReading r;
    EXPECT_FALSE(d.read(r));
    EXPECT_FALSE(d.write(JointCommand{1.0, 1.0}));
    ASSERT_TRUE(d.configure(&error)) << error;
    ASSERT_TRUE(d.activate(&error)) << error;
    EXPECT_FALSE(d.activate(&error));
    EXPECT_CONTAINS(error, "already active");
    EXPECT_FALSE(d.configure(&error));
    EXPECT_CONTAINS(error, "while active");
    EXPECT_EQ(d.name(), "COMEDI /dev/comedi0");
    EXPECT_FALSE(d.isSimulation());
    EXPECT_EQ(d.boardName(), "fake-6221 (fake_pcimio)");
}

// --- activate --------------------------------------------------------------------------------

TEST_F(ComediDeviceTest, ActivateFailsCleanlyWhenTheDeviceDoesNotOpen) {
    card.failOpen = true;
    ComediDeviceConfig c = wiredConfig();
    c.deviceFile = "/dev/comedi3";
    const std::string error = start(c);
    EXPECT_CONTAINS(error, "cannot open /dev/comedi3: No such file or directory");
    EXPECT_CONTAINS(error, "docs/comedi.md");
    EXPECT_FALSE(device->isActive());
    JointReading r;
    EXPECT_FALSE(device->read(r));
    EXPECT_EQ(card.writeCount, 0u);
}

TEST_F(ComediDeviceTest, ActivateNamesAMissingSubdevice) {
    ComediDeviceConfig c = wiredConfig();
    c.analogOutputSubdevice = 5;
    EXPECT_CONTAINS(start(c),
                    "/dev/comedi0 has 5 subdevices; analog_output_subdevice 5 is out of range "
                    "(0..4)");
    EXPECT_FALSE(card.open) << "a failed activate() closes the card";
    EXPECT_EQ(card.closes, 1);
    EXPECT_EQ(card.writeCount, 0u);
}

TEST_F(ComediDeviceTest, ActivateRefusesASubdeviceOfTheWrongType) {
    ComediDeviceConfig c = wiredConfig();
    c.analogOutputSubdevice = 2;
    c.digitalInputSubdevice = 3;
    EXPECT_CONTAINS(start(c),
                    "subdevice 2 is of type digital input/output, not analog output "
                    "(analog_output_subdevice)");
    c = wiredConfig();
    c.digitalInputSubdevice = 4;
    EXPECT_CONTAINS(start(c),
                    "subdevice 4 is of type counter, not digital input or digital "
                    "input/output (digital_input_subdevice)");
    EXPECT_FALSE(card.open);
}

TEST_F(ComediDeviceTest, ActivateNamesAMissingChannel) {
    ComediDeviceConfig c = wiredConfig();
    c.angleChannel = 9;
    EXPECT_CONTAINS(start(c), "subdevice 0 has 8 channels; angle_channel 9 is out of range (0..7)");
    c = wiredConfig();
    c.valveBChannel = 2;
    EXPECT_CONTAINS(start(c),
                    "subdevice 1 has 2 channels; valve_b_channel 2 is out of range (0..1)");
    c = wiredConfig();
    c.stopButtonChannel = 8;
    EXPECT_CONTAINS(start(c),
                    "subdevice 2 has 8 channels; stop_button_channel 8 is out of range (0..7)");
    EXPECT_FALSE(card.open);
    EXPECT_EQ(card.writeCount, 0u);
}

TEST_F(ComediDeviceTest, ActivateNamesAMissingOrUnusableRange) {
    ComediDeviceConfig c = wiredConfig();
    c.inputRange = 7;
    EXPECT_CONTAINS(start(c),
                    "subdevice 0 channel 0 has 4 ranges; input_range 7 is out of range (0..3)");
    c.inputRange = 3;
    EXPECT_CONTAINS(start(c), "input_range 3 of subdevice 0 channel 0 is not a voltage range");
    c = wiredConfig();
    c.outputRange = 3;
    EXPECT_CONTAINS(start(c),
                    "subdevice 1 channel 0 has 3 ranges; output_range 3 is out of range (0..2)");
}

TEST_F(ComediDeviceTest, ActivateRefusesAnUnsupportedReference) {
    card.subdevices[0].arefs = (1u << 0) | (1u << 1);
    ComediDeviceConfig c = wiredConfig();
    c.aref = ComediAref::Differential;
    EXPECT_CONTAINS(start(c), "subdevice 0 cannot use aref diff (it supports: ground, common)");
    // A driver that does not list its references is trusted.
    card.subdevices[0].arefs = 0;
    EXPECT_EQ(start(c), "");
}

TEST_F(ComediDeviceTest, ActivateRefusesASafePressureOutsideTheOutputRange) {
    ComediDeviceConfig c = wiredConfig();
    c.outputRange = 2;  // 0..5 V = 0..3 bar through the default valve line
    c.safePressureBar = 2.94;
    EXPECT_EQ(start(c), "");
    c.safePressureBar = 4.0;
    EXPECT_CONTAINS(start(c),
                    "safe_pressure_bar 4 bar needs 6.66667 V on valve_a_channel 0, "
                    "outside output_range 2 (0..5 V); check calibration.valve_a");
}

TEST_F(ComediDeviceTest, ActivateReportsAChannelThatCannotBeRead) {
    card.failAnalogReadChannel = 2;
    card.error = "Input/output error";
    EXPECT_CONTAINS(start(), "cannot read pressure_b_channel 2 of subdevice 0: Input/output error");
    EXPECT_FALSE(card.open);
    card.failAnalogReadChannel = -1;
    card.failDigitalReads = true;
    EXPECT_CONTAINS(start(), "cannot read stop_button_channel 3 of subdevice 2");
}

TEST_F(ComediDeviceTest, ActivateReportsAFailedSafeWrite) {
    card.failWriteChannel = 1;
    card.error = "Device or resource busy";
    EXPECT_CONTAINS(start(),
                    "cannot write the safe pressure to valve_b_channel 1 of subdevice 1: "
                    "Device or resource busy");
    EXPECT_FALSE(card.open);
}

TEST_F(ComediDeviceTest, ActivateWritesTheSafePressureToBothValves) {
    ASSERT_EQ(start(), "");
    EXPECT_TRUE(card.open);
    EXPECT_EQ(card.openedFile, "/dev/comedi0");
    // 2.94 bar / 0.6 bar/V = 4.9 V = 32112 counts of 65535 over 0..10 V.
    for (unsigned ch : {0u, 1u}) {
        const auto w = card.writesTo(1, ch);
        ASSERT_EQ(w.size(), 1u) << "channel " << ch;
        EXPECT_EQ(w[0].counts, 32112u);
        EXPECT_EQ(w[0].counts, expectedCounts(2.94 / 0.6));
        EXPECT_EQ(w[0].range, 0u);
        EXPECT_EQ(w[0].aref, ComediAref::Ground);
    }
    EXPECT_EQ(card.writeCount, 2u);
}

TEST_F(ComediDeviceTest, ActivateMakesAStopButtonOnADioLineAnInput) {
    ASSERT_EQ(start(), "");
    ASSERT_EQ(card.dioInputs.size(), 1u);
    EXPECT_EQ(card.dioInputs[0], std::make_pair(2u, 3u));

    // A pure digital-input subdevice needs (and accepts) no direction setting.
    card.dioInputs.clear();
    ComediDeviceConfig c = wiredConfig();
    c.digitalInputSubdevice = 3;
    c.stopButtonChannel = 1;
    card.bits[3][1] = true;
    ASSERT_EQ(start(c), "");
    EXPECT_TRUE(card.dioInputs.empty());

    card.failDioConfig = true;
    EXPECT_CONTAINS(start(), "cannot make stop_button_channel 3 of subdevice 2 an input");
}

// --- read ------------------------------------------------------------------------------------

TEST_F(ComediDeviceTest, ReadConvertsCountsToVoltsToEngineeringUnits) {
    ComediDeviceConfig c = wiredConfig();
    c.aref = ComediAref::Differential;
    c.inputSettleNs = 5000;
    ASSERT_EQ(start(c), "");
    card.counts[0][0] = 13107;  // 2 V -> 34 * 2 - 170 = -102 deg
    card.counts[0][1] = 39321;  // 6 V -> 6 bar
    card.counts[0][2] = 52428;  // 8 V -> 8 bar
    JointReading r;
    ASSERT_TRUE(device->read(r));
    EXPECT_DOUBLE_EQ(r.angleDeg, -102.0);
    EXPECT_DOUBLE_EQ(r.pressureABar, 6.0);
    EXPECT_DOUBLE_EQ(r.pressureBBar, 8.0);
    EXPECT_FALSE(r.patientStop);
    EXPECT_TRUE(std::isnan(r.trueAngleDeg)) << "hardware has no ground truth";
    EXPECT_TRUE(std::isnan(r.disturbanceNm));
    EXPECT_EQ(card.lastReadRange, 0u);
    EXPECT_EQ(card.lastReadAref, ComediAref::Differential);
    EXPECT_EQ(card.lastReadSettleNs, 5000u);
    EXPECT_DOUBLE_EQ(device->lastVolts(ComediInput::Angle), 2.0);
    EXPECT_DOUBLE_EQ(device->lastVolts(ComediInput::PressureB), 8.0);

    // The rails: 0 and 65535 counts are the ends of the potentiometer's span.
    card.counts[0][0] = 0;
    ASSERT_TRUE(device->read(r));
    EXPECT_DOUBLE_EQ(r.angleDeg, -170.0);
    card.counts[0][0] = k16Bit;
    ASSERT_TRUE(device->read(r));
    EXPECT_DOUBLE_EQ(r.angleDeg, 170.0);
    // Mid-scale is one count above 5 V.
    card.counts[0][0] = 32768;
    ASSERT_TRUE(device->read(r));
    EXPECT_DOUBLE_EQ(r.angleDeg, 34.0 * (10.0 * 32768.0 / 65535.0) - 170.0);
}

TEST_F(ComediDeviceTest, ReadAppliesTheConfiguredCalibrationAndRange) {
    ComediDeviceConfig c = wiredConfig();
    c.inputRange = 1;  // -10..10 V
    c.calibration.angle = {8.0, 0.0};
    c.calibration.pressureA = {0.5, -1.0};
    c.calibration.pressureB = {2.0, 0.25};
    ASSERT_EQ(start(c), "");
    card.counts[0][0] = 0;       // -10 V
    card.counts[0][1] = k16Bit;  // +10 V
    card.counts[0][2] = 39321;   // -10 + 20 * 0.6 = 2 V
    JointReading r;
    ASSERT_TRUE(device->read(r));
    EXPECT_DOUBLE_EQ(r.angleDeg, -80.0);
    EXPECT_DOUBLE_EQ(r.pressureABar, 4.0);
    EXPECT_DOUBLE_EQ(r.pressureBBar, 4.25);
    EXPECT_EQ(card.lastReadRange, 1u);
}

TEST_F(ComediDeviceTest, StopButtonActiveLowByDefault) {
    ASSERT_EQ(start(), "");
    JointReading r;
    card.bits[2][3] = true;
    ASSERT_TRUE(device->read(r));
    EXPECT_FALSE(r.patientStop);
    card.bits[2][3] = false;  // pressed, or its wire is broken
    ASSERT_TRUE(device->read(r));
    EXPECT_TRUE(r.patientStop);
}

TEST_F(ComediDeviceTest, StopButtonActiveHighWhenConfigured) {
    ComediDeviceConfig c = wiredConfig();
    c.stopButtonActiveHigh = true;
    ASSERT_EQ(start(c), "");
    JointReading r;
    card.bits[2][3] = true;
    ASSERT_TRUE(device->read(r));
    EXPECT_TRUE(r.patientStop);
    card.bits[2][3] = false;
    ASSERT_TRUE(device->read(r));
    EXPECT_FALSE(r.patientStop);
}

TEST_F(ComediDeviceTest, WithoutAStopButtonNoDigitalInputIsRead) {
    ComediDeviceConfig c = wiredConfig();
    c.digitalInputSubdevice = -1;
    c.stopButtonChannel = 200;  // ignored without a subdevice
    ASSERT_EQ(start(c), "");
    card.digitalReads = 0;
    JointReading r;
    r.patientStop = true;
    ASSERT_TRUE(device->read(r));
    EXPECT_FALSE(r.patientStop);
    EXPECT_EQ(card.digitalReads, 0);
}

TEST_F(ComediDeviceTest, ReadReturnsFalseOnApiErrorsAndLeavesTheReading) {
    ASSERT_EQ(start(), "");
    card.counts[0][0] = 13107;
    JointReading r;
    r.angleDeg = 12.5;
    card.failAnalogReadChannel = 1;
    EXPECT_FALSE(device->read(r));
    EXPECT_EQ(r.angleDeg, 12.5);
    card.failAnalogReadChannel = -1;
    card.failDigitalReads = true;
    EXPECT_FALSE(device->read(r));
    EXPECT_EQ(r.angleDeg, 12.5);
    card.failDigitalReads = false;
    EXPECT_TRUE(device->read(r));
    EXPECT_DOUBLE_EQ(r.angleDeg, -102.0);
}

TEST_F(ComediDeviceTest, AFailedCallIsNamedAsAComediErrorWithComedisMessage) {
    ASSERT_EQ(start(), "");
    FaultDetail detail;
    EXPECT_EQ(device->lastFailure(detail), FaultKind::None) << "no failure yet";
    JointReading r;
    card.error = "Input/output error";
    card.errorNumber = 5;
    card.failAnalogReadChannel = 2;
    EXPECT_FALSE(device->read(r));
    ASSERT_EQ(device->lastFailure(detail), FaultKind::DeviceComediError);
    EXPECT_EQ(detail.code, 5);
    EXPECT_STREQ(detail.text, "Input/output error");
    EXPECT_EQ(faultDetailText(FaultKind::DeviceComediError, detail),
              "comedi: Input/output error (comedi errno 5)");
    card.failAnalogReadChannel = -1;
    card.error = "Device or resource busy";
    card.failWriteChannel = 1;
    EXPECT_FALSE(device->write({2.0, 2.0}));
    ASSERT_EQ(device->lastFailure(detail), FaultKind::DeviceComediError);
    EXPECT_STREQ(detail.text, "Device or resource busy");
    // A non-finite command is refused by the device, not failed by the card.
    card.failWriteChannel = -1;
    EXPECT_FALSE(device->write({std::nan(""), 2.0}));
    EXPECT_EQ(device->lastFailure(detail), FaultKind::None);
}

TEST_F(ComediDeviceTest, EachTickIsOneInstructionListForAllReadsAndWrites) {
    ComediDeviceConfig config = wiredConfig();
    config.heartbeatSubdevice = 2;  // the DIO subdevice, beside the stop button
    config.heartbeatChannel = 5;
    ASSERT_EQ(start(config), "");
    EXPECT_EQ(card.dioOutputs, (std::vector<std::pair<unsigned, unsigned>>{{2, 5}}));
    const int listsBefore = card.instructionLists;
    JointReading r;
    card.counts[0][0] = 32768;
    constexpr int kTicks = 200;
    for (int tick = 0; tick < kTicks; ++tick) {
        ASSERT_TRUE(device->read(r)) << tick;
        ASSERT_TRUE(device->write({2.0 + 0.001 * tick, 3.0}));
    }
    // The first read has no list of a previous write to take its inputs from.
    EXPECT_EQ(card.instructionLists - listsBefore, kTicks + 1);
    EXPECT_NEAR(r.angleDeg, 34.0 * (32768.0 / 65535.0 * 10.0) - 170.0, 1e-9);
    // A changed input shows at the next read (converted right after the last write).
    card.counts[0][0] = 0;
    ASSERT_TRUE(device->write({2.0, 3.0}));
    ASSERT_TRUE(device->read(r));
    EXPECT_DOUBLE_EQ(r.angleDeg, -170.0);
    EXPECT_EQ(card.lastCounts(1, 0), expectedCounts(2.0 / 0.6));
}

TEST_F(ComediDeviceTest, HeartbeatTogglesEveryTickWhileHealthyAndStopsOnAFault) {
    ComediDeviceConfig config = wiredConfig();
    config.heartbeatSubdevice = 2;
    config.heartbeatChannel = 5;
    ASSERT_EQ(start(config), "");
    JointReading r;
    std::vector<bool> levels;
    for (int tick = 0; tick < 6; ++tick) {
        ASSERT_TRUE(device->read(r));
        ASSERT_TRUE(device->write({2.94, 2.94}));
        levels.push_back(card.bits[2][5]);
    }
    EXPECT_EQ(levels, (std::vector<bool>{true, false, true, false, true, false}));
    // A fault: the engine reports it; the line keeps its level from then on.
    device->setHealthy(false);
    const int writesBefore = card.digitalWrites;
    for (int tick = 0; tick < 20; ++tick) {
        ASSERT_TRUE(device->read(r));
        ASSERT_TRUE(device->write({2.94, 2.94}));
    }
    EXPECT_EQ(card.digitalWrites, writesBefore) << "no heartbeat while not healthy";
    // Acknowledged: it toggles again.
    device->setHealthy(true);
    ASSERT_TRUE(device->write({2.94, 2.94}));
    EXPECT_TRUE(card.bits[2][5]);
    // Released: the line goes low.
    device->deactivate();
    EXPECT_FALSE(card.bits[2][5]);
}

TEST_F(ComediDeviceTest, HeartbeatLineIsChecked) {
    ComediDeviceConfig config = wiredConfig();
    config.heartbeatSubdevice = 0;
    EXPECT_CONTAINS(configureError(config), "heartbeat_subdevice 0 is an analog subdevice");
    config.heartbeatSubdevice = 2;
    config.heartbeatChannel = 3;
    EXPECT_CONTAINS(configureError(config), "heartbeat_channel 3 is the stop button's line");
    config.heartbeatSubdevice = 4;  // the counter
    config.heartbeatChannel = 0;
    EXPECT_CONTAINS(start(config), "heartbeat_subdevice");
    config.heartbeatSubdevice = 2;
    config.heartbeatChannel = 9;  // DIO 2 has 8 channels
    EXPECT_CONTAINS(start(config), "heartbeat_channel 9 is out of range");
}

TEST_F(ComediDeviceTest, ReadRawGivesTheVoltsBeforeCalibration) {
    ASSERT_EQ(start(), "");
    JointRawReading raw;
    card.counts[0][0] = 13107;  // 2 V
    card.counts[0][1] = 39321;  // 6 V
    card.counts[0][2] = 52428;  // 8 V
    ASSERT_TRUE(device->readRaw(raw));
    EXPECT_DOUBLE_EQ(raw.angleVolts, 2.0);
    EXPECT_DOUBLE_EQ(raw.pressureAVolts, 6.0);
    EXPECT_DOUBLE_EQ(raw.pressureBVolts, 8.0);
    EXPECT_DOUBLE_EQ(device->lastVolts(ComediInput::PressureA), 6.0);
    card.failAnalogReadChannel = 2;
    EXPECT_FALSE(device->readRaw(raw));
    EXPECT_EQ(device->simulationHooks(), nullptr) << "no training torque on hardware";
    card.failAnalogReadChannel = -1;
    device->deactivate();
    EXPECT_FALSE(device->readRaw(raw)) << "not active";
}

// --- write -----------------------------------------------------------------------------------

TEST_F(ComediDeviceTest, WriteConvertsBarToVoltsToCounts) {
    ASSERT_EQ(start(), "");
    ASSERT_TRUE(device->write(JointCommand{2.4, 1.2}));  // 4 V and 2 V at 0.6 bar/V
    EXPECT_EQ(card.lastCounts(1, 0), 26214u);
    EXPECT_EQ(card.lastCounts(1, 1), 13107u);
    ASSERT_TRUE(device->write(JointCommand{6.0, 0.0}));  // full scale and zero
    EXPECT_EQ(card.lastCounts(1, 0), k16Bit);
    EXPECT_EQ(card.lastCounts(1, 1), 0u);
    ASSERT_TRUE(device->write(JointCommand{3.5, 2.94}));
    EXPECT_EQ(card.lastCounts(1, 0), expectedCounts(3.5 / 0.6));
    EXPECT_EQ(card.lastCounts(1, 1), 32112u);
}

TEST_F(ComediDeviceTest, WriteClampsToTheOutputRange) {
    ASSERT_EQ(start(), "");
    ASSERT_TRUE(device->write(JointCommand{9.0, -1.0}));  // 15 V and -1.7 V
    EXPECT_EQ(card.lastCounts(1, 0), k16Bit);
    EXPECT_EQ(card.lastCounts(1, 1), 0u);

    // Bipolar output range: 0 bar is mid-scale, and 6 bar still ends at +10 V.
    ComediDeviceConfig c = wiredConfig();
    c.outputRange = 1;
    ASSERT_EQ(start(c), "");
    ASSERT_TRUE(device->write(JointCommand{0.0, 7.0}));
    EXPECT_EQ(card.lastCounts(1, 0), 32768u);  // 32767.5 rounds up
    EXPECT_EQ(card.lastCounts(1, 1), k16Bit);
    EXPECT_EQ(card.writesTo(1, 1).back().range, 1u);
}

TEST_F(ComediDeviceTest, WriteUsesEachValvesCalibration) {
    ComediDeviceConfig c = wiredConfig();
    c.calibration.valveA = {0.5, 0.0};   // 0..10 V = 0..5 bar
    c.calibration.valveB = {0.8, -0.8};  // 1..10 V = 0..7.2 bar
    c.safePressureBar = 2.0;
    ASSERT_EQ(start(c), "");
    EXPECT_EQ(card.lastCounts(1, 0), expectedCounts(4.0));  // safe: 2 bar -> 4 V
    EXPECT_EQ(card.lastCounts(1, 1), expectedCounts(3.5));  // safe: 2 bar -> 3.5 V
    ASSERT_TRUE(device->write(JointCommand{1.0, 0.8}));
    EXPECT_EQ(card.lastCounts(1, 0), expectedCounts(2.0));
    EXPECT_EQ(card.lastCounts(1, 1), expectedCounts(2.0));
}

TEST_F(ComediDeviceTest, WriteReturnsFalseWhenTheCardFailsAnInstructionOfTheList) {
    ASSERT_EQ(start(), "");
    // The list runs in order, as the kernel runs it: valve a is written before b fails...
    card.failWriteChannel = 1;
    EXPECT_FALSE(device->write(JointCommand{2.4, 1.2}));
    EXPECT_EQ(card.lastCounts(1, 0), 26214u) << "valve a ran before valve b failed";
    FaultDetail detail;
    EXPECT_EQ(device->lastFailure(detail), FaultKind::DeviceComediError);
    // ... and a failure stops the list: the next read() has no conversions from it.
    card.failWriteChannel = -1;
    const int lists = card.instructionLists;
    JointReading r;
    EXPECT_TRUE(device->read(r));
    EXPECT_EQ(card.instructionLists, lists + 1) << "read() ran its own list";
    card.failWrites = true;
    EXPECT_FALSE(device->write(JointCommand{2.4, 1.2}));
    card.failWrites = false;
    EXPECT_TRUE(device->write(JointCommand{2.4, 1.2}));
}

TEST_F(ComediDeviceTest, ANonFiniteCommandWritesTheSafePressure) {
    ASSERT_EQ(start(), "");
    ASSERT_TRUE(device->write(JointCommand{6.0, 0.0}));
    EXPECT_FALSE(device->write(JointCommand{kNaN, 1.0}));
    EXPECT_EQ(card.lastCounts(1, 0), 32112u);
    EXPECT_EQ(card.lastCounts(1, 1), 32112u);
    ASSERT_TRUE(device->write(JointCommand{6.0, 0.0}));
    EXPECT_FALSE(device->write(JointCommand{1.0, std::numeric_limits<double>::infinity()}));
    EXPECT_EQ(card.lastCounts(1, 0), 32112u);
    EXPECT_EQ(card.lastCounts(1, 1), 32112u);
}

// --- deactivate ------------------------------------------------------------------------------

TEST_F(ComediDeviceTest, DeactivateWritesTheSafePressureAndCloses) {
    ASSERT_EQ(start(), "");
    ASSERT_TRUE(device->write(JointCommand{6.0, 0.0}));
    const std::size_t before = card.writeCount;
    device->deactivate();
    EXPECT_EQ(card.writeCount, before + 2);
    EXPECT_EQ(card.lastCounts(1, 0), 32112u);
    EXPECT_EQ(card.lastCounts(1, 1), 32112u);
    EXPECT_FALSE(card.open);
    EXPECT_FALSE(device->isActive());
    JointReading r;
    EXPECT_FALSE(device->read(r));
    EXPECT_FALSE(device->write(JointCommand{1.0, 1.0}));
    device->deactivate();  // idempotent
    EXPECT_EQ(card.writeCount, before + 2);
    EXPECT_EQ(card.closes, 1);

    // And it can start again.
    std::string error;
    ASSERT_TRUE(device->activate(&error)) << error;
    EXPECT_TRUE(card.open);
}

TEST_F(ComediDeviceTest, DestroyingAnActiveDeviceLeavesTheValvesSafe) {
    ASSERT_EQ(start(), "");
    ASSERT_TRUE(device->write(JointCommand{0.0, 6.0}));
    device.reset();
    EXPECT_EQ(card.lastCounts(1, 0), 32112u);
    EXPECT_EQ(card.lastCounts(1, 1), 32112u);
    EXPECT_FALSE(card.open);
}

// --- real-time safety ------------------------------------------------------------------------

TEST(AllocationCheck, DetectsAnAllocation) {
    CountAllocations scope;
    auto* v = new std::vector<int>(10);
    delete v;
    EXPECT_GE(scope.count(), 2u);
}

TEST_F(ComediDeviceTest, ReadAndWriteDoNotAllocate) {
    ASSERT_EQ(start(), "");
    JointReading r;
    bool ok = true;
    std::size_t allocations = 0;
    {
        CountAllocations scope;
        for (int k = 0; k < 10000; ++k) {
            card.counts[0][0] = static_cast<std::uint32_t>(k * 6);
            ok = device->read(r) && ok;
            ok = device->write(JointCommand{0.001 * (k % 7000), 6.0 - 0.001 * (k % 7000)}) && ok;
        }
        // Error paths too: they must not build messages on the loop.
        card.failAnalogReads = true;
        card.failWrites = true;
        device->read(r);
        device->write(JointCommand{1.0, 1.0});
        device->write(JointCommand{kNaN, 1.0});
        allocations = scope.count();
    }
    EXPECT_TRUE(ok);
    EXPECT_EQ(allocations, 0u);
}

// --- calibration wizard helpers ---------------------------------------------------------------

TEST_F(ComediDeviceTest, ReadChannelVoltsAveragesRawVoltsForACalibrationPoint) {
    ComediDeviceConfig c = wiredConfig();
    c.calibration.angle = {100.0, 3.0};  // the raw volts must not depend on the calibration
    std::string error;
    double volts = 0.0;
    make(c);
    EXPECT_FALSE(device->readChannelVolts(ComediInput::Angle, volts, 1, &error));
    EXPECT_CONTAINS(error, "not active");
    ASSERT_EQ(start(c), "");
    card.counts[0][1] = 26214;  // 4 V
    const int before = card.analogReads;
    ASSERT_TRUE(device->readChannelVolts(ComediInput::PressureA, volts, 50, &error)) << error;
    EXPECT_DOUBLE_EQ(volts, 4.0);
    EXPECT_EQ(card.analogReads - before, 50);
    card.counts[0][0] = 13107;
    ASSERT_TRUE(device->readChannelVolts(ComediInput::Angle, volts));
    EXPECT_DOUBLE_EQ(volts, 2.0);
    EXPECT_FALSE(device->readChannelVolts(ComediInput::Angle, volts, 0, &error));
    EXPECT_CONTAINS(error, "samples must be between 1 and");
    card.failAnalogReads = true;
    card.error = "Input/output error";
    EXPECT_FALSE(device->readChannelVolts(ComediInput::PressureB, volts, 3, &error));
    EXPECT_CONTAINS(error, "cannot read subdevice 0 channel 2: Input/output error");
}

TEST_F(ComediDeviceTest, TwoPointCalibrationFromRawVolts) {
    ASSERT_EQ(start(), "");
    // The engineer holds the joint at -30 deg, then at +30 deg.
    card.counts[0][0] = 26214;  // 4 V
    double v1 = 0.0;
    ASSERT_TRUE(device->readChannelVolts(ComediInput::Angle, v1, 10));
    card.counts[0][0] = 39321;  // 6 V
    double v2 = 0.0;
    ASSERT_TRUE(device->readChannelVolts(ComediInput::Angle, v2, 10));
    LinearCalibration angle;
    ASSERT_EQ(LinearCalibration::fromTwoPoints(v1, -30.0, v2, 30.0, angle), "");
    EXPECT_NEAR(angle.gain, 30.0, 1e-9);
    EXPECT_NEAR(angle.offset, -150.0, 1e-9);

    // The new calibration applies once the device is rebuilt with it.
    ComediDeviceConfig c = wiredConfig();
    c.calibration.angle = angle;
    ASSERT_EQ(start(c), "");
    card.counts[0][0] = 32768;
    JointReading r;
    ASSERT_TRUE(device->read(r));
    EXPECT_NEAR(r.angleDeg, 0.0, 0.01);
}

TEST_F(ComediDeviceTest, WriteOutputVoltsDrivesOneValveRaw) {
    ASSERT_EQ(start(), "");
    std::string error;
    ASSERT_TRUE(device->writeOutputVolts(ComediOutput::ValveB, 2.0, &error)) << error;
    EXPECT_EQ(card.lastCounts(1, 1), 13107u);
    EXPECT_EQ(card.lastCounts(1, 0), 32112u) << "the other valve is untouched";
    ASSERT_TRUE(device->writeOutputVolts(ComediOutput::ValveA, 11.0, &error));
    EXPECT_EQ(card.lastCounts(1, 0), k16Bit);
    EXPECT_FALSE(device->writeOutputVolts(ComediOutput::ValveA, kNaN, &error));
    EXPECT_CONTAINS(error, "finite");
}

// --- LibComediApi without a card -------------------------------------------------------------

TEST(LibComediApi, ReportsADeviceThatDoesNotExist) {
    LibComediApi api;
    EXPECT_FALSE(api.open("/dev/comedi-softcpm-test-does-not-exist"));
    EXPECT_FALSE(api.isOpen());
    EXPECT_CONTAINS(api.lastError(), "No such file or directory");
    api.close();  // harmless when not open
}

TEST(LibComediApi, CallsOnAClosedDeviceFailWithoutCrashing) {
    LibComediApi api;
    EXPECT_EQ(api.subdeviceCount(), -1);
    EXPECT_EQ(api.lastError(), "device not open");
    ComediSubdeviceType type{};
    EXPECT_FALSE(api.subdeviceType(0, type));
    EXPECT_EQ(api.channelCount(0), -1);
    EXPECT_EQ(api.rangeCount(0, 0), -1);
    ComediRange r;
    EXPECT_FALSE(api.range(0, 0, 0, r));
    EXPECT_EQ(api.maxData(0, 0), 0u);
    EXPECT_EQ(api.supportedArefs(0), 0u);
    EXPECT_FALSE(api.configureDigitalInput(0, 0));
    std::uint32_t counts = 0;
    EXPECT_FALSE(api.readAnalog(0, 0, 0, ComediAref::Ground, 0, counts));
    EXPECT_FALSE(api.writeAnalog(0, 0, 0, ComediAref::Ground, 0));
    bool bit = false;
    EXPECT_FALSE(api.readDigital(0, 0, bit));
    EXPECT_EQ(api.boardName(), "");
}

TEST(LibComediApi, DeviceOnAMissingCardFailsToActivateWithAMessage) {
    ComediDeviceConfig c;
    c.deviceFile = "/dev/comedi-softcpm-test-does-not-exist";
    ComediJointDevice device(c, std::make_unique<LibComediApi>());
    std::string error;
    ASSERT_TRUE(device.configure(&error)) << error;
    EXPECT_FALSE(device.activate(&error));
    EXPECT_CONTAINS(error, "cannot open /dev/comedi-softcpm-test-does-not-exist: No such file");
}
