#include "app/Evaluation.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QStringList>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <thread>

#include "app/JsonReader.h"
#include "app/RunOutputs.h"
#include "core/ControllerFactory.h"
#include "devices/IdentificationRun.h"
#include "devices/SimulatedJointDevice.h"

namespace softcpm {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A triangular average of twice this width separates a limit cycle (6-7 Hz was seen) from the
/// tracking error of the motion (at most about 1 Hz): what is left of the error passes 60 % of
/// a 5 Hz, 81 % of a 6.5 Hz and all of a 10 Hz oscillation, but only 2 % of a 0.8 Hz error.
constexpr double kLimitCycleWindowS = 0.1;

/// Checks one override against the controller's spec; returns the value or throws.
double checkedParameter(const std::string& kind, const std::string& name, double value,
                        const QString& where) {
    auto controller = makeController(kind);
    const std::string error = controller->setParameter(name, value);
    if (!error.empty()) {
        throw InputError(
            QStringLiteral("%1: %2").arg(where, QString::fromStdString(error)).toStdString());
    }
    return value;
}

/// RMS of x over [begin, end).
double rmsOf(const std::vector<double>& x, std::size_t begin, std::size_t end) {
    if (end <= begin) {
        return 0.0;
    }
    double sum = 0.0;
    for (std::size_t i = begin; i < end; ++i) {
        sum += x[i] * x[i];
    }
    return std::sqrt(sum / static_cast<double>(end - begin));
}

/// Mean of x over [i - half, i + half], the window clipped at both ends.
std::vector<double> centredAverage(const std::vector<double>& x, std::size_t half) {
    std::vector<double> prefix(x.size() + 1, 0.0);
    for (std::size_t i = 0; i < x.size(); ++i) {
        prefix[i + 1] = prefix[i] + x[i];
    }
    std::vector<double> out(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        const std::size_t from = i > half ? i - half : 0;
        const std::size_t to = std::min(x.size(), i + half + 1);
        out[i] = (prefix[to] - prefix[from]) / static_cast<double>(to - from);
    }
    return out;
}

}  // namespace

ControllerSetup parseControllerSetup(const QString& text) {
    const QStringList parts = text.split(QLatin1Char(':'));
    const QString where = QStringLiteral("--controllers '%1'").arg(text);
    const QStringList kinds = controllerKindNames();
    if (!kinds.contains(parts.front())) {
        throw InputError(QStringLiteral("%1: '%2' is not a controller (allowed: %3)")
                             .arg(where, parts.front(), kinds.join(QStringLiteral(", ")))
                             .toStdString());
    }
    ControllerSetup setup;
    setup.label = text.toStdString();
    setup.kind = parts.front().toStdString();
    for (int i = 1; i < parts.size(); ++i) {
        const QStringList assignment = parts[i].split(QLatin1Char('='));
        bool ok = false;
        const double value = assignment.size() == 2 ? assignment[1].toDouble(&ok) : 0.0;
        if (!ok) {
            throw InputError(
                QStringLiteral("%1: '%2' must be NAME=NUMBER").arg(where, parts[i]).toStdString());
        }
        const std::string name = assignment[0].toStdString();
        setup.parameters.emplace_back(name, checkedParameter(setup.kind, name, value, where));
    }
    return setup;
}

std::vector<std::pair<std::string, std::vector<std::pair<std::string, double>>>> loadGainsFile(
    const QString& path) {
    const QJsonObject object = readJsonObjectFile(path);
    JsonObjectReader top(object, path, QString());
    std::vector<std::pair<std::string, std::vector<std::pair<std::string, double>>>> gains;
    for (const QString& kind : controllerKindNames()) {
        if (!top.has(kind)) {
            continue;
        }
        JsonObjectReader entry(top.object(kind), path, kind);
        std::vector<std::pair<std::string, double>> parameters;
        readControllerParameters(entry, entry.object(QStringLiteral("parameters"), true),
                                 QStringLiteral("parameters"), kind.toStdString(), parameters);
        entry.freeText(QStringLiteral("description"), kMaxDescriptionChars);
        entry.object(QStringLiteral("predicted_margins"));  // kept for people, not read
        entry.finish();
        gains.emplace_back(kind.toStdString(), std::move(parameters));
    }
    top.freeText(QStringLiteral("description"), kMaxDescriptionChars);
    top.finish();
    if (gains.empty()) {
        top.fail(QString(), QStringLiteral("names no controller (allowed keys: %1)")
                                .arg(controllerKindNames().join(QStringLiteral(", "))));
    }
    return gains;
}

