#include "devices/ComediJointDevice.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <tuple>
#include <utility>

namespace softcpm {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr ComediAref kOutputAref = ComediAref::Ground;  // what every AO driver expects
constexpr int kMaxCalibrationSamples = 100000;

std::string number(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return buffer;
}

std::string range(int lo, int hi) {
    return "(" + std::to_string(lo) + ".." + std::to_string(hi) + ")";
}

std::string checkIndex(const char* key, int value, int lo, int hi) {
    if (value < lo || value > hi) {
        return std::string(key) + " " + std::to_string(value) + " is out of range " + range(lo, hi);
    }
    return {};
}

std::string checkCalibration(const char* key, const LinearCalibration& c) {
    if (!std::isfinite(c.gain) || !std::isfinite(c.offset)) {
        return std::string("calibration.") + key + " must have a finite gain and offset";
    }
    if (c.gain == 0.0) {
        return std::string("calibration.") + key + ".gain must not be 0";
    }
    return {};
}

void setError(std::string* error, const std::string& message) {
    if (error != nullptr) {
        *error = message;
    }
}

}  // namespace

ComediJointDevice::ComediJointDevice(ComediDeviceConfig config, std::unique_ptr<ComediApi> api)
    : m_config(std::move(config)), m_api(std::move(api)) {
    for (auto& v : m_lastVolts) {
        v.store(kNaN, std::memory_order_relaxed);
    }
}

ComediJointDevice::~ComediJointDevice() { deactivate(); }

std::string ComediJointDevice::name() const { return "COMEDI " + m_config.deviceFile; }

