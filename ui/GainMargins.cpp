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
    if (kind == QLatin1String("PID")) {
        return linearisePid(value("kp_bar_per_deg"), value("ki_bar_per_deg_s"),
                            value("kd_bar_s_per_deg"), value("velocity_bandwidth_hz"));
    }
    if (kind == QLatin1String("ASTFC")) {
        // sigma_i counts only in the extended law (mode 1), as in AstfcController::update().
        const double integral = value("mode") >= 0.5 ? value("integral_gain_per_s2") : 0.0;
        return lineariseAstfc(value("slope_per_s"), integral, value("robust_gain_deg_per_s2"),
                              value("boundary_layer_deg_per_s"),
                              value("nominal_gain_deg_per_s2_per_bar"), value("fa_gain_per_s"),
                              value("fuzzy_gain_per_s2"), value("velocity_bandwidth_hz"));
    }
    if (kind == QLatin1String("FSMC")) {
        return lineariseFsmc(value("slope_per_s"), value("input_scale_s_per_deg"),
                             value("output_scale_bar"), value("velocity_bandwidth_hz"));
    }
    return std::nullopt;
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