void applyGains(
    const std::vector<std::pair<std::string, std::vector<std::pair<std::string, double>>>>& gains,
    std::vector<ControllerSetup>& setups) {
    for (ControllerSetup& setup : setups) {
        for (const auto& [kind, parameters] : gains) {
            if (kind == setup.kind) {
                setup.parameters.insert(setup.parameters.begin(), parameters.begin(),
                                        parameters.end());
            }
        }
    }
}

CaseFigures evaluateRun(const Scenario& scenario, const RunResult& result) {
    CaseFigures f;
    const auto& samples = result.run.samples;
    f.deviceOk = result.run.deviceOk;
    if (samples.empty()) {
        f.diverged = true;
        f.fromStart.peakToPeakErrorPct = kNaN;
        return f;
    }
    f.fromStart = computeRunMetrics(samples, result.periodS, 0.0).whole;
    f.afterLearning = result.metrics.whole;
    f.commandRippleBar = commandRippleBar(samples, scenario.metricsStartS);

    // Ground truth: the simulator's angle, free of sensor noise and quantisation.
    std::vector<double> trueError(samples.size());
    double referenceMin = samples.front().referenceDeg;
    double referenceMax = referenceMin;
    bool finite = true;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const ClosedLoopSample& s = samples[i];
        trueError[i] = s.trueAngleDeg - s.referenceDeg;
        finite = finite && std::isfinite(trueError[i]) && std::isfinite(s.controlBar);
        f.maxAbsTrueErrorDeg = std::max(f.maxAbsTrueErrorDeg, std::abs(trueError[i]));
        referenceMin = std::min(referenceMin, s.referenceDeg);
        referenceMax = std::max(referenceMax, s.referenceDeg);
        // The stops engage at the plant's hard_stop_angle_deg.
        f.hardStop = f.hardStop || std::abs(s.trueAngleDeg) > scenario.plant.hardStopAngleDeg;
    }

    // Convergence: the earliest time from which the measured error stays inside the band.
    f.convergenceBandDeg =
        std::max(kConvergenceBandMinDeg, kConvergenceBandFraction * (referenceMax - referenceMin));
    std::size_t firstInside = samples.size();
    while (firstInside > 0 && std::abs(samples[firstInside - 1].errorDeg) <= f.convergenceBandDeg) {
        --firstInside;
    }
    f.convergenceTimeS = firstInside == samples.size() ? kNaN : samples[firstInside].timeS;

    // Limit cycle: the true error minus a triangular average (a centred 100 ms moving average
    // applied twice) in four quarters of the after-learning window; sustained when even the
    // quietest quarter exceeds the threshold.
    const auto half = static_cast<std::size_t>(
        std::max(1.0, std::round(0.5 * kLimitCycleWindowS / scenario.samplePeriodS)));
    const std::vector<double> smooth = centredAverage(centredAverage(trueError, half), half);
    std::size_t begin = 0;
    while (begin < samples.size() && samples[begin].timeS < scenario.metricsStartS) {
        ++begin;
    }
    begin = std::max(begin, 2 * half);
    const std::size_t end = samples.size() > 2 * half ? samples.size() - 2 * half : 0;
    if (end > begin + 4) {
        std::vector<double> highPass(samples.size(), 0.0);
        for (std::size_t i = begin; i < end; ++i) {
            highPass[i] = trueError[i] - smooth[i];
        }
        const std::size_t quarter = (end - begin) / 4;
        f.limitCycleRmsDeg = std::numeric_limits<double>::infinity();
        for (int q = 0; q < 4; ++q) {
            const std::size_t from = begin + q * quarter;
            f.limitCycleRmsDeg =
                std::min(f.limitCycleRmsDeg, rmsOf(highPass, from, from + quarter));
        }
    }
    f.limitCycle = f.limitCycleRmsDeg >= kLimitCycleRmsDeg;
    f.diverged = !finite || !f.deviceOk || f.hardStop || f.maxAbsTrueErrorDeg > kDivergedErrorDeg;
    return f;
}

