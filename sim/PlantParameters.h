#pragma once
/// @file PlantParameters.h
/// Physical parameters of the simulated PAM joint, their self-description (name, unit, range,
/// source) and the closed-form pieces of the model that other code needs without a plant: the
/// static muscle force and the linearised control gain. See docs/plant.md for the equations.

#include <string>
#include <string_view>
#include <vector>

#include <algorithm>

#include "core/ParameterSpec.h"
#include "core/Units.h"

namespace softcpm {

/// Every number of the plant model. Field names carry their unit; defaults are the reference
/// plant (Festo MAS-10-300N pair, MAC PPC5C valves, 2 kg limb). Plain data; any thread may
/// read or copy it. Integer-valued fields (bits, substeps) are stored as double so that the
/// whole struct goes through one registry; the registry rejects non-integers for them.
struct PlantParameters {
    // --- muscles (Festo MAS-10-300N) ---
    double muscleInnerRadiusM = 0.005;      ///< r0, inner radius of the bladder
    double muscleRestLengthM = 0.300;       ///< L0, nominal (uncontracted) length
    double muscleBraidAngleDeg = 20.0;      ///< alpha0, braid angle at rest length
    double muscleEndCorrection = 1.5;       ///< k, end-effect correction on contraction (1)
    double musclePreContraction = 0.10;     ///< eps0, contraction of both muscles at theta = 0
    double muscleStiffnessK0NPerM = 100.0;  ///< K0 of the extra bladder elasticity K = K0 + K1*p
    double muscleStiffnessK1NPerMPerBar = 20.0;  ///< K1, pressure slope of K
    double muscleDampingB0NsPerM = 5.0;          ///< B0 of the muscle damping B = B0 + B1*p
    double muscleDampingB1NsPerMPerBar = 2.0;    ///< B1, pressure slope of B

    // --- geometry ---
    double pulleyRadiusM = 0.043;  ///< r, lever arm of both muscles on the joint

    // --- load ---
    double linkMassKg = 2.0;                   ///< M, link plus limb
    double linkComDistanceM = 0.20;            ///< l, joint axis to centre of mass
    double extraInertiaKgM2 = 0.01;            ///< J0, pulley and link inertia about the axis
    double viscousFrictionNmsPerRad = 0.2;     ///< viscous joint friction
    double coulombFrictionNm = 0.3;            ///< Coulomb joint friction magnitude
    double coulombVelocityScaleDegPerS = 0.5;  ///< omega_s of tanh(omega/omega_s)

    // --- hard stops (symmetric, beyond the rated +/-40 deg) ---
    double hardStopAngleDeg = 42.0;             ///< |theta| where the stops engage
    double hardStopStiffnessNmPerRad = 2000.0;  ///< contact stiffness
    double hardStopDampingNmsPerRad = 20.0;     ///< contact damping (only while in contact)

    // --- valves (MAC PPC5C) and supply ---
    double valveTimeConstantS = 0.025;    ///< first-order lag of the regulated pressure
    double valveRateLimitBarPerS = 40.0;  ///< flow limit expressed as max |dp/dt|
    double valveDeadTimeS = 0.001;        ///< pure delay from command to valve (DAQ + electronics)
    double supplyPressureBar = 5.88;      ///< gauge supply; ceiling of both muscle pressures

    // --- sensors ---
    double angleSensorSpanDeg = 340.0;     ///< electrical span of the potentiometer
    double angleAdcBits = 16.0;            ///< resolution of the angle A/D
    double angleNoiseSigmaDeg = 0.01;      ///< white noise on the angle reading
    double pressureSensorRangeBar = 10.0;  ///< full scale of the pressure transducers
    double pressureAdcBits = 12.0;         ///< resolution of the pressure A/D
    double pressureNoiseSigmaBar = 0.005;  ///< white noise on each pressure reading

