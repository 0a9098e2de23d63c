#include "ui/GainMargins.h"

namespace softcpm {

std::optional<LinearController> linearActionOf(const QString& kind,
                                               const std::vector<ParameterSpec>& specs,
                                               const std::map<QString, double>& values) {
    auto value = [&](const char* name) {
        const QString key = QString::fromLatin1(name);
        if (const auto it = values.find(key); it != values.end()) {
            return it->second;
        }
        for (const ParameterSpec& spec : specs) {
            if (spec.name == name) {
                return spec.defaultValue;
            }
        }
        return 0.0;
    };
    std::optional<LinearController> linear;
    bool leadCounts = true;
    if (kind == QLatin1String("PID")) {
        linear = linearisePid(value("kp_bar_per_deg"), value("ki_bar_per_deg_s"),
                              value("kd_bar_s_per_deg"), value("velocity_bandwidth_hz"));
    } else if (kind == QLatin1String("ASTFC")) {
        // sigma_i and the valve lead count only in the extended law (mode 1), as in
        // AstfcController.
        const bool extended = value("mode") >= 0.5;
        const double integral = extended ? value("integral_gain_per_s2") : 0.0;
        linear = lineariseAstfc(value("slope_per_s"), integral, value("robust_gain_deg_per_s2"),
                                value("boundary_layer_deg_per_s"),
                                value("nominal_gain_deg_per_s2_per_bar"), value("fa_gain_per_s"),
                                value("fuzzy_gain_per_s2"), value("velocity_bandwidth_hz"));
        leadCounts = extended;
    } else if (kind == QLatin1String("FSMC")) {
        linear = lineariseFsmc(value("slope_per_s"), value("input_scale_s_per_deg"),
                               value("output_scale_bar"), value("velocity_bandwidth_hz"));
    } else {
        return std::nullopt;
    }
    if (leadCounts) {
        linear->valveLeadTimeS = value("valve_lead_time_s");
        linear->valveLeadRatio = value("valve_lead_ratio");
    }
    return linear;
}

std::optional<LoopMargins> predictedMargins(const IdentifiedModel& model, const QString& kind,
                                            const std::vector<ParameterSpec>& specs,
                                            const std::map<QString, double>& values) {
    const std::optional<LinearController> linear = linearActionOf(kind, specs, values);
    if (!linear) {
        return std::nullopt;
    }
    return loopMargins(loopPlantFrom(model), *linear);
}

}  // namespace softcpm
