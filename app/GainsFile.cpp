#include "app/GainsFile.h"

#include "app/JsonReader.h"
#include "core/ControllerFactory.h"

namespace softcpm {

namespace {
const QString kFormat = QStringLiteral("softcpm-gains");
}

QJsonObject gainsToJson(const QString& name, const std::vector<TunedGains>& gains,
                        const LoopPlant& plant, const TuningTargets& targets) {
    QJsonObject controllers;
    for (const TunedGains& g : gains) {
        QJsonObject parameters;
        for (const auto& [key, value] : g.parameters) {
            parameters.insert(QString::fromStdString(key), value);
        }
        controllers.insert(
            QString::fromStdString(g.kind),
            QJsonObject{
                {QStringLiteral("parameters"), parameters},
                {QStringLiteral("predicted"),
                 QJsonObject{{QStringLiteral("phase_margin_deg"), g.margins.phaseMarginDeg},
                             {QStringLiteral("gain_margin_db"), g.margins.gainMarginDb},
                             {QStringLiteral("crossover_hz"), g.margins.crossoverHz},
                             {QStringLiteral("phase_crossover_hz"), g.margins.phaseCrossoverHz}}},
                {QStringLiteral("linear"),
                 QJsonObject{
                     {QStringLiteral("kp_bar_per_deg"), g.linear.kpBarPerDeg},
                     {QStringLiteral("ki_bar_per_deg_s"), g.linear.kiBarPerDegS},
                     {QStringLiteral("kd_bar_s_per_deg"), g.linear.kdBarSPerDeg},
                     {QStringLiteral("kii_bar_per_deg_s2"), g.linear.kiiBarPerDegS2},
                     {QStringLiteral("valve_lead_time_s"), g.linear.valveLeadTimeS},
                     {QStringLiteral("valve_lead_ratio"), g.linear.valveLeadRatio},
                     {QStringLiteral("observer_bandwidth_hz"), g.linear.observerBandwidthHz}}}});
    }
    return QJsonObject{
        {QStringLiteral("format"), kFormat},
        {QStringLiteral("version"), 1},
        {QStringLiteral("name"), name},
        {QStringLiteral("targets"),
         QJsonObject{{QStringLiteral("min_phase_margin_deg"), targets.minPhaseMarginDeg},
                     {QStringLiteral("min_gain_margin_db"), targets.minGainMarginDb},
                     {QStringLiteral("reference_period_s"), targets.referencePeriodS}}},
        {QStringLiteral("plant"),
         QJsonObject{{QStringLiteral("b_deg_per_s2_per_bar"), plant.gainDegPerS2PerBar},
                     {QStringLiteral("damping_per_s"), plant.dampingPerS},
                     {QStringLiteral("spring_per_s2"), plant.springPerS2},
                     {QStringLiteral("valve_time_constant_s"), plant.valveTimeConstantS},
                     {QStringLiteral("valve_dead_time_s"), plant.valveDeadTimeS},
                     {QStringLiteral("sample_period_s"), plant.samplePeriodS}}},
        {QStringLiteral("controllers"), controllers}};
}

std::vector<std::pair<std::string, double>> loadGainsFor(const QString& path,
                                                         const std::string& kind) {
    const QJsonObject top = readJsonObjectFile(path);
    JsonObjectReader r(top, path, QString());
    r.choice(QStringLiteral("format"), {kFormat});
    r.integer(QStringLiteral("version"), 1, 1);
    const QString k = QString::fromStdString(kind);
    JsonObjectReader controllers(r.object(QStringLiteral("controllers"), true), path,
                                 QStringLiteral("controllers"));
    if (!controllers.has(k)) {
        controllers.fail(k, QStringLiteral("is missing: this gain set has no gains for the "
                                           "scenario's controller"));
    }
    JsonObjectReader entry(controllers.object(k, true), path, controllers.childPath(k));
    JsonObjectReader parameters(entry.object(QStringLiteral("parameters"), true), path,
                                entry.childPath(QStringLiteral("parameters")));
    const auto controller = makeController(kind);
    std::vector<std::pair<std::string, double>> out;
    const QJsonObject object = entry.object(QStringLiteral("parameters"), true);
    for (auto it = object.begin(); it != object.end(); ++it) {
        const ParameterSpec* spec =
            findParameterSpec(controller->parameterSpecs(), it.key().toStdString());
        if (spec == nullptr) {
            parameters.fail(it.key(), QStringLiteral("is not a %1 parameter").arg(k));
        }
        out.emplace_back(spec->name, parameters.number(it.key(), *spec));
    }
    return out;
}

}  // namespace softcpm
