#include "sim/PlantParameters.h"

#include <algorithm>
#include <cmath>

#include "core/ParameterTable.h"
#include "core/Units.h"

namespace softcpm {

namespace {

const ParameterTable<PlantParameters>& plantParameterTable() {
    static const ParameterTable<PlantParameters> table({
        // --- muscles ---
        {{"muscle_inner_radius_m", "m", 0.005, 0.002, 0.02,
          "Inner radius r0 of the muscle bladder; sets the pressurised area pi*r0^2.",
          "Datasheet: Festo MAS-10-300N has a 10 mm inner diameter."},
         &PlantParameters::muscleInnerRadiusM},
        {{"muscle_rest_length_m", "m", 0.300, 0.05, 1.0,
          "Nominal length L0 of each muscle; converts pulley travel into contraction.",
          "Datasheet: the -300 in MAS-10-300N is the 300 mm nominal length."},
         &PlantParameters::muscleRestLengthM},
        {{"muscle_braid_angle_deg", "deg", 20.0, 10.0, 50.0,
          "Braid angle alpha0 at rest length; sets a = 3/tan^2(alpha0) and b = 1/sin^2(alpha0).",
          "Assumption: not on the datasheet; 20 deg with k = 1.5 reproduces the datasheet's "
          "~630 N at 6 bar and ~25 % maximum contraction (model gives 664 N and 25.7 %). Must "
          "stay below 54.7 deg or the muscle produces no force."},
         &PlantParameters::muscleBraidAngleDeg},
        {{"muscle_end_correction", "1", 1.5, 1.0, 2.5,
          "End-effect correction k on the contraction in F = pi*r0^2*P*[a*(1-k*eps)^2 - b].",
          "Assumption (Tondu-Lopez form): the end caps stop the braid from staying cylindrical, "
          "so the force falls faster than the ideal cylinder predicts; 1.5 brings the maximum "
          "contraction down to the datasheet's ~25 %."},
         &PlantParameters::muscleEndCorrection},
        {{"muscle_pre_contraction_ratio", "1", 0.10, 0.0, 0.2,
          "Contraction eps0 of both muscles at theta = 0 (mounting pre-tension).",
          "Design assumption: with the pulley radius it maps the rated +/-40 deg onto 0..20 % "
          "contraction, the 20 % maximum deformation the paper allows."},
         &PlantParameters::musclePreContraction},
        {{"muscle_stiffness_k0_n_per_m", "N/m", 100.0, 0.0, 5000.0,
          "Base K0 of the extra bladder elasticity K = K0 + K1*p acting on the length change.",
          "Assumption: a small residual rubber stiffness the static force law misses; with K1 "
          "it stays near 10 % of the static force even at 20 % contraction and full supply, "
          "where the static force is smallest."},
         &PlantParameters::muscleStiffnessK0NPerM},
        {{"muscle_stiffness_k1_n_per_m_per_bar", "N/(m*bar)", 20.0, 0.0, 1000.0,
          "Pressure slope K1 of the extra bladder elasticity K = K0 + K1*p.",
          "Assumption: the bladder stiffens as it inflates; kept small so that it lowers the "
          "control gain at theta = 0 by only 1 %."},
         &PlantParameters::muscleStiffnessK1NPerMPerBar},
        {{"muscle_damping_b0_n_s_per_m", "N*s/m", 5.0, 0.0, 500.0,
          "Base B0 of the muscle damping B = B0 + B1*p acting on the muscle length rate.",
          "Assumption: braid and bladder friction; order of magnitude of reported PAM damping, "
          "small next to the joint friction once multiplied by r^2."},
         &PlantParameters::muscleDampingB0NsPerM},
        {{"muscle_damping_b1_n_s_per_m_per_bar", "N*s/(m*bar)", 2.0, 0.0, 100.0,
          "Pressure slope B1 of the muscle damping B = B0 + B1*p.",
          "Assumption: braid friction grows with the contact pressure between the layers."},
         &PlantParameters::muscleDampingB1NsPerMPerBar},
        // --- geometry ---
        {{"pulley_radius_m", "m", 0.043, 0.01, 0.1,
          "Pulley radius r: lever arm of both muscles and ratio of muscle travel to angle.",
          "Design: r = 0.1*L0/deg2rad(40) = 0.043 m, so +/-40 deg spans +/-10 % contraction "
          "around eps0."},
         &PlantParameters::pulleyRadiusM},
        // --- load ---
        {{"link_mass_kg", "kg", 2.0, 0.0, 20.0,
          "Mass M of the link plus the patient's limb segment.",
          "Assumption: an adult forearm and hand (about 1.5-2 kg) on a light link."},
         &PlantParameters::linkMassKg},
        {{"link_com_distance_m", "m", 0.20, 0.0, 0.6,
          "Distance l from the joint axis to the centre of mass of link plus limb.",
          "Assumption: forearm-and-hand centre of mass lies roughly 0.15-0.2 m from the elbow."},
         &PlantParameters::linkComDistanceM},
        {{"extra_inertia_kg_m2", "kg*m^2", 0.01, 1.0e-4, 1.0,
          "Inertia J0 of pulley and link about the axis, added to M*l^2.",
          "Assumption: aluminium pulley and link; must be positive so that J > 0 with no limb."},
         &PlantParameters::extraInertiaKgM2},
        {{"viscous_friction_nm_s_per_rad", "N*m*s/rad", 0.2, 0.0, 20.0,
          "Viscous friction of the joint (bearings, soft tissue).",
          "Assumption: light bearing drag plus passive limb tissue."},
         &PlantParameters::viscousFrictionNmsPerRad},
        {{"coulomb_friction_nm", "N*m", 0.3, 0.0, 10.0,
          "Magnitude of the Coulomb friction of the joint, smoothed with tanh.",
          "Assumption: bearing and cable friction, a few percent of the muscle torque."},
         &PlantParameters::coulombFrictionNm},
        {{"coulomb_velocity_scale_deg_per_s", "deg/s", 0.5, 0.01, 100.0,
          "Velocity scale omega_s of the smooth Coulomb law tanh(omega/omega_s).",
          "Numerical assumption: smooths sign(omega) below about 1 deg/s, far under the tens of "
          "deg/s of a CPM motion, so friction is Coulomb-like at working speeds."},
         &PlantParameters::coulombVelocityScaleDegPerS},
        // --- hard stops ---
        {{"hard_stop_angle_deg", "deg", 42.0, 10.0, 90.0,
          "Angle magnitude where the symmetric mechanical stops engage.",
          "Design: stops 2 deg past the rated +/-40 deg range."},
         &PlantParameters::hardStopAngleDeg},
        {{"hard_stop_stiffness_nm_per_rad", "N*m/rad", 2000.0, 10.0, 1.0e5,
          "Contact stiffness of the stops (one-sided, only pushes back).",
          "Assumption: stiff rubber pad. 500 N*m/rad let a full-supply slam (about 660 deg/s at "
          "contact) travel 5.7 deg past the stop; 2000 keeps it near 2 deg and the static "
          "penetration under the largest load pressing on a stop (~7 N*m) near 0.2 deg."},
         &PlantParameters::hardStopStiffnessNmPerRad},
        {{"hard_stop_damping_nm_s_per_rad", "N*m*s/rad", 20.0, 0.0, 1000.0,
          "Contact damping of the stops, active only while in contact.",
          "Assumption: a contact damping ratio of about 0.75 with the reference stiffness and "
          "inertia, so the limb does not bounce off the stop."},
         &PlantParameters::hardStopDampingNmsPerRad},
        // --- valves ---
        {{"valve_time_constant_s", "s", 0.025, 0.001, 1.0,
          "Time constant of the first-order lag from (delayed) command to muscle pressure.",
          "Assumption: a MAC PPC5C regulating a ~25 cm^3 muscle responds in tens of ms."},
         &PlantParameters::valveTimeConstantS},
        {{"valve_rate_limit_bar_per_s", "bar/s", 40.0, 0.1, 1000.0,
          "Maximum rate of change of a muscle pressure (valve flow limit).",
          "Assumption: a full 0-to-supply swing then takes about 0.15 s, while small control "
          "moves stay inside the linear lag."},
         &PlantParameters::valveRateLimitBarPerS},
        {{"valve_dead_time_s", "s", 0.001, 0.0, 0.05,
          "Pure delay between a command and the valve acting on it.",
          "Assumption: one 1 ms DAQ period plus valve electronics."},
         &PlantParameters::valveDeadTimeS},
        {{"supply_pressure_bar", "bar", 5.88, 0.5, 8.0,
          "Gauge supply pressure; the ceiling of both commands and muscle pressures.",
          "Paper: 6 kgf/cm^2 = 5.88 bar; the range stops at the muscle's 8 bar datasheet limit."},
         &PlantParameters::supplyPressureBar},
        // --- sensors ---
        {{"angle_sensor_span_deg", "deg", 340.0, 90.0, 360.0,
          "Electrical span of the angle potentiometer, centred on theta = 0.",
          "Assumption: typical electrical angle of a single-turn potentiometer."},
         &PlantParameters::angleSensorSpanDeg},
        {{"angle_adc_bits", "bit", 16.0, 10.0, 24.0,
          "Resolution of the angle A/D; the step is span/2^bits.",
          "Design: the paper's DAQ has 12-16 bit inputs; 16 bits gives 0.0052 deg steps.", true},
         &PlantParameters::angleAdcBits},
        {{"angle_noise_sigma_deg", "deg", 0.01, 0.0, 1.0,
          "Standard deviation of the white noise on the angle reading.",
          "Assumption: wiper and electrical noise of a good potentiometer."},
         &PlantParameters::angleNoiseSigmaDeg},
        {{"pressure_sensor_range_bar", "bar", 10.0, 1.0, 20.0,
          "Full scale of the pressure transducers (readings saturate at 0 and full scale).",
          "Assumption: a standard 0-10 bar transducer covers the 8 bar muscle maximum."},
         &PlantParameters::pressureSensorRangeBar},
        {{"pressure_adc_bits", "bit", 12.0, 8.0, 24.0,
          "Resolution of the pressure A/D over the transducer range.",
          "Assumption: 12-bit DAQ input, 0.0024 bar steps over 10 bar.", true},
         &PlantParameters::pressureAdcBits},
        {{"pressure_noise_sigma_bar", "bar", 0.005, 0.0, 0.5,
          "Standard deviation of the white noise on each pressure reading.",
          "Assumption: 0.05 % of full scale, typical for an industrial transducer."},
         &PlantParameters::pressureNoiseSigmaBar},
        // --- integration ---
        {{"integration_substeps", "1", 10.0, 1.0, 100.0,
          "Number of integration steps per step(dt) call; the integration step is dt/substeps.",
          "Numerical: at a 1 ms loop it gives 0.1 ms steps, resolving the 1 ms dead time and "
          "keeping the explicit parts of the scheme accurate.",
          true},
         &PlantParameters::integrationSubsteps},
    });
    return table;
}

double braidCoefficientA(const PlantParameters& params) noexcept {
    const double tanAlpha = std::tan(degToRad(params.muscleBraidAngleDeg));
    return 3.0 / (tanAlpha * tanAlpha);
}

double braidCoefficientB(const PlantParameters& params) noexcept {
    const double sinAlpha = std::sin(degToRad(params.muscleBraidAngleDeg));
    return 1.0 / (sinAlpha * sinAlpha);
}

/// dT/dP of one muscle at rest at contraction eps, in N per bar; zero when it is slack.
double tensionPressureSlopeNPerBar(const PlantParameters& params, double pressureBar,
                                   double contraction) {
    if (muscleTensionN(params, pressureBar, contraction, 0.0) <= 0.0) {
        return 0.0;
    }
    double staticSlope = 0.0;
    if (contraction < muscleMaxContraction(params)) {
        const double r0 = params.muscleInnerRadiusM;
        const double shape = 1.0 - params.muscleEndCorrection * contraction;
        staticSlope = kPi * r0 * r0 * kPaPerBar *
                      (braidCoefficientA(params) * shape * shape - braidCoefficientB(params));
    }
    return staticSlope -
           params.muscleStiffnessK1NPerMPerBar * params.muscleRestLengthM * contraction;
}

}  // namespace

const std::vector<ParameterSpec>& plantParameterSpecs() { return plantParameterTable().specs(); }

bool setPlantParameter(PlantParameters& params, std::string_view name, double value,
                       std::string* error) {
    if (findParameterSpec(plantParameterSpecs(), name) == nullptr) {
        if (error != nullptr) {
            *error = "unknown plant parameter '" + std::string(name) + "'";
        }
        return false;
    }
    std::string problem = plantParameterTable().set(params, name, value);
    if (problem.empty()) {
        return true;
    }
    if (error != nullptr) {
        *error = std::move(problem);
    }
    return false;
}

double plantParameter(const PlantParameters& params, std::string_view name) {
    return plantParameterTable().get(params, name);
}

PlantParameters referencePlantParameters() { return plantParameterTable().defaults(); }

bool validatePlantParameters(const PlantParameters& params, std::string* error) {
    std::string problem = plantParameterTable().validate(params);
    if (problem.empty()) {
        return true;
    }
    if (error != nullptr) {
        *error = std::move(problem);
    }
    return false;
}

double jointInertiaKgM2(const PlantParameters& params) noexcept {
    return params.linkMassKg * params.linkComDistanceM * params.linkComDistanceM +
           params.extraInertiaKgM2;
}

double muscleMaxContraction(const PlantParameters& params) noexcept {
    return (1.0 - std::sqrt(braidCoefficientB(params) / braidCoefficientA(params))) /
           params.muscleEndCorrection;
}

MuscleCoefficients muscleCoefficients(const PlantParameters& params) noexcept {
    const double r0 = params.muscleInnerRadiusM;
    return {kPi * r0 * r0, braidCoefficientA(params), braidCoefficientB(params),
            muscleMaxContraction(params)};
}

double muscleStaticForceN(const PlantParameters& params, double pressureBar,
                          double contraction) noexcept {
    return muscleStaticForceN(params, muscleCoefficients(params), pressureBar, contraction);
}

double muscleTensionN(const PlantParameters& params, double pressureBar, double contraction,
                      double contractionRatePerS) noexcept {
    return muscleTensionN(params, muscleCoefficients(params), pressureBar, contraction,
                          contractionRatePerS);
}

double nominalControlGainDegPerS2PerBar(const PlantParameters& params, double nominalPressureBar) {
    // At theta = 0 both muscles sit at eps0. p_a rises and p_b falls with dp, so
    // d(torque)/d(dp) = r * (dT_a/dp_a + dT_b/dp_b).
    const double eps0 = params.musclePreContraction;
    const double slopeA = tensionPressureSlopeNPerBar(params, nominalPressureBar, eps0);
    const double slopeB = tensionPressureSlopeNPerBar(params, nominalPressureBar, eps0);
    const double torquePerBar = params.pulleyRadiusM * (slopeA + slopeB);
    return radToDeg(torquePerBar / jointInertiaKgM2(params));
}

}  // namespace softcpm
