#include "core/ValveLead.h"

#include <cmath>

namespace softcpm {

ParameterSpec valveLeadTimeSpec() {
    return {.name = "valve_lead_time_s",
            .unit = "s",
            .defaultValue = 0.0,
            .minValue = 0.0,
            .maxValue = 0.2,
            .description =
                "tau of the valve lead (tau s + 1)/(tau/N s + 1) on the command, which "
                "gives back the phase the valve's lag takes at the crossover; 0 = off",
            .source = "the identified valve time constant (tuning sets it); off by default"};
}

ParameterSpec valveLeadRatioSpec() {
    return {.name = "valve_lead_ratio",
            .unit = "1",
            .defaultValue = 3.0,
            .minValue = 1.0,
            .maxValue = 10.0,
            .description =
                "N of the valve lead: its gain at high frequencies, which bounds how "
                "much the command's noise grows",
            .source = "chosen on the tuning family (docs/controller.md, \"Valve lead\")"};
}

void ValveLead::configure(double timeConstantS, double ratio, double samplePeriodS) noexcept {
    m_samplePeriodS = samplePeriodS;
    m_timeConstantS = -1.0;  // forces follow() to compute
    follow(timeConstantS, ratio);
    m_initialised = false;
}

void ValveLead::follow(double timeConstantS, double ratio) noexcept {
    if (timeConstantS == m_timeConstantS && ratio == m_ratio) {
        return;
    }
    m_timeConstantS = timeConstantS;
    m_ratio = ratio >= 1.0 ? ratio : 1.0;
    m_alpha = timeConstantS > 0.0 && m_samplePeriodS > 0.0
                  ? 1.0 - std::exp(-m_samplePeriodS * m_ratio / timeConstantS)
                  : 0.0;
}

void ValveLead::reset(double controlBar) noexcept {
    m_lowPass = controlBar;
    m_initialised = true;
}

double ValveLead::update(double controlBar) noexcept {
    if (!std::isfinite(controlBar)) {
        return controlBar;
    }
    if (!active()) {
        // Off: the command passes; the state follows it, so a lead switched on live starts
        // from the command's last value.
        m_lowPass = controlBar;
        m_initialised = true;
        return controlBar;
    }
    if (!m_initialised) {
        reset(controlBar);
    }
    const double led = m_ratio * controlBar - (m_ratio - 1.0) * m_lowPass;
    m_lowPass += m_alpha * (controlBar - m_lowPass);
    return led;
}

}  // namespace softcpm
