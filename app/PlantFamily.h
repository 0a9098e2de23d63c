#pragma once
/// @file PlantFamily.h
/// A plant family file (docs/evaluation.md): named variations of the simulated joint that
/// `softcpm-cli evaluate` runs every scenario and controller on. Each plant's "parameters"
/// object is read like a plant file, on top of the reference plant.

#include <QString>
#include <string>
#include <vector>

#include "sim/PlantParameters.h"

namespace softcpm {

/// One member of a family. Plain data; any thread may read it.
struct FamilyPlant {
    std::string name;         ///< unique within the family, used in tables
    std::string description;  ///< free text, may be empty
    PlantParameters parameters;
};

/// A validated plant family. Plain data.
struct PlantFamily {
    std::string description;
    std::vector<FamilyPlant> plants;
};

/// Largest family a file may hold (the evaluation runs plants x scenarios x controllers).
inline constexpr int kMaxFamilyPlants = 1000;

/// Reads and validates a family file:
/// {"description": "...", "plants": [{"name": "E01", "description": "...", "parameters": {...}}]}.
/// Throws InputError naming the file, the key path (e.g. plants[3].parameters.link_mass_kg)
/// and the allowed range; refuses unknown keys, an empty list and duplicate names.
/// Off the loop.
PlantFamily loadPlantFamily(const QString& path);

}  // namespace softcpm