EvaluationPlan loadEvaluationPlan(const QString& familyPath, const QString& scenarioDir,
                                  std::vector<ControllerSetup> controllers) {
    EvaluationPlan plan;
    plan.family = loadPlantFamily(familyPath);
    const QDir dir(scenarioDir);
    if (!QFileInfo(scenarioDir).isDir()) {
        throw InputError(
            QStringLiteral("--scenarios %1: not a directory").arg(scenarioDir).toStdString());
    }
    const QStringList files = dir.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name);
    if (files.isEmpty()) {
        throw InputError(QStringLiteral("--scenarios %1: holds no *.json scenario file")
                             .arg(scenarioDir)
                             .toStdString());
    }
    for (const QString& file : files) {
        plan.scenarioNames.push_back(QFileInfo(file).completeBaseName().toStdString());
    }
    for (const FamilyPlant& plant : plan.family.plants) {
        std::vector<Scenario> row;
        for (const QString& file : files) {
            try {
                row.push_back(loadScenarioOnPlant(dir.filePath(file), plant.parameters,
                                                  ControllerSection::Optional));
            } catch (const InputError& e) {
                // A scenario can fit the reference plant and not this one (supply pressure).
                throw InputError(std::string(e.what()) + " (on plant '" + plant.name + "' of " +
                                 familyPath.toStdString() + ")");
            }
        }
        plan.scenarios.push_back(std::move(row));
    }
    plan.controllers = std::move(controllers);
    return plan;
}

namespace {

/// Runs @p work(i) for i in [0, count) on @p threads threads, handing indices out from a counter.
template <typename Work>
void forEachIndex(std::size_t count, int threads, const Work& work) {
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t index = next++; index < count; index = next++) {
            work(index);
        }
    };
    std::vector<std::thread> pool;
    const int n = std::clamp(threads, 1, 64);
    for (int i = 1; i < n; ++i) {
        pool.emplace_back(worker);
    }
    worker();
    for (std::thread& t : pool) {
        t.join();
    }
}

PlantCommissioning commissionPlant(const FamilyPlant& plant, const TuningTargets& targets) {
    PlantCommissioning c;
    c.plant = plant.name;
    const double p0 = 0.5 * plant.parameters.supplyPressureBar;
    c.trueValveTimeConstantS = plant.parameters.valveTimeConstantS;
    c.trueValveDeadTimeS = plant.parameters.valveDeadTimeS;
    c.trueGainDegPerS2PerBar = nominalControlGainDegPerS2PerBar(plant.parameters, p0);
    SimulatedJointConfig sc;
    sc.plant = plant.parameters;
    sc.nominalPressureBar = p0;
    SimulatedJointDevice device(sc);
    IdentificationRunConfig config;
    config.nominalPressureBar = p0;
    config.supplyPressureBar = plant.parameters.supplyPressureBar;
    std::string error;
    if (!device.configure(&error) || !device.activate(&error)) {
        c.message = "simulated joint: " + error;
        return c;
    }
    IdentificationRunOutcome outcome;
    try {
        outcome = runIdentification(device, config);
    } catch (const std::exception& e) {
        c.message = e.what();
    }
    device.deactivate();
    c.machineTimeS = outcome.machineTimeS;
    if (outcome.status != IdentificationStatus::Identified) {
        if (c.message.empty()) {
            c.message = std::string("identification ") + identificationStatusName(outcome.status) +
                        ": " + outcome.message;
        }
        return c;
    }
    const IdentifiedModel& m = outcome.result.model;
    c.identified = true;
    c.valveTimeConstantS = m.valveTimeConstantS.value;
    c.valveDeadTimeS = m.valveDeadTimeS.value;
    c.gainDegPerS2PerBar = m.controlGain.value;
    try {
        c.tuned = tuneControllers(loopPlantFrom(m), targets);
    } catch (const std::invalid_argument& e) {
        c.message = std::string("tuning: ") + e.what();
        return c;
    }
    for (const TunedGains& g : c.tuned) {
        c.gains.emplace_back(g.kind, g.parameters);
    }
    return c;
}

}  // namespace

