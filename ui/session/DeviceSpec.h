#pragma once
/// @file DeviceSpec.h
/// The one parser of a device as a user names it (softcpm-cli --device, the settings dialog,
/// the RigFactory): "sim", "sim-realtime", "modbus://HOST:PORT" and "comedi:/dev/comediN".
/// HOST is a host name, an IPv4 address or an IPv6 address in brackets
/// ("modbus://[::1]:1502"); "modbus:HOST:PORT" (without the slashes) is read the same.

#include <QString>
#include <optional>

namespace softcpm {

/// A parsed device spec. Any thread.
struct DeviceSpec {
    enum class Kind { Simulation, Modbus, Comedi };

    Kind kind = Kind::Simulation;
    /// "sim-realtime": the simulated joint on the engine's real-time thread (softcpm-cli; the
    /// GUI runs every session in real time, so there it is the same as "sim").
    bool realTimeSimulation = false;
    QString host;          ///< Modbus: the name or address, an IPv6 address without its brackets
    int port = 0;          ///< Modbus: 1 to 65535
    QString comediDevice;  ///< Comedi: "/dev/comediN"

    /// Parses @p text (surrounding white space ignored). Without a value, @p error (if given)
    /// says what is wrong and which forms are allowed, starting with "Device".
    static std::optional<DeviceSpec> parse(const QString& text, QString* error = nullptr);

    bool isSimulation() const { return kind == Kind::Simulation; }
    /// "SIMULATION", "Modbus 10.0.0.5:502", "Modbus [::1]:1502", "Comedi /dev/comedi0".
    QString displayName() const;
};

}  // namespace softcpm