std::string ComediJointDevice::validate(const ComediDeviceConfig& c) {
    using C = ComediDeviceConfig;
    if (c.deviceFile.empty() || c.deviceFile.front() != '/') {
        return "device must be the absolute path of the comedi device file, e.g. /dev/comedi0";
    }
    for (const auto& [key, value] :
         {std::pair{"analog_input_subdevice", c.analogInputSubdevice},
          std::pair{"analog_output_subdevice", c.analogOutputSubdevice}}) {
        if (auto e = checkIndex(key, value, 0, C::kMaxSubdevice); !e.empty()) {
            return e;
        }
    }
    if (c.digitalInputSubdevice < -1 || c.digitalInputSubdevice > C::kMaxSubdevice) {
        return "digital_input_subdevice " + std::to_string(c.digitalInputSubdevice) +
               " is out of range (-1 = no stop button, or 0.." + std::to_string(C::kMaxSubdevice) +
               ")";
    }
    if (c.analogInputSubdevice == c.analogOutputSubdevice) {
        return "analog_output_subdevice " + std::to_string(c.analogOutputSubdevice) +
               " is the same subdevice as analog_input_subdevice";
    }
    for (const auto& [key, value] : {std::pair{"angle_channel", c.angleChannel},
                                     std::pair{"pressure_a_channel", c.pressureAChannel},
                                     std::pair{"pressure_b_channel", c.pressureBChannel},
                                     std::pair{"valve_a_channel", c.valveAChannel},
                                     std::pair{"valve_b_channel", c.valveBChannel},
                                     std::pair{"stop_button_channel", c.stopButtonChannel}}) {
        if (auto e = checkIndex(key, value, 0, C::kMaxChannel); !e.empty()) {
            return e;
        }
    }
    // Two signals on one channel is a wiring or typing error the card cannot detect.
    if (c.pressureAChannel == c.angleChannel) {
        return "pressure_a_channel " + std::to_string(c.pressureAChannel) +
               " is the same channel as angle_channel";
    }
    if (c.pressureBChannel == c.angleChannel) {
        return "pressure_b_channel " + std::to_string(c.pressureBChannel) +
               " is the same channel as angle_channel";
    }
    if (c.pressureBChannel == c.pressureAChannel) {
        return "pressure_b_channel " + std::to_string(c.pressureBChannel) +
               " is the same channel as pressure_a_channel";
    }
    if (c.valveBChannel == c.valveAChannel) {
        return "valve_b_channel " + std::to_string(c.valveBChannel) +
               " is the same channel as valve_a_channel";
    }
    for (const auto& [key, value] :
         {std::pair{"input_range", c.inputRange}, std::pair{"output_range", c.outputRange}}) {
        if (auto e = checkIndex(key, value, 0, C::kMaxRange); !e.empty()) {
            return e;
        }
    }
    if (c.aref != ComediAref::Ground && c.aref != ComediAref::Common &&
        c.aref != ComediAref::Differential) {
        return "aref must be one of ground, common, diff";
    }
    if (c.heartbeatSubdevice < -1 || c.heartbeatSubdevice > C::kMaxSubdevice) {
        return "heartbeat_subdevice " + std::to_string(c.heartbeatSubdevice) +
               " is out of range (-1 = no heartbeat, or 0.." + std::to_string(C::kMaxSubdevice) +
               ")";
    }
    if (auto e = checkIndex("heartbeat_channel", c.heartbeatChannel, 0, C::kMaxChannel);
        !e.empty()) {
        return e;
    }
    if (c.heartbeatSubdevice >= 0 && c.heartbeatSubdevice == c.digitalInputSubdevice &&
        c.heartbeatChannel == c.stopButtonChannel) {
        return "heartbeat_channel " + std::to_string(c.heartbeatChannel) +
               " is the stop button's line (stop_button_channel)";
    }
    if (c.heartbeatSubdevice >= 0 && (c.heartbeatSubdevice == c.analogInputSubdevice ||
                                      c.heartbeatSubdevice == c.analogOutputSubdevice)) {
        return "heartbeat_subdevice " + std::to_string(c.heartbeatSubdevice) +
               " is an analog subdevice of this configuration";
    }
    if (c.inputSettleNs < 0 || c.inputSettleNs > C::kMaxInputSettleNs) {
        return "input_settle_ns " + std::to_string(c.inputSettleNs) + " is out of range (0.." +
               std::to_string(C::kMaxInputSettleNs) + " ns)";
    }
    if (!(c.safePressureBar >= 0.0 && c.safePressureBar <= C::kMaxSafePressureBar)) {
        return "safe_pressure_bar must be between 0 and " + number(C::kMaxSafePressureBar) +
               " bar (got " + number(c.safePressureBar) + ")";
    }
    for (const auto& [key, cal] : {std::pair{"angle", &c.calibration.angle},
                                   std::pair{"pressure_a", &c.calibration.pressureA},
                                   std::pair{"pressure_b", &c.calibration.pressureB},
                                   std::pair{"valve_a", &c.calibration.valveA},
                                   std::pair{"valve_b", &c.calibration.valveB}}) {
        if (auto e = checkCalibration(key, *cal); !e.empty()) {
            return e;
        }
    }
    return {};
}

bool ComediJointDevice::configure(std::string* error) {
    if (m_active) {
        setError(error, "comedi joint: configure() while active; deactivate() first");
        return false;
    }
    if (!m_api) {
        setError(error, "comedi joint: no ComediApi given");
        return false;
    }
    const std::string problem = validate(m_config);
    if (!problem.empty()) {
        setError(error, problem);
        return false;
    }
    m_configured = true;
    return true;
}

