#include "sim/PamJointPlant.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/Units.h"

namespace softcpm {

namespace {

/// Commands kept while they wait out the dead time. At a 1 ms loop and the largest allowed
/// dead time (50 ms) about 51 are pending; 1024 leaves room for loops down to ~50 us.
constexpr std::size_t kCommandHistoryCapacity = 1024;

/// Slack on the dead-time comparison so that accumulated floating-point time does not push a
/// command that is due exactly at a substep boundary into the next substep.
constexpr double kTimeToleranceS = 1.0e-9;

/// Decorrelates the disturbance stream from the sensor-noise stream (splitmix64 finaliser).
std::uint64_t mixSeed(std::uint64_t seed) noexcept {
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

const PlantParameters& validated(const PlantParameters& params) {
    std::string error;
    if (!validatePlantParameters(params, &error)) {
        throw std::invalid_argument(error);
    }
    return params;
}

}  // namespace

PamJointPlant::PamJointPlant(const PlantParameters& params, const DisturbanceConfig& disturbance,
                             std::uint64_t seed)
    : m_params(validated(params)),
      m_disturbance(disturbance, mixSeed(seed)),
      m_seed(seed),
      m_noiseGenerator(seed),
      m_muscle(muscleCoefficients(m_params)),
      m_inertiaKgM2(jointInertiaKgM2(m_params)),
      m_supplyPa(barToPa(m_params.supplyPressureBar)),
      m_hardStopRad(degToRad(m_params.hardStopAngleDeg)),
      m_coulombScaleRadPerS(degToRad(m_params.coulombVelocityScaleDegPerS)),
      m_travelRatio(m_params.pulleyRadiusM / m_params.muscleRestLengthM),
      m_gravityTorqueNm(-m_params.linkMassKg * kGravity * m_params.linkComDistanceM),
      m_substeps(static_cast<int>(m_params.integrationSubsteps)),
      m_angleStepDeg(m_params.angleSensorSpanDeg / std::exp2(m_params.angleAdcBits)),
      m_angleMaxCode(std::exp2(m_params.angleAdcBits) - 1.0),
      m_pressureStepBar(m_params.pressureSensorRangeBar / std::exp2(m_params.pressureAdcBits)),
      m_pressureMaxCode(std::exp2(m_params.pressureAdcBits) - 1.0),
      m_substepTorquesNm(static_cast<std::size_t>(m_substeps)),
      m_commandHistory(kCommandHistoryCapacity) {
    reset(0.0, 0.0, 0.0);
}

void PamJointPlant::reset(double initialAngleDeg, double initialPressureABar,
                          double initialPressureBBar) {
    if (!std::isfinite(initialAngleDeg)) {
        throw std::invalid_argument("initial angle must be finite");
    }
    const double supply = m_params.supplyPressureBar;
    for (double pressure : {initialPressureABar, initialPressureBBar}) {
        if (!(pressure >= 0.0 && pressure <= supply)) {
            throw std::invalid_argument(
                "initial pressure " + std::to_string(pressure) +
                " bar is outside [0, supply_pressure_bar = " + std::to_string(supply) + "]");
        }
    }
    m_timeS = 0.0;
    m_angleRad = degToRad(initialAngleDeg);
    m_velocityRadPerS = 0.0;
    m_pressureAPa = barToPa(initialPressureABar);
    m_pressureBPa = barToPa(initialPressureBBar);
    m_commandAPa = m_pressureAPa;
    m_commandBPa = m_pressureBPa;

    // The settled valves behave as if they had been given these commands long ago.
    m_historyOldest = 0;
    m_historyCount = 1;
    m_commandHistory[0] = {-std::numeric_limits<double>::infinity(), m_commandAPa, m_commandBPa};

    m_noiseGenerator.seed(m_seed);
    m_normal.reset();
    m_disturbance.reset();
    refreshState(m_disturbance.torqueNm(0.0));
}

void PamJointPlant::setValveCommands(double pressureABar, double pressureBBar) noexcept {
    if (!std::isnan(pressureABar)) {
        m_commandAPa = std::clamp(barToPa(pressureABar), 0.0, m_supplyPa);
    }
    if (!std::isnan(pressureBBar)) {
        m_commandBPa = std::clamp(barToPa(pressureBBar), 0.0, m_supplyPa);
    }
    pushCommand(m_commandAPa, m_commandBPa);
    m_state.commandABar = paToBar(m_commandAPa);
    m_state.commandBBar = paToBar(m_commandBPa);
}

void PamJointPlant::pushCommand(double pressureAPa, double pressureBPa) noexcept {
    const std::size_t capacity = m_commandHistory.size();
    TimedCommand& newest = m_commandHistory[(m_historyOldest + m_historyCount - 1) % capacity];
    if (newest.timeS == m_timeS) {
        newest.pressureAPa = pressureAPa;  // several commands in one instant: the last wins
        newest.pressureBPa = pressureBPa;
        return;
    }
    if (m_historyCount == capacity) {
        // Overflow only happens with more than `capacity` commands inside one dead time;
        // dropping the oldest lets the next one act slightly early rather than allocating.
        m_historyOldest = (m_historyOldest + 1) % capacity;
        --m_historyCount;
    }
    m_commandHistory[(m_historyOldest + m_historyCount) % capacity] = {m_timeS, pressureAPa,
                                                                       pressureBPa};
    ++m_historyCount;
}

const PamJointPlant::TimedCommand& PamJointPlant::delayedCommand(double tS) noexcept {
    // The valve acts on the newest command issued at or before t - dead time.
    const std::size_t capacity = m_commandHistory.size();
    const double dueBeforeS = tS - m_params.valveDeadTimeS + kTimeToleranceS;
    while (m_historyCount > 1 &&
           m_commandHistory[(m_historyOldest + 1) % capacity].timeS <= dueBeforeS) {
        m_historyOldest = (m_historyOldest + 1) % capacity;
        --m_historyCount;
    }
    return m_commandHistory[m_historyOldest];
}

// Inlined into the substep loop, its hot caller (the only other one is off the loop).
[[gnu::always_inline]] inline PamJointPlant::TorqueTerms PamJointPlant::evaluateTorque(
    double angleRad, double cosAngle, double velocityRadPerS, double pressureAPa,
    double pressureBPa, double disturbanceNm) const noexcept {
    const PlantParameters& p = m_params;
    const double r = p.pulleyRadiusM;
    const double travelRatio = m_travelRatio;  // d(eps)/d(theta) = r/L0

    // Muscle a shortens as theta rises, muscle b lengthens.
    const double contractionA = p.musclePreContraction + travelRatio * angleRad;
    const double contractionB = p.musclePreContraction - travelRatio * angleRad;
    const double contractionRate = travelRatio * velocityRadPerS;
    const double pressureABar = paToBar(pressureAPa);
    const double pressureBBar = paToBar(pressureBPa);

    TorqueTerms terms;
    terms.tensionAN = muscleTensionN(p, m_muscle, pressureABar, contractionA, contractionRate);
    terms.tensionBN = muscleTensionN(p, m_muscle, pressureBBar, contractionB, -contractionRate);

    // A taut muscle's damping B*L0*eps' opposes the joint motion with B*r^2 either way.
    double dampingNmsPerRad = p.viscousFrictionNmsPerRad;
    if (terms.tensionAN > 0.0) {
        dampingNmsPerRad +=
            (p.muscleDampingB0NsPerM + p.muscleDampingB1NsPerMPerBar * pressureABar) * r * r;
    }
    if (terms.tensionBN > 0.0) {
        dampingNmsPerRad +=
            (p.muscleDampingB0NsPerM + p.muscleDampingB1NsPerMPerBar * pressureBBar) * r * r;
    }

    // tanh(x) rounds to +/-1 exactly for |x| >= 20 (1 - tanh(20) = 8.5e-18 < half an ulp):
    // at working speeds the library call is skipped without changing a bit.
    const double frictionArgument = velocityRadPerS / m_coulombScaleRadPerS;
    const double friction = frictionArgument >= 20.0    ? 1.0
                            : frictionArgument <= -20.0 ? -1.0
                                                        : std::tanh(frictionArgument);
    const double coulombNm = p.coulombFrictionNm * friction;
    const double coulombSlope =
        p.coulombFrictionNm * (1.0 - friction * friction) / m_coulombScaleRadPerS;

    const double gravityNm = m_gravityTorqueNm * cosAngle;

    // One-sided stops: spring-damper in contact, but never pulling the joint into the stop.
    double stopNm = 0.0;
    double stopStiffness = 0.0;
    double stopDamping = 0.0;
    const double overUpper = angleRad - m_hardStopRad;
    const double overLower = -m_hardStopRad - angleRad;
    if (overUpper > 0.0) {
        const double contact =
            -p.hardStopStiffnessNmPerRad * overUpper - p.hardStopDampingNmsPerRad * velocityRadPerS;
        if (contact < 0.0) {
            stopNm = contact;
            stopStiffness = p.hardStopStiffnessNmPerRad;
            stopDamping = p.hardStopDampingNmsPerRad;
        }
    } else if (overLower > 0.0) {
        const double contact =
            p.hardStopStiffnessNmPerRad * overLower - p.hardStopDampingNmsPerRad * velocityRadPerS;
        if (contact > 0.0) {
            stopNm = contact;
            stopStiffness = p.hardStopStiffnessNmPerRad;
            stopDamping = p.hardStopDampingNmsPerRad;
        }
    }

    // The muscle damping is already inside the tensions; only the joint's viscous part is
    // added explicitly here.
    terms.torqueNm = (terms.tensionAN - terms.tensionBN) * r -
                     p.viscousFrictionNmsPerRad * velocityRadPerS - coulombNm + gravityNm + stopNm +
                     disturbanceNm;
    terms.dTorqueDVelocity = -dampingNmsPerRad - coulombSlope - stopDamping;
    terms.dTorqueDAngle = -stopStiffness;
    return terms;
}

namespace {

/// Rotates (cos a, sin a) to (cos(a + d), sin(a + d)). The joint turns by about 1e-3 rad per
/// substep at most (10 rad/s at 0.1 ms); below |d| = 0.01 the Taylor series here is exact to
/// double precision (the first omitted term, d^7/5040, is under 2e-18); larger turns take the
/// library functions.
void rotate(double& cosAngle, double& sinAngle, double d) noexcept {
    double cosD;
    double sinD;
    if (std::abs(d) < 1.0e-2) {
        const double d2 = d * d;
        cosD = 1.0 - d2 * (0.5 - d2 * (1.0 / 24.0 - d2 * (1.0 / 720.0)));
        sinD = d * (1.0 - d2 * (1.0 / 6.0 - d2 * (1.0 / 120.0)));
    } else {
        cosD = std::cos(d);
        sinD = std::sin(d);
    }
    const double nextCos = cosAngle * cosD - sinAngle * sinD;
    sinAngle = sinAngle * cosD + cosAngle * sinD;
    cosAngle = nextCos;
}

}  // namespace

void PamJointPlant::step(double dtS) noexcept {
    if (!(dtS > 0.0) || !std::isfinite(dtS)) {
        return;
    }
    const double h = dtS / m_substeps;
    const double lagFactor = std::exp(-h / m_params.valveTimeConstantS);
    const double maxPressureChangePa = barToPa(m_params.valveRateLimitBarPerS) * h;
    const double startS = m_timeS;
    // One disturbance query and one sin/cos pair per step; the substeps advance both.
    m_disturbance.torquesNm(startS, h, m_substeps, m_substepTorquesNm.data());
    double cosAngle = std::cos(m_angleRad);
    double sinAngle = std::sin(m_angleRad);

    for (int i = 0; i < m_substeps; ++i) {
        const double disturbanceNm =
            m_substepTorquesNm[static_cast<std::size_t>(i)] + m_extraTorqueNm;
        const TorqueTerms terms = evaluateTorque(m_angleRad, cosAngle, m_velocityRadPerS,
                                                 m_pressureAPa, m_pressureBPa, disturbanceNm);

        // Linearly implicit in the stiff terms (friction, damping, stop contact), explicit in
        // the rest; then the angle uses the new velocity (symplectic Euler ordering).
        const double effectiveInertia =
            m_inertiaKgM2 - h * terms.dTorqueDVelocity - h * h * terms.dTorqueDAngle;
        const double velocityChange =
            h * (terms.torqueNm + h * terms.dTorqueDAngle * m_velocityRadPerS) / effectiveInertia;
        m_velocityRadPerS = m_blocked ? 0.0 : m_velocityRadPerS + velocityChange;
        const double turn = h * m_velocityRadPerS;
        m_angleRad += turn;
        rotate(cosAngle, sinAngle, turn);

        // Valves: exact first-order lag towards the delayed command, then the flow limit.
        const TimedCommand& command = delayedCommand(m_timeS);
        auto advanceValve = [&](double pressurePa, double targetPa) {
            const double lagged = targetPa + (pressurePa - targetPa) * lagFactor;
            const double change =
                std::clamp(lagged - pressurePa, -maxPressureChangePa, maxPressureChangePa);
            return std::clamp(pressurePa + change, 0.0, m_supplyPa);
        };
        m_pressureAPa = advanceValve(m_pressureAPa, command.pressureAPa);
        m_pressureBPa = advanceValve(m_pressureBPa, command.pressureBPa);

        m_timeS = startS + (i + 1) * h;
    }
    m_timeS = startS + dtS;
    refreshState(m_disturbance.torqueNm(m_timeS) + m_extraTorqueNm);
}

void PamJointPlant::refreshState(double disturbanceNm) noexcept {
    // Only the tensions are reported: no need for the friction and gravity terms here.
    const PlantParameters& p = m_params;
    const double travelRatio = p.pulleyRadiusM / p.muscleRestLengthM;
    const double contractionRate = travelRatio * m_velocityRadPerS;
    m_state.muscleForceAN =
        muscleTensionN(p, m_muscle, paToBar(m_pressureAPa),
                       p.musclePreContraction + travelRatio * m_angleRad, contractionRate);
    m_state.muscleForceBN =
        muscleTensionN(p, m_muscle, paToBar(m_pressureBPa),
                       p.musclePreContraction - travelRatio * m_angleRad, -contractionRate);
    m_state.angleDeg = radToDeg(m_angleRad);
    m_state.velocityDegPerS = radToDeg(m_velocityRadPerS);
    m_state.pressureABar = paToBar(m_pressureAPa);
    m_state.pressureBBar = paToBar(m_pressureBPa);
    m_state.commandABar = paToBar(m_commandAPa);
    m_state.commandBBar = paToBar(m_commandBPa);
    m_state.disturbanceNm = disturbanceNm;
    m_state.timeS = m_timeS;
    m_state.atHardStop = std::abs(m_angleRad) > m_hardStopRad;
}

PlantMeasurement PamJointPlant::measure() noexcept {
    // Draw all three every time so the noise stream does not depend on the sigmas.
    const double angleNoise = m_normal(m_noiseGenerator);
    const double pressureANoise = m_normal(m_noiseGenerator);
    const double pressureBNoise = m_normal(m_noiseGenerator);

    // Potentiometer centred on theta = 0: code 2^(bits-1) reads exactly 0.
    const double halfSpanDeg = 0.5 * m_params.angleSensorSpanDeg;
    const double angleDeg = m_state.angleDeg + m_params.angleNoiseSigmaDeg * angleNoise;
    const double angleCode =
        std::clamp(std::round((angleDeg + halfSpanDeg) / m_angleStepDeg), 0.0, m_angleMaxCode);

    auto readPressure = [&](double trueBar, double noise) {
        const double bar = trueBar + m_params.pressureNoiseSigmaBar * noise;
        return std::clamp(std::round(bar / m_pressureStepBar), 0.0, m_pressureMaxCode) *
               m_pressureStepBar;
    };

    PlantMeasurement measurement;
    measurement.angleDeg = angleCode * m_angleStepDeg - halfSpanDeg;
    measurement.pressureABar = readPressure(m_state.pressureABar, pressureANoise);
    measurement.pressureBBar = readPressure(m_state.pressureBBar, pressureBNoise);
    return measurement;
}

double PamJointPlant::equilibriumPressureDifferenceBar(double angleDeg,
                                                       double nominalPressureBar) const {
    const double supplyBar = m_params.supplyPressureBar;
    if (!(nominalPressureBar >= 0.0 && nominalPressureBar <= supplyBar) ||
        !std::isfinite(angleDeg)) {
        throw std::invalid_argument(
            "nominal pressure must lie in [0, supply_pressure_bar] and "
            "the angle must be finite");
    }
    const double angleRad = degToRad(angleDeg);
    auto staticTorque = [&](double dpBar) {
        return evaluateTorque(angleRad, std::cos(angleRad), 0.0,
                              barToPa(nominalPressureBar + dpBar),
                              barToPa(nominalPressureBar - dpBar), 0.0)
            .torqueNm;
    };
    // Both muscle pressures must stay inside [0, supply].
    double low = std::max(-nominalPressureBar, nominalPressureBar - supplyBar);
    double high = std::min(supplyBar - nominalPressureBar, nominalPressureBar);
    if (staticTorque(low) > 0.0 || staticTorque(high) < 0.0) {
        throw std::domain_error("no pressure difference within the supply holds the joint at " +
                                std::to_string(angleDeg) +
                                " deg with p0 = " + std::to_string(nominalPressureBar) + " bar");
    }
    // The torque rises monotonically with dp, so bisection is robust (also where a muscle
    // goes slack and the slope changes).
    for (int i = 0; i < 200 && high - low > 1.0e-12; ++i) {
        const double middle = 0.5 * (low + high);
        if (staticTorque(middle) < 0.0) {
            low = middle;
        } else {
            high = middle;
        }
    }
    return 0.5 * (low + high);
}

}  // namespace softcpm
