#include "ui/session/DeviceSpec.h"

#include <QCoreApplication>
#include <QHostAddress>
#include <QRegularExpression>

namespace softcpm {

namespace {

/// One translation context, "softcpm::DeviceSpec", for lupdate and QCoreApplication alike (a
/// free tr() outside DeviceSpec's members was read by lupdate as "softcpm").
struct DeviceSpecText {
    Q_DECLARE_TR_FUNCTIONS(softcpm::DeviceSpec)
};

QString formsText(const QString& text) {
    return DeviceSpecText::tr(
               "Device \"%1\": use sim, sim-realtime, modbus://HOST:PORT (HOST a name, an IPv4 "
               "address or an IPv6 address in brackets such as [::1]; PORT 1 to 65535) or "
               "comedi:/dev/comediN.")
        .arg(text);
}

}  // namespace

std::optional<DeviceSpec> DeviceSpec::parse(const QString& text, QString* error) {
    const QString spec = text.trimmed();
    auto fail = [&](const QString& why) -> std::optional<DeviceSpec> {
        if (error != nullptr) {
            *error = why;
        }
        return std::nullopt;
    };
    DeviceSpec d;
    if (spec == QLatin1String("sim") || spec == QLatin1String("sim-realtime")) {
        d.kind = Kind::Simulation;
        d.realTimeSimulation = spec == QLatin1String("sim-realtime");
        return d;
    }
    static const QRegularExpression comedi(QStringLiteral("^comedi:(/dev/comedi\\d+)$"));
    if (const auto m = comedi.match(spec); m.hasMatch()) {
        d.kind = Kind::Comedi;
        d.comediDevice = m.captured(1);
        return d;
    }
    // A host name (letters, digits, dots, hyphens), or any address in brackets (checked below).
    static const QRegularExpression modbus(QStringLiteral(
        "^modbus:(?://)?(?:([A-Za-z0-9][A-Za-z0-9.-]*)|\\[([0-9A-Fa-f:.]+)\\]):(\\d{1,5})$"));
    if (const auto m = modbus.match(spec); m.hasMatch()) {
        d.kind = Kind::Modbus;
        const QString bracketed = m.captured(2);
        if (!bracketed.isEmpty()) {
            const QHostAddress address(bracketed);
            if (address.protocol() != QAbstractSocket::IPv6Protocol) {
                return fail(DeviceSpecText::tr("Device \"%1\": [%2] is not an IPv6 address.")
                                .arg(spec, bracketed));
            }
            d.host = bracketed;
        } else {
            d.host = m.captured(1);
        }
        d.port = m.captured(3).toInt();
        if (d.port < 1 || d.port > 65535) {
            return fail(
                DeviceSpecText::tr("Device: the Modbus port must be between 1 and 65535 (got %1).")
                    .arg(d.port));
        }
        return d;
    }
    return fail(formsText(spec));
}

QString DeviceSpec::displayName() const {
    switch (kind) {
        case Kind::Simulation:
            return QStringLiteral("SIMULATION");
        case Kind::Modbus:
            return host.contains(QLatin1Char(':'))
                       ? QStringLiteral("Modbus [%1]:%2").arg(host).arg(port)
                       : QStringLiteral("Modbus %1:%2").arg(host).arg(port);
        case Kind::Comedi:
            return QStringLiteral("Comedi %1").arg(comediDevice);
    }
    return {};
}

}  // namespace softcpm
