#pragma once
/// @file LoopModel.h
/// The linearised control loop of the PAM joint for tuning with margins
/// (docs/commissioning.md): identified plant (valve lag and dead time, mechanics), the sample
/// and hold, the alpha-beta velocity observer and a controller reduced to its linear action.
///
///   L(s) = C(s) * e^{-s h/2} * e^{-s D} / (tau s + 1) * b / (s^2 - d s - k)
///   C(s) = (Kp + Ki/s + Kii/s^2 + Kd * s * w_v^2/(s + w_v)^2) * (T s + 1)/(T/N s + 1)
///          (bar per deg of error; the last factor is the valve lead, core/ValveLead.h)
///
/// Kii is the ASTFC's: its adaptive terms integrate a sliding variable that itself holds the
/// error's integral.
///
/// d and k are the identified damping and spring coefficients (both negative for a damped,
/// restoring joint). Pure math; any thread.

#include <complex>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/Identification.h"

namespace softcpm {

/// The identified plant, angle in deg and dp in bar.
struct LoopPlant {
    double gainDegPerS2PerBar = 3327.0;  ///< b
    double dampingPerS = -5.0;           ///< d, coefficient of x' in x''
    double springPerS2 = -150.0;         ///< k, coefficient of x in x''
    double valveTimeConstantS = 0.025;
    double valveDeadTimeS = 0.001;
    double samplePeriodS = 0.001;
};

/// The loop plant of an identified model: b at 0 deg, damping and spring averaged over the
/// holding angles, the valve's lag and dead time. Any thread.
LoopPlant loopPlantFrom(const IdentifiedModel& model);

/// A controller's linear action on the error e = x - x_d
/// (dp = -(Kp e + Ki int e + Kii int int e + Kd e')).
struct LinearController {
    double kpBarPerDeg = 0.0;
    double kiBarPerDegS = 0.0;
    double kdBarSPerDeg = 0.0;
    double observerBandwidthHz = 150.0;  ///< e' comes from the alpha-beta observer
    double kiiBarPerDegS2 = 0.0;         ///< double integral (the ASTFC's, mode 1)
    double valveLeadTimeS = 0.0;         ///< tau of the lead (tau s + 1)/(tau/N s + 1); 0 = none
    double valveLeadRatio = 1.0;         ///< N of the lead
};

/// Stability margins of a loop.
struct LoopMargins {
    double phaseMarginDeg = 0.0;    ///< 180 + arg L at the (highest) gain crossover
    double gainMarginDb = 0.0;      ///< -20 log10 |L| at the first phase crossover above it
    double crossoverHz = 0.0;       ///< gain crossover
    double phaseCrossoverHz = 0.0;  ///< where the phase passes -180 deg (0 when it never does)
};

/// L(j*omega). Any thread.
std::complex<double> loopGain(const LoopPlant& plant, const LinearController& controller,
                              double omegaRadPerS);
/// The phase of L in degrees, a sum of the pieces' phases: continuous in omega for controllers
/// whose locus passes below the origin (PID, PD, the tuned ASTFC). loopMargins() and bode()
/// unwrap along their scans, which covers the rest.
double loopPhaseDeg(const LoopPlant& plant, const LinearController& controller,
                    double omegaRadPerS);

/// Margins from a dense logarithmic scan (0.01 .. 500 Hz). Any thread.
LoopMargins loopMargins(const LoopPlant& plant, const LinearController& controller);

/// One point of a Bode plot.
struct BodePoint {
    double frequencyHz;
    double magnitudeDb;
    double phaseDeg;
};
/// @p points log-spaced points from @p fromHz to @p toHz. Any thread.
std::vector<BodePoint> bode(const LoopPlant& plant, const LinearController& controller,
                            double fromHz = 0.05, double toHz = 200.0, int points = 400);

/// What the tuning must achieve.
struct TuningTargets {
    double minPhaseMarginDeg = 35.0;
    double minGainMarginDb = 6.0;
    double referencePeriodS = 5.0;  ///< period of the motion the ASTFC's Fourier basis learns
};

/// Gains for one controller kind, with what the linear model predicts for them.
struct TunedGains {
    std::string kind;                                        ///< "ASTFC", "PID" or "FSMC"
    std::vector<std::pair<std::string, double>> parameters;  ///< by Controller parameter name
    LinearController linear;  ///< the linear action the margins were computed for
    LoopMargins margins;
};

/// The linear action of each controller law with the given parameters (names as in the
/// controllers' parameter tables; absent names take their defaults). Any thread.
LinearController linearisePid(double kp, double ki, double kd, double observerHz);
/// @p integralGainPerS2 is sigma_i (0 for the paper's law, mode 0).
LinearController lineariseAstfc(double slopePerS, double integralGainPerS2, double robustGain,
                                double boundaryLayer, double nominalGain, double faGainPerS,
                                double fuzzyGainPerS2, double observerHz);
LinearController lineariseFsmc(double slopePerS, double inputScale, double outputScale,
                               double observerHz);

/// Tunes the ASTFC, the PID and the FSMC for @p plant: for each, families of gains (a target
/// crossover, and for the ASTFC and the PID a few shapes) are searched, and of the members that
/// meet the targets the one with the most loop gain |L| at the reference's frequency
/// (1/referencePeriodS) is taken.
/// @p progress gets 0..1 and returns false to cancel (then the result is empty). Throws
/// std::invalid_argument when no member of a family meets the targets (the message says
/// which controller and the best margins found). Any thread (the GUI's worker).
std::vector<TunedGains> tuneControllers(const LoopPlant& plant, const TuningTargets& targets,
                                        const std::function<bool(double)>& progress = {});

}  // namespace softcpm