bool ComediJointDevice::resolveAnalog(int subdevice, int channel, int rangeIndex, ComediAref aref,
                                      const char* channelKey, const char* subdeviceKey,
                                      const char* rangeKey, Channel& out, std::string& error) {
    const auto sub = static_cast<unsigned>(subdevice);
    const auto chan = static_cast<unsigned>(channel);
    const std::string where = "subdevice " + std::to_string(subdevice);
    const int channels = m_api->channelCount(sub);
    if (channels < 0) {
        error = "cannot count the channels of " + where + " (" + subdeviceKey +
                "): " + m_api->lastError();
        return false;
    }
    if (channel >= channels) {
        error = where + " has " + std::to_string(channels) + " channels; " + channelKey + " " +
                std::to_string(channel) + " is out of range " + range(0, channels - 1);
        return false;
    }
    const std::string whereChannel = where + " channel " + std::to_string(channel);
    const int ranges = m_api->rangeCount(sub, chan);
    if (ranges < 0) {
        error = "cannot count the ranges of " + whereChannel + ": " + m_api->lastError();
        return false;
    }
    if (rangeIndex >= ranges) {
        error = whereChannel + " has " + std::to_string(ranges) + " ranges; " + rangeKey + " " +
                std::to_string(rangeIndex) + " is out of range " + range(0, ranges - 1);
        return false;
    }
    ComediRange r;
    if (!m_api->range(sub, chan, static_cast<unsigned>(rangeIndex), r)) {
        error = "cannot read " + std::string(rangeKey) + " " + std::to_string(rangeIndex) + " of " +
                whereChannel + ": " + m_api->lastError();
        return false;
    }
    if (!r.volts) {
        error = std::string(rangeKey) + " " + std::to_string(rangeIndex) + " of " + whereChannel +
                " is not a voltage range (current or other unit); choose a volt range";
        return false;
    }
    if (!(r.max > r.min)) {
        error = std::string(rangeKey) + " " + std::to_string(rangeIndex) + " of " + whereChannel +
                " is empty (" + number(r.min) + ".." + number(r.max) + " V)";
        return false;
    }
    const std::uint32_t maxData = m_api->maxData(sub, chan);
    if (maxData == 0) {
        error = "cannot read the resolution of " + whereChannel + ": " + m_api->lastError();
        return false;
    }
    out.subdevice = sub;
    out.channel = chan;
    out.range = static_cast<unsigned>(rangeIndex);
    out.aref = aref;
    out.volts = r;
    out.maxData = maxData;
    return true;
}