void commissionPlants(EvaluationPlan& plan, const TuningTargets& targets, int threads) {
    const std::size_t count = plan.family.plants.size();
    plan.commissioning.assign(count, PlantCommissioning{});
    forEachIndex(count, threads, [&](std::size_t i) {
        plan.commissioning[i] = commissionPlant(plan.family.plants[i], targets);
    });
    plan.plantGains.clear();
    for (const PlantCommissioning& c : plan.commissioning) {
        plan.plantGains.push_back(c.gains);
    }
}

std::vector<EvaluationRow> runEvaluation(const EvaluationPlan& plan, int threads) {
    const std::size_t scenarioCount = plan.scenarioNames.size();
    const std::size_t controllerCount = plan.controllers.size();
    const std::size_t total = plan.family.plants.size() * scenarioCount * controllerCount;
    std::vector<EvaluationRow> rows(total);
    forEachIndex(total, threads, [&](std::size_t index) {
        const std::size_t plant = index / (scenarioCount * controllerCount);
        const std::size_t scenarioIndex = (index / controllerCount) % scenarioCount;
        const ControllerSetup& setup = plan.controllers[index % controllerCount];
        Scenario scenario = plan.scenarios[plant][scenarioIndex];
        scenario.controllerKind = setup.kind;
        scenario.bumplessStart = true;  // as every session starts (docs/evaluation.md)
        scenario.controllerParameters.clear();
        if (plant < plan.plantGains.size()) {
            for (const auto& [kind, parameters] : plan.plantGains[plant]) {
                if (kind == setup.kind) {
                    scenario.controllerParameters = parameters;
                }
            }
        }
        scenario.controllerParameters.insert(scenario.controllerParameters.end(),
                                             setup.parameters.begin(), setup.parameters.end());
        const RunResult result = runScenario(scenario);
        EvaluationRow& row = rows[index];
        row.plant = plan.family.plants[plant].name;
        row.scenario = plan.scenarioNames[scenarioIndex];
        row.controller = setup.label;
        row.figures = evaluateRun(scenario, result);
    });
    return rows;
}

namespace {

QJsonValue number(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); }

/// The evaluation's targets (issue 9), counted per controller.
struct ControllerSummary {
    int cases = 0;
    int ppWithin = 0;   ///< after learning, p-p error <= 0.5 %
    int lagWithin = 0;  ///< after learning, |lag| <= 0.1 deg
    int bothWithin = 0;
    int diverged = 0;
    int limitCycles = 0;
    int rmsAtOrBelowPid = 0;
    int pidCompared = 0;
    std::vector<double> rms;
    std::vector<double> rmsFromStart;
    std::vector<double> maxError;
    std::vector<double> pp;
    std::vector<double> lag;
    std::vector<double> ripple;
};

double median(std::vector<double> v) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }),
            v.end());
    if (v.empty()) {
        return kNaN;
    }
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double worst(const std::vector<double>& v) {
    double w = 0.0;
    for (double x : v) {
        w = std::isfinite(x) ? std::max(w, std::abs(x)) : std::numeric_limits<double>::infinity();
    }
    return w;
}

