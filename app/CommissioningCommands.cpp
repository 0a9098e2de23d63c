#include "app/CommissioningCommands.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QRegularExpression>
#include <cstdio>
#include <memory>

#include "app/DeviceConfigFile.h"
#include "app/IdentifiedModelFile.h"
#include "app/JsonReader.h"
#include "app/RunOutputs.h"
#include "app/Scenario.h"
#include "devices/ComediJointDevice.h"
#include "devices/IdentificationRun.h"
#include "devices/ModbusJointDevice.h"
#include "devices/SimulatedJointDevice.h"

namespace softcpm {

namespace {

void printError(const QString& message) {
    std::fprintf(stderr, "softcpm-cli: %s\n", message.toLocal8Bit().constData());
}

/// --name VALUE options and --flags; throws InputError on anything else.
struct Options {
    QMap<QString, QString> values;
    QStringList flags;
    QString value(const char* name) const { return values.value(QString::fromLatin1(name)); }
    bool has(const char* name) const { return values.contains(QString::fromLatin1(name)); }
    bool flag(const char* name) const { return flags.contains(QString::fromLatin1(name)); }
};

Options parseOptions(const QStringList& args, const QStringList& withValue,
                     const QStringList& flags, const char* usage) {
    Options o;
    for (int i = 0; i < args.size(); ++i) {
        const QString& a = args[i];
        if (flags.contains(a)) {
            o.flags << a;
        } else if (withValue.contains(a) && i + 1 < args.size()) {
            o.values.insert(a, args[++i]);
        } else {
            throw InputError(
                QStringLiteral("unexpected argument '%1' (%2)").arg(a, QLatin1String(usage))
                    .toStdString());
        }
    }
    return o;
}

void prepareOutputDir(const QString& dir) {
    const QFileInfo info(dir);
    if ((info.exists() && !info.isDir()) || !QDir().mkpath(dir)) {
        throw InputError(
            QStringLiteral("--out %1: cannot create the directory").arg(dir).toStdString());
    }
}

double numberOption(const Options& o, const char* name, double lo, double hi, double fallback,
                    const char* unit) {
    if (!o.has(name)) {
        return fallback;
    }
    bool ok = false;
    const double v = o.value(name).toDouble(&ok);
    if (!ok || !(v >= lo && v <= hi)) {
        throw InputError(QStringLiteral("%1: must be a number between %2 and %3 %4 (got '%5')")
                             .arg(QLatin1String(name))
                             .arg(lo)
                             .arg(hi)
                             .arg(QLatin1String(unit), o.value(name))
                             .toStdString());
    }
    return v;
}

QByteArray traceCsv(const FitTrace& t, const char* unit) {
    QByteArray csv = QByteArray("time_s,measured_") + unit + ",model_" + unit + ",held_out\n";
    for (std::size_t i = 0; i < t.timeS.size(); ++i) {
        csv += QByteArray::number(t.timeS[i], 'f', 4) + ',' +
               QByteArray::number(t.measured[i], 'g', 7) + ',' +
               QByteArray::number(t.model[i], 'g', 7) + ',' + (i >= t.heldOutFrom ? "1" : "0") +
               '\n';
    }
    return csv;
}

QByteArray staticMapCsv(const StaticMap& m) {
    QByteArray csv = "angle_deg,up_stroke_dp_bar,down_stroke_dp_bar,model_hold_dp_bar\n";
    for (std::size_t i = 0; i < m.anglesDeg.size(); ++i) {
        csv += QByteArray::number(m.anglesDeg[i], 'f', 3) + ',' +
               QByteArray::number(m.upBar[i], 'g', 7) + ',' +
               QByteArray::number(m.downBar[i], 'g', 7) + ',' +
               QByteArray::number(m.holdBar(m.anglesDeg[i]), 'g', 7) + '\n';
    }
    return csv;
}

}  // namespace

int identifyCommand(const QStringList& args) {
    const char* const usage =
        "usage: softcpm-cli identify --device sim|modbus://HOST:PORT|comedi:/dev/comediN --out DIR "
        "[--device-config FILE] [--plant PLANT.json] [--nominal-pressure BAR] [--angles A,B,C] "
        "--no-patient-attached";
    QString outDir;
    QString deviceConfigPath;
    IdentificationRunConfig config;
    std::unique_ptr<JointDevice> device;
    try {
        const Options o = parseOptions(
            args,
            {QStringLiteral("--device"), QStringLiteral("--out"), QStringLiteral("--device-config"),
             QStringLiteral("--plant"), QStringLiteral("--nominal-pressure"),
             QStringLiteral("--angles")},
            {QStringLiteral("--no-patient-attached")}, usage);
        if (!o.has("--device") || !o.has("--out")) {
            throw InputError(usage);
        }
        if (!o.flag("--no-patient-attached")) {
            throw InputError(
                "identify moves the joint with an excitation no patient may feel: confirm with "
                "--no-patient-attached that no patient is attached to the machine");
        }
        outDir = o.value("--out");
        deviceConfigPath = o.value("--device-config");
        const QString spec = o.value("--device");
        QJsonObject deviceFile;
        if (!deviceConfigPath.isEmpty()) {
            deviceFile = readJsonObjectFile(deviceConfigPath);
            deviceConfigFromJson(deviceFile, deviceConfigPath);  // throws naming file and key
        }
        PlantParameters plant = referencePlantParameters();
        if (o.has("--plant")) {
            if (spec != QLatin1String("sim")) {
                throw InputError("--plant: only with --device sim (it sets the simulated machine)");
            }
            applyPlantFile(o.value("--plant"), plant);
        }
        config.supplyPressureBar = plant.supplyPressureBar;
        config.nominalPressureBar = numberOption(o, "--nominal-pressure", 0.5,
                                                 config.supplyPressureBar - 0.5,
                                                 0.5 * config.supplyPressureBar, "bar");
        if (o.has("--angles")) {
            config.plan.anglesDeg.clear();
            for (const QString& part : o.value("--angles").split(QLatin1Char(','))) {
                bool ok = false;
                config.plan.anglesDeg.push_back(part.trimmed().toDouble(&ok));
                if (!ok) {
                    throw InputError(("--angles: '" + part +
                                      "' is not a number (give 3 to 9 ascending angles in deg, "
                                      "e.g. -15,0,15)")
                                         .toStdString());
                }
            }
        }
        if (const std::string why = checkIdentificationRun(config); !why.empty()) {
            throw InputError("refused: " + why);
        }
        static const QRegularExpression modbus(QStringLiteral("^modbus://([^:/]+):(\\d{1,5})$"));
        static const QRegularExpression comedi(QStringLiteral("^comedi:(/dev/comedi\\d+)$"));
        if (spec == QLatin1String("sim")) {
            SimulatedJointConfig sc;
            sc.plant = plant;
            sc.nominalPressureBar = config.nominalPressureBar;
            sc.initialAngleDeg = config.restAngleDeg;
            device = std::make_unique<SimulatedJointDevice>(sc);
        } else if (const auto m = modbus.match(spec); m.hasMatch()) {
            ModbusJointConfig mc;
            mc.host = m.captured(1).toStdString();
            mc.port = m.captured(2).toInt();
            mc.safePressureBar = config.nominalPressureBar;
            device = std::make_unique<ModbusJointDevice>(mc);
        } else if (const auto c = comedi.match(spec); c.hasMatch()) {
            if (deviceConfigPath.isEmpty()) {
                throw InputError(("refused: " + spec +
                                  " is not calibrated: give its device file with --device-config "
                                  "(calibrate it first, docs/comedi.md)")
                                     .toStdString());
            }
            if (const QString missing = missingCalibration(deviceFile); !missing.isEmpty()) {
                throw InputError(("refused: " + spec + " is not calibrated: " + deviceConfigPath +
                                  " has no calibration for " + missing +
                                  " (run the calibration wizard first, docs/comedi.md)")
                                     .toStdString());
            }
            ComediDeviceConfig cc = deviceConfigFromJson(deviceFile, deviceConfigPath);
            cc.deviceFile = c.captured(1).toStdString();
            device = std::make_unique<ComediJointDevice>(cc, std::make_unique<LibComediApi>());
        } else {
            throw InputError(("--device " + spec +
                              ": must be sim, modbus://HOST:PORT or comedi:/dev/comediN")
                                 .toStdString());
        }
        prepareOutputDir(outDir);
    } catch (const InputError& e) {
        printError(QString::fromUtf8(e.what()));
        return 2;
    }

    std::string error;
    if (!device->configure(&error) || !device->activate(&error)) {
        printError(QStringLiteral("device %1: %2; nothing identified")
                       .arg(QString::fromStdString(device->name()), QString::fromStdString(error)));
        return 1;
    }
    int lastTenth = -1;
    const IdentificationRunOutcome outcome =
        runIdentification(*device, config, [&](double fraction) {
            const int tenth = static_cast<int>(fraction * 10.0);
            if (tenth != lastTenth) {
                lastTenth = tenth;
                std::fprintf(stderr, "identify: %3d %%\n", tenth * 10);
            }
        });
    device->deactivate();
    if (outcome.status != IdentificationStatus::Identified) {
        printError(QStringLiteral("identification %1: %2")
                       .arg(QLatin1String(identificationStatusName(outcome.status)),
                            QString::fromStdString(outcome.message)));
        return 1;
    }

    const IdentifiedModel& m = outcome.result.model;
    IdentificationProvenance provenance;
    provenance.device = QString::fromStdString(device->name());
    provenance.simulation = device->isSimulation();
    provenance.identifiedAt = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
    provenance.machineTimeS = outcome.machineTimeS;
    provenance.supplyPressureBar = config.supplyPressureBar;
    const QJsonObject json = identifiedModelToJson(m, provenance);
    const QDir out(outDir);
    QString writeError;
    if (!writeFileAtomically(out.filePath(QStringLiteral("model.json")),
                             QJsonDocument(json).toJson(QJsonDocument::Indented), &writeError) ||
        !writeFileAtomically(out.filePath(QStringLiteral("valve_fit.csv")),
                             traceCsv(outcome.result.valveTrace, "bar"), &writeError) ||
        !writeFileAtomically(out.filePath(QStringLiteral("acceleration_fit.csv")),
                             traceCsv(outcome.result.accelerationTrace, "deg_per_s2"),
                             &writeError) ||
        !writeFileAtomically(out.filePath(QStringLiteral("static_map.csv")),
                             staticMapCsv(m.staticMap), &writeError)) {
        printError(writeError);
        return 1;
    }
    if (!deviceConfigPath.isEmpty() && !storeIdentifiedModel(deviceConfigPath, json, &writeError)) {
        printError(writeError);
        return 1;
    }
    std::printf(
        "identified in %.1f s of machine time: valve time constant %.4f +/- %.4f s, dead time "
        "%.5f +/- %.5f s (VAF %.1f %%), b %.0f +/- %.0f deg/s^2/bar (VAF %.1f %%), holding dp "
        "at 0 deg %.3f bar, friction %.3f bar (static map VAF %.1f %%) -> %s%s%s\n",
        outcome.machineTimeS, m.valveTimeConstantS.value, m.valveTimeConstantS.uncertainty,
        m.valveDeadTimeS.value, m.valveDeadTimeS.uncertainty, m.valveVafPercent,
        m.controlGain.value, m.controlGain.uncertainty, m.controlGainVafPercent,
        m.staticMap.holdBar(0.0), m.staticMap.frictionBar.value, m.staticMap.vafPercent,
        outDir.toLocal8Bit().constData(), deviceConfigPath.isEmpty() ? "" : " and ",
        deviceConfigPath.toLocal8Bit().constData());
    return 0;
}

}  // namespace softcpm