bool ComediJointDevice::activate(std::string* error) {
    if (!m_configured) {
        setError(error, "comedi joint: activate() before configure()");
        return false;
    }
    if (m_active) {
        setError(error, "comedi joint: already active");
        return false;
    }
    const ComediDeviceConfig& c = m_config;
    std::string problem;
    // Every failure below closes the card again, so a retry starts from scratch.
    const auto fail = [&](const std::string& message) {
        m_api->close();
        m_boardName.clear();
        setError(error, message);
        return false;
    };

    if (!m_api->open(c.deviceFile)) {
        return fail("cannot open " + c.deviceFile + ": " + m_api->lastError() +
                    " (is the card's comedi driver loaded and configured, and may this user "
                    "open the device? see docs/comedi.md)");
    }
    m_boardName = m_api->boardName();
    const int subdevices = m_api->subdeviceCount();
    if (subdevices < 0) {
        return fail("cannot count the subdevices of " + c.deviceFile + ": " + m_api->lastError());
    }

    struct Expected {
        const char* key;
        int index;
        ComediSubdeviceType type;
        ComediSubdeviceType alsoAccepted;
    };
    const Expected expected[] = {
        {"analog_input_subdevice", c.analogInputSubdevice, ComediSubdeviceType::AnalogInput,
         ComediSubdeviceType::AnalogInput},
        {"analog_output_subdevice", c.analogOutputSubdevice, ComediSubdeviceType::AnalogOutput,
         ComediSubdeviceType::AnalogOutput},
        {"digital_input_subdevice", c.digitalInputSubdevice, ComediSubdeviceType::DigitalInput,
         ComediSubdeviceType::DigitalInputOutput},
    };
    ComediSubdeviceType stopType = ComediSubdeviceType::Unused;
    for (const Expected& e : expected) {
        if (e.index < 0) {
            continue;  // no stop button
        }
        if (e.index >= subdevices) {
            return fail(c.deviceFile + " has " + std::to_string(subdevices) + " subdevices; " +
                        e.key + " " + std::to_string(e.index) + " is out of range " +
                        range(0, subdevices - 1));
        }
        ComediSubdeviceType type{};
        if (!m_api->subdeviceType(static_cast<unsigned>(e.index), type)) {
            return fail("cannot read the type of subdevice " + std::to_string(e.index) + " (" +
                        e.key + "): " + m_api->lastError());
        }
        if (type != e.type && type != e.alsoAccepted) {
            return fail("subdevice " + std::to_string(e.index) + " is of type " +
                        comediSubdeviceTypeName(type) + ", not " + comediSubdeviceTypeName(e.type) +
                        (e.type != e.alsoAccepted
                             ? std::string(" or ") + comediSubdeviceTypeName(e.alsoAccepted)
                             : std::string()) +
                        " (" + e.key + ")");
        }
        if (e.type == ComediSubdeviceType::DigitalInput) {
            stopType = type;
        }
    }

    // A card that lists its references must list ours; many drivers list none (no check).
    const unsigned arefs = m_api->supportedArefs(static_cast<unsigned>(c.analogInputSubdevice));
    if (arefs != 0 && (arefs & (1u << static_cast<unsigned>(c.aref))) == 0) {
        std::string supported;
        for (const ComediAref a :
             {ComediAref::Ground, ComediAref::Common, ComediAref::Differential}) {
            if ((arefs & (1u << static_cast<unsigned>(a))) != 0) {
                supported += (supported.empty() ? "" : ", ") + std::string(comediArefName(a));
            }
        }
        return fail("subdevice " + std::to_string(c.analogInputSubdevice) + " cannot use aref " +
                    comediArefName(c.aref) + " (it supports: " + supported + ")");
    }

    const struct {
        int channel;
        const char* key;
    } inputs[] = {{c.angleChannel, "angle_channel"},
                  {c.pressureAChannel, "pressure_a_channel"},
                  {c.pressureBChannel, "pressure_b_channel"}};
    static_assert(std::size(inputs) == std::tuple_size_v<decltype(m_inputs)>);
    for (std::size_t i = 0; i < std::size(inputs); ++i) {
        if (!resolveAnalog(c.analogInputSubdevice, inputs[i].channel, c.inputRange, c.aref,
                           inputs[i].key, "analog_input_subdevice", "input_range", m_inputs[i],
                           problem)) {
            return fail(problem);
        }
    }
    const struct {
        int channel;
        const char* key;
        const char* calibrationKey;
        const LinearCalibration* calibration;
    } outputs[] = {{c.valveAChannel, "valve_a_channel", "valve_a", &c.calibration.valveA},
                   {c.valveBChannel, "valve_b_channel", "valve_b", &c.calibration.valveB}};
    static_assert(std::size(outputs) == std::tuple_size_v<decltype(m_outputs)>);
    for (std::size_t i = 0; i < std::size(outputs); ++i) {
        Channel& out = m_outputs[i];
        if (!resolveAnalog(c.analogOutputSubdevice, outputs[i].channel, c.outputRange, kOutputAref,
                           outputs[i].key, "analog_output_subdevice", "output_range", out,
                           problem)) {
            return fail(problem);
        }
        // The safe state must be reachable exactly; clamping it would be a silent surprise.
        const double volts = outputs[i].calibration->toRaw(c.safePressureBar);
        if (!(volts >= out.volts.min && volts <= out.volts.max)) {
            return fail("safe_pressure_bar " + number(c.safePressureBar) + " bar needs " +
                        number(volts) + " V on " + outputs[i].key + " " +
                        std::to_string(outputs[i].channel) + ", outside output_range " +
                        std::to_string(c.outputRange) + " (" + number(out.volts.min) + ".." +
                        number(out.volts.max) + " V); check calibration." +
                        outputs[i].calibrationKey);
        }
        m_safeVolts[i] = volts;
    }

    m_hasStopButton = c.digitalInputSubdevice >= 0;
    if (m_hasStopButton) {
        const auto sub = static_cast<unsigned>(c.digitalInputSubdevice);
        const int channels = m_api->channelCount(sub);
        if (channels < 0) {
            return fail("cannot count the channels of subdevice " +
                        std::to_string(c.digitalInputSubdevice) +
                        " (digital_input_subdevice): " + m_api->lastError());
        }
        if (c.stopButtonChannel >= channels) {
            return fail("subdevice " + std::to_string(c.digitalInputSubdevice) + " has " +
                        std::to_string(channels) + " channels; stop_button_channel " +
                        std::to_string(c.stopButtonChannel) + " is out of range " +
                        range(0, channels - 1));
        }
        // A DIO line may power up as an output: make sure it reads the button.
        if (stopType == ComediSubdeviceType::DigitalInputOutput &&
            !m_api->configureDigitalInput(sub, static_cast<unsigned>(c.stopButtonChannel))) {
            return fail("cannot make stop_button_channel " + std::to_string(c.stopButtonChannel) +
                        " of subdevice " + std::to_string(c.digitalInputSubdevice) +
                        " an input: " + m_api->lastError());
        }
    }

    m_hasHeartbeat = c.heartbeatSubdevice >= 0;
    if (m_hasHeartbeat) {
        const auto sub = static_cast<unsigned>(c.heartbeatSubdevice);
        if (c.heartbeatSubdevice >= subdevices) {
            return fail(c.deviceFile + " has " + std::to_string(subdevices) +
                        " subdevices; heartbeat_subdevice " + std::to_string(c.heartbeatSubdevice) +
                        " is out of range " + range(0, subdevices - 1));
        }
        ComediSubdeviceType type{};
        if (!m_api->subdeviceType(sub, type)) {
            return fail("cannot read the type of subdevice " +
                        std::to_string(c.heartbeatSubdevice) +
                        " (heartbeat_subdevice): " + m_api->lastError());
        }
        if (type != ComediSubdeviceType::DigitalOutput &&
            type != ComediSubdeviceType::DigitalInputOutput) {
            return fail("subdevice " + std::to_string(c.heartbeatSubdevice) + " is of type " +
                        comediSubdeviceTypeName(type) +
                        ", not digital output or digital input/output (heartbeat_subdevice)");
        }
        const int channels = m_api->channelCount(sub);
        if (c.heartbeatChannel >= channels) {
            return fail("subdevice " + std::to_string(c.heartbeatSubdevice) + " has " +
                        std::to_string(std::max(channels, 0)) + " channels; heartbeat_channel " +
                        std::to_string(c.heartbeatChannel) + " is out of range");
        }
        if (type == ComediSubdeviceType::DigitalInputOutput &&
            !m_api->configureDigitalOutput(sub, static_cast<unsigned>(c.heartbeatChannel))) {
            return fail("cannot make heartbeat_channel " + std::to_string(c.heartbeatChannel) +
                        " of subdevice " + std::to_string(c.heartbeatSubdevice) +
                        " an output: " + m_api->lastError());
        }
    }

    for (std::size_t i = 0; i < std::size(outputs); ++i) {
        if (!writeVolts(m_outputs[i], m_safeVolts[i])) {
            return fail("cannot write the safe pressure to " + std::string(outputs[i].key) + " " +
                        std::to_string(outputs[i].channel) + " of subdevice " +
                        std::to_string(c.analogOutputSubdevice) + ": " + m_api->lastError());
        }
    }
    // Read everything once, so a dead channel is reported here, by name, not as a loop fault.
    for (std::size_t i = 0; i < std::size(inputs); ++i) {
        double volts = 0.0;
        if (!readVolts(m_inputs[i], volts)) {
            const std::string message = "cannot read " + std::string(inputs[i].key) + " " +
                                        std::to_string(inputs[i].channel) + " of subdevice " +
                                        std::to_string(c.analogInputSubdevice) + ": " +
                                        m_api->lastError();
            writeSafeOutputs();
            return fail(message);
        }
        m_lastVolts[i].store(volts, std::memory_order_relaxed);
    }
    if (m_hasStopButton) {
        bool bit = false;
        if (!m_api->readDigital(static_cast<unsigned>(c.digitalInputSubdevice),
                                static_cast<unsigned>(c.stopButtonChannel), bit)) {
            const std::string message = "cannot read stop_button_channel " +
                                        std::to_string(c.stopButtonChannel) + " of subdevice " +
                                        std::to_string(c.digitalInputSubdevice) + ": " +
                                        m_api->lastError();
            writeSafeOutputs();
            return fail(message);
        }
    }
    m_active = true;
    return true;
}

