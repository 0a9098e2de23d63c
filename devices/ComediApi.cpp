#include "devices/ComediApi.h"

#include <comedilib.h>

namespace softcpm {

// Our enums are passed to libcomedi by value: they must keep libcomedi's numbering.
static_assert(static_cast<int>(ComediSubdeviceType::AnalogInput) == COMEDI_SUBD_AI);
static_assert(static_cast<int>(ComediSubdeviceType::AnalogOutput) == COMEDI_SUBD_AO);
static_assert(static_cast<int>(ComediSubdeviceType::DigitalInput) == COMEDI_SUBD_DI);
static_assert(static_cast<int>(ComediSubdeviceType::DigitalOutput) == COMEDI_SUBD_DO);
static_assert(static_cast<int>(ComediSubdeviceType::DigitalInputOutput) == COMEDI_SUBD_DIO);
static_assert(static_cast<int>(ComediSubdeviceType::Pwm) == COMEDI_SUBD_PWM);
static_assert(static_cast<unsigned>(ComediAref::Ground) == AREF_GROUND);
static_assert(static_cast<unsigned>(ComediAref::Common) == AREF_COMMON);
static_assert(static_cast<unsigned>(ComediAref::Differential) == AREF_DIFF);

const char* comediSubdeviceTypeName(ComediSubdeviceType type) noexcept {
    switch (type) {
        case ComediSubdeviceType::Unused:
            return "unused";
        case ComediSubdeviceType::AnalogInput:
            return "analog input";
        case ComediSubdeviceType::AnalogOutput:
            return "analog output";
        case ComediSubdeviceType::DigitalInput:
            return "digital input";
        case ComediSubdeviceType::DigitalOutput:
            return "digital output";
        case ComediSubdeviceType::DigitalInputOutput:
            return "digital input/output";
        case ComediSubdeviceType::Counter:
            return "counter";
        case ComediSubdeviceType::Timer:
            return "timer";
        case ComediSubdeviceType::Memory:
            return "memory";
        case ComediSubdeviceType::Calibration:
            return "calibration";
        case ComediSubdeviceType::Processor:
            return "processor";
        case ComediSubdeviceType::Serial:
            return "serial";
        case ComediSubdeviceType::Pwm:
            return "PWM";
    }
    return "unknown";
}

const char* comediArefName(ComediAref aref) noexcept {
    switch (aref) {
        case ComediAref::Ground:
            return "ground";
        case ComediAref::Common:
            return "common";
        case ComediAref::Differential:
            return "diff";
    }
    return "unknown";
}

/// An analog read with a settling wait takes three comedi instructions (select, wait, convert).
struct LibComediApi::InstructionStorage {
    static constexpr int kMaxInsns = 3 * ComediApi::kMaxInstructions;
    comedi_insn insns[kMaxInsns];
    lsampl_t data[kMaxInsns];
    int resultIndex[ComediApi::kMaxInstructions];  ///< which data word holds a read's value
};

LibComediApi::LibComediApi() : m_storage(std::make_unique<InstructionStorage>()) {}

LibComediApi::~LibComediApi() { close(); }

bool LibComediApi::open(const std::string& deviceFile) {
    close();
    m_ownError = nullptr;
    m_errno = 0;
    m_device = comedi_open(deviceFile.c_str());
    if (m_device == nullptr) {
        m_errno = comedi_errno();
        return false;
    }
    return true;
}

void LibComediApi::close() noexcept {
    if (m_device != nullptr) {
        comedi_close(m_device);
        m_device = nullptr;
    }
}

std::string LibComediApi::boardName() {
    if (m_device == nullptr) {
        return {};
    }
    const char* driver = comedi_get_driver_name(m_device);
    const char* board = comedi_get_board_name(m_device);
    std::string name = board != nullptr ? board : "";
    if (driver != nullptr && name != driver) {
        name += name.empty() ? driver : std::string(" (") + driver + ")";
    }
    return name;
}

int LibComediApi::subdeviceCount() {
    if (m_device == nullptr) {
        m_ownError = "device not open";
        return -1;
    }
    const int n = comedi_get_n_subdevices(m_device);
    if (n < 0) {
        m_errno = comedi_errno();
        m_ownError = nullptr;
    }
    return n;
}

bool LibComediApi::subdeviceType(unsigned subdevice, ComediSubdeviceType& type) {
    if (m_device == nullptr) {
        m_ownError = "device not open";
        return false;
    }
    const int t = comedi_get_subdevice_type(m_device, subdevice);
    if (t < 0) {
        m_errno = comedi_errno();
        m_ownError = nullptr;
        return false;
    }
    type = static_cast<ComediSubdeviceType>(t);
    return true;
}

unsigned LibComediApi::supportedArefs(unsigned subdevice) {
    if (m_device == nullptr) {
        return 0;
    }
    const int flags = comedi_get_subdevice_flags(m_device, subdevice);
    if (flags < 0) {
        return 0;
    }
    unsigned mask = 0;
    if ((flags & SDF_GROUND) != 0) {
        mask |= 1u << AREF_GROUND;
    }
    if ((flags & SDF_COMMON) != 0) {
        mask |= 1u << AREF_COMMON;
    }
    if ((flags & SDF_DIFF) != 0) {
        mask |= 1u << AREF_DIFF;
    }
    return mask;
}

int LibComediApi::channelCount(unsigned subdevice) {
    if (m_device == nullptr) {
        m_ownError = "device not open";
        return -1;
    }
    const int n = comedi_get_n_channels(m_device, subdevice);
    if (n < 0) {
        m_errno = comedi_errno();
        m_ownError = nullptr;
    }
    return n;
}

int LibComediApi::rangeCount(unsigned subdevice, unsigned channel) {
    if (m_device == nullptr) {
        m_ownError = "device not open";
        return -1;
    }
    const int n = comedi_get_n_ranges(m_device, subdevice, channel);
    if (n < 0) {
        m_errno = comedi_errno();
        m_ownError = nullptr;
    }
    return n;
}

bool LibComediApi::range(unsigned subdevice, unsigned channel, unsigned rangeIndex,
                         ComediRange& out) {
    if (m_device == nullptr) {
        m_ownError = "device not open";
        return false;
    }
    const comedi_range* r = comedi_get_range(m_device, subdevice, channel, rangeIndex);
    if (r == nullptr) {
        m_errno = comedi_errno();
        m_ownError = nullptr;
        return false;
    }
    out.min = r->min;
    out.max = r->max;
    out.volts = r->unit == UNIT_volt;
    return true;
}

std::uint32_t LibComediApi::maxData(unsigned subdevice, unsigned channel) {
    if (m_device == nullptr) {
        m_ownError = "device not open";
        return 0;
    }
    const lsampl_t m = comedi_get_maxdata(m_device, subdevice, channel);
    if (m == 0) {
        m_errno = comedi_errno();
        m_ownError = nullptr;
    }
    return m;
}

bool LibComediApi::configureDigital(unsigned subdevice, unsigned channel, bool output) {
    if (m_device == nullptr) {
        m_ownError = "device not open";
        return false;
    }
    if (comedi_dio_config(m_device, subdevice, channel, output ? COMEDI_OUTPUT : COMEDI_INPUT) <
        0) {
        m_errno = comedi_errno();
        m_ownError = nullptr;
        return false;
    }
    return true;
}

bool LibComediApi::configureDigitalInput(unsigned subdevice, unsigned channel) {
    return configureDigital(subdevice, channel, false);
}

bool LibComediApi::configureDigitalOutput(unsigned subdevice, unsigned channel) {
    return configureDigital(subdevice, channel, true);
}

bool LibComediApi::runInstructions(ComediInstruction* list, int count) noexcept {
    if (m_device == nullptr) {
        m_ownError = "device not open";
        return false;
    }
    if (count < 1 || count > kMaxInstructions) {
        m_ownError = "instruction list empty or too long";
        return false;
    }
    InstructionStorage& s = *m_storage;
    int n = 0;
    const auto add = [&](unsigned insn, unsigned samples, unsigned subdevice, unsigned chanspec,
                         lsampl_t value) {
        comedi_insn& i = s.insns[n];
        i = comedi_insn{};
        i.insn = insn;
        i.n = samples;
        i.data = &s.data[n];
        i.subdev = subdevice;
        i.chanspec = chanspec;
        s.data[n] = value;
        return n++;
    };
    for (int k = 0; k < count; ++k) {
        const ComediInstruction& in = list[k];
        const unsigned analog = CR_PACK(in.channel, in.range, static_cast<unsigned>(in.aref));
        const unsigned digital = CR_PACK(in.channel, 0, 0);
        switch (in.kind) {
            case ComediInstruction::Kind::ReadAnalog:
                if (in.settleNs > 0) {
                    // As comedi_data_read_delayed: select the channel, wait, then convert.
                    add(INSN_READ, 0, in.subdevice, analog, 0);
                    add(INSN_WAIT, 1, 0, 0, in.settleNs);
                }
                s.resultIndex[k] = add(INSN_READ, 1, in.subdevice, analog, 0);
                break;
            case ComediInstruction::Kind::WriteAnalog:
                s.resultIndex[k] = add(INSN_WRITE, 1, in.subdevice, analog, in.value);
                break;
            case ComediInstruction::Kind::ReadDigital:
                // The comedi core serves single-channel reads of digital subdevices from their
                // bit instruction.
                s.resultIndex[k] = add(INSN_READ, 1, in.subdevice, digital, 0);
                break;
            case ComediInstruction::Kind::WriteDigital:
                s.resultIndex[k] = add(INSN_WRITE, 1, in.subdevice, digital, in.value != 0);
                break;
        }
    }
    comedi_insnlist insnList{};
    insnList.n_insns = static_cast<unsigned>(n);
    insnList.insns = s.insns;
    const int done = comedi_do_insnlist(m_device, &insnList);
    if (done != n) {
        m_errno = done < 0 ? comedi_errno() : 0;
        m_ownError = done < 0 ? nullptr : "the card stopped in the middle of the instruction list";
        return false;
    }
    for (int k = 0; k < count; ++k) {
        if (list[k].kind == ComediInstruction::Kind::ReadAnalog ||
            list[k].kind == ComediInstruction::Kind::ReadDigital) {
            list[k].value = s.data[s.resultIndex[k]];
        }
    }
    return true;
}

// The three calls below serve activate() and calibration; the loop uses runInstructions().
// libcomedi builds their instructions on the stack and makes one ioctl each.

bool LibComediApi::readAnalog(unsigned subdevice, unsigned channel, unsigned rangeIndex,
                              ComediAref aref, unsigned settleNs, std::uint32_t& counts) noexcept {
    if (m_device == nullptr) {
        m_ownError = "device not open";
        return false;
    }
    lsampl_t data = 0;
    const auto a = static_cast<unsigned>(aref);
    const int rc =
        settleNs > 0
            ? comedi_data_read_delayed(m_device, subdevice, channel, rangeIndex, a, &data, settleNs)
            : comedi_data_read(m_device, subdevice, channel, rangeIndex, a, &data);
    if (rc < 0) {
        m_errno = comedi_errno();
        m_ownError = nullptr;
        return false;
    }
    counts = data;
    return true;
}

bool LibComediApi::writeAnalog(unsigned subdevice, unsigned channel, unsigned rangeIndex,
                               ComediAref aref, std::uint32_t counts) noexcept {
    if (m_device == nullptr) {
        m_ownError = "device not open";
        return false;
    }
    if (comedi_data_write(m_device, subdevice, channel, rangeIndex, static_cast<unsigned>(aref),
                          counts) < 0) {
        m_errno = comedi_errno();
        m_ownError = nullptr;
        return false;
    }
    return true;
}

bool LibComediApi::readDigital(unsigned subdevice, unsigned channel, bool& bit) noexcept {
    if (m_device == nullptr) {
        m_ownError = "device not open";
        return false;
    }
    unsigned int value = 0;
    if (comedi_dio_read(m_device, subdevice, channel, &value) < 0) {
        m_errno = comedi_errno();
        m_ownError = nullptr;
        return false;
    }
    bit = value != 0;
    return true;
}

const char* LibComediApi::lastErrorText() const noexcept {
    if (m_ownError != nullptr) {
        return m_ownError;
    }
    // comedi_strerror() indexes a static table: no allocation.
    const char* text = m_errno != 0 ? comedi_strerror(m_errno) : nullptr;
    return text != nullptr ? text : "unknown error";
}

std::string LibComediApi::lastError() const {
    if (m_ownError != nullptr) {
        return m_ownError;
    }
    if (m_errno == 0) {
        return "unknown error";
    }
    const char* text = comedi_strerror(m_errno);
    return text != nullptr ? text : "comedi error " + std::to_string(m_errno);
}

}  // namespace softcpm
