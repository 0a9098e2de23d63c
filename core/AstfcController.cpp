#include "core/AstfcController.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/Units.h"

namespace softcpm {

namespace {

using P = AstfcParams;

// Defaults are for the reference plant (docs/plant.md) at 1 kHz; docs/controller.md explains
// each one and how the paper's values relate to them.
ParameterTable<AstfcParams> makeTable() {
    return ParameterTable<AstfcParams>({
        {{"slope_per_s", "1/s", 60.0, 0.1, 1000.0,
          "sigma: slope of the sliding surface s = e' + sigma*e; the error decays at this rate on "
          "the surface",
          "grid search on the reference plant with its 25 ms valve lag (paper: 400, unstable with "
          "that lag; docs/controller.md)"},
         &P::slopePerS},
        {{"robust_gain_deg_per_s2", "deg/s^2", 800.0, 0.0, 1.0e6,
          "eta: gain of the switching term eta*sat(s/phi) that covers the gain uncertainty",
          "eta >= tau_max*u_max (paper eq. 41): 0.2*b_m*1.2 bar; raised to 800 by the grid search"},
         &P::robustGainDegPerS2},
        {{"boundary_layer_deg_per_s", "deg/s", 20.0, 1.0e-3, 1.0e4,
          "phi: width of the boundary layer that replaces sgn(s) by sat(s/phi) to avoid chattering",
          "eta/phi = 40 rad/s keeps the loop inside the valve bandwidth (paper: 0.05)"},
         &P::boundaryLayerDegPerS},
        {{"nominal_gain_deg_per_s2_per_bar", "deg/s^2/bar", 4000.0, 1.0, 1.0e6,
          "b_m: nominal gain from control pressure to joint acceleration",
          "conservative nominal: 1.2x the reference plant's 3327 (docs/plant.md), chosen on the "
          "tuning family (docs/controller.md); paper: 18000 in its own units; identification "
          "gives the machine's own"},
         &P::nominalGainDegPerS2PerBar},
        {{"fa_gain_per_s", "1/s", 25.0, 0.0, 1.0e5,
          "q = Q_f^-1: adaptation gain of the Fourier weights, W' = q*Z*s", "paper: Q_f = 0.04*I"},
         &P::faGainPerS},
        {{"fa_harmonics", "1", 6.0, 0.0, AstfcController::kMaxHarmonics,
          "n: harmonics of the base period in the Fourier basis (2n+1 terms)",
          "paper: 'the first 12 terms'; 6 harmonics give 13 terms", true, false},
         &P::faHarmonics},
        {{"fa_base_period_s", "s", 0.0, 0.0, 3600.0,
          "T: base period of the Fourier basis; 0 takes the period of the reference motion",
          "a periodic motion makes f periodic in time, so its harmonics can learn it", false,
          false},
         &P::faBasePeriodS},
        {{"fa_weight_limit_deg_per_s2", "deg/s^2", 20000.0, 1.0, 1.0e7,
          "projection radius: |W| never exceeds this, so the weights stay bounded",
          "about 3x the largest |f| of the reference plant over +/-40 deg"},
         &P::faWeightLimitDegPerS2},
        {{"fa_leakage_per_s", "1/s", 0.0, 0.0, 100.0,
          "leakage (sigma-modification) W' -= leak*W; forgets slowly when the motion changes",
          "off by default: projection already bounds W"},
         &P::faLeakagePerS},
        {{"fuzzy_input_scale_s_per_deg", "s/deg", 0.1, 1.0e-4, 100.0,
          "scales s onto the fuzzy universe [-3, 3]", "|s| = 30 deg/s reaches the outer sets"},
         &P::fuzzyInputScaleSPerDeg},
        {{"fuzzy_gain_per_s2", "1/s^2", 15.0, 0.0, 1.0e5,
          "gamma: adaptation gain of the fuzzy consequents, C' = gamma*s*xi - kappa*|s|*C",
          "grid search on the tuning family: larger values raise the loop gain until it "
          "limit-cycles (paper: not given)"},
         &P::fuzzyGainPerS2},
        {{"fuzzy_leakage_per_deg", "1/deg", 0.05, 0.0, 10.0,
          "kappa: leakage of the fuzzy consequents, pulls C back towards zero",
          "grid search: it bounds C and damps the valve ripple C otherwise adds (paper: not "
          "given)"},
         &P::fuzzyLeakagePerDeg},
        {{"fuzzy_consequent_limit_deg_per_s2", "deg/s^2", 3000.0, 0.0, 1.0e6,
          "projection bound for every fuzzy consequent |C_j|", "about 1 bar of control pressure"},
         &P::fuzzyConsequentLimitDegPerS2},
        {{"velocity_bandwidth_hz", "Hz", 150.0, 0.5, 400.0,
          "bandwidth of the alpha-beta observer that estimates velocity from the quantised angle",
          "its lag limits the loop: 30 Hz limit-cycles at 6-7 Hz; 150 Hz with a 16-bit angle",
          false, false},
         &P::velocityBandwidthHz},
        {{"anti_windup", "1", 1.0, 0.0, 1.0,
          "1 freezes W and C while the valves saturate in the direction adaptation would push",
          "the paper's proof assumes no actuator limits", true},
         &P::antiWindup},
        {{"mode", "1", 1.0, 0.0, 1.0,
          "0 = the paper's law (no error integral in s, no learning phase lead); 1 = extended",
          "docs/controller.md lists both departures and the evaluation behind them", true, false},
         &P::mode},
        {{"integral_gain_per_s2", "1/s^2", 300.0, 0.0, 1.0e5,
          "sigma_i: weight of the error integral in s = e' + sigma*e + sigma_i*int(e) (mode 1)",
          "grid search on the tuning family (docs/controller.md); 0 = the paper's surface"},
         &P::integralGainPerS2},
        {{"integral_limit_deg_per_s", "deg/s", 40.0, 0.0, 1.0e4,
          "bound on |sigma_i*int(e)|, so a long transient cannot wind the surface up",
          "grid search on the tuning family (20 and 40 tried; 40 holds the family's load steps)"},
         &P::integralLimitDegPerS},
        {{"fa_phase_lead_s", "s", 0.0, 0.0, 0.5,
          "L: the Fourier weights learn from Z(t - L)*s, compensating the loop's delay at each "
          "harmonic (mode 1; robust repetitive control's phase lead)",
          "about the valve lag plus dead time; 0 = the paper's W' = q*Z*s", false, false},
         &P::faPhaseLeadS},
        {{"fa_max_frequency_hz", "Hz", 2.0, 0.0, 1000.0,
          "the Fourier basis keeps only the harmonics k with k/T at or below this frequency "
          "(mode 1; robust repetitive control's low-pass); 0 = all fa_harmonics",
          "grid search on the tuning family (1 and 2 Hz tried): harmonics near the loop's "
          "crossover learn out of phase; 0 = the paper's basis",
          false, false},
         &P::faMaxFrequencyHz},
        {valveLeadTimeSpec(), &P::valveLeadTimeS},  // mode 1 only
        {valveLeadRatioSpec(), &P::valveLeadRatio},
    });
}

}  // namespace

const ParameterTable<AstfcParams>& AstfcController::parameterTable() {
    static const ParameterTable<AstfcParams> table = makeTable();
    return table;
}

AstfcController::AstfcController() : TunableController(parameterTable()) {
    configure(ControllerContext{});
}

void AstfcController::configure(const ControllerContext& context) {
    checkConfiguration(context, "ASTFC");
    m_context = context;
    m_basePeriod = m_params.faBasePeriodS > 0.0 ? m_params.faBasePeriodS : context.referencePeriodS;
    if (!(m_basePeriod > 0.0) || !std::isfinite(m_basePeriod)) {
        throw std::invalid_argument(
            "ASTFC: 'fa_base_period_s' is 0 and the reference motion has no period; set it");
    }
    m_omega = 2.0 * kPi / m_basePeriod;
    int harmonics = static_cast<int>(m_params.faHarmonics);
    if (m_params.mode >= 0.5 && m_params.faMaxFrequencyHz > 0.0) {
        // k/T <= f_max; the small tolerance keeps a harmonic exactly at f_max.
        const double below = m_params.faMaxFrequencyHz * m_basePeriod * (1.0 + 1.0e-9);
        harmonics = std::min(harmonics, static_cast<int>(std::floor(below)));
    }
    m_terms = 2 * harmonics + 1;
    m_basis.setZero(m_terms);
    m_learningBasis.setZero(m_terms);
    m_weights.setZero(m_terms);
    m_leadCos.setZero(m_terms);
    m_leadSin.setZero(m_terms);
    const double lead = m_params.mode >= 0.5 ? m_params.faPhaseLeadS : 0.0;
    for (int k = 0; 2 * k < m_terms; ++k) {
        m_leadCos[k] = std::cos(k * m_omega * lead);
        m_leadSin[k] = std::sin(k * m_omega * lead);
    }
    m_stepCos = std::cos(m_omega * context.samplePeriodS);
    m_stepSin = std::sin(m_omega * context.samplePeriodS);
    m_velocity.configure(m_params.velocityBandwidthHz, context.samplePeriodS);
    m_valveLead.configure(m_params.mode >= 0.5 ? m_params.valveLeadTimeS : 0.0,
                          m_params.valveLeadRatio, context.samplePeriodS);
    reset();
}

void AstfcController::reset() noexcept {
    m_weights.setZero();
    m_consequents.fill(0.0);
    m_velocity.reset(0.0);
    m_velocityInitialised = false;
    m_ticksSinceSync = -1;
    m_errorIntegralDegS = 0.0;
    m_valveLead.clear();
    m_diag = ControllerDiagnostics{};
}

void AstfcController::presetOutput(double controlBar) noexcept {
    if (std::isfinite(controlBar) && m_weights.size() > 0) {
        m_weights[0] = -controlBar * m_params.nominalGainDegPerS2PerBar;
        m_valveLead.reset(controlBar);
    }
}

void AstfcController::fillBasis(double timeS, double dtS) noexcept {
    // The first harmonic: between consecutive ticks of the nominal period a rotation by w*dt,
    // re-synchronised with sin/cos every 1000 ticks (rounding stays near 1e-13); otherwise the
    // phase taken modulo the base period so long sessions keep full precision.
    constexpr int kResyncTicks = 1000;
    const bool consecutive = m_ticksSinceSync >= 0 && m_ticksSinceSync < kResyncTicks &&
                             dtS == m_context.samplePeriodS &&
                             std::abs(timeS - (m_basisTimeS + dtS)) <= 1.0e-9 * dtS;
    if (consecutive) {
        const double nextCos = m_cos1 * m_stepCos - m_sin1 * m_stepSin;
        m_sin1 = m_sin1 * m_stepCos + m_cos1 * m_stepSin;
        m_cos1 = nextCos;
        ++m_ticksSinceSync;
    } else {
        const double phase = m_omega * std::fmod(timeS, m_basePeriod);
        m_cos1 = std::cos(phase);
        m_sin1 = std::sin(phase);
        m_ticksSinceSync = 0;
    }
    m_basisTimeS = timeS;
    // Higher harmonics by the angle-addition recurrence; Z(t - L) by rotating each harmonic
    // back by k*w*L.
    m_basis[0] = 1.0;
    m_learningBasis[0] = 1.0;
    double ck = 1.0;
    double sk = 0.0;
    for (int k = 1; 2 * k < m_terms; ++k) {
        const double nextC = ck * m_cos1 - sk * m_sin1;
        sk = sk * m_cos1 + ck * m_sin1;
        ck = nextC;
        m_basis[2 * k - 1] = ck;
        m_basis[2 * k] = sk;
        m_learningBasis[2 * k - 1] = ck * m_leadCos[k] + sk * m_leadSin[k];
        m_learningBasis[2 * k] = sk * m_leadCos[k] - ck * m_leadSin[k];
    }
}

double AstfcController::update(const ControlInput& in) noexcept {
    const AstfcParams& p = m_params;
    const double dt = in.dtS > 0.0 ? in.dtS : m_context.samplePeriodS;
    if (!m_velocityInitialised) {
        m_velocity.reset(in.angleDeg);
        m_velocityInitialised = true;
    }
    const double velocity = m_velocity.update(in.angleDeg, dt);
    const double e = in.angleDeg - in.reference.positionDeg;
    const double eDot = velocity - in.reference.velocityDegPerS;
    const bool extended = p.mode >= 0.5;
    const double integralGain = extended ? p.integralGainPerS2 : 0.0;
    const double s = eDot + p.slopePerS * e + integralGain * m_errorIntegralDegS;

    fillBasis(in.timeS, dt);
    const double fHat = m_weights.dot(m_basis);

    FuzzySurface13::Vector& xi = m_diag.activations;
    FuzzySurface13::activations(p.fuzzyInputScaleSPerDeg * s, xi);
    double fuzzy = 0.0;
    for (int j = 0; j < FuzzySurface13::kSetCount; ++j) {
        fuzzy += m_consequents[j] * xi[j];
    }

    const double robust = p.robustGainDegPerS2 * std::clamp(s / p.boundaryLayerDegPerS, -1.0, 1.0);
    // The valve lead (off unless tuned) acts on the whole law's output, before the limits.
    m_valveLead.follow(extended ? p.valveLeadTimeS : 0.0, p.valveLeadRatio);
    const double unsaturated =
        m_valveLead.update((in.reference.accelerationDegPerS2 - p.slopePerS * eDot -
                            integralGain * e - fHat - robust - fuzzy) /
                           p.nominalGainDegPerS2PerBar);
    const double command = std::clamp(unsaturated, m_context.outputMinBar, m_context.outputMaxBar);
    const bool saturated = command != unsaturated;

    // Adaptation raises u when s < 0; stop it from winding further into a limit.
    const bool pushingOutward = (unsaturated > m_context.outputMaxBar && s < 0.0) ||
                                (unsaturated < m_context.outputMinBar && s > 0.0);
    const bool frozen = p.antiWindup >= 0.5 && pushingOutward;
    if (!frozen && std::isfinite(s)) {
        m_weights += (dt * p.faGainPerS * s) * m_learningBasis - (dt * p.faLeakagePerS) * m_weights;
        const double norm = m_weights.norm();
        if (norm > p.faWeightLimitDegPerS2) {
            m_weights *= p.faWeightLimitDegPerS2 / norm;
        }
        const double leak = p.fuzzyLeakagePerDeg * std::abs(s);
        for (int j = 0; j < FuzzySurface13::kSetCount; ++j) {
            const double dc = p.fuzzyGainPerS2 * s * xi[j] - leak * m_consequents[j];
            m_consequents[j] =
                std::clamp(m_consequents[j] + dt * dc, -p.fuzzyConsequentLimitDegPerS2,
                           p.fuzzyConsequentLimitDegPerS2);
        }
        if (integralGain > 0.0 && std::isfinite(e)) {
            const double limit = p.integralLimitDegPerS / integralGain;
            m_errorIntegralDegS = std::clamp(m_errorIntegralDegS + dt * e, -limit, limit);
        }
    }

    m_diag.errorDeg = e;
    m_diag.errorRateDegPerS = eDot;
    m_diag.velocityEstimateDegPerS = velocity;
    m_diag.slidingVariable = s;
    m_diag.boundaryLayer = p.boundaryLayerDegPerS;
    m_diag.fHat = fHat;
    m_diag.fuzzyTerm = fuzzy;
    m_diag.robustTerm = robust;
    m_diag.unsaturatedCommandBar = unsaturated;
    m_diag.commandBar = command;
    m_diag.saturated = saturated;
    m_diag.adaptationFrozen = frozen;
    m_diag.faWeightNorm = m_weights.norm();
    m_diag.consequents = m_consequents;
    return std::isfinite(command) ? command : 0.0;
}

}  // namespace softcpm
