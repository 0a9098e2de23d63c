#include "app/DeviceConfigFile.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

#include "app/JsonReader.h"
#include "app/StrictJsonParser.h"

namespace softcpm {

namespace {

constexpr double kMaxRawVolts = 100.0;  // wider than any comedi voltage range
constexpr double kMaxGain = 1.0e4;
constexpr double kMaxOffset = 1.0e5;

const QString kDevice = QStringLiteral("device");
const QString kDescription = QStringLiteral("description");
const QString kIdentifiedModel = QStringLiteral("identified_model");

/// How one channel's line is described in the file.
struct LineSpec {
    const char* key;     ///< "pressure_a"
    const char* unit;    ///< physical unit, "bar"
    double physicalMin;  ///< for calibration points
    double physicalMax;
    LinearCalibration JointCalibration::*member;
};

constexpr LineSpec kLines[] = {
    {"angle", "deg", -360.0, 360.0, &JointCalibration::angle},
    {"pressure_a", "bar", -1.0, 20.0, &JointCalibration::pressureA},
    {"pressure_b", "bar", -1.0, 20.0, &JointCalibration::pressureB},
    {"valve_a", "bar", -1.0, 20.0, &JointCalibration::valveA},
    {"valve_b", "bar", -1.0, 20.0, &JointCalibration::valveB},
};

QStringList arefNames() {
    return {QString::fromLatin1(comediArefName(ComediAref::Ground)),
            QString::fromLatin1(comediArefName(ComediAref::Common)),
            QString::fromLatin1(comediArefName(ComediAref::Differential))};
}

ComediAref arefFromName(const QString& name) {
    if (name == QLatin1String(comediArefName(ComediAref::Common))) {
        return ComediAref::Common;
    }
    if (name == QLatin1String(comediArefName(ComediAref::Differential))) {
        return ComediAref::Differential;
    }
    return ComediAref::Ground;
}

/// {"gain": g, "offset": o} or {"points": [{"raw": v, "physical": x}, {...}]}.
LinearCalibration readLine(JsonObjectReader& parent, const QJsonObject& object,
                           const LineSpec& spec) {
    const QString key = QString::fromLatin1(spec.key);
    const QString unit = QString::fromLatin1(spec.unit);
    JsonObjectReader r(object, parent.file(), parent.childPath(key));
    const bool hasLine = r.has(QStringLiteral("gain")) || r.has(QStringLiteral("offset"));
    const bool hasPoints = r.has(QStringLiteral("points"));
    if (hasLine == hasPoints) {
        r.fail(QString(),
               QStringLiteral("needs either \"gain\" (%1/V) and \"offset\" (%1), or two \"points\" "
                              "[{\"raw\": volts, \"physical\": %1}, ...]%2")
                   .arg(unit, hasLine ? QStringLiteral(", not both") : QString()));
    }
    LinearCalibration line;
    if (hasLine) {
        line.gain = r.number(QStringLiteral("gain"), -kMaxGain, kMaxGain, std::nullopt,
                             unit + QStringLiteral("/V"));
        if (line.gain == 0.0) {
            r.fail(QStringLiteral("gain"), QStringLiteral("must not be 0"));
        }
        line.offset =
            r.number(QStringLiteral("offset"), -kMaxOffset, kMaxOffset, std::nullopt, unit);
    } else {
        const QJsonArray points = r.array(QStringLiteral("points"), true);
        if (points.size() != 2) {
            r.fail(QStringLiteral("points"),
                   QStringLiteral("must hold exactly two points [{\"raw\": volts, \"physical\": "
                                  "%1}, {...}] (got %2)")
                       .arg(unit)
                       .arg(points.size()));
        }
        double raw[2] = {};
        double physical[2] = {};
        for (int i = 0; i < 2; ++i) {
            const QString pointKey = QStringLiteral("points[%1]").arg(i);
            if (!points[i].isObject()) {
                r.fail(pointKey, QStringLiteral("must be an object {\"raw\": volts, \"physical\": "
                                                "%1}")
                                     .arg(unit));
            }
            JsonObjectReader p(points[i].toObject(), r.file(), r.childPath(pointKey));
            raw[i] = p.number(QStringLiteral("raw"), -kMaxRawVolts, kMaxRawVolts, std::nullopt,
                              QStringLiteral("V"));
            physical[i] = p.number(QStringLiteral("physical"), spec.physicalMin, spec.physicalMax,
                                   std::nullopt, unit);
            p.finish();
        }
        const std::string error =
            LinearCalibration::fromTwoPoints(raw[0], physical[0], raw[1], physical[1], line);
        if (!error.empty()) {
            r.fail(QStringLiteral("points"), QString::fromStdString(error));
        }
    }
    r.finish();
    return line;
}

void readCalibration(JsonObjectReader& top, JointCalibration& calibration) {
    const QJsonObject object = top.object(QStringLiteral("calibration"));
    JsonObjectReader r(object, top.file(), QStringLiteral("calibration"));
    for (const LineSpec& spec : kLines) {
        const QString key = QString::fromLatin1(spec.key);
        if (r.has(key)) {
            calibration.*spec.member = readLine(r, r.object(key, true), spec);
        }
    }
    // finish() lists the keys read as allowed; add the absent ones so every channel is named.
    QStringList absent;
    for (const LineSpec& spec : kLines) {
        if (!r.has(QString::fromLatin1(spec.key))) {
            absent << QString::fromLatin1(spec.key);
        }
    }
    r.finish(absent);
}

int readIndex(JsonObjectReader& r, const char* key, int minValue, int maxValue, int fallback) {
    return static_cast<int>(r.integer(QString::fromLatin1(key), minValue, maxValue, fallback));
}

}  // namespace

ComediDeviceConfig deviceConfigFromJson(const QJsonObject& object, const QString& file) {
    using C = ComediDeviceConfig;
    C c;
    JsonObjectReader top(object, file, QString());
    top.choice(QStringLiteral("type"), {QStringLiteral("comedi")});

    if (object.contains(kDevice)) {
        const QJsonValue v = object.value(kDevice);
        if (!v.isString() || !v.toString().startsWith(QLatin1Char('/'))) {
            top.fail(kDevice, QStringLiteral("must be the path of the comedi device file, a "
                                             "string such as \"/dev/comedi0\""));
        }
        c.deviceFile = v.toString().toStdString();
    }
    top.freeText(kDescription, kMaxDescriptionChars);

    c.analogInputSubdevice =
        readIndex(top, "analog_input_subdevice", 0, C::kMaxSubdevice, c.analogInputSubdevice);
    c.analogOutputSubdevice =
        readIndex(top, "analog_output_subdevice", 0, C::kMaxSubdevice, c.analogOutputSubdevice);
    c.digitalInputSubdevice =
        readIndex(top, "digital_input_subdevice", -1, C::kMaxSubdevice, c.digitalInputSubdevice);
    c.angleChannel = readIndex(top, "angle_channel", 0, C::kMaxChannel, c.angleChannel);
    c.pressureAChannel =
        readIndex(top, "pressure_a_channel", 0, C::kMaxChannel, c.pressureAChannel);
    c.pressureBChannel =
        readIndex(top, "pressure_b_channel", 0, C::kMaxChannel, c.pressureBChannel);
    c.valveAChannel = readIndex(top, "valve_a_channel", 0, C::kMaxChannel, c.valveAChannel);
    c.valveBChannel = readIndex(top, "valve_b_channel", 0, C::kMaxChannel, c.valveBChannel);
    c.stopButtonChannel =
        readIndex(top, "stop_button_channel", 0, C::kMaxChannel, c.stopButtonChannel);
    c.inputRange = readIndex(top, "input_range", 0, C::kMaxRange, c.inputRange);
    c.outputRange = readIndex(top, "output_range", 0, C::kMaxRange, c.outputRange);
    c.aref = arefFromName(top.choice(QStringLiteral("aref"), arefNames(),
                                     QString::fromLatin1(comediArefName(c.aref))));
    c.stopButtonActiveHigh = top.choice(QStringLiteral("stop_button_active_level"),
                                        {QStringLiteral("low"), QStringLiteral("high")},
                                        QStringLiteral("low")) == QLatin1String("high");
    c.safePressureBar = top.number(QStringLiteral("safe_pressure_bar"), 0.0, C::kMaxSafePressureBar,
                                   c.safePressureBar, QStringLiteral("bar"));
    c.inputSettleNs = readIndex(top, "input_settle_ns", 0, C::kMaxInputSettleNs, c.inputSettleNs);
    c.heartbeatSubdevice =
        readIndex(top, "heartbeat_subdevice", -1, C::kMaxSubdevice, c.heartbeatSubdevice);
    c.heartbeatChannel = readIndex(top, "heartbeat_channel", 0, C::kMaxChannel, c.heartbeatChannel);
    readCalibration(top, c.calibration);
    if (object.contains(kIdentifiedModel) && !object.value(kIdentifiedModel).isObject()) {
        top.fail(kIdentifiedModel,
                 QStringLiteral("must be the object softcpm-cli identify wrote (model.json)"));
    }
    top.finish({kDevice, kIdentifiedModel});

    // What no single key shows: two signals on one channel, a subdevice used twice, ...
    const std::string error = ComediJointDevice::validate(c);
    if (!error.empty()) {
        top.fail(QString(), QString::fromStdString(error));
    }
    return c;
}

ModbusJointConfig modbusDeviceConfigFromJson(const QJsonObject& object, const QString& file) {
    ModbusJointConfig c;
    JsonObjectReader top(object, file, QString());
    top.choice(QStringLiteral("type"), {QStringLiteral("modbus")});
    top.freeText(kDescription, kMaxDescriptionChars);
    const QString ms = QStringLiteral("ms");
    c.responseTimeoutS = top.number(QStringLiteral("response_timeout_ms"), 0.1, 1000.0,
                                    c.responseTimeoutS * 1000.0, ms) /
                         1000.0;
    c.setupTimeoutS =
        top.number(QStringLiteral("setup_timeout_ms"), 1.0, 60000.0, c.setupTimeoutS * 1000.0, ms) /
        1000.0;
    c.unitId = static_cast<int>(top.integer(QStringLiteral("unit_id"), 0, 255, c.unitId));
    c.reconnectAttempts = static_cast<int>(
        top.integer(QStringLiteral("reconnect_attempts"), 0, 10, c.reconnectAttempts));
    c.reconnectTimeoutS = top.number(QStringLiteral("reconnect_timeout_ms"), 0.5, 1000.0,
                                     c.reconnectTimeoutS * 1000.0, ms) /
                          1000.0;
    c.watchdogTimeoutMs = static_cast<int>(
        top.integer(QStringLiteral("watchdog_timeout_ms"), 0, 65535, c.watchdogTimeoutMs));
    c.frozenTicks =
        static_cast<int>(top.integer(QStringLiteral("frozen_reads"), 0, 1000000, c.frozenTicks));
    top.finish();
    return c;
}

ModbusJointConfig loadModbusDeviceConfig(const QString& path) {
    return modbusDeviceConfigFromJson(readJsonObjectFile(path), path);
}

ComediDeviceConfig loadDeviceConfig(const QString& path) {
    return deviceConfigFromJson(readJsonObjectFile(path), path);
}

QJsonObject deviceConfigToJson(const ComediDeviceConfig& c) {
    QJsonObject o;
    o.insert(QStringLiteral("type"), QStringLiteral("comedi"));
    o.insert(kDevice, QString::fromStdString(c.deviceFile));
    o.insert(QStringLiteral("analog_input_subdevice"), c.analogInputSubdevice);
    o.insert(QStringLiteral("analog_output_subdevice"), c.analogOutputSubdevice);
    o.insert(QStringLiteral("digital_input_subdevice"), c.digitalInputSubdevice);
    o.insert(QStringLiteral("angle_channel"), c.angleChannel);
    o.insert(QStringLiteral("pressure_a_channel"), c.pressureAChannel);
    o.insert(QStringLiteral("pressure_b_channel"), c.pressureBChannel);
    o.insert(QStringLiteral("valve_a_channel"), c.valveAChannel);
    o.insert(QStringLiteral("valve_b_channel"), c.valveBChannel);
    o.insert(QStringLiteral("stop_button_channel"), c.stopButtonChannel);
    o.insert(QStringLiteral("input_range"), c.inputRange);
    o.insert(QStringLiteral("output_range"), c.outputRange);
    o.insert(QStringLiteral("aref"), QString::fromLatin1(comediArefName(c.aref)));
    o.insert(QStringLiteral("stop_button_active_level"),
             c.stopButtonActiveHigh ? QStringLiteral("high") : QStringLiteral("low"));
    o.insert(QStringLiteral("safe_pressure_bar"), c.safePressureBar);
    o.insert(QStringLiteral("input_settle_ns"), c.inputSettleNs);
    o.insert(QStringLiteral("heartbeat_subdevice"), c.heartbeatSubdevice);
    o.insert(QStringLiteral("heartbeat_channel"), c.heartbeatChannel);
    QJsonObject calibration;
    for (const LineSpec& spec : kLines) {
        const LinearCalibration& line = c.calibration.*spec.member;
        calibration.insert(QString::fromLatin1(spec.key),
                           QJsonObject{{QStringLiteral("gain"), line.gain},
                                       {QStringLiteral("offset"), line.offset}});
    }
    o.insert(QStringLiteral("calibration"), calibration);
    return o;
}

bool saveDeviceConfig(const QString& path, const ComediDeviceConfig& config, QString* error) {
    const auto setError = [error](const QString& message) {
        if (error != nullptr) {
            *error = message;
        }
        return false;
    };
    QJsonObject object = deviceConfigToJson(config);
    // Never write a file that would be refused on the next start.
    try {
        deviceConfigFromJson(object, path);
    } catch (const InputError& e) {
        return setError(QStringLiteral("not saved: %1").arg(QString::fromUtf8(e.what())));
    }
    // Keep the engineer's note about this rig; a file that cannot be read has none to keep.
    QFile old(path);
    if (old.open(QIODevice::ReadOnly)) {
        QJsonObject previous;
        try {
            const QJsonValue value = StrictJsonParser(old.readAll(), path).parse();
            previous = value.toObject();
        } catch (const InputError&) {
            // a file that does not parse has nothing to keep
        }
        if (previous.value(kDescription).isString()) {
            object.insert(kDescription, previous.value(kDescription));
        }
        if (previous.value(kIdentifiedModel).isObject()) {
            object.insert(kIdentifiedModel, previous.value(kIdentifiedModel));
        }
    }
    const QByteArray bytes = QJsonDocument(object).toJson(QJsonDocument::Indented);
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
        return setError(QStringLiteral("%1: cannot be written: %2").arg(path, file.errorString()));
    }
    return true;
}

bool storeIdentifiedModel(const QString& path, const QJsonObject& model, QString* error) {
    QJsonObject object;
    try {
        object = readJsonObjectFile(path);
        deviceConfigFromJson(object, path);  // refuse to add to a file that does not load
    } catch (const InputError& e) {
        if (error != nullptr) {
            *error = QStringLiteral("model not stored: %1").arg(QString::fromUtf8(e.what()));
        }
        return false;
    }
    object.insert(kIdentifiedModel, model);
    const QByteArray bytes = QJsonDocument(object).toJson(QJsonDocument::Indented);
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
        if (error != nullptr) {
            *error = QStringLiteral("%1: cannot be written: %2").arg(path, file.errorString());
        }
        return false;
    }
    return true;
}

QString missingCalibration(const QJsonObject& deviceFile) {
    const QJsonObject calibration = deviceFile.value(QStringLiteral("calibration")).toObject();
    QStringList missing;
    for (const char* key : {"angle", "pressure_a", "pressure_b"}) {
        if (!calibration.contains(QString::fromLatin1(key))) {
            missing << QString::fromLatin1(key);
        }
    }
    return missing.join(QStringLiteral(", "));
}

}  // namespace softcpm
