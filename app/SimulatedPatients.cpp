#include "app/SimulatedPatients.h"

#include "ui/session/RigFactory.h"

namespace softcpm {

namespace {

/// Scales the limb's mass and the link's inertia together (a lighter or heavier limb).
void scaleLimb(PlantParameters& plant, double factor) {
    plant.linkMassKg *= factor;
    plant.extraInertiaKgM2 *= factor;
}

}  // namespace

bool applySimulatedPatient(const QString& id, PlantParameters& plant,
                           DisturbanceConfig& disturbance) {
    if (!kSimulatedPatients.contains(id)) {
        return false;
    }
    if (id == QLatin1String("light")) {
        scaleLimb(plant, 0.6);
    } else if (id == QLatin1String("heavy")) {
        scaleLimb(plant, 1.6);
    } else if (id == QLatin1String("stiff")) {
        // The plant has no joint spring: a stiff joint shows as much more tissue drag (viscous
        // and Coulomb) and a stiffer passive elasticity around the muscles.
        plant.viscousFrictionNmsPerRad *= 8.0;  // 0.2 -> 1.6 N*m*s/rad
        plant.coulombFrictionNm *= 3.0;         // 0.3 -> 0.9 N*m
        plant.muscleStiffnessK0NPerM *= 5.0;    // 100 -> 500 N/m
        plant.muscleDampingB0NsPerM *= 4.0;
    } else if (id == QLatin1String("spastic")) {
        // Bursts of resisting tone: smooth 1.5 s pulses every 6 s that push the limb down,
        // below the reverse-on-load threshold (3 N*m) so the controller has to ride them out.
        disturbance = DisturbanceConfig{};
        disturbance.kind = DisturbanceKind::Paper;
        disturbance.paperPulseAmplitudeNm = -2.0;
        disturbance.paperPulsePeriodS = 6.0;
        disturbance.paperPulseDurationS = 1.5;
        disturbance.paperPulseRiseS = 0.2;
        disturbance.paperFirstPulseS = 3.0;
        disturbance.paperWaveAmplitudeNm = 0.0;
        disturbance.paperWaveFrequencyHz = 0.0;
    } else if (id == QLatin1String("resisting")) {
        // From 2 s on the patient holds the limb down with 4.5 N*m: beyond the default
        // reverse-on-load threshold (3 N*m) on every upward stroke.
        disturbance = DisturbanceConfig{};
        disturbance.kind = DisturbanceKind::Steps;
        disturbance.steps = {{2.0, -4.5}};
        disturbance.stepRiseTimeS = 0.5;
    }
    return true;
}

}  // namespace softcpm
