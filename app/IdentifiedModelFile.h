#pragma once
/// @file IdentifiedModelFile.h
/// model.json: what softcpm-cli identify (and the GUI's identification page) found, with fit
/// qualities and uncertainties, and what softcpm-cli tune and whatif read back. The same
/// object is stored under "identified_model" in the machine's device file.

#include <QJsonObject>
#include <QString>

#include "core/Identification.h"

namespace softcpm {

/// Where and when a model was identified.
struct IdentificationProvenance {
    QString device;           ///< JointDevice::name()
    bool simulation = false;  ///< identified on the simulator
    QString identifiedAt;     ///< ISO 8601 UTC
    double machineTimeS = 0.0;
    double supplyPressureBar = 5.88;
};

/// The model as JSON (format "softcpm-identified-model", version 1). Off the loop.
QJsonObject identifiedModelToJson(const IdentifiedModel& model,
                                  const IdentificationProvenance& provenance);

/// Reads a model object back (from model.json or a device file's "identified_model"). Checks
/// the format, version and that every number the tuning needs is present, finite and in a
/// plausible range. Throws InputError naming @p file and the key. Off the loop.
IdentifiedModel identifiedModelFromJson(const QJsonObject& object, const QString& file);

/// Reads model.json, or the "identified_model" of a device file. Throws InputError.
IdentifiedModel loadIdentifiedModel(const QString& path);

}  // namespace softcpm
