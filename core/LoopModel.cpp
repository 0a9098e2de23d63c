#include "core/LoopModel.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "core/AstfcController.h"
#include "core/FsmcController.h"
#include "core/PidController.h"

namespace softcpm {

namespace {

constexpr double kTwoPi = 2.0 * M_PI;
constexpr double kDegPerRad = 180.0 / M_PI;

std::complex<double> controllerGain(const LinearController& c, double w) {
    const std::complex<double> s(0.0, w);
    const double wv = kTwoPi * c.observerBandwidthHz;
    const std::complex<double> observer = wv * wv / ((s + wv) * (s + wv));
    return c.kpBarPerDeg + c.kiBarPerDegS / s + c.kiiBarPerDegS2 / (s * s) +
           c.kdBarSPerDeg * s * observer;
}

std::complex<double> mechanics(const LoopPlant& p, double w) {
    const std::complex<double> s(0.0, w);
    return p.gainDegPerS2PerBar / (s * s - p.dampingPerS * s - p.springPerS2);
}

std::complex<double> valveLead(const LinearController& c, double w) {
    if (!(c.valveLeadTimeS > 0.0) || !(c.valveLeadRatio > 1.0)) {
        return 1.0;
    }
    const std::complex<double> s(0.0, w);
    return (c.valveLeadTimeS * s + 1.0) / (c.valveLeadTimeS / c.valveLeadRatio * s + 1.0);
}

double delayS(const LoopPlant& p) { return 0.5 * p.samplePeriodS + p.valveDeadTimeS; }

/// Phase unwrapping along a frequency scan: each new phase is moved by whole turns to lie
/// within half a turn of the previous one. loopPhaseDeg() is continuous for the usual
/// controllers; one whose locus circles the origin (a double integral with a weak
/// proportional part) needs this.
class Unwrap {
public:
    explicit Unwrap(double first) : m_previous(first) {}
    /// The unwrapped value of @p phase, which becomes the new previous one.
    double operator()(double phase) {
        m_previous = near(phase);
        return m_previous;
    }
    /// @p phase moved by whole turns to within half a turn of the previous one.
    double near(double phase) const {
        return phase - 360.0 * std::round((phase - m_previous) / 360.0);
    }

private:
    double m_previous;
};

}  // namespace

std::complex<double> loopGain(const LoopPlant& p, const LinearController& c, double w) {
    const std::complex<double> s(0.0, w);
    return controllerGain(c, w) * valveLead(c, w) * std::exp(-s * delayS(p)) /
           (p.valveTimeConstantS * s + 1.0) * mechanics(p, w);
}

double loopPhaseDeg(const LoopPlant& p, const LinearController& c, double w) {
    const std::complex<double> cg = controllerGain(c, w);
    // + 0.0 turns a -0.0 (no damping) into +0.0, which atan2 reads as the upper half-plane.
    const double mech = -std::atan2(-p.dampingPerS * w + 0.0, -p.springPerS2 - w * w);
    // The controller's phase lies in [-180, 90] deg: from the double integral's -180 at low
    // frequencies through the derivative's +90 to the observer's -90. atan2 reports the part
    // beyond -180 (negative real, positive imaginary) as above +90; that part continues below
    // -180.
    double controller = std::atan2(cg.imag(), cg.real());
    if (controller > 0.5 * M_PI + 1e-9) {
        controller -= 2.0 * M_PI;
    }
    const double lead = std::arg(valveLead(c, w));  // within [0, 90) deg
    return kDegPerRad *
               (controller + lead - std::atan(w * p.valveTimeConstantS) - w * delayS(p) + mech) +
           (p.gainDegPerS2PerBar < 0.0 ? -180.0 : 0.0);
}

LoopMargins loopMargins(const LoopPlant& p, const LinearController& c) {
    LoopMargins m;
    const int n = 4000;
    const double f0 = 0.01;
    const double f1 = 500.0;
    double prevF = f0;
    double prevMag = std::abs(loopGain(p, c, kTwoPi * f0));
    double prevPhase = loopPhaseDeg(p, c, kTwoPi * f0);
    Unwrap unwrap(prevPhase);
    std::vector<std::pair<double, double>> phaseCrossings;  // (f, |L|)
    for (int i = 1; i <= n; ++i) {
        const double f = f0 * std::pow(f1 / f0, double(i) / n);
        const double mag = std::abs(loopGain(p, c, kTwoPi * f));
        const double phase = unwrap(loopPhaseDeg(p, c, kTwoPi * f));
        if (prevMag >= 1.0 && mag < 1.0) {
            // log-linear interpolation of the crossing; the highest one counts
            const double x = std::log(prevMag) / (std::log(prevMag) - std::log(mag));
            m.crossoverHz = prevF * std::pow(f / prevF, x);
            m.phaseMarginDeg = 180.0 + unwrap.near(loopPhaseDeg(p, c, kTwoPi * m.crossoverHz));
        }
        // Phase crossings of -180 - k*360 downwards.
        for (int k = 0; k < 4; ++k) {
            const double level = -180.0 - 360.0 * k;
            if (prevPhase > level && phase <= level) {
                const double x = (prevPhase - level) / (prevPhase - phase);
                const double fc = prevF * std::pow(f / prevF, x);
                phaseCrossings.emplace_back(fc, std::abs(loopGain(p, c, kTwoPi * fc)));
            }
        }
        prevF = f;
        prevMag = mag;
        prevPhase = phase;
    }
    if (m.crossoverHz == 0.0) {
        m.phaseMarginDeg = 180.0;  // |L| < 1 everywhere: nothing to lose phase on
    }
    m.gainMarginDb = 1.0e9;
    for (const auto& [f, mag] : phaseCrossings) {
        if (f >= m.crossoverHz) {
            const double gm = -20.0 * std::log10(mag);
            if (gm < m.gainMarginDb) {
                m.gainMarginDb = gm;
                m.phaseCrossoverHz = f;
            }
        }
    }
    return m;
}

std::vector<BodePoint> bode(const LoopPlant& p, const LinearController& c, double fromHz,
                            double toHz, int points) {
    std::vector<BodePoint> out;
    out.reserve(std::size_t(points));
    for (int i = 0; i < points; ++i) {
        const double f = fromHz * std::pow(toHz / fromHz, double(i) / std::max(1, points - 1));
        const double raw = loopPhaseDeg(p, c, kTwoPi * f);
        const double phase = out.empty() ? raw : Unwrap(out.back().phaseDeg)(raw);
        out.push_back({f, 20.0 * std::log10(std::abs(loopGain(p, c, kTwoPi * f))), phase});
    }
    return out;
}

LoopPlant loopPlantFrom(const IdentifiedModel& m) {
    LoopPlant p;
    p.gainDegPerS2PerBar = m.controlGain.value;
    p.valveTimeConstantS = m.valveTimeConstantS.value;
    p.valveDeadTimeS = m.valveDeadTimeS.value;
    p.samplePeriodS = m.samplePeriodS;
    if (!m.controlGainFits.empty()) {
        double damping = 0.0;
        double spring = 0.0;
        for (const ControlGainFit& g : m.controlGainFits) {
            damping += g.dampingPerS;
            spring += g.springPerS2;
        }
        p.dampingPerS = damping / double(m.controlGainFits.size());
        p.springPerS2 = spring / double(m.controlGainFits.size());
    }
    return p;
}

LinearController linearisePid(double kp, double ki, double kd, double observerHz) {
    return {kp, ki, kd, observerHz};
}

LinearController lineariseAstfc(double slope, double integralGain, double robustGain,
                                double boundaryLayer, double nominalGain, double faGain,
                                double fuzzyGain, double observerHz) {
    // u = -(sigma*e' + sigma_i*e + (eta/phi)*s + f_hat + C^T xi)/b_m inside the boundary
    // layer, s = e' + sigma*e + sigma_i*int(e), with the adaptive terms at their worst for the
    // margins: the constant Fourier weight and the fuzzy consequents act as integrators of s
    // with gains q and gamma (sum of xi = 1). With k = eta/phi and g = q + gamma:
    //   b_m*u = -((sigma + k) e' + (sigma_i + k sigma + g) e + (k sigma_i + g sigma) int e
    //             + g sigma_i int int e)
    const double k = robustGain / boundaryLayer;
    const double g = faGain + fuzzyGain;
    LinearController c;
    c.kdBarSPerDeg = (slope + k) / nominalGain;
    c.kpBarPerDeg = (integralGain + slope * k + g) / nominalGain;
    c.kiBarPerDegS = (k * integralGain + g * slope) / nominalGain;
    c.kiiBarPerDegS2 = g * integralGain / nominalGain;
    c.observerBandwidthHz = observerHz;
    return c;
}

LinearController lineariseFsmc(double slope, double inputScale, double outputScale,
                               double observerHz) {
    // The opposing rule table with singletons at the set centres is the line -x on the
    // universe: u = -Gu*GS*(e' + lambda*e) until |GS*s| reaches 3.
    const double k = outputScale * inputScale;
    return {k * slope, 0.0, k, observerHz};
}

namespace {

/// Scales a controller so that |C(j w)| * |P(j w)| = 1 at w for the double-integrator part of
/// the plant (the rest is left to the margin check).
double unitGainScale(const LoopPlant& p, const LinearController& unit, double w) {
    return w * w / (std::abs(controllerGain(unit, w)) * std::abs(p.gainDegPerS2PerBar));
}

/// The valve lead's ratio N in tuned gains, chosen on the tuning family (docs/controller.md,
/// "Valve lead"): N = 1 (no lead), 2, 2.5, 3, 4 and 5 were tried; 3 left the fewest cases
/// beyond 3 deg, with about 0.3 bar of command ripple (5: 0.77 bar).
constexpr double kTunedValveLeadRatio = 3.0;

/// How far the tuned ASTFC's fuzzy term may push on its own, gamma/(kappa*b_m), in bar.
/// Chosen on the tuning family (docs/commissioning.md): 0.075, 0.15, 0.3 and 0.6 bar tried
/// against the fixed kappa = 0.05; 0.3 left the fewest cases diverged and then limit-cycling.
constexpr double kTunedFuzzyAmplitudeBar = 0.3;

/// Adds the valve lead with the plant's valve time constant to @p c.
void withValveLead(const LoopPlant& p, LinearController& c) {
    c.valveLeadTimeS = p.valveTimeConstantS;
    c.valveLeadRatio = kTunedValveLeadRatio;
}

struct Candidate {
    std::vector<std::pair<std::string, double>> parameters;
    LinearController linear;
};

/// Shapes of each family, searched beside the crossover: the tuner keeps, of the members that
/// meet the margins, the one with the most loop gain at the motion's frequency. Chosen on the
/// tuning family (docs/commissioning.md): for the ASTFC the learning gains q and gamma at 1 or
/// 2.5 times 0.04 w^2 and 0.03 w^2 (a slope of w/2 and sigma_i = 4 sigma^2 were tried and
/// left out: more loop gain at the motion's frequency, worse tracking); for the PID the
/// integral zero Ki/Kp at w/10, w/3 or 2w/3.
struct AstfcShape {
    double slopeRatio;     ///< sigma / w
    double integralRatio;  ///< sigma_i / sigma^2
    double learningRatio;  ///< q and gamma against 0.04 w^2 and 0.03 w^2
};
constexpr AstfcShape kAstfcShapes[] = {{0.25, 1.0, 1.0}, {0.25, 1.0, 2.5}};
constexpr double kPidIntegralRatios[] = {0.1, 1.0 / 3.0, 2.0 / 3.0};  ///< Ki/Kp against w

Candidate pidCandidate(const LoopPlant& p, double w, int shape) {
    const PidParams d = PidController::parameterTable().defaults();
    // PD zero at a third of the crossover, the integral zero by the shape. The muscles'
    // stiffness makes the joint a spring below a few hertz, where a double integrator's rule
    // (integral zero at a tenth) alone leaves too little gain at CPM frequencies.
    LinearController unit =
        linearisePid(w / 3.0, w / 3.0 * w * kPidIntegralRatios[shape], 1.0, d.velocityBandwidthHz);
    const double g = unitGainScale(p, unit, w);
    LinearController c =
        linearisePid(g * unit.kpBarPerDeg, g * unit.kiBarPerDegS, g, d.velocityBandwidthHz);
    withValveLead(p, c);
    return {{{"kp_bar_per_deg", c.kpBarPerDeg},
             {"ki_bar_per_deg_s", c.kiBarPerDegS},
             {"kd_bar_s_per_deg", c.kdBarSPerDeg},
             {"valve_lead_time_s", c.valveLeadTimeS},
             {"valve_lead_ratio", c.valveLeadRatio}},
            c};
}

Candidate astfcCandidate(const LoopPlant& p, double w, double referencePeriodS, int shape) {
    const AstfcParams d = AstfcController::parameterTable().defaults();
    const AstfcShape& form = kAstfcShapes[shape];
    const double b = p.gainDegPerS2PerBar;
    const double slope = w * form.slopeRatio;
    const double k = 0.75 * w;
    const double robust = k * d.boundaryLayerDegPerS;
    // Learning well below the crossover: the integral zero of the adaptive terms at about a
    // tenth of it, and the Fourier harmonics below a fifth of it.
    const double fa = 0.04 * form.learningRatio * w * w;
    const double fuzzy = 0.03 * form.learningRatio * w * w;
    // The consequents settle where gamma*s*xi_j = kappa*|s|*C_j, at |C_j| up to gamma/kappa:
    // that is how far the fuzzy term can push on its own, and with gamma growing as w^2 and
    // kappa fixed it grew into a relay of a bar and more that held the loop in a limit cycle.
    // The leakage keeps gamma/kappa at kTunedFuzzyAmplitudeBar of control pressure.
    const double leakage = std::min(
        findParameterSpec(AstfcController::parameterTable().specs(), "fuzzy_leakage_per_deg")
            ->maxValue,
        fuzzy / (kTunedFuzzyAmplitudeBar * b));
    const double harmonicsBelow = w / 5.0 / (kTwoPi / referencePeriodS);
    const double harmonics = std::clamp(std::floor(harmonicsBelow), 0.0, d.faHarmonics);
    // The error integral in s, with the surface s^2 + sigma s + sigma^2 (damping ratio 0.5):
    // the integral that holds a limb against gravity, friction and the muscles' stiffness, on
    // the slope's time scale. Counted in the margins (Kii).
    const double integral = d.mode >= 0.5 ? form.integralRatio * slope * slope : 0.0;
    LinearController c = lineariseAstfc(slope, integral, robust, d.boundaryLayerDegPerS, b, fa,
                                        fuzzy, d.velocityBandwidthHz);
    // The valve lead only in the extended law (mode 1), as in AstfcController.
    if (d.mode >= 0.5) {
        withValveLead(p, c);
    }
    // The law the margins were computed for: a scenario that asks for the paper's law (mode 0)
    // would otherwise run these gains without the integral surface and the lead.
    return {{{"mode", d.mode},
             {"slope_per_s", slope},
             {"integral_gain_per_s2", integral},
             {"robust_gain_deg_per_s2", robust},
             {"nominal_gain_deg_per_s2_per_bar", b},
             {"fa_gain_per_s", fa},
             {"fa_harmonics", harmonics},
             {"fuzzy_gain_per_s2", fuzzy},
             {"fuzzy_leakage_per_deg", leakage},
             {"valve_lead_time_s", c.valveLeadTimeS},
             {"valve_lead_ratio", c.valveLeadRatio}},
            c};
}

Candidate fsmcCandidate(const LoopPlant& p, double w) {
    const FsmcParams d = FsmcController::parameterTable().defaults();
    const double slope = w / 3.0;
    // The loop gain is Gu*GS; scale GS and keep Gu, whose 3*Gu is the most dp the fuzzy
    // surface can give (a small Gu could not even hold the limb against gravity).
    const LinearController unit =
        lineariseFsmc(slope, 1.0, d.outputScaleBar, d.velocityBandwidthHz);
    const double gs = unitGainScale(p, unit, w);
    LinearController c = lineariseFsmc(slope, gs, d.outputScaleBar, d.velocityBandwidthHz);
    withValveLead(p, c);
    return {{{"slope_per_s", slope},
             {"input_scale_s_per_deg", gs},
             {"valve_lead_time_s", c.valveLeadTimeS},
             {"valve_lead_ratio", c.valveLeadRatio}},
            c};
}

}  // namespace

std::vector<TunedGains> tuneControllers(const LoopPlant& plant, const TuningTargets& targets,
                                        const std::function<bool(double)>& progress) {
    if (!(plant.gainDegPerS2PerBar > 0.0) || !(plant.valveTimeConstantS > 0.0) ||
        !(plant.valveDeadTimeS >= 0.0) || !(plant.samplePeriodS > 0.0)) {
        throw std::invalid_argument(
            "tuning needs a positive gain b, valve time constant and sample period and a "
            "non-negative dead time");
    }
    const char* kinds[] = {"ASTFC", "PID", "FSMC"};
    const int steps = 160;
    const double w0 = kTwoPi * 0.2;
    const double w1 = kTwoPi * 40.0;
    std::vector<TunedGains> result;
    for (int ki = 0; ki < 3; ++ki) {
        TunedGains best;
        best.kind = kinds[ki];
        bool found = false;
        double bestScore = 0.0;
        LoopMargins closest;
        const int shapes = ki == 0   ? int(std::size(kAstfcShapes))
                           : ki == 1 ? int(std::size(kPidIntegralRatios))
                                     : 1;
        const double motion = kTwoPi / targets.referencePeriodS;
        for (int shape = 0; shape < shapes; ++shape) {
            for (int i = 0; i <= steps; ++i) {
                const double done =
                    (ki + (shape * (steps + 1.0) + i) / (shapes * (steps + 1.0))) / 3.0;
                if (progress && !progress(done)) {
                    return {};
                }
                const double w = w0 * std::pow(w1 / w0, double(i) / steps);
                const Candidate c = ki == 0
                                        ? astfcCandidate(plant, w, targets.referencePeriodS, shape)
                                    : ki == 1 ? pidCandidate(plant, w, shape)
                                              : fsmcCandidate(plant, w);
                const LoopMargins m = loopMargins(plant, c.linear);
                if ((shape == 0 && i == 0) || m.phaseMarginDeg > closest.phaseMarginDeg) {
                    closest = m;
                }
                if (m.phaseMarginDeg >= targets.minPhaseMarginDeg &&
                    m.gainMarginDb >= targets.minGainMarginDb && m.crossoverHz > 0.0) {
                    // Of the members that meet the targets, the most loop gain at the motion's
                    // frequency: what keeps the tracking error small.
                    const double score = std::abs(loopGain(plant, c.linear, motion));
                    if (!found || score >= bestScore) {
                        best.parameters = c.parameters;
                        best.linear = c.linear;
                        best.margins = m;
                        bestScore = score;
                        found = true;
                    }
                }
            }
        }
        if (!found) {
            std::ostringstream s;
            s << kinds[ki] << ": no gains reach " << targets.minPhaseMarginDeg
              << " deg phase margin and " << targets.minGainMarginDb
              << " dB gain margin on this plant (best phase margin " << closest.phaseMarginDeg
              << " deg)";
            throw std::invalid_argument(s.str());
        }
        result.push_back(std::move(best));
    }
    if (progress) {
        progress(1.0);
    }
    return result;
}

}  // namespace softcpm
