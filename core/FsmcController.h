#pragma once
/// @file FsmcController.h
/// The paper's baseline: fuzzy sliding-mode control with a fixed 1 x 13 rule table.
///
///   s = e' + lambda*e,   u = Gu * sum(mu_j c_j) / sum(mu_j),  mu_j = mu_j(GS * s)
/// with the opposing rule table NVB -> PVB, ..., PVB -> NVB and singleton consequents at the
/// set centres. No adaptation, no integral action: what the ASTFC is compared against.
///
/// Incremental form (incremental_gain_per_s = K_I > 0), a fairer baseline: the fuzzy output
/// is also integrated, u = Gu*phi(GS*s) + u_I, u_I' = K_I*Gu*phi(GS*s), with u_I held inside
/// the output limits (and not driven further into a limit the command already sits in).
/// K_I = 0 is the paper's positional Eq. 16.

#include "core/FuzzySurface13.h"
#include "core/TunableController.h"
#include "core/ValveLead.h"
#include "core/VelocityEstimator.h"

namespace softcpm {

/// FSMC parameters; units in the names.
struct FsmcParams {
    double slopePerS;            ///< lambda in s = e' + lambda*e
    double inputScaleSPerDeg;    ///< GS: maps s onto the fuzzy universe [-3, 3]
    double outputScaleBar;       ///< Gu: control pressure per unit of fuzzy output
    double velocityBandwidthHz;  ///< alpha-beta observer bandwidth
    double incrementalGainPerS;  ///< K_I: integral of the fuzzy output (0 = positional Eq. 16)
    double valveLeadTimeS;       ///< tau of the valve lead on the command (0 = off)
    double valveLeadRatio;       ///< N of the valve lead
};

class FsmcController final : public TunableController<FsmcParams> {
public:
    FsmcController();

    /// The parameter table (names, units, ranges, meanings). Any thread.
    static const ParameterTable<FsmcParams>& parameterTable();

    std::string_view kind() const noexcept override { return "FSMC"; }
    void configure(const ControllerContext& context) override;
    void reset() noexcept override;
    /// Incremental form: puts the hold into u_I. Positional form: ignored.
    void presetOutput(double controlBar) noexcept override;
    double update(const ControlInput& input) noexcept override;
    const ControllerDiagnostics& diagnostics() const noexcept override { return m_diag; }

private:
    static constexpr FuzzySurface13::Vector kRules = FuzzySurface13::opposingRuleTable();
    ControllerContext m_context;
    VelocityEstimator m_velocity;
    ValveLead m_valveLead;
    bool m_velocityInitialised = false;
    double m_integralBar = 0.0;  ///< u_I of the incremental form
    ControllerDiagnostics m_diag;
};

}  // namespace softcpm
