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
#include "app/RecordsCommands.h"
#include "app/RunOutputs.h"
#include "app/Scenario.h"
#include "core/LoopModel.h"
#include "devices/ComediJointDevice.h"
#include "devices/IdentificationRun.h"
#include "devices/ModbusJointDevice.h"
#include "devices/SimulatedJointDevice.h"
#include "devices/WhatIfReplay.h"
#include "ui/WhatIfPanel.h"
#include "ui/records/RecordStore.h"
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

/// The run as the engine logged it while the plan ran (plan time, phase, angle, pressures,
/// commands), so that a fault or a refused fit can be looked at, not only a success.
QByteArray runCsv(const IdentificationRecord& r, const IdentificationPlan& plan) {
    QByteArray csv =
        "plan_time_s,phase,angle_deg,pressure_a_bar,pressure_b_bar,command_a_bar,command_b_bar\n";
    csv.reserve(static_cast<qsizetype>(r.size()) * 64);
    for (std::size_t i = 0; i < r.size(); ++i) {
        csv += QByteArray::number(r.planTimeS[i], 'f', 3) + ',' +
               identificationPhaseName(plan.at(r.planTimeS[i]).phase) + ',' +
               QByteArray::number(r.angleDeg[i], 'g', 7) + ',' +
               QByteArray::number(r.pressureABar[i], 'g', 6) + ',' +
               QByteArray::number(r.pressureBBar[i], 'g', 6) + ',' +
               QByteArray::number(r.commandABar[i], 'g', 6) + ',' +
               QByteArray::number(r.commandBBar[i], 'g', 6) + '\n';
    }
    return csv;
}

}  // namespace