bool ComediJointDevice::readVolts(const Channel& ch, double& volts) noexcept {
    std::uint32_t counts = 0;
    if (!m_api->readAnalog(ch.subdevice, ch.channel, ch.range, ch.aref,
                           static_cast<unsigned>(m_config.inputSettleNs), counts)) {
        m_apiFailed = true;
        return false;
    }
    volts = countsToVolts(std::min(counts, ch.maxData), ch.volts, ch.maxData);
    return true;
}

bool ComediJointDevice::writeVolts(const Channel& ch, double volts) noexcept {
    if (!m_api->writeAnalog(ch.subdevice, ch.channel, ch.range, ch.aref,
                            voltsToCounts(volts, ch.volts, ch.maxData))) {
        m_apiFailed = true;
        return false;
    }
    return true;
}

FaultKind ComediJointDevice::lastFailure(FaultDetail& detail) const noexcept {
    if (!m_apiFailed) {
        return FaultKind::None;
    }
    detail = FaultDetail{};
    detail.code = m_api->lastErrorNumber();
    setFaultDetailText(detail, m_api->lastErrorText());
    return FaultKind::DeviceComediError;
}

bool ComediJointDevice::writeSafeOutputs() noexcept {
    const bool a = writeVolts(m_outputs[0], m_safeVolts[0]);
    const bool b = writeVolts(m_outputs[1], m_safeVolts[1]);
    return a && b;
}

