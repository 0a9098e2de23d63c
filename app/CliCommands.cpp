#include "app/CliCommands.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMap>
#include <cstdio>
#include <thread>

#include "app/Evaluation.h"
#include "app/GainsFile.h"
#include "app/JsonReader.h"
#include "app/PaperReproduction.h"
#include "app/RunOutputs.h"
#include "app/Scenario.h"
#include "app/ScenarioRunner.h"
#include "sim/PlantParameters.h"
#include "ui/records/PrivateFiles.h"

namespace softcpm {

namespace {

void printError(const QString& message) {
    std::fprintf(stderr, "softcpm-cli: %s\n", message.toLocal8Bit().constData());
}

/// Options of the form --name VALUE plus positional arguments. Throws InputError.
struct ParsedArgs {
    QStringList positional;
    QString out;
    QString plant;
    QMap<QString, QString> values;  ///< every option given, by name
    QString gains;
};

ParsedArgs parseArgs(const QStringList& args, const QStringList& allowedOptions) {
    ParsedArgs parsed;
    for (int i = 0; i < args.size(); ++i) {
        const QString& a = args[i];
        if (a.startsWith(QLatin1String("--"))) {
            if (!allowedOptions.contains(a)) {
                throw InputError(QStringLiteral("unknown option %1 (allowed: %2)")
                                     .arg(a, allowedOptions.join(QStringLiteral(", ")))
                                     .toStdString());
            }
            if (i + 1 >= args.size()) {
                throw InputError(QStringLiteral("option %1 needs a value").arg(a).toStdString());
            }
            if (parsed.values.contains(a)) {
                throw InputError(QStringLiteral("option %1 given twice").arg(a).toStdString());
            }
            parsed.values[a] = args[++i];
            if (a == QLatin1String("--out")) {
                parsed.out = parsed.values[a];
            } else if (a == QLatin1String("--plant")) {
                parsed.plant = parsed.values[a];
            } else if (a == QLatin1String("--gains")) {
                parsed.gains = parsed.values[a];
            }
        } else {
            parsed.positional << a;
        }
    }
    return parsed;
}

/// Creates DIR (and parents). Throws InputError when it cannot, or when DIR is a file.
void prepareOutputDir(const QString& dir) {
    const QFileInfo info(dir);
    if (info.exists() && !info.isDir()) {
        throw InputError(
            QStringLiteral("--out %1: exists and is not a directory").arg(dir).toStdString());
    }
    QString error;
    if (!makePrivateDirectory(dir, &error)) {
        throw InputError(QStringLiteral("--out: %1").arg(error).toStdString());
    }
}

}  // namespace

int runScenarioCommand(const QStringList& args) {
    Scenario scenario;
    QString outDir;
    try {
        QStringList valued = args;
        const bool bumpless = valued.removeAll(QStringLiteral("--bumpless-start")) > 0;
        const ParsedArgs parsed = parseArgs(
            valued,
            {QStringLiteral("--out"), QStringLiteral("--plant"), QStringLiteral("--gains")});
        if (parsed.positional.size() != 1 || parsed.out.isEmpty()) {
            throw InputError(
                "usage: softcpm-cli run SCENARIO.json [--plant PLANT.json] [--gains GAINS.json] "
                "[--bumpless-start] --out DIR");
        }
        scenario = loadScenario(parsed.positional.front(), parsed.plant);
        scenario.bumplessStart = bumpless;
        if (const std::string joint = checkScenarioJoint(scenario); !joint.empty()) {
            throw InputError(QStringLiteral("%1: the simulated joint cannot run with these plant "
                                            "and session values together: %2")
                                 .arg(parsed.positional.front(), QString::fromStdString(joint))
                                 .toStdString());
        }
        if (!parsed.gains.isEmpty()) {
            // The gain set replaces the defaults and the scenario's values of the same names.
            for (auto& p : loadGainsFor(parsed.gains, scenario.controllerKind)) {
                scenario.controllerParameters.push_back(std::move(p));
            }
        }
        outDir = parsed.out;
        prepareOutputDir(outDir);
    } catch (const InputError& e) {
        printError(QString::fromStdString(e.what()));
        return 2;
    }

    // samples.csv is written row by row as the run makes them (to samples.csv.partial, renamed
    // when complete) and the metrics are computed on the way: memory stays flat in duration_s.
    const QString samplesPath = QDir(outDir).filePath(QStringLiteral("samples.csv"));
    PrivateFileWriter samples(samplesPath);
    QByteArray chunk = runSamplesCsvHeader();
    constexpr qsizetype kChunkBytes = 1 << 20;
    chunk.reserve(kChunkBytes + 512);
    const StreamedRunResult result = streamScenario(scenario, [&](const ClosedLoopSample& s) {
        appendSamplesCsvRow(chunk, s);
        if (chunk.size() < kChunkBytes) {
            return true;
        }
        const bool written = samples.write(chunk);
        chunk.clear();
        return written;
    });
    QString error;
    const QJsonObject metrics = runMetricsToJson(result.metrics);
    if (!samples.write(chunk) || !samples.commit(&error) ||
        !writeFileAtomically(QDir(outDir).filePath(QStringLiteral("metrics.json")),
                             QJsonDocument(metrics).toJson(QJsonDocument::Indented), &error)) {
        printError(samples.ok() ? error : samples.error());
        return 1;
    }
    std::printf(
        "%s: %lld samples, peak-to-peak error %.3f %%, phase lag %.4f deg (%.2f ms), "
        "RMS error %.4f deg, max |error| %.4f deg -> %s\n",
        scenario.controllerKind.c_str(), result.end.sampleCount,
        result.metrics.whole.peakToPeakErrorPct, result.metrics.whole.phaseLagDeg,
        result.metrics.whole.phaseLagMs, result.metrics.whole.rmsErrorDeg,
        result.metrics.whole.maxAbsErrorDeg, outDir.toLocal8Bit().constData());
    if (!result.end.error.empty()) {
        printError(QString::fromStdString(result.end.error));
        return 1;
    }
    return 0;
}

int plantParamsCommand(const QStringList& args) {
    if (!args.isEmpty()) {
        printError(QStringLiteral("usage: softcpm-cli plant-params"));
        return 2;
    }
    QJsonArray list;
    for (const ParameterSpec& spec : plantParameterSpecs()) {
        QJsonObject o;
        o[QStringLiteral("name")] = QString::fromStdString(spec.name);
        o[QStringLiteral("unit")] = QString::fromStdString(spec.unit);
        o[QStringLiteral("default")] = spec.defaultValue;
        o[QStringLiteral("min")] = spec.minValue;
        o[QStringLiteral("max")] = spec.maxValue;
        o[QStringLiteral("integer")] = spec.isInteger;
        o[QStringLiteral("description")] = QString::fromStdString(spec.description);
        o[QStringLiteral("source")] = QString::fromStdString(spec.source);
        list.append(o);
    }
    QJsonObject top;
    top[QStringLiteral("parameters")] = list;
    const PlantParameters reference = referencePlantParameters();
    top[QStringLiteral("derived")] =
        QJsonObject{{QStringLiteral("joint_inertia_kg_m2"), jointInertiaKgM2(reference)},
                    {QStringLiteral("nominal_control_gain_deg_per_s2_per_bar_at_p0_2_94_bar"),
                     nominalControlGainDegPerS2PerBar(reference, 2.94)},
                    {QStringLiteral("muscle_max_contraction"), muscleMaxContraction(reference)}};
    std::fputs(QJsonDocument(top).toJson(QJsonDocument::Indented).constData(), stdout);
    return 0;
}

int reproducePaperCommand(const QStringList& args) {
    QString outDir;
    try {
        const ParsedArgs parsed = parseArgs(args, {QStringLiteral("--out")});
        if (!parsed.positional.isEmpty() || parsed.out.isEmpty()) {
            throw InputError("usage: softcpm-cli reproduce-paper --out DIR");
        }
        outDir = parsed.out;
        prepareOutputDir(outDir);
    } catch (const InputError& e) {
        printError(QString::fromStdString(e.what()));
        return 2;
    }
    QString error;
    if (!reproducePaper(outDir, &error)) {
        printError(error);
        return 1;
    }
    return 0;
}

int evaluateCommand(const QStringList& args) {
    const char* const usage =
        "usage: softcpm-cli evaluate --plants FAMILY.json --scenarios DIR --out DIR "
        "[--controllers KIND[:name=value...],...] [--gains GAINS.json | --commission "
        "[--phase-margin DEG] [--gain-margin DB]] [--threads N]";
    EvaluationPlan plan;
    bool commission = false;
    TuningTargets targets;
    QString outDir;
    int threads = 1;
    try {
        QStringList valued = args;
        commission = valued.removeAll(QStringLiteral("--commission")) > 0;
        const ParsedArgs parsed =
            parseArgs(valued, {QStringLiteral("--plants"), QStringLiteral("--scenarios"),
                               QStringLiteral("--out"), QStringLiteral("--controllers"),
                               QStringLiteral("--gains"), QStringLiteral("--threads"),
                               QStringLiteral("--phase-margin"), QStringLiteral("--gain-margin")});
        const QString plants = parsed.values.value(QStringLiteral("--plants"));
        const QString scenarios = parsed.values.value(QStringLiteral("--scenarios"));
        if (!parsed.positional.isEmpty() || plants.isEmpty() || scenarios.isEmpty() ||
            parsed.out.isEmpty()) {
            throw InputError(usage);
        }
        std::vector<ControllerSetup> controllers;
        const QString list =
            parsed.values.value(QStringLiteral("--controllers"), QStringLiteral("ASTFC,FSMC,PID"));
        for (const QString& item : list.split(QLatin1Char(','))) {
            controllers.push_back(parseControllerSetup(item.trimmed()));
        }
        if (parsed.values.contains(QStringLiteral("--gains"))) {
            if (commission) {
                throw InputError(
                    "--gains and --commission exclude each other: --commission tunes the gains "
                    "of each plant itself");
            }
            applyGains(loadGainsFile(parsed.values.value(QStringLiteral("--gains"))), controllers);
        }
        const auto margin = [&](const char* name, double lo, double hi, double fallback,
                                const char* unit) {
            const QString key = QLatin1String(name);
            if (!parsed.values.contains(key)) {
                return fallback;
            }
            if (!commission) {
                throw InputError(std::string(name) + ": only with --commission");
            }
            bool ok = false;
            const double v = parsed.values.value(key).toDouble(&ok);
            if (!ok || !(v >= lo && v <= hi)) {
                throw InputError(
                    QStringLiteral("%1: must be a number between %2 and %3 %4 (got '%5')")
                        .arg(key)
                        .arg(lo)
                        .arg(hi)
                        .arg(QLatin1String(unit), parsed.values.value(key))
                        .toStdString());
            }
            return v;
        };
        targets.minPhaseMarginDeg = margin("--phase-margin", 10, 80, 35, "deg");
        targets.minGainMarginDb = margin("--gain-margin", 1, 30, 6, "dB");
        const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
        if (parsed.values.contains(QStringLiteral("--threads"))) {
            bool ok = false;
            threads = parsed.values.value(QStringLiteral("--threads")).toInt(&ok);
            if (!ok || threads < 1 || threads > 64) {
                throw InputError("--threads must be a whole number between 1 and 64");
            }
        } else {
            threads = static_cast<int>(cores);
        }
        plan = loadEvaluationPlan(plants, scenarios, std::move(controllers));
        outDir = parsed.out;
        prepareOutputDir(outDir);
    } catch (const InputError& e) {
        printError(QString::fromStdString(e.what()));
        return 2;
    }
    if (commission) {
        commissionPlants(plan, targets, threads);
        int failed = 0;
        for (const PlantCommissioning& c : plan.commissioning) {
            if (c.gains.empty()) {
                ++failed;
                std::fprintf(stderr, "commission %s: %s; its cases run the given gains\n",
                             c.plant.c_str(), c.message.c_str());
            }
        }
        std::fprintf(stderr, "commissioned %zu of %zu plants\n",
                     plan.commissioning.size() - std::size_t(failed), plan.commissioning.size());
    }
    const std::vector<EvaluationRow> rows = runEvaluation(plan, threads);
    QString error;
    const QString commandLine =
        QStringLiteral("softcpm-cli evaluate ") + args.join(QLatin1Char(' '));
    if (!writeFileAtomically(
            QDir(outDir).filePath(QStringLiteral("evaluation.json")),
            QJsonDocument(evaluationToJson(plan, rows)).toJson(QJsonDocument::Indented), &error) ||
        !writeFileAtomically(QDir(outDir).filePath(QStringLiteral("evaluation.md")),
                             evaluationToMarkdown(plan, rows, commandLine), &error)) {
        printError(error);
        return 1;
    }
    std::printf("%zu cases (%zu plants x %zu scenarios x %zu controllers) -> %s\n", rows.size(),
                plan.family.plants.size(), plan.scenarioNames.size(), plan.controllers.size(),
                outDir.toLocal8Bit().constData());
    return 0;
}

}  // namespace softcpm