int identifyCommand(const QStringList& args) {
    const char* const usage =
        "usage: softcpm-cli identify --device sim|modbus://HOST:PORT|comedi:/dev/comediN --out DIR "
        "[--device-config FILE] [--plant PLANT.json] [--nominal-pressure BAR] [--angles A,B,C] "
        "[--db DB --user LOGIN] --no-patient-attached";
    QString outDir;
    QString deviceConfigPath;
    IdentificationRunConfig config;
    std::unique_ptr<JointDevice> device;
    std::optional<CliRecords> records;
    try {
        const Options o = parseOptions(
            args,
            {QStringLiteral("--device"), QStringLiteral("--out"), QStringLiteral("--device-config"),
             QStringLiteral("--plant"), QStringLiteral("--nominal-pressure"),
             QStringLiteral("--angles"), QStringLiteral("--db"), QStringLiteral("--user")},
            {QStringLiteral("--no-patient-attached")}, usage);
        if (!o.has("--device") || !o.has("--out")) {
            throw InputError(usage);
        }
        if (o.has("--db") != o.has("--user")) {
            throw InputError(
                "--db and --user: give both (the stored model is audited in the records as that "
                "engineer; the password comes from SOFTCPM_PASSWORD) or neither");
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
        if (o.has("--db")) {
            records = openRecordsAs(o.value("--db"), o.value("--user"), QStringLiteral("--user"));
            try {
                requireRole(records->user, Role::Engineer,
                            QStringLiteral("Storing an identified model"));
            } catch (const PermissionDenied& e) {
                throw InputError(("--user: " + e.message()).toStdString());
            }
        }
        prepareOutputDir(outDir);
    } catch (const InputError& e) {
        printError(QString::fromUtf8(e.what()));
        return 2;
    } catch (const RecordsError& e) {
        printError(QStringLiteral("--db: %1").arg(e.message()));
        return 1;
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
    {
        // Whatever the outcome: the engineer's evidence of what the machine did.
        QString runError;
        const QString runPath = QDir(outDir).filePath(QStringLiteral("run.csv"));
        if (!writeFileAtomically(runPath, runCsv(outcome.record, IdentificationPlan(config.plan)),
                                 &runError)) {
            printError(runError);
            return 1;
        }
    }
    if (outcome.status != IdentificationStatus::Identified) {
        printError(QStringLiteral("identification %1: %2 (the run as recorded: %3)")
                       .arg(QLatin1String(identificationStatusName(outcome.status)),
                            QString::fromStdString(outcome.message),
                            QDir(outDir).filePath(QStringLiteral("run.csv"))));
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
    if (records) {
        // The audit row first: a model that cannot be audited is not stored (as in the GUI).
        try {
            RecordStore(*records->db)
                .recordCommissioning(
                    records->user, QStringLiteral("identified_model"), 0,
                    provenance.device + QStringLiteral(" -> ") +
                        (deviceConfigPath.isEmpty() ? out.filePath(QStringLiteral("model.json"))
                                                    : deviceConfigPath),
                    QString(),
                    QStringLiteral("tau %1 +/- %2 ms, D %3 +/- %4 ms (VAF %5 %), b %6 +/- %7 "
                                   "deg/s^2/bar (VAF %8 %), static map VAF %9 %")
                        .arg(m.valveTimeConstantS.value * 1e3, 0, 'f', 2)
                        .arg(m.valveTimeConstantS.uncertainty * 1e3, 0, 'f', 2)
                        .arg(m.valveDeadTimeS.value * 1e3, 0, 'f', 2)
                        .arg(m.valveDeadTimeS.uncertainty * 1e3, 0, 'f', 2)
                        .arg(m.valveVafPercent, 0, 'f', 1)
                        .arg(m.controlGain.value, 0, 'f', 0)
                        .arg(m.controlGain.uncertainty, 0, 'f', 0)
                        .arg(m.controlGainVafPercent, 0, 'f', 1)
                        .arg(m.staticMap.vafPercent, 0, 'f', 1));
        } catch (const RecordsError& e) {
            printError(QStringLiteral("--db: the audit entry could not be written (%1); nothing "
                                      "stored")
                           .arg(e.message()));
            return 1;
        }
    }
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
        "usage: softcpm-cli whatif (--samples SAMPLES.csv | --db DB --user LOGIN --session ID) "
        "--model DIR/model.json --gains GAINS.json [--controller ASTFC|PID|FSMC] [--period S] "
        "--out DIR";
    QString outDir;
    RecordedMotion motion;
    IdentifiedModel model;
    std::string kind = "ASTFC";
    std::vector<std::pair<std::string, double>> parameters;
    double periodS = 0.0;
    try {
        const Options o = parseOptions(
            args,
            {QStringLiteral("--samples"), QStringLiteral("--db"), QStringLiteral("--user"),
             QStringLiteral("--session"), QStringLiteral("--model"), QStringLiteral("--gains"),
             QStringLiteral("--controller"), QStringLiteral("--period"), QStringLiteral("--out")},
            {}, usage);
        const bool fromRecords = o.has("--db") || o.has("--user") || o.has("--session");
        if (fromRecords && o.has("--samples")) {
            throw InputError(
                "--samples and --db: give one source of the motion, a samples.csv or "
                "a recorded session");
        }
        if (fromRecords && (!o.has("--db") || !o.has("--user") || !o.has("--session"))) {
            throw InputError(
                "--db, --user and --session go together: the session ID in the "
                "records DB, read as LOGIN (password in SOFTCPM_PASSWORD)");
        }
        if ((!fromRecords && !o.has("--samples")) || !o.has("--model") || !o.has("--gains") ||
            !o.has("--out")) {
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
        std::vector<RecordedSample> samples;
        QString source;
        if (fromRecords) {
            bool ok = false;
            const QString idText = o.value("--session");
            const qint64 sessionId = idText.toLongLong(&ok);
            if (!ok || sessionId < 1) {
                throw InputError(QStringLiteral("--session: '%1' is not a session id (1 or more)")
                                     .arg(idText)
                                     .toStdString());
            }
            source = QStringLiteral("--session %1").arg(sessionId);
            // Reading a session's samples is what export allows any signed-in user. A
            // database that cannot be opened is exit 1 (below), a wrong session exit 2.
            CliRecords records =
                openRecordsAs(o.value("--db"), o.value("--user"), QStringLiteral("--user"));
            if (!RecordStore(*records.db).session(sessionId)) {
                throw InputError((source + QStringLiteral(": no such session in ") +
                                  records.db->location().displayName())
                                     .toStdString());
            }
            try {
                samples = loadSamples(*records.db, sessionId);  // archived: RecordsError
            } catch (const RecordsError& e) {
                throw InputError((source + QStringLiteral(": ") + e.message()).toStdString());
            }
        } else {
            source = QStringLiteral("--samples ") + o.value("--samples");
            try {
                samples = importSamplesCsv(o.value("--samples"));
            } catch (const RecordsError& e) {
                throw InputError(e.what());
            }
        }
        QString problem;
        std::optional<RecordedMotion> running = WhatIfPanel::motionFromSamples(samples, &problem);
        if (!running) {
            throw InputError((source + QStringLiteral(": ") + problem).toStdString());
        }
        motion = std::move(*running);
        const double recordS = motion.timeS.back() - motion.timeS.front();
        periodS = numberOption(o, "--period", 0.5, 86400, recordS, "s");
        outDir = o.value("--out");
        prepareOutputDir(outDir);
    } catch (const InputError& e) {
        printError(QString::fromUtf8(e.what()));
        return 2;
    } catch (const RecordsError& e) {
        printError(QStringLiteral("--db: %1").arg(e.message()));
        return 1;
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

int gainsCommand(const QStringList& args) {
    const char* const usage =
        "usage: softcpm-cli gains list --db DB --user LOGIN [--controller ASTFC|PID|FSMC] | "
        "softcpm-cli gains save --db DB --user LOGIN --gains GAINS.json --controller K --name "
        "NAME | softcpm-cli gains show --db DB --user LOGIN --controller K --name NAME [--out "
        "GAINS.json]";
    const QString action = args.value(0);
    std::optional<CliRecords> records;
    Options o;
    QString kind;
    try {
        if (action != QLatin1String("list") && action != QLatin1String("save") &&
            action != QLatin1String("show")) {
            throw InputError(usage);
        }
        o = parseOptions(
            args.mid(1),
            {QStringLiteral("--db"), QStringLiteral("--user"), QStringLiteral("--controller"),
             QStringLiteral("--gains"), QStringLiteral("--name"), QStringLiteral("--out")},
            {}, usage);
        if (!o.has("--db") || !o.has("--user")) {
            throw InputError(usage);
        }
        if (o.has("--controller")) {
            kind = o.value("--controller");
            if (kind != QLatin1String("ASTFC") && kind != QLatin1String("PID") &&
                kind != QLatin1String("FSMC")) {
                throw InputError("--controller: must be ASTFC, PID or FSMC");
            }
        }
        if (action != QLatin1String("list") && (kind.isEmpty() || !o.has("--name"))) {
            throw InputError(("gains " + action + ": --controller and --name are required (" +
                              QLatin1String(usage) + ")")
                                 .toStdString());
        }
        if (action == QLatin1String("save") && !o.has("--gains")) {
            throw InputError("gains save: --gains GAINS.json is required (from softcpm-cli tune)");
        }
        if (action != QLatin1String("save") && o.has("--gains")) {
            throw InputError("--gains: only with gains save");
        }
        if (action != QLatin1String("show") && o.has("--out")) {
            throw InputError("--out: only with gains show");
        }
        records = openRecordsAs(o.value("--db"), o.value("--user"), QStringLiteral("--user"));
        try {
            requireRole(records->user, Role::Engineer, QStringLiteral("Gain sets"));
        } catch (const PermissionDenied& e) {
            throw InputError(("--user: " + e.message()).toStdString());
        }
    } catch (const InputError& e) {
        printError(QString::fromUtf8(e.what()));
        return 2;
    } catch (const RecordsError& e) {
        printError(QStringLiteral("--db: %1").arg(e.message()));
        return 1;
    }
    RecordStore store(*records->db);
    auto marginsText = [](const std::optional<GainSetMargins>& m) {
        return m ? QStringLiteral("PM %1 deg, GM %2 dB, crossover %3 Hz")
                       .arg(m->phaseMarginDeg, 0, 'f', 1)
                       .arg(m->gainMarginDb, 0, 'f', 1)
                       .arg(m->crossoverHz, 0, 'f', 2)
                 : QStringLiteral("no predicted margins (saved by hand)");
    };
    try {
        if (action == QLatin1String("list")) {
            for (const GainSet& set : store.gainSets(kind)) {
                std::printf("%s\t%s\t%s\n", set.controllerKind.toUtf8().constData(),
                            set.name.toUtf8().constData(),
                            marginsText(set.margins).toUtf8().constData());
            }
            return 0;
        }
        if (action == QLatin1String("save")) {
            const QString path = o.value("--gains");
            GainSet set;
            set.name = o.value("--name");
            set.controllerKind = kind;
            try {
                for (const auto& [name, value] : loadGainsFor(path, kind.toStdString())) {
                    set.parameters.insert(QString::fromStdString(name), value);
                }
                const QJsonObject top = readJsonObjectFile(path);
                JsonObjectReader r(top, path, QString());
                JsonObjectReader controllers(r.object(QStringLiteral("controllers"), true), path,
                                             QStringLiteral("controllers"));
                JsonObjectReader entry(controllers.object(kind, true), path,
                                       controllers.childPath(kind));
                if (entry.has(QStringLiteral("predicted"))) {
                    JsonObjectReader p(entry.object(QStringLiteral("predicted"), true), path,
                                       entry.childPath(QStringLiteral("predicted")));
                    JsonObjectReader t(r.object(QStringLiteral("targets"), true), path,
                                       QStringLiteral("targets"));
                    GainSetMargins m;
                    m.phaseMarginDeg = p.number(QStringLiteral("phase_margin_deg"), -180, 180,
                                                std::nullopt, "deg");
                    m.gainMarginDb =
                        p.number(QStringLiteral("gain_margin_db"), -200, 200, std::nullopt, "dB");
                    m.crossoverHz =
                        p.number(QStringLiteral("crossover_hz"), 0, 1e4, std::nullopt, "Hz");
                    m.targetPhaseMarginDeg = t.number(QStringLiteral("min_phase_margin_deg"), 0, 90,
                                                      std::nullopt, "deg");
                    m.targetGainMarginDb =
                        t.number(QStringLiteral("min_gain_margin_db"), 0, 60, std::nullopt, "dB");
                    m.plant = r.object(QStringLiteral("plant"));
                    set.margins = m;
                }
            } catch (const InputError& e) {
                printError(QString::fromUtf8(e.what()));
                return 2;
            }
            const qint64 id = store.saveGainSet(records->user, set);
            std::printf("saved %s gain set \"%s\" (#%lld): %s\n", kind.toUtf8().constData(),
                        set.name.toUtf8().constData(), static_cast<long long>(id),
                        marginsText(set.margins).toUtf8().constData());
            return 0;
        }
        // show
        std::optional<GainSet> found;
        for (const GainSet& set : store.gainSets(kind)) {
            if (set.name == o.value("--name")) {
                found = set;
            }
        }
        if (!found) {
            printError(QStringLiteral("--name: there is no %1 gain set \"%2\" (softcpm-cli gains "
                                      "list shows them)")
                           .arg(kind, o.value("--name")));
            return 2;
        }
        std::printf("%s gain set \"%s\": %s\n", kind.toUtf8().constData(),
                    found->name.toUtf8().constData(),
                    marginsText(found->margins).toUtf8().constData());
        for (auto it = found->parameters.begin(); it != found->parameters.end(); ++it) {
            std::printf("  %s = %.10g\n", it.key().toUtf8().constData(), it.value().toDouble());
        }
        if (o.has("--out")) {
            QJsonObject entry{{QStringLiteral("parameters"), found->parameters}};
            if (found->margins) {
                entry.insert(
                    QStringLiteral("predicted"),
                    QJsonObject{
                        {QStringLiteral("phase_margin_deg"), found->margins->phaseMarginDeg},
                        {QStringLiteral("gain_margin_db"), found->margins->gainMarginDb},
                        {QStringLiteral("crossover_hz"), found->margins->crossoverHz}});
            }
            const QJsonObject file{{QStringLiteral("format"), QStringLiteral("softcpm-gains")},
                                   {QStringLiteral("version"), 1},
                                   {QStringLiteral("name"), found->name},
                                   {QStringLiteral("controllers"), QJsonObject{{kind, entry}}}};
            QString error;
            if (!writeFileAtomically(o.value("--out"),
                                     QJsonDocument(file).toJson(QJsonDocument::Indented), &error)) {
                printError(error);
                return 1;
            }
        }
        return 0;
    } catch (const PermissionDenied& e) {
        printError(e.message());
        return 2;
    } catch (const InvalidRecord& e) {
        printError(e.message());
        return 2;
    } catch (const RecordsError& e) {
        printError(e.message());
        return 1;
    }
}

}  // namespace softcpm