    // --- integration ---
    double integrationSubsteps = 10.0;  ///< integration steps per call of step(dt)
};

/// Every plant parameter with its snake_case name, unit, default, range, description and the
/// source of the default. Built once; any thread (the first call initialises a static).
const std::vector<ParameterSpec>& plantParameterSpecs();

/// Sets one parameter by its spec name. Returns false, leaves @p params unchanged and writes a
/// message naming the parameter and its allowed range into @p error (if non-null) when the name
/// is unknown or the value is NaN, out of range, or not an integer where one is required.
/// Off the loop.
bool setPlantParameter(PlantParameters& params, std::string_view name, double value,
                       std::string* error);

/// Reads one parameter by its spec name. Throws std::out_of_range on an unknown name.
/// Off the loop.
double plantParameter(const PlantParameters& params, std::string_view name);

/// The reference plant: the defaults of plantParameterSpecs(). Any thread.
PlantParameters referencePlantParameters();

/// Checks every field against its spec (range, integrality). Returns false and writes a message
/// naming the first offending parameter into @p error (if non-null). Off the loop.
bool validatePlantParameters(const PlantParameters& params, std::string* error);

/// J = M*l^2 + J0 in kg*m^2. Any thread.
double jointInertiaKgM2(const PlantParameters& params) noexcept;

/// Contraction at which the static muscle force reaches zero:
/// eps_max = (1 - sqrt(b/a)) / k with a = 3/tan^2(alpha0), b = 1/sin^2(alpha0). Any thread.
double muscleMaxContraction(const PlantParameters& params) noexcept;

/// The braid terms of the force model, computed once per parameter set because they cost a
/// tan, a sin and a sqrt; the plant's 10 kHz substeps use them through the overloads below.
struct MuscleCoefficients {
    double areaM2 = 0.0;          ///< pi*r0^2
    double a = 0.0;               ///< 3/tan^2(alpha0)
    double b = 0.0;               ///< 1/sin^2(alpha0)
    double maxContraction = 0.0;  ///< eps_max, where the force reaches zero
};

/// Precomputes the braid terms of @p params. Any thread.
MuscleCoefficients muscleCoefficients(const PlantParameters& params) noexcept;

/// Static muscle force F = pi*r0^2*P*[a*(1 - k*eps)^2 - b] in N, for gauge pressure P in bar
/// (negative pressures count as zero) and contraction eps (positive = shorter than L0). Zero
/// at and beyond eps_max: a muscle cannot push. Any thread, real-time safe.
double muscleStaticForceN(const PlantParameters& params, double pressureBar,
                          double contraction) noexcept;

/// Cable tension of one muscle in N: the static force minus the extra bladder elasticity
/// (K0 + K1*P)*L0*eps and the damping (B0 + B1*P)*L0*eps' (eps' in 1/s, positive when
/// shortening), clipped at zero because a muscle cannot push. Any thread, real-time safe.
double muscleTensionN(const PlantParameters& params, double pressureBar, double contraction,
                      double contractionRatePerS) noexcept;

/// muscleStaticForceN with precomputed coefficients. Any thread, real-time safe. Inline: the
/// plant calls it twice per 0.1 ms substep.
inline double muscleStaticForceN(const PlantParameters& params,
                                 const MuscleCoefficients& coefficients, double pressureBar,
                                 double contraction) noexcept {
    // Past eps_max the quadratic would rise again (at eps > 1/k); physically the muscle is
    // fully contracted and slack, so cut it off there instead of at the sign change alone.
    if (!(pressureBar > 0.0) || contraction >= coefficients.maxContraction) {
        return 0.0;
    }
    const double shape = 1.0 - params.muscleEndCorrection * contraction;
    const double force = coefficients.areaM2 * barToPa(pressureBar) *
                         (coefficients.a * shape * shape - coefficients.b);
    return std::max(0.0, force);
}

/// muscleTensionN with precomputed coefficients. Any thread, real-time safe. Inline, as above.
inline double muscleTensionN(const PlantParameters& params, const MuscleCoefficients& coefficients,
                             double pressureBar, double contraction,
                             double contractionRatePerS) noexcept {
    const double pressure = std::max(0.0, pressureBar);
    const double stiffness =
        params.muscleStiffnessK0NPerM + params.muscleStiffnessK1NPerMPerBar * pressure;
    const double damping =
        params.muscleDampingB0NsPerM + params.muscleDampingB1NsPerMPerBar * pressure;
    const double lengthFromRest = params.muscleRestLengthM * contraction;          // L0 - L
    const double shorteningRate = params.muscleRestLengthM * contractionRatePerS;  // -L'
    const double tension = muscleStaticForceN(params, coefficients, pressure, contraction) -
                           stiffness * lengthFromRest - damping * shorteningRate;
    return std::max(0.0, tension);
}

/// Linearised control gain b = d(theta'')/d(dp) at theta = 0, at rest, with p_a = p0 + dp and
/// p_b = p0 - dp, in deg/s^2 per bar. Derived from the muscle force model (including the
/// pressure slope of the bladder elasticity), the pulley radius and the inertia; a slack muscle
/// contributes nothing. Any thread.
double nominalControlGainDegPerS2PerBar(const PlantParameters& params, double nominalPressureBar);

}  // namespace softcpm
