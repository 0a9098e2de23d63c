#pragma once
/// @file Disturbance.h
/// External torque profiles applied to the simulated joint: held steps, a sine, band-limited
/// random noise and a cylinder-like profile standing in for the paper's (lost) Figure 9.

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

namespace softcpm {

/// Which profile a DisturbanceSource produces.
enum class DisturbanceKind { None, Steps, Sine, Random, Paper };

/// Name used in scenario files: "none", "steps", "sine", "random", "paper". Any thread.
std::string_view disturbanceKindName(DisturbanceKind kind) noexcept;

/// Inverse of disturbanceKindName (exact, lower case); std::nullopt when unknown. Any thread.
std::optional<DisturbanceKind> parseDisturbanceKind(std::string_view name) noexcept;

/// One level of the Steps profile: from timeS on, the torque moves to torqueNm and holds.
struct DisturbanceStep {
    double timeS = 0.0;
    double torqueNm = 0.0;
};

/// Everything a disturbance profile needs. Only the fields of the selected kind are used (and
/// validated). Positive torque acts in the direction of positive joint angle. Plain data.
struct DisturbanceConfig {
    DisturbanceKind kind = DisturbanceKind::None;

    // Steps: the torque is 0 before the first step and holds each level until the next step;
    // each change is spread over stepRiseTimeS with a smoothstep so the torque is continuous.
    std::vector<DisturbanceStep> steps;  ///< sorted by non-decreasing timeS
    double stepRiseTimeS = 0.05;         ///< duration of each transition; 0 gives a hard step

    // Sine: offset + amplitude * sin(2*pi*f*t + phase).
    double sineAmplitudeNm = 1.0;
    double sineFrequencyHz = 0.1;
    double sinePhaseDeg = 0.0;
    double sineOffsetNm = 0.0;

    // Random: Ornstein-Uhlenbeck process (first-order low-pass of white noise) started at 0,
    // stationary standard deviation randomSigmaNm, corner frequency randomBandwidthHz.
    double randomSigmaNm = 0.5;
    double randomBandwidthHz = 1.0;

    // Paper: a pneumatic cylinder pushing on the joint. Smooth pulses of paperPulseAmplitudeNm
    // starting at paperFirstPulseS and then every paperPulsePeriodS, each lasting
    // paperPulseDurationS (rise and fall included), on top of a slow sine wave.
    double paperPulseAmplitudeNm = 2.0;
    double paperPulsePeriodS = 10.0;
    double paperPulseDurationS = 4.0;
    double paperPulseRiseS = 0.3;  ///< rise time at the start and fall time at the end
    double paperFirstPulseS = 5.0;
    double paperWaveAmplitudeNm = 1.0;
    double paperWaveFrequencyHz = 0.05;
};

/// Checks the fields of the selected kind. Returns false and writes a message naming the
/// offending field into @p error (if non-null). Off the loop.
bool validateDisturbanceConfig(const DisturbanceConfig& config, std::string* error);

/// Produces the configured disturbance torque over time. Deterministic for a given config,
/// seed and sequence of query times.
class DisturbanceSource {
public:
    /// Copies and validates the config (throws std::invalid_argument naming the field) and
    /// seeds the random generator. Off the loop.
    DisturbanceSource(const DisturbanceConfig& config, std::uint64_t seed);

    /// Torque in N*m at time tS (seconds). The random kind advances its state from the previous
    /// query time; query with non-decreasing times (an earlier time returns the current value
    /// unchanged). Control thread: no allocation, lock or exception.
    double torqueNm(double tS) noexcept;

    /// Torques at the @p count times startS + i*stepS (i = 0..count-1) into @p out, the same
    /// values (to rounding) as count calls of torqueNm: the plant asks once per step for all its
    /// substeps. Sinusoids advance by an exact rotation instead of a sin per time; the random
    /// kind reuses its decay factor for equal spacing. Control thread: no allocation.
    void torquesNm(double startS, double stepS, int count, double* out) noexcept;

    /// Restarts from time 0 with the original seed, so a rerun repeats the same torque.
    /// Control thread or off the loop.
    void reset() noexcept;

    /// The validated configuration. Any thread.
    const DisturbanceConfig& config() const noexcept { return m_config; }

private:
    double stepsTorqueNm(double tS) const noexcept;
    double sineTorqueNm(double tS) const noexcept;
    double randomTorqueNm(double tS) noexcept;
    double paperTorqueNm(double tS) const noexcept;
    double paperPulseNm(double tS) const noexcept;
    /// offset + amplitude*sin(2*pi*f*t + phase) at count equally spaced times.
    static void fillSine(double offset, double amplitude, double frequencyHz, double phaseRad,
                         double startS, double stepS, int count, double* out) noexcept;

    DisturbanceConfig m_config;
    std::uint64_t m_seed;
    std::mt19937_64 m_generator;
    std::normal_distribution<double> m_normal;
    double m_randomValueNm = 0.0;
    double m_randomTimeS = 0.0;
    double m_randomElapsedS = -1.0;  ///< spacing the two factors below were computed for
    double m_randomDecay = 0.0;
    double m_randomInnovationNm = 0.0;
};

}  // namespace softcpm
