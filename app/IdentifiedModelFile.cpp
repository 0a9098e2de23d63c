#include "app/IdentifiedModelFile.h"

#include <QJsonArray>

#include "app/JsonReader.h"

namespace softcpm {

namespace {

const QString kFormat = QStringLiteral("softcpm-identified-model");

QJsonObject estimateToJson(const Estimate& e) {
    return {{QStringLiteral("value"), e.value}, {QStringLiteral("uncertainty"), e.uncertainty}};
}

QJsonArray numbers(const std::vector<double>& v) {
    QJsonArray a;
    for (double x : v) {
        a.append(x);
    }
    return a;
}

Estimate readEstimate(JsonObjectReader& parent, const QString& key, double lo, double hi,
                      const QString& unit) {
    JsonObjectReader r(parent.object(key, true), parent.file(), parent.childPath(key));
    Estimate e;
    e.value = r.number(QStringLiteral("value"), lo, hi, std::nullopt, unit);
    e.uncertainty = r.number(QStringLiteral("uncertainty"), 0.0, hi, 0.0, unit);
    return e;
}

}  // namespace

QJsonObject identifiedModelToJson(const IdentifiedModel& m, const IdentificationProvenance& p) {
    QJsonObject o;
    o[QStringLiteral("format")] = kFormat;
    o[QStringLiteral("version")] = 1;
    o[QStringLiteral("device")] = p.device;
    o[QStringLiteral("simulation")] = p.simulation;
    o[QStringLiteral("identified_at")] = p.identifiedAt;
    o[QStringLiteral("machine_time_s")] = p.machineTimeS;
    o[QStringLiteral("sample_period_s")] = m.samplePeriodS;
    o[QStringLiteral("nominal_pressure_bar")] = m.nominalPressureBar;
    o[QStringLiteral("supply_pressure_bar")] = p.supplyPressureBar;

    QJsonArray valveFits;
    for (const ValveFit& f : m.valveFits) {
        valveFits.append(
            QJsonObject{{QStringLiteral("angle_index"), f.angleIndex},
                        {QStringLiteral("muscle"), QString(QChar::fromLatin1(f.muscle))},
                        {QStringLiteral("time_constant_s"), f.timeConstantS},
                        {QStringLiteral("dead_time_s"), f.deadTimeS},
                        {QStringLiteral("gain"), f.gain},
                        {QStringLiteral("offset_bar"), f.offsetBar},
                        {QStringLiteral("vaf_percent"), f.vafPercent}});
    }
    o[QStringLiteral("valve")] =
        QJsonObject{{QStringLiteral("time_constant_s"), estimateToJson(m.valveTimeConstantS)},
                    {QStringLiteral("dead_time_s"), estimateToJson(m.valveDeadTimeS)},
                    {QStringLiteral("vaf_percent"), m.valveVafPercent},
                    {QStringLiteral("fits"), valveFits}};

    QJsonArray gainFits;
    for (const ControlGainFit& g : m.controlGainFits) {
        gainFits.append(
            QJsonObject{{QStringLiteral("angle_deg"), g.angleDeg},
                        {QStringLiteral("b_deg_per_s2_per_bar"), estimateToJson(g.gain)},
                        {QStringLiteral("damping_per_s"), g.dampingPerS},
                        {QStringLiteral("spring_per_s2"), g.springPerS2},
                        {QStringLiteral("friction_deg_per_s2"), g.frictionDegPerS2},
                        {QStringLiteral("vaf_percent"), g.vafPercent}});
    }
    o[QStringLiteral("control_gain")] =
        QJsonObject{{QStringLiteral("b_deg_per_s2_per_bar"), estimateToJson(m.controlGain)},
                    {QStringLiteral("vaf_percent"), m.controlGainVafPercent},
                    {QStringLiteral("damping_per_s"), m.dampingPerS},
                    {QStringLiteral("at_angles"), gainFits}};

    const StaticMap& s = m.staticMap;
    o[QStringLiteral("static_map")] = QJsonObject{
        {QStringLiteral("hold_dp_coefficients_bar"), numbers(s.coefficients)},
        {QStringLiteral("angles_deg"), numbers(s.anglesDeg)},
        {QStringLiteral("up_stroke_dp_bar"), numbers(s.upBar)},
        {QStringLiteral("down_stroke_dp_bar"), numbers(s.downBar)},
        {QStringLiteral("vaf_percent"), s.vafPercent},
        {QStringLiteral("hold_dp_at_0_deg_bar"), s.coefficients.empty() ? 0.0 : s.holdBar(0.0)},
        {QStringLiteral("stiffness_bar_per_deg_at_0_deg"),
         s.coefficients.empty() ? 0.0 : s.slopeBarPerDeg(0.0)}};
    o[QStringLiteral("friction")] = QJsonObject{
        {QStringLiteral("dp_bar"), estimateToJson(s.frictionBar)},
        {QStringLiteral("acceleration_deg_per_s2"), s.frictionBar.value * m.controlGain.value}};
    return o;
}

IdentifiedModel identifiedModelFromJson(const QJsonObject& object, const QString& file) {
    JsonObjectReader top(object, file, QString());
    top.choice(QStringLiteral("format"), {kFormat});
    top.integer(QStringLiteral("version"), 1, 1);
    IdentifiedModel m;
    m.samplePeriodS = top.number(QStringLiteral("sample_period_s"), 1e-4, 0.01, std::nullopt, "s");
    m.nominalPressureBar =
        top.number(QStringLiteral("nominal_pressure_bar"), 0.1, 10.0, std::nullopt, "bar");
    {
        JsonObjectReader v(top.object(QStringLiteral("valve"), true), file,
                           QStringLiteral("valve"));
        m.valveTimeConstantS =
            readEstimate(v, QStringLiteral("time_constant_s"), 1e-3, 1.0, QStringLiteral("s"));
        m.valveDeadTimeS =
            readEstimate(v, QStringLiteral("dead_time_s"), 0.0, 0.05, QStringLiteral("s"));
        m.valveVafPercent = v.number(QStringLiteral("vaf_percent"), -1e9, 100.0, 0.0, "%");
    }
    {
        JsonObjectReader g(top.object(QStringLiteral("control_gain"), true), file,
                           QStringLiteral("control_gain"));
        m.controlGain = readEstimate(g, QStringLiteral("b_deg_per_s2_per_bar"), 10.0, 1.0e6,
                                     QStringLiteral("deg/s^2/bar"));
        m.controlGainVafPercent = g.number(QStringLiteral("vaf_percent"), -1e9, 100.0, 0.0, "%");
        m.dampingPerS = g.number(QStringLiteral("damping_per_s"), -1e4, 1e4, 0.0, "1/s");
        const QJsonArray at = g.array(QStringLiteral("at_angles"));
        for (int i = 0; i < at.size(); ++i) {
            const QString key = QStringLiteral("at_angles[%1]").arg(i);
            JsonObjectReader a(g.objectAt(at, i, QStringLiteral("at_angles")), file,
                               g.childPath(key));
            ControlGainFit fit;
            fit.angleDeg = a.number(QStringLiteral("angle_deg"), -90, 90, std::nullopt, "deg");
            fit.gain = readEstimate(a, QStringLiteral("b_deg_per_s2_per_bar"), -1e6, 1e6,
                                    QStringLiteral("deg/s^2/bar"));
            fit.dampingPerS = a.number(QStringLiteral("damping_per_s"), -1e4, 1e4, 0.0, "1/s");
            fit.springPerS2 = a.number(QStringLiteral("spring_per_s2"), -1e6, 1e6, 0.0, "1/s^2");
            fit.frictionDegPerS2 =
                a.number(QStringLiteral("friction_deg_per_s2"), -1e6, 1e6, 0.0, "deg/s^2");
            fit.vafPercent = a.number(QStringLiteral("vaf_percent"), -1e9, 100.0, 0.0, "%");
            m.controlGainFits.push_back(fit);
        }
    }
    {
        JsonObjectReader s(top.object(QStringLiteral("static_map")), file,
                           QStringLiteral("static_map"));
        m.staticMap.coefficients =
            s.numbers(QStringLiteral("hold_dp_coefficients_bar"), -1e6, 1e6, QStringLiteral("bar"));
        m.staticMap.anglesDeg =
            s.numbers(QStringLiteral("angles_deg"), -360, 360, QStringLiteral("deg"));
        m.staticMap.upBar =
            s.numbers(QStringLiteral("up_stroke_dp_bar"), -20, 20, QStringLiteral("bar"));
        m.staticMap.downBar =
            s.numbers(QStringLiteral("down_stroke_dp_bar"), -20, 20, QStringLiteral("bar"));
        m.staticMap.vafPercent = s.number(QStringLiteral("vaf_percent"), -1e9, 100.0, 0.0, "%");
    }
    {
        JsonObjectReader f(top.object(QStringLiteral("friction")), file,
                           QStringLiteral("friction"));
        if (f.has(QStringLiteral("dp_bar"))) {
            m.staticMap.frictionBar =
                readEstimate(f, QStringLiteral("dp_bar"), -10.0, 10.0, QStringLiteral("bar"));
        }
    }
    return m;
}

IdentifiedModel loadIdentifiedModel(const QString& path) {
    const QJsonObject object = readJsonObjectFile(path);
    if (object.contains(QStringLiteral("identified_model"))) {
        if (!object.value(QStringLiteral("identified_model")).isObject()) {
            JsonObjectReader(object, path, QString())
                .fail(QStringLiteral("identified_model"),
                      QStringLiteral("must be the object softcpm-cli identify wrote (model.json)"));
        }
        return identifiedModelFromJson(object.value(QStringLiteral("identified_model")).toObject(),
                                       path + QStringLiteral(": identified_model"));
    }
    return identifiedModelFromJson(object, path);
}

}  // namespace softcpm