ComediInstruction ComediJointDevice::analogInstruction(ComediInstruction::Kind kind,
                                                       const Channel& ch) noexcept {
    ComediInstruction in;
    in.kind = kind;
    in.subdevice = ch.subdevice;
    in.channel = ch.channel;
    in.range = ch.range;
    in.aref = ch.aref;
    return in;
}

ComediInstruction ComediJointDevice::digitalInstruction(ComediInstruction::Kind kind, int subdevice,
                                                        int channel) noexcept {
    ComediInstruction in;
    in.kind = kind;
    in.subdevice = static_cast<unsigned>(subdevice);
    in.channel = static_cast<unsigned>(channel);
    return in;
}

int ComediJointDevice::appendInputs(int at) noexcept {
    int n = at;
    for (const Channel& ch : m_inputs) {
        ComediInstruction& in = m_list[n++];
        in = analogInstruction(ComediInstruction::Kind::ReadAnalog, ch);
        in.settleNs = static_cast<unsigned>(m_config.inputSettleNs);
    }
    if (m_hasStopButton) {
        m_list[n++] =
            digitalInstruction(ComediInstruction::Kind::ReadDigital, m_config.digitalInputSubdevice,
                               m_config.stopButtonChannel);
    }
    return n - at;
}

void ComediJointDevice::takeInputs(int at, JointReading& reading) noexcept {
    const JointCalibration& cal = m_config.calibration;
    double volts[3] = {};
    for (std::size_t i = 0; i < m_inputs.size(); ++i) {
        const Channel& ch = m_inputs[i];
        volts[i] = countsToVolts(std::min(m_list[at + static_cast<int>(i)].value, ch.maxData),
                                 ch.volts, ch.maxData);
        m_lastVolts[i].store(volts[i], std::memory_order_relaxed);
    }
    const bool bit = m_hasStopButton && m_list[at + 3].value != 0;
    reading.angleDeg = cal.angle.toPhysical(volts[0]);
    reading.pressureABar = cal.pressureA.toPhysical(volts[1]);
    reading.pressureBBar = cal.pressureB.toPhysical(volts[2]);
    reading.patientStop = m_hasStopButton && bit == m_config.stopButtonActiveHigh;
    reading.trueAngleDeg = kNaN;  // hardware has no ground truth
    reading.disturbanceNm = kNaN;
}

bool ComediJointDevice::read(JointReading& reading) noexcept {
    if (!m_active) {
        return false;
    }
    if (m_prefetched) {
        // Converted by the previous write()'s list, right after the valve outputs.
        m_prefetched = false;
        takeInputs(m_inputsAt, reading);
        return true;
    }
    // No write() since the last read() (the first tick, or after a failed write): a list of
    // the inputs alone.
    const int n = appendInputs(0);
    if (!m_api->runInstructions(m_list.data(), n)) {
        m_apiFailed = true;
        return false;
    }
    takeInputs(0, reading);
    return true;
}

bool ComediJointDevice::readRaw(JointRawReading& raw) noexcept {
    if (!m_active) {
        return false;
    }
    double volts[3] = {};
    for (std::size_t i = 0; i < m_inputs.size(); ++i) {
        if (!readVolts(m_inputs[i], volts[i])) {
            return false;
        }
        m_lastVolts[i].store(volts[i], std::memory_order_relaxed);
    }
    raw.angleVolts = volts[0];
    raw.pressureAVolts = volts[1];
    raw.pressureBVolts = volts[2];
    return true;
}