std::vector<ControllerSummary> summarise(const EvaluationPlan& plan,
                                         const std::vector<EvaluationRow>& rows) {
    const std::size_t controllers = plan.controllers.size();
    std::vector<ControllerSummary> out(controllers);
    std::size_t pid = controllers;
    for (std::size_t c = 0; c < controllers; ++c) {
        if (plan.controllers[c].kind == "PID") {
            pid = c;
            break;
        }
    }
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const CaseFigures& f = rows[i].figures;
        ControllerSummary& s = out[i % controllers];
        const TrackingMetrics& m = f.afterLearning;
        ++s.cases;
        const bool pp = m.peakToPeakErrorPct <= 0.5;
        const bool lag = std::abs(m.phaseLagDeg) <= 0.1;
        s.ppWithin += pp ? 1 : 0;
        s.lagWithin += lag ? 1 : 0;
        s.bothWithin += pp && lag ? 1 : 0;
        s.diverged += f.diverged ? 1 : 0;
        s.limitCycles += f.limitCycle ? 1 : 0;
        s.rms.push_back(m.rmsErrorDeg);
        s.rmsFromStart.push_back(f.fromStart.rmsErrorDeg);
        s.maxError.push_back(m.maxAbsErrorDeg);
        s.pp.push_back(m.peakToPeakErrorPct);
        s.lag.push_back(m.phaseLagDeg);
        s.ripple.push_back(f.commandRippleBar);
        if (pid < controllers) {
            const double pidRms = rows[i - i % controllers + pid].figures.afterLearning.rmsErrorDeg;
            ++s.pidCompared;
            s.rmsAtOrBelowPid += m.rmsErrorDeg <= pidRms ? 1 : 0;
        }
    }
    return out;
}

QJsonObject figuresToJson(const CaseFigures& f) {
    QJsonObject o;
    o[QStringLiteral("from_start")] = metricsToJson(f.fromStart);
    o[QStringLiteral("after_learning")] = metricsToJson(f.afterLearning);
    o[QStringLiteral("command_ripple_bar")] = number(f.commandRippleBar);
    o[QStringLiteral("convergence_time_s")] = number(f.convergenceTimeS);
    o[QStringLiteral("convergence_band_deg")] = number(f.convergenceBandDeg);
    o[QStringLiteral("max_abs_true_error_deg")] = number(f.maxAbsTrueErrorDeg);
    o[QStringLiteral("limit_cycle_rms_deg")] = number(f.limitCycleRmsDeg);
    o[QStringLiteral("hard_stop")] = f.hardStop;
    o[QStringLiteral("device_ok")] = f.deviceOk;
    o[QStringLiteral("diverged")] = f.diverged;
    o[QStringLiteral("limit_cycle")] = f.limitCycle;
    return o;
}

QString fmt(double v, int decimals) {
    return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("-");
}

QString pct(int count, int of) {
    return of > 0 ? QStringLiteral("%1/%2 (%3 %)")
                        .arg(count)
                        .arg(of)
                        .arg(QString::number(100.0 * count / of, 'f', 0))
                  : QStringLiteral("-");
}

}  // namespace

