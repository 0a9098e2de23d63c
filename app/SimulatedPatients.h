#pragma once
/// @file SimulatedPatients.h
/// The simulated patients of training mode (ui/session/RigFactory.h kSimulatedPatients): each one
/// changes the reference plant and the disturbance so that a trainee meets the matching
/// reaction of the machine (a heavy limb, a stiff joint, spastic bursts, steady resistance
/// that reverse-on-load answers).

#include <QString>

#include "sim/Disturbance.h"
#include "sim/PlantParameters.h"

namespace softcpm {

/// Applies patient @p id to @p plant and @p disturbance (starting from the reference plant and
/// no disturbance). False, changing nothing, for an unknown id. Any thread.
bool applySimulatedPatient(const QString& id, PlantParameters& plant,
                           DisturbanceConfig& disturbance);

}  // namespace softcpm
