#include "sim/Disturbance.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/Units.h"

namespace softcpm {

namespace {

/// 0 before x = 0, 1 after x = 1, C1-continuous cubic in between.
double smoothStep(double x) noexcept {
    if (x <= 0.0) {
        return 0.0;
    }
    if (x >= 1.0) {
        return 1.0;
    }
    return x * x * (3.0 - 2.0 * x);
}

/// Smooth 0 -> 1 transition that starts at time 0 and takes riseS (a hard step when riseS = 0).
double smoothRise(double sinceStartS, double riseS) noexcept {
    if (riseS <= 0.0) {
        return sinceStartS >= 0.0 ? 1.0 : 0.0;
    }
    return smoothStep(sinceStartS / riseS);
}

bool fail(std::string* error, const std::string& message) {
    if (error != nullptr) {
        *error = message;
    }
    return false;
}

std::string describe(std::string_view field, double value, std::string_view requirement) {
    std::ostringstream message;
    message << "disturbance " << field << " = " << value << " is not allowed: " << requirement;
    return message.str();
}

}  // namespace

std::string_view disturbanceKindName(DisturbanceKind kind) noexcept {
    switch (kind) {
        case DisturbanceKind::None:
            return "none";
        case DisturbanceKind::Steps:
            return "steps";
        case DisturbanceKind::Sine:
            return "sine";
        case DisturbanceKind::Random:
            return "random";
        case DisturbanceKind::Paper:
            return "paper";
    }
    return "none";
}

std::optional<DisturbanceKind> parseDisturbanceKind(std::string_view name) noexcept {
    for (DisturbanceKind kind :
         {DisturbanceKind::None, DisturbanceKind::Steps, DisturbanceKind::Sine,
          DisturbanceKind::Random, DisturbanceKind::Paper}) {
        if (disturbanceKindName(kind) == name) {
            return kind;
        }
    }
    return std::nullopt;
}

bool validateDisturbanceConfig(const DisturbanceConfig& config, std::string* error) {
    switch (config.kind) {
        case DisturbanceKind::None:
            return true;
        case DisturbanceKind::Steps: {
            if (!(std::isfinite(config.stepRiseTimeS) && config.stepRiseTimeS >= 0.0)) {
                return fail(error, describe("step_rise_time_s", config.stepRiseTimeS,
                                            "it must be finite and >= 0 s"));
            }
            double previousTimeS = -INFINITY;
            for (std::size_t i = 0; i < config.steps.size(); ++i) {
                const DisturbanceStep& step = config.steps[i];
                const std::string field = "steps[" + std::to_string(i) + "]";
                if (!std::isfinite(step.timeS) || step.timeS < previousTimeS) {
                    return fail(error, describe(field + ".time_s", step.timeS,
                                                "step times must be finite and non-decreasing"));
                }
                if (!std::isfinite(step.torqueNm)) {
                    return fail(error,
                                describe(field + ".torque_nm", step.torqueNm, "it must be finite"));
                }
                previousTimeS = step.timeS;
            }
            return true;
        }
        case DisturbanceKind::Sine:
            if (!std::isfinite(config.sineAmplitudeNm)) {
                return fail(error, describe("sine_amplitude_nm", config.sineAmplitudeNm,
                                            "it must be finite"));
            }
            if (!(std::isfinite(config.sineFrequencyHz) && config.sineFrequencyHz >= 0.0)) {
                return fail(error, describe("sine_frequency_hz", config.sineFrequencyHz,
                                            "it must be finite and >= 0 Hz"));
            }
            if (!std::isfinite(config.sinePhaseDeg)) {
                return fail(error,
                            describe("sine_phase_deg", config.sinePhaseDeg, "it must be finite"));
            }
            if (!std::isfinite(config.sineOffsetNm)) {
                return fail(error,
                            describe("sine_offset_nm", config.sineOffsetNm, "it must be finite"));
            }
            return true;
        case DisturbanceKind::Random:
            if (!(std::isfinite(config.randomSigmaNm) && config.randomSigmaNm >= 0.0)) {
                return fail(error, describe("random_sigma_nm", config.randomSigmaNm,
                                            "it must be finite and >= 0 N*m"));
            }
            if (!(std::isfinite(config.randomBandwidthHz) && config.randomBandwidthHz > 0.0)) {
                return fail(error, describe("random_bandwidth_hz", config.randomBandwidthHz,
                                            "it must be finite and > 0 Hz"));
            }
            return true;
        case DisturbanceKind::Paper:
            if (!std::isfinite(config.paperPulseAmplitudeNm)) {
                return fail(error, describe("paper_pulse_amplitude_nm",
                                            config.paperPulseAmplitudeNm, "it must be finite"));
            }
            if (!(std::isfinite(config.paperPulsePeriodS) && config.paperPulsePeriodS > 0.0)) {
                return fail(error, describe("paper_pulse_period_s", config.paperPulsePeriodS,
                                            "it must be finite and > 0 s"));
            }
            if (!(config.paperPulseDurationS > 0.0 &&
                  config.paperPulseDurationS <= config.paperPulsePeriodS)) {
                return fail(error, describe("paper_pulse_duration_s", config.paperPulseDurationS,
                                            "it must be in (0, paper_pulse_period_s]"));
            }
            if (!(config.paperPulseRiseS >= 0.0 &&
                  2.0 * config.paperPulseRiseS <= config.paperPulseDurationS)) {
                return fail(error, describe("paper_pulse_rise_s", config.paperPulseRiseS,
                                            "it must be in [0, paper_pulse_duration_s / 2]"));
            }
            if (!(std::isfinite(config.paperFirstPulseS) && config.paperFirstPulseS >= 0.0)) {
                return fail(error, describe("paper_first_pulse_s", config.paperFirstPulseS,
                                            "it must be finite and >= 0 s"));
            }
            if (!std::isfinite(config.paperWaveAmplitudeNm)) {
                return fail(error, describe("paper_wave_amplitude_nm", config.paperWaveAmplitudeNm,
                                            "it must be finite"));
            }
            if (!(std::isfinite(config.paperWaveFrequencyHz) &&
                  config.paperWaveFrequencyHz >= 0.0)) {
                return fail(error, describe("paper_wave_frequency_hz", config.paperWaveFrequencyHz,
                                            "it must be finite and >= 0 Hz"));
            }
            return true;
    }
    return fail(error, "disturbance kind is not one of none, steps, sine, random, paper");
}

DisturbanceSource::DisturbanceSource(const DisturbanceConfig& config, std::uint64_t seed)
    : m_config(config), m_seed(seed), m_generator(seed) {
    std::string error;
    if (!validateDisturbanceConfig(m_config, &error)) {
        throw std::invalid_argument(error);
    }
}

void DisturbanceSource::reset() noexcept {
    m_generator.seed(m_seed);
    m_normal.reset();
    m_randomValueNm = 0.0;
    m_randomTimeS = 0.0;
    m_randomElapsedS = -1.0;
}

double DisturbanceSource::torqueNm(double tS) noexcept {
    switch (m_config.kind) {
        case DisturbanceKind::None:
            return 0.0;
        case DisturbanceKind::Steps:
            return stepsTorqueNm(tS);
        case DisturbanceKind::Sine:
            return sineTorqueNm(tS);
        case DisturbanceKind::Random:
            return randomTorqueNm(tS);
        case DisturbanceKind::Paper:
            return paperTorqueNm(tS);
    }
    return 0.0;
}

double DisturbanceSource::stepsTorqueNm(double tS) const noexcept {
    // Superpose the level changes: continuous even when a step arrives mid-transition.
    double torque = 0.0;
    double previousLevel = 0.0;
    for (const DisturbanceStep& step : m_config.steps) {
        if (step.timeS > tS) {
            break;  // sorted: no later step has started either
        }
        torque +=
            (step.torqueNm - previousLevel) * smoothRise(tS - step.timeS, m_config.stepRiseTimeS);
        previousLevel = step.torqueNm;
    }
    return torque;
}

double DisturbanceSource::sineTorqueNm(double tS) const noexcept {
    return m_config.sineOffsetNm +
           m_config.sineAmplitudeNm * std::sin(2.0 * kPi * m_config.sineFrequencyHz * tS +
                                               degToRad(m_config.sinePhaseDeg));
}

double DisturbanceSource::randomTorqueNm(double tS) noexcept {
    const double elapsedS = tS - m_randomTimeS;
    if (!(elapsedS > 0.0)) {
        return m_randomValueNm;
    }
    // Exact discretisation of the Ornstein-Uhlenbeck process: the stationary deviation is
    // sigma for any query spacing, so the plant's substep size does not change the torque's
    // statistics.
    if (elapsedS != m_randomElapsedS) {
        const double correlationTimeS = 1.0 / (2.0 * kPi * m_config.randomBandwidthHz);
        m_randomDecay = std::exp(-elapsedS / correlationTimeS);
        m_randomInnovationNm =
            m_config.randomSigmaNm * std::sqrt(1.0 - m_randomDecay * m_randomDecay);
        m_randomElapsedS = elapsedS;
    }
    m_randomValueNm =
        m_randomValueNm * m_randomDecay + m_randomInnovationNm * m_normal(m_generator);
    m_randomTimeS = tS;
    return m_randomValueNm;
}

double DisturbanceSource::paperTorqueNm(double tS) const noexcept {
    const double wave =
        m_config.paperWaveAmplitudeNm * std::sin(2.0 * kPi * m_config.paperWaveFrequencyHz * tS);
    return wave + paperPulseNm(tS);
}

double DisturbanceSource::paperPulseNm(double tS) const noexcept {
    const double sinceFirstS = tS - m_config.paperFirstPulseS;
    if (sinceFirstS < 0.0) {
        return 0.0;
    }
    const double period = m_config.paperPulsePeriodS;
    const double inPulseS = sinceFirstS - period * std::floor(sinceFirstS / period);
    const double duration = m_config.paperPulseDurationS;
    const double rise = m_config.paperPulseRiseS;
    double shape = 0.0;
    if (inPulseS < duration) {
        // Rising edge from the start, falling edge ending exactly at the pulse's end.
        shape = smoothRise(inPulseS, rise) * smoothRise(duration - inPulseS, rise);
    }
    return m_config.paperPulseAmplitudeNm * shape;
}

void DisturbanceSource::fillSine(double offset, double amplitude, double frequencyHz,
                                 double phaseRad, double startS, double stepS, int count,
                                 double* out) noexcept {
    // sin(a + i*d) by the angle-addition rotation: one sin/cos pair per call, not per time.
    const double omega = 2.0 * kPi * frequencyHz;
    double sine = std::sin(omega * startS + phaseRad);
    double cosine = std::cos(omega * startS + phaseRad);
    const double stepSine = std::sin(omega * stepS);
    const double stepCosine = std::cos(omega * stepS);
    for (int i = 0; i < count; ++i) {
        out[i] = offset + amplitude * sine;
        const double next = sine * stepCosine + cosine * stepSine;
        cosine = cosine * stepCosine - sine * stepSine;
        sine = next;
    }
}

void DisturbanceSource::torquesNm(double startS, double stepS, int count, double* out) noexcept {
    switch (m_config.kind) {
        case DisturbanceKind::Sine:
            fillSine(m_config.sineOffsetNm, m_config.sineAmplitudeNm, m_config.sineFrequencyHz,
                     degToRad(m_config.sinePhaseDeg), startS, stepS, count, out);
            return;
        case DisturbanceKind::Paper:
            fillSine(0.0, m_config.paperWaveAmplitudeNm, m_config.paperWaveFrequencyHz, 0.0, startS,
                     stepS, count, out);
            for (int i = 0; i < count; ++i) {
                out[i] += paperPulseNm(startS + i * stepS);
            }
            return;
        case DisturbanceKind::None:
        case DisturbanceKind::Steps:
        case DisturbanceKind::Random:
            break;
    }
    for (int i = 0; i < count; ++i) {
        out[i] = torqueNm(startS + i * stepS);
    }
}

}  // namespace softcpm