QJsonObject evaluationToJson(const EvaluationPlan& plan, const std::vector<EvaluationRow>& rows) {
    QJsonArray cases;
    for (const EvaluationRow& row : rows) {
        QJsonObject o = figuresToJson(row.figures);
        o[QStringLiteral("plant")] = QString::fromStdString(row.plant);
        o[QStringLiteral("scenario")] = QString::fromStdString(row.scenario);
        o[QStringLiteral("controller")] = QString::fromStdString(row.controller);
        cases.append(o);
    }
    QJsonArray summary;
    const auto summaries = summarise(plan, rows);
    for (std::size_t c = 0; c < summaries.size(); ++c) {
        const ControllerSummary& s = summaries[c];
        QJsonObject o;
        o[QStringLiteral("controller")] = QString::fromStdString(plan.controllers[c].label);
        o[QStringLiteral("cases")] = s.cases;
        o[QStringLiteral("peak_to_peak_within_0_5_pct")] = s.ppWithin;
        o[QStringLiteral("lag_within_0_1_deg")] = s.lagWithin;
        o[QStringLiteral("both_within")] = s.bothWithin;
        o[QStringLiteral("diverged")] = s.diverged;
        o[QStringLiteral("limit_cycles")] = s.limitCycles;
        o[QStringLiteral("rms_at_or_below_pid")] = s.rmsAtOrBelowPid;
        o[QStringLiteral("pid_compared")] = s.pidCompared;
        o[QStringLiteral("median_rms_error_deg")] = number(median(s.rms));
        o[QStringLiteral("median_rms_error_from_start_deg")] = number(median(s.rmsFromStart));
        o[QStringLiteral("median_max_abs_error_deg")] = number(median(s.maxError));
        o[QStringLiteral("worst_max_abs_error_deg")] = number(worst(s.maxError));
        o[QStringLiteral("median_peak_to_peak_error_pct")] = number(median(s.pp));
        o[QStringLiteral("median_phase_lag_deg")] = number(median(s.lag));
        o[QStringLiteral("median_command_ripple_bar")] = number(median(s.ripple));
        summary.append(o);
    }
    QJsonArray controllers;
    for (const ControllerSetup& c : plan.controllers) {
        controllers.append(QString::fromStdString(c.label));
    }
    QJsonArray scenarios;
    for (const std::string& name : plan.scenarioNames) {
        scenarios.append(QString::fromStdString(name));
    }
    QJsonArray plants;
    for (const FamilyPlant& p : plan.family.plants) {
        plants.append(QString::fromStdString(p.name));
    }
    QJsonObject top;
    if (!plan.commissioning.empty()) {
        QJsonArray commissioning;
        for (const PlantCommissioning& c : plan.commissioning) {
            QJsonObject o;
            o[QStringLiteral("plant")] = QString::fromStdString(c.plant);
            o[QStringLiteral("identified")] = c.identified;
            o[QStringLiteral("message")] = QString::fromStdString(c.message);
            o[QStringLiteral("machine_time_s")] = number(c.machineTimeS);
            o[QStringLiteral("valve_time_constant_s")] =
                QJsonObject{{QStringLiteral("identified"), number(c.valveTimeConstantS)},
                            {QStringLiteral("true"), number(c.trueValveTimeConstantS)}};
            o[QStringLiteral("valve_dead_time_s")] =
                QJsonObject{{QStringLiteral("identified"), number(c.valveDeadTimeS)},
                            {QStringLiteral("true"), number(c.trueValveDeadTimeS)}};
            o[QStringLiteral("b_deg_per_s2_per_bar")] =
                QJsonObject{{QStringLiteral("identified"), number(c.gainDegPerS2PerBar)},
                            {QStringLiteral("true"), number(c.trueGainDegPerS2PerBar)}};
            QJsonObject tuned;
            for (const TunedGains& g : c.tuned) {
                QJsonObject parameters;
                for (const auto& [name, value] : g.parameters) {
                    parameters[QString::fromStdString(name)] = value;
                }
                tuned[QString::fromStdString(g.kind)] = QJsonObject{
                    {QStringLiteral("parameters"), parameters},
                    {QStringLiteral("phase_margin_deg"), number(g.margins.phaseMarginDeg)},
                    {QStringLiteral("gain_margin_db"), number(g.margins.gainMarginDb)},
                    {QStringLiteral("crossover_hz"), number(g.margins.crossoverHz)}};
            }
            o[QStringLiteral("tuned")] = tuned;
            commissioning.append(o);
        }
        top[QStringLiteral("commissioning")] = commissioning;
    }
    top[QStringLiteral("plants")] = plants;
    top[QStringLiteral("scenarios")] = scenarios;
    top[QStringLiteral("controllers")] = controllers;
    top[QStringLiteral("summary")] = summary;
    top[QStringLiteral("cases")] = cases;
    return top;
}