bool ComediJointDevice::write(const JointCommand& command) noexcept {
    if (!m_active) {
        return false;
    }
    m_prefetched = false;
    if (!std::isfinite(command.pressureABar) || !std::isfinite(command.pressureBBar)) {
        // A broken controller must not leave the valves at its last value.
        writeSafeOutputs();
        m_apiFailed = false;  // not the card's failure
        return false;
    }
    // One list for the tick: both valves (voltsToCounts clamps to the output range), the
    // heartbeat, then the next tick's inputs.
    const JointCalibration& cal = m_config.calibration;
    const double valveVolts[2] = {cal.valveA.toRaw(command.pressureABar),
                                  cal.valveB.toRaw(command.pressureBBar)};
    int n = 0;
    for (std::size_t i = 0; i < m_outputs.size(); ++i) {
        const Channel& ch = m_outputs[i];
        ComediInstruction& out = m_list[n++];
        out = analogInstruction(ComediInstruction::Kind::WriteAnalog, ch);
        out.value = voltsToCounts(valveVolts[i], ch.volts, ch.maxData);
    }
    const bool toggle = m_hasHeartbeat && m_healthy;
    if (toggle) {
        ComediInstruction& beat = m_list[n++];
        beat = digitalInstruction(ComediInstruction::Kind::WriteDigital,
                                  m_config.heartbeatSubdevice, m_config.heartbeatChannel);
        beat.value = m_heartbeatLevel ? 0u : 1u;
    }
    const int inputsAt = n;
    n += appendInputs(n);
    if (!m_api->runInstructions(m_list.data(), n)) {
        m_apiFailed = true;
        return false;
    }
    if (toggle) {
        m_heartbeatLevel = !m_heartbeatLevel;
    }
    m_inputsAt = inputsAt;
    m_prefetched = true;
    return true;
}

void ComediJointDevice::deactivate() noexcept {
    if (!m_active) {
        return;
    }
    writeSafeOutputs();
    m_prefetched = false;
    if (m_hasHeartbeat) {
        // Released: the watchdog relay drops out (it would anyway once the toggling stops).
        ComediInstruction low =
            digitalInstruction(ComediInstruction::Kind::WriteDigital, m_config.heartbeatSubdevice,
                               m_config.heartbeatChannel);
        m_api->runInstructions(&low, 1);
        m_heartbeatLevel = false;
    }
    m_api->close();
    m_active = false;
}

bool ComediJointDevice::readChannelVolts(ComediInput input, double& volts, int samples,
                                         std::string* error) {
    if (!m_active) {
        setError(error, "comedi joint: not active");
        return false;
    }
    if (samples < 1 || samples > kMaxCalibrationSamples) {
        setError(error, "samples must be between 1 and " + std::to_string(kMaxCalibrationSamples));
        return false;
    }
    const Channel& ch = m_inputs[static_cast<std::size_t>(input)];
    double sum = 0.0;
    for (int i = 0; i < samples; ++i) {
        double v = 0.0;
        if (!readVolts(ch, v)) {
            setError(error, "cannot read subdevice " + std::to_string(ch.subdevice) + " channel " +
                                std::to_string(ch.channel) + ": " + m_api->lastError());
            return false;
        }
        sum += v;
    }
    volts = sum / samples;
    return true;
}

bool ComediJointDevice::writeOutputVolts(ComediOutput output, double volts, std::string* error) {
    if (!m_active) {
        setError(error, "comedi joint: not active");
        return false;
    }
    if (!std::isfinite(volts)) {
        setError(error, "output voltage must be a finite number");
        return false;
    }
    const Channel& ch = m_outputs[static_cast<std::size_t>(output)];
    if (!writeVolts(ch, volts)) {
        setError(error, "cannot write subdevice " + std::to_string(ch.subdevice) + " channel " +
                            std::to_string(ch.channel) + ": " + m_api->lastError());
        return false;
    }
    return true;
}

}  // namespace softcpm
