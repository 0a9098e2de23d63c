#include "app/CommissioningCommands.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <cstdio>
#include <memory>
#include <optional>

#include "app/DeviceConfigFile.h"
#include "app/GainsFile.h"
#include "app/IdentifiedModelFile.h"
#include "app/JsonReader.h"
#include "app/RunOutputs.h"
#include "app/Scenario.h"
#include "app/WhatIfReplay.h"
#include "core/LoopModel.h"
#include "devices/ComediJointDevice.h"
#include "devices/IdentificationRun.h"
#include "devices/ModbusJointDevice.h"
#include "devices/SimulatedJointDevice.h"
#include "ui/records/RecordTypes.h"
#include "ui/records/SessionExport.h"
#include "ui/session/DeviceSpec.h"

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
            throw InputError(QStringLiteral("unexpected argument '%1' (%2)")
                                 .arg(a, QLatin1String(usage))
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
        const Options o =
            parseOptions(args,
                         {QStringLiteral("--device"), QStringLiteral("--out"),
                          QStringLiteral("--device-config"), QStringLiteral("--plant"),
                          QStringLiteral("--nominal-pressure"), QStringLiteral("--angles")},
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
        QString specError;
        const std::optional<DeviceSpec> parsed = DeviceSpec::parse(spec, &specError);
        if (!parsed) {
            throw InputError(("--device: " + specError).toStdString());
        }
        QJsonObject deviceFile;
        if (!deviceConfigPath.isEmpty()) {
            deviceFile = readJsonObjectFile(deviceConfigPath);
            deviceConfigFromJson(deviceFile, deviceConfigPath);  // throws naming file and key
        }
        PlantParameters plant = referencePlantParameters();
        if (o.has("--plant")) {
            if (!parsed->isSimulation()) {
                throw InputError("--plant: only with --device sim (it sets the simulated machine)");
            }
            applyPlantFile(o.value("--plant"), plant);
        }
        config.supplyPressureBar = plant.supplyPressureBar;
        config.nominalPressureBar =
            numberOption(o, "--nominal-pressure", 0.5, config.supplyPressureBar - 0.5,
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
        switch (parsed->kind) {
            case DeviceSpec::Kind::Simulation: {
                SimulatedJointConfig sc;
                sc.plant = plant;
                sc.nominalPressureBar = config.nominalPressureBar;
                sc.initialAngleDeg = config.restAngleDeg;
                device = std::make_unique<SimulatedJointDevice>(sc);
                break;
            }
            case DeviceSpec::Kind::Modbus: {
                ModbusJointConfig mc;
                mc.host = parsed->host.toStdString();
                mc.port = parsed->port;
                mc.safePressureBar = config.nominalPressureBar;
                device = std::make_unique<ModbusJointDevice>(mc);
                break;
            }
            case DeviceSpec::Kind::Comedi: {
                if (deviceConfigPath.isEmpty()) {
                    throw InputError(("refused: " + spec +
                                      " is not calibrated: give its device file with "
                                      "--device-config (calibrate it first, docs/comedi.md)")
                                         .toStdString());
                }
                if (const QString missing = missingCalibration(deviceFile); !missing.isEmpty()) {
                    throw InputError(("refused: " + spec + " is not calibrated: " +
                                      deviceConfigPath + " has no calibration for " + missing +
                                      " (run the calibration wizard first, docs/comedi.md)")
                                         .toStdString());
                }
                ComediDeviceConfig cc = deviceConfigFromJson(deviceFile, deviceConfigPath);
                cc.deviceFile = parsed->comediDevice.toStdString();
                device = std::make_unique<ComediJointDevice>(cc, std::make_unique<LibComediApi>());
                break;
            }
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

int tuneCommand(const QStringList& args) {
    const char* const usage =
        "usage: softcpm-cli tune --model DIR/model.json|DEVICE.json --out DIR2 [--phase-margin "
        "DEG] "
        "[--gain-margin DB] [--reference-period S] [--name NAME]";
    QString outDir;
    QString name;
    IdentifiedModel model;
    TuningTargets targets;
    try {
        const Options o =
            parseOptions(args,
                         {QStringLiteral("--model"), QStringLiteral("--out"),
                          QStringLiteral("--phase-margin"), QStringLiteral("--gain-margin"),
                          QStringLiteral("--reference-period"), QStringLiteral("--name")},
                         {}, usage);
        if (!o.has("--model") || !o.has("--out")) {
            throw InputError(usage);
        }
        model = loadIdentifiedModel(o.value("--model"));
        targets.minPhaseMarginDeg = numberOption(o, "--phase-margin", 10, 80, 35, "deg");
        targets.minGainMarginDb = numberOption(o, "--gain-margin", 1, 30, 6, "dB");
        targets.referencePeriodS = numberOption(o, "--reference-period", 0.5, 3600, 5, "s");
        name = o.has("--name") ? o.value("--name")
                               : QStringLiteral("tuned %1")
                                     .arg(QDateTime::currentDateTimeUtc().toString(Qt::ISODate));
        outDir = o.value("--out");
        prepareOutputDir(outDir);
    } catch (const InputError& e) {
        printError(QString::fromUtf8(e.what()));
        return 2;
    }
    const LoopPlant plant = loopPlantFrom(model);
    std::vector<TunedGains> gains;
    try {
        gains = tuneControllers(plant, targets);
    } catch (const std::invalid_argument& e) {
        printError(
            QStringLiteral("tuning refused: %1; nothing written").arg(QString::fromUtf8(e.what())));
        return 1;
    }
    QByteArray bodeCsv = "frequency_hz";
    for (const TunedGains& g : gains) {
        const QByteArray k = QByteArray::fromStdString(g.kind).toLower();
        bodeCsv += "," + k + "_magnitude_db," + k + "_phase_deg";
    }
    bodeCsv += '\n';
    std::vector<std::vector<BodePoint>> curves;
    for (const TunedGains& g : gains) {
        curves.push_back(bode(plant, g.linear));
    }
    for (std::size_t i = 0; i < curves.front().size(); ++i) {
        bodeCsv += QByteArray::number(curves.front()[i].frequencyHz, 'g', 6);
        for (const auto& c : curves) {
            bodeCsv += ',' + QByteArray::number(c[i].magnitudeDb, 'f', 3) + ',' +
                       QByteArray::number(c[i].phaseDeg, 'f', 3);
        }
        bodeCsv += '\n';
    }
    const QDir out(outDir);
    QString error;
    if (!writeFileAtomically(
            out.filePath(QStringLiteral("gains.json")),
            QJsonDocument(gainsToJson(name, gains, plant, targets)).toJson(QJsonDocument::Indented),
            &error) ||
        !writeFileAtomically(out.filePath(QStringLiteral("bode.csv")), bodeCsv, &error)) {
        printError(error);
        return 1;
    }
    for (const TunedGains& g : gains) {
        std::printf("%s: phase margin %.1f deg, gain margin %.1f dB, crossover %.2f Hz\n",
                    g.kind.c_str(), g.margins.phaseMarginDeg, g.margins.gainMarginDb,
                    g.margins.crossoverHz);
    }
    std::printf("-> %s\n", out.filePath(QStringLiteral("gains.json")).toLocal8Bit().constData());
    return 0;
}

int whatIfCommand(const QStringList& args) {
    const char* const usage =
        "usage: softcpm-cli whatif --samples SAMPLES.csv --model DIR/model.json --gains "
        "GAINS.json [--controller ASTFC|PID|FSMC] [--period S] --out DIR";
    QString outDir;
    RecordedMotion motion;
    IdentifiedModel model;
    std::string kind = "ASTFC";
    std::vector<std::pair<std::string, double>> parameters;
    double periodS = 0.0;
    try {
        const Options o = parseOptions(
            args,
            {QStringLiteral("--samples"), QStringLiteral("--model"), QStringLiteral("--gains"),
             QStringLiteral("--controller"), QStringLiteral("--period"), QStringLiteral("--out")},
            {}, usage);
        if (!o.has("--samples") || !o.has("--model") || !o.has("--gains") || !o.has("--out")) {
            throw InputError(usage);
        }
        if (o.has("--controller")) {
            kind = o.value("--controller").toStdString();
            if (kind != "ASTFC" && kind != "PID" && kind != "FSMC") {
                throw InputError("--controller: must be ASTFC, PID or FSMC");
            }
        }
        model = loadIdentifiedModel(o.value("--model"));
        parameters = loadGainsFor(o.value("--gains"), kind);
        const QString samplesPath = o.value("--samples");
        std::vector<RecordedSample> samples;
        try {
            samples = importSamplesCsv(samplesPath);
        } catch (const RecordsError& e) {
            throw InputError(e.what());
        }
        for (const RecordedSample& s : samples) {
            if (s.state == QLatin1String("running")) {
                motion.timeS.push_back(s.timeS);
                motion.referenceDeg.push_back(s.referenceDeg);
                motion.angleDeg.push_back(s.angleDeg);
            }
        }
        if (motion.timeS.size() < 1000) {
            throw InputError(("--samples " + samplesPath +
                              ": fewer than 1000 samples in the running state (a session's "
                              "samples.csv from softcpm-cli session or an export)")
                                 .toStdString());
        }
        motion.samplePeriodS =
            (motion.timeS.back() - motion.timeS.front()) / double(motion.timeS.size() - 1);
        if (!(motion.samplePeriodS > 1e-4 && motion.samplePeriodS < 0.011)) {
            throw InputError(("--samples " + samplesPath +
                              ": the running samples are not evenly spaced at 0.1 to 10 ms")
                                 .toStdString());
        }
        const double recordS = motion.timeS.back() - motion.timeS.front();
        periodS = numberOption(o, "--period", 0.5, 86400, recordS, "s");
        outDir = o.value("--out");
        prepareOutputDir(outDir);
    } catch (const InputError& e) {
        printError(QString::fromUtf8(e.what()));
        return 2;
    }
    WhatIfResult r;
    try {
        r = replayWhatIf(motion, model, kind, parameters, periodS);
    } catch (const std::invalid_argument& e) {
        printError(QStringLiteral("whatif: %1").arg(QString::fromUtf8(e.what())));
        return 1;
    }
    QByteArray csv = "time_s,reference_deg,recorded_angle_deg,replay_angle_deg\n";
    for (std::size_t i = 0; i < r.replayAngleDeg.size(); ++i) {
        csv += QByteArray::number(motion.timeS[i], 'f', 4) + ',' +
               QByteArray::number(motion.referenceDeg[i], 'f', 5) + ',' +
               QByteArray::number(motion.angleDeg[i], 'f', 5) + ',' +
               QByteArray::number(r.replayAngleDeg[i], 'f', 5) + '\n';
    }
    auto row = [](const char* what, const ReplayFigures& f) {
        return QByteArray("| ") + what + " | " + QByteArray::number(f.rmsErrorDeg, 'f', 4) + " | " +
               QByteArray::number(f.p95AbsErrorDeg, 'f', 4) + " | " +
               QByteArray::number(f.maxAbsErrorDeg, 'f', 4) + " |\n";
    };
    const QByteArray table =
        "| run | RMS error (deg) | 95 % of abs error (deg) | max abs error (deg) |\n"
        "|---|---|---|---|\n" +
        row("recorded", r.recorded) +
        row(("what-if: " + kind + " with the candidate gains on the identified plant").c_str(),
            r.replay);
    const QDir out(outDir);
    QString error;
    if (!writeFileAtomically(out.filePath(QStringLiteral("whatif.csv")), csv, &error) ||
        !writeFileAtomically(out.filePath(QStringLiteral("whatif.md")), table, &error)) {
        printError(error);
        return 1;
    }
    std::fputs(table.constData(), stdout);
    return 0;
}

}  // namespace softcpm