QByteArray evaluationToMarkdown(const EvaluationPlan& plan, const std::vector<EvaluationRow>& rows,
                                const QString& commandLine) {
    QString md;
    md += QStringLiteral("# Evaluation\n\n`%1`\n\n").arg(commandLine);
    md += QStringLiteral(
              "%1 plants x %2 scenarios x %3 controllers. Figures after learning "
              "(from each scenario's metrics_start_s) unless marked \"from t = 0\"; "
              "definitions in docs/evaluation.md.\n\n")
              .arg(plan.family.plants.size())
              .arg(plan.scenarioNames.size())
              .arg(plan.controllers.size());
    md += QStringLiteral(
        "| controller | p-p <= 0.5 % | abs(lag) <= 0.1 deg | both | RMS <= PID's | diverged | "
        "limit cycles | median RMS (deg) | median RMS from t = 0 (deg) | median max (deg) | "
        "worst max (deg) | median p-p (%) | median lag (deg) | median ripple (bar) |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    const auto summaries = summarise(plan, rows);
    for (std::size_t c = 0; c < summaries.size(); ++c) {
        const ControllerSummary& s = summaries[c];
        md += QStringLiteral(
                  "| %1 | %2 | %3 | %4 | %5 | %6 | %7 | %8 | %9 | %10 | %11 | %12 | "
                  "%13 | %14 |\n")
                  .arg(QString::fromStdString(plan.controllers[c].label), pct(s.ppWithin, s.cases),
                       pct(s.lagWithin, s.cases), pct(s.bothWithin, s.cases),
                       pct(s.rmsAtOrBelowPid, s.pidCompared), pct(s.diverged, s.cases),
                       pct(s.limitCycles, s.cases), fmt(median(s.rms), 3),
                       fmt(median(s.rmsFromStart), 3))
                  .arg(fmt(median(s.maxError), 3), fmt(worst(s.maxError), 2), fmt(median(s.pp), 3),
                       fmt(median(s.lag), 4), fmt(median(s.ripple), 4));
    }
    if (!plan.commissioning.empty()) {
        md += QStringLiteral(
            "\n## Commissioning (identification and tuning on each plant)\n\n"
            "| plant | identified | tau (ms) | true | D (ms) | true | b (deg/s^2/bar) | true | "
            "ASTFC PM (deg) / GM (dB) / crossover (Hz) | PID PM / GM / crossover | note |\n"
            "|---|---|---|---|---|---|---|---|---|---|---|\n");
        for (const PlantCommissioning& c : plan.commissioning) {
            auto margins = [&](const char* kind) {
                for (const TunedGains& g : c.tuned) {
                    if (g.kind == kind) {
                        return QStringLiteral("%1 / %2 / %3")
                            .arg(fmt(g.margins.phaseMarginDeg, 1), fmt(g.margins.gainMarginDb, 1),
                                 fmt(g.margins.crossoverHz, 2));
                    }
                }
                return QStringLiteral("-");
            };
            md += QStringLiteral("| %1 | %2 | %3 | %4 | %5 | %6 | %7 | %8 | %9 | %10 | %11 |\n")
                      .arg(QString::fromStdString(c.plant),
                           c.identified ? QStringLiteral("yes") : QStringLiteral("no"),
                           fmt(1e3 * c.valveTimeConstantS, 1),
                           fmt(1e3 * c.trueValveTimeConstantS, 1), fmt(1e3 * c.valveDeadTimeS, 2),
                           fmt(1e3 * c.trueValveDeadTimeS, 2), fmt(c.gainDegPerS2PerBar, 0),
                           fmt(c.trueGainDegPerS2PerBar, 0), margins("ASTFC"))
                      .arg(margins("PID"), QString::fromStdString(c.message));
        }
    }
    md += QStringLiteral(
        "\n## Every case\n\n"
        "| plant | scenario | controller | p-p (%) | lag (deg) | RMS (deg) | max (deg) | "
        "RMS from t = 0 (deg) | max from t = 0 (deg) | ripple (bar) | converged at (s) | flags |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const EvaluationRow& row : rows) {
        const CaseFigures& f = row.figures;
        QStringList flags;
        if (f.diverged) {
            flags << QStringLiteral("diverged");
        }
        if (f.limitCycle) {
            flags << QStringLiteral("limit_cycle");
        }
        if (f.hardStop) {
            flags << QStringLiteral("hard_stop");
        }
        md += QStringLiteral("| %1 | %2 | %3 | %4 | %5 | %6 | %7 | %8 | %9 | %10 | %11 | %12 |\n")
                  .arg(QString::fromStdString(row.plant), QString::fromStdString(row.scenario),
                       QString::fromStdString(row.controller),
                       fmt(f.afterLearning.peakToPeakErrorPct, 3),
                       fmt(f.afterLearning.phaseLagDeg, 4), fmt(f.afterLearning.rmsErrorDeg, 3),
                       fmt(f.afterLearning.maxAbsErrorDeg, 3), fmt(f.fromStart.rmsErrorDeg, 3),
                       fmt(f.fromStart.maxAbsErrorDeg, 3))
                  .arg(fmt(f.commandRippleBar, 4), fmt(f.convergenceTimeS, 2),
                       flags.join(QStringLiteral(", ")));
    }
    return md.toUtf8();
}

}  // namespace softcpm
