#include "app/Scenario.h"

#include <QJsonArray>
#include <QRegularExpression>

#include "app/JsonReader.h"
#include "core/ControllerFactory.h"

namespace softcpm {

namespace {

constexpr double kMaxDurationS = 24.0 * 3600.0;
constexpr double kMaxTorqueNm = 50.0;

}  // namespace

QStringList controllerKindNames() {
    QStringList names;
    for (const auto kind : controllerKinds()) {
        names << QString::fromLatin1(kind.data(), static_cast<int>(kind.size()));
    }
    return names;
}

/// Core validators name struct fields (offsetDeg); files use snake_case keys (offset_deg).
QString toFileKeys(const std::string& message) {
    QString text = QString::fromStdString(message);
    static const QRegularExpression camel(QStringLiteral("\\b([a-z]+)((?:[A-Z][a-z0-9]*)+)\\b"));
    QString out;
    qsizetype last = 0;
    for (auto it = camel.globalMatch(text); it.hasNext();) {
        const QRegularExpressionMatch m = it.next();
        out += text.mid(last, m.capturedStart() - last);
        QString snake = m.captured(1);
        for (const QChar c : m.captured(2)) {
            snake += c.isUpper() ? QLatin1Char('_') + c.toLower() : QString(c);
        }
        out += snake;
        last = m.capturedEnd();
    }
    out += text.mid(last);
    // The disturbance validator prefixes fields with their profile (paper_pulse_duration_s).
    static const QRegularExpression profilePrefix(QStringLiteral("\\b(paper|random|sine)_"));
    return out.replace(profilePrefix, QString());
}

void readPlantOverrides(JsonObjectReader& parent, const QJsonObject& object, const QString& key,
                        PlantParameters& plant) {
    JsonObjectReader reader(object, parent.file(), parent.childPath(key));
    QStringList known;
    for (const ParameterSpec& spec : plantParameterSpecs()) {
        const QString name = QString::fromStdString(spec.name);
        known << name;
        if (reader.has(name)) {
            setPlantParameter(plant, spec.name, reader.number(name, spec), nullptr);
        }
    }
    for (const QString& name : object.keys()) {
        if (!known.contains(name)) {
            reader.fail(name, QStringLiteral("is not a plant parameter (softcpm-cli plant-params "
                                             "lists them all)"));
        }
    }
    std::string error;
    if (!validatePlantParameters(plant, &error)) {
        reader.fail(QString(), QString::fromStdString(error));
    }
}

void readControllerSection(JsonObjectReader& top, std::string& kind,
                           std::vector<std::pair<std::string, double>>& parameters) {
    JsonObjectReader reader(top.object(QStringLiteral("controller"), true), top.file(),
                            QStringLiteral("controller"));
    kind = reader.choice(QStringLiteral("type"), controllerKindNames()).toStdString();
    const QJsonObject params = reader.object(QStringLiteral("parameters"));
    reader.finish();
    readControllerParameters(reader, params, QStringLiteral("parameters"), kind, parameters);
}

void readControllerParameters(JsonObjectReader& parent, const QJsonObject& params,
                              const QString& key, const std::string& kind,
                              std::vector<std::pair<std::string, double>>& parameters) {
    auto controller = makeController(kind);
    JsonObjectReader paramReader(params, parent.file(), parent.childPath(key));
    for (const QString& name : params.keys()) {
        const ParameterSpec* spec =
            findParameterSpec(controller->parameterSpecs(), name.toStdString());
        if (spec == nullptr) {
            QStringList allowed;
            for (const auto& p : controller->parameterSpecs()) {
                allowed << QString::fromStdString(p.name);
            }
            paramReader.fail(
                name, QStringLiteral("is not a %1 parameter (allowed: %2)")
                          .arg(QString::fromStdString(kind), allowed.join(QStringLiteral(", "))));
        }
        parameters.emplace_back(name.toStdString(), paramReader.number(name, *spec));
    }
}

namespace {

void readTrajectory(JsonObjectReader& top, Scenario& s) {
    JsonObjectReader r(top.object(QStringLiteral("trajectory"), true), top.file(),
                       QStringLiteral("trajectory"));
    const QString type =
        r.choice(QStringLiteral("type"), {QStringLiteral("sine"), QStringLiteral("cpm")});
    std::string error;
    if (type == QLatin1String("sine")) {
        s.trajectoryKind = TrajectoryKind::Sine;
        s.sine.amplitudeDeg =
            r.number(QStringLiteral("amplitude_deg"), 0.0, 40.0, std::nullopt, "deg");
        s.sine.frequencyHz =
            r.number(QStringLiteral("frequency_hz"), 0.01, 2.0, std::nullopt, "Hz");
        s.sine.offsetDeg = r.number(QStringLiteral("offset_deg"), -40.0, 40.0, 0.0, "deg");
        s.sine.rampInS = r.number(QStringLiteral("ramp_in_s"), 0.0, kMaxDurationS, 0.0, "s");
        r.finish();
        s.sine.durationS = s.durationS;
        error = SineTrajectory::validate(s.sine);
    } else {
        s.trajectoryKind = TrajectoryKind::Cpm;
        CpmTrajectoryConfig& c = s.cpm;
        c.lowerDeg = r.number(QStringLiteral("lower_deg"), -40.0, 40.0, std::nullopt, "deg");
        c.upperDeg = r.number(QStringLiteral("upper_deg"), -40.0, 40.0, std::nullopt, "deg");
        c.speedDegPerS =
            r.number(QStringLiteral("speed_deg_per_s"), 0.5, 60.0, std::nullopt, "deg/s");
        c.accelerationDegPerS2 = r.number(QStringLiteral("acceleration_deg_per_s2"), 1.0, 500.0,
                                          c.accelerationDegPerS2, "deg/s^2");
        c.pauseLowerS = r.number(QStringLiteral("pause_lower_s"), 0.0, 600.0, 0.0, "s");
        c.pauseUpperS = r.number(QStringLiteral("pause_upper_s"), 0.0, 600.0, 0.0, "s");
        const bool hasCycles = r.has(QStringLiteral("cycles"));
        const bool hasDuration = r.has(QStringLiteral("duration_s"));
        if (hasCycles == hasDuration) {
            r.fail(QStringLiteral("cycles"),
                   QStringLiteral("or 'trajectory.duration_s': give exactly one"));
        }
        c.cycles =
            static_cast<int>(r.integer(QStringLiteral("cycles"), 1, CpmTrajectory::kMaxCycles, 0));
        c.durationS = r.number(QStringLiteral("duration_s"), 1.0e-3, kMaxDurationS, 0.0, "s");
        c.warmupCycles = static_cast<int>(
            r.integer(QStringLiteral("warmup_cycles"), 0, CpmTrajectory::kMaxWarmupCycles, 0));
        r.finish();
        error = CpmTrajectory::validate(c);
    }
    if (!error.empty()) {
        r.fail(QString(), toFileKeys(error));
    }
}

}  // namespace

void readDisturbanceSection(JsonObjectReader& top, DisturbanceConfig& d) {
    JsonObjectReader r(top.object(QStringLiteral("disturbance")), top.file(),
                       QStringLiteral("disturbance"));
    const QString type =
        r.choice(QStringLiteral("type"),
                 {QStringLiteral("none"), QStringLiteral("steps"), QStringLiteral("sine"),
                  QStringLiteral("random"), QStringLiteral("paper")},
                 QStringLiteral("none"));
    d.kind = *parseDisturbanceKind(type.toStdString());
    const QString nm = QStringLiteral("N*m");
    switch (d.kind) {
        case DisturbanceKind::None:
            break;
        case DisturbanceKind::Steps: {
            const QJsonArray steps = r.array(QStringLiteral("steps"), true);
            for (int i = 0; i < steps.size(); ++i) {
                const QString path = r.childPath(QStringLiteral("steps[%1]").arg(i));
                if (!steps[i].isObject()) {
                    r.fail(
                        QStringLiteral("steps[%1]").arg(i),
                        QStringLiteral("must be an object {\"time_s\": ..., \"torque_nm\": ...}"));
                }
                JsonObjectReader step(steps[i].toObject(), r.file(), path);
                DisturbanceStep st;
                st.timeS =
                    step.number(QStringLiteral("time_s"), 0.0, kMaxDurationS, std::nullopt, "s");
                st.torqueNm = step.number(QStringLiteral("torque_nm"), -kMaxTorqueNm, kMaxTorqueNm,
                                          std::nullopt, nm);
                step.finish();
                d.steps.push_back(st);
            }
            d.stepRiseTimeS =
                r.number(QStringLiteral("rise_time_s"), 0.0, 10.0, d.stepRiseTimeS, "s");
            break;
        }
        case DisturbanceKind::Sine:
            d.sineAmplitudeNm =
                r.number(QStringLiteral("amplitude_nm"), 0.0, kMaxTorqueNm, d.sineAmplitudeNm, nm);
            d.sineFrequencyHz =
                r.number(QStringLiteral("frequency_hz"), 0.0, 50.0, d.sineFrequencyHz, "Hz");
            d.sinePhaseDeg = r.number(QStringLiteral("phase_deg"), -360.0, 360.0, 0.0, "deg");
            d.sineOffsetNm =
                r.number(QStringLiteral("offset_nm"), -kMaxTorqueNm, kMaxTorqueNm, 0.0, nm);
            break;
        case DisturbanceKind::Random:
            d.randomSigmaNm =
                r.number(QStringLiteral("sigma_nm"), 0.0, kMaxTorqueNm, d.randomSigmaNm, nm);
            d.randomBandwidthHz =
                r.number(QStringLiteral("bandwidth_hz"), 0.01, 100.0, d.randomBandwidthHz, "Hz");
            break;
        case DisturbanceKind::Paper:
            d.paperPulseAmplitudeNm = r.number(QStringLiteral("pulse_amplitude_nm"), -kMaxTorqueNm,
                                               kMaxTorqueNm, d.paperPulseAmplitudeNm, nm);
            d.paperPulsePeriodS =
                r.number(QStringLiteral("pulse_period_s"), 0.1, 3600.0, d.paperPulsePeriodS, "s");
            d.paperPulseDurationS = r.number(QStringLiteral("pulse_duration_s"), 0.0, 3600.0,
                                             d.paperPulseDurationS, "s");
            d.paperPulseRiseS =
                r.number(QStringLiteral("pulse_rise_s"), 0.0, 60.0, d.paperPulseRiseS, "s");
            d.paperFirstPulseS = r.number(QStringLiteral("first_pulse_s"), 0.0, kMaxDurationS,
                                          d.paperFirstPulseS, "s");
            d.paperWaveAmplitudeNm = r.number(QStringLiteral("wave_amplitude_nm"), -kMaxTorqueNm,
                                              kMaxTorqueNm, d.paperWaveAmplitudeNm, nm);
            d.paperWaveFrequencyHz = r.number(QStringLiteral("wave_frequency_hz"), 0.0, 50.0,
                                              d.paperWaveFrequencyHz, "Hz");
            break;
    }
    r.finish();
    std::string error;
    if (!validateDisturbanceConfig(d, &error)) {
        r.fail(QString(), toFileKeys(error));
    }
}

void applyPlantFile(const QString& plantPath, PlantParameters& plant) {
    const QJsonObject object = readJsonObjectFile(plantPath);
    JsonObjectReader file(object, plantPath, QString());
    readPlantOverrides(file, object, QString(), plant);
}

Scenario loadScenario(const QString& scenarioPath, const QString& plantPath) {
    PlantParameters plant = referencePlantParameters();
    if (!plantPath.isEmpty()) {
        applyPlantFile(plantPath, plant);
    }
    return loadScenarioOnPlant(scenarioPath, plant, ControllerSection::Required);
}

Scenario loadScenarioOnPlant(const QString& scenarioPath, const PlantParameters& basePlant,
                             ControllerSection controller) {
    Scenario s;
    s.plant = basePlant;
    JsonObjectReader top(readJsonObjectFile(scenarioPath), scenarioPath, QString());
    // Duration first: the sine trajectory and the metrics window are checked against it.
    const bool cpmWithoutDuration = !top.has(QStringLiteral("duration_s"));
    s.durationS = top.number(QStringLiteral("duration_s"), 1.0e-3, kMaxDurationS, 0.0, "s");
    if (controller == ControllerSection::Required || top.has(QStringLiteral("controller"))) {
        readControllerSection(top, s.controllerKind, s.controllerParameters);
    }
    readTrajectory(top, s);
    if (cpmWithoutDuration) {
        if (s.trajectoryKind == TrajectoryKind::Sine) {
            top.fail(QStringLiteral("duration_s"),
                     QStringLiteral("is required for a sine trajectory: a number between 0.001 and "
                                    "86400 s"));
        }
        s.durationS = CpmTrajectory(s.cpm).duration();
    }
    readDisturbanceSection(top, s.disturbance);
    s.seed =
        static_cast<std::uint64_t>(top.integer(QStringLiteral("seed"), 0, 9007199254740991LL, 1));
    const QJsonObject plant = top.object(QStringLiteral("plant"));
    readPlantOverrides(top, plant, QStringLiteral("plant"), s.plant);
    const double supply = s.plant.supplyPressureBar;
    s.nominalPressureBar =
        top.number(QStringLiteral("nominal_pressure_bar"), 0.2, supply - 0.2, supply / 2.0, "bar");
    s.samplePeriodS = top.number(QStringLiteral("sample_period_s"), 1.0e-4, 0.01, 0.001, "s");
    s.metricsStartS = top.number(QStringLiteral("metrics_start_s"), 0.0, s.durationS, 0.0, "s");
    if (top.has(QStringLiteral("initial_angle_deg"))) {
        s.initialAngleDeg =
            top.number(QStringLiteral("initial_angle_deg"), -40.0, 40.0, 0.0, "deg");
    }
    top.freeText(QStringLiteral("description"), kMaxDescriptionChars);
    top.finish();
    return s;
}

std::unique_ptr<Trajectory> makeTrajectory(const Scenario& s) {
    if (s.trajectoryKind == TrajectoryKind::Sine) {
        SineTrajectoryConfig c = s.sine;
        c.durationS = s.durationS;
        return std::make_unique<SineTrajectory>(c);
    }
    return std::make_unique<CpmTrajectory>(s.cpm);
}

std::unique_ptr<Controller> makeScenarioController(const Scenario& s) {
    auto controller = makeController(s.controllerKind);
    for (const auto& [name, value] : s.controllerParameters) {
        const std::string error = controller->setParameter(name, value);
        if (!error.empty()) {
            throw InputError(error);
        }
    }
    return controller;
}

SimulatedJointConfig simulatedJointConfig(const Scenario& s, const Trajectory& trajectory) {
    SimulatedJointConfig c;
    c.plant = s.plant;
    c.disturbance = s.disturbance;
    c.seed = s.seed;
    c.samplePeriodS = s.samplePeriodS;
    c.initialAngleDeg = s.initialAngleDeg.value_or(trajectory.evaluate(0.0).positionDeg);
    c.nominalPressureBar = s.nominalPressureBar;
    return c;
}

}  // namespace softcpm
