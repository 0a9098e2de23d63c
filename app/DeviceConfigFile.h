#pragma once
/// @file DeviceConfigFile.h
/// The device file (docs/comedi.md): which DAQ card, which channels and ranges, and each
/// channel's calibration. Read strictly, like scenario files: every key known, of the right
/// type and in range, and every message names the file, the key and what is allowed. Written
/// back atomically so that a calibration done in the GUI survives a restart.

#include <QJsonObject>
#include <QString>

#include "devices/ComediJointDevice.h"
#include "devices/ModbusJointDevice.h"

namespace softcpm {

/// Reads and validates a device file. Throws InputError naming the file, the key and the
/// allowed range. Off the loop.
ComediDeviceConfig loadDeviceConfig(const QString& path);

/// The same from an already parsed object; @p file names it in messages. Throws InputError.
/// Off the loop.
ComediDeviceConfig deviceConfigFromJson(const QJsonObject& object, const QString& file);

/// A Modbus device file ({"type": "modbus", ...}, docs/modbus-hil.md): timeouts, unit id,
/// reconnect policy, watchdog and frozen-value detection. Host and port come from the
/// --device modbus://HOST:PORT argument. Throws InputError naming the file, the key and the
/// allowed range. Off the loop.
ModbusJointConfig loadModbusDeviceConfig(const QString& path);
/// The same from an already parsed object. Throws InputError. Off the loop.
ModbusJointConfig modbusDeviceConfigFromJson(const QJsonObject& object, const QString& file);

/// Every key of the device file for @p config; calibrations as gain and offset. Off the loop.
QJsonObject deviceConfigToJson(const ComediDeviceConfig& config);

/// Writes @p config to @p path atomically (QSaveFile: a crash never leaves half a file),
/// keeping the "description" of the file it replaces. Refuses a configuration that would not
/// load again. False with a message naming the file on failure. Off the loop (GUI thread).
bool saveDeviceConfig(const QString& path, const ComediDeviceConfig& config, QString* error);

/// Puts @p model under "identified_model" in the device file at @p path, keeping every other
/// key, atomically. Refuses (false, message naming the file) when the file does not load.
/// Off the loop.
bool storeIdentifiedModel(const QString& path, const QJsonObject& model, QString* error);

/// The sensor channels (angle, pressure_a, pressure_b) that the device file's "calibration"
/// does not calibrate, comma-separated; empty when all are. Any thread.
QString missingCalibration(const QJsonObject& deviceFile);

}  // namespace softcpm
