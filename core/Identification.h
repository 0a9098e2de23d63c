#pragma once
/// @file Identification.h
/// Estimators of an identification run (docs/commissioning.md): valve time constant and dead
/// time from the command -> measured pressure response, the control gain b from dp -> angle at
/// each holding angle, and the static holding map (gravity/offset and stiffness against
/// angle) with the friction hysteresis from the quasi-static sweep. Each estimate has a fit
/// quality (VAF % on a held-out part of the record) and an uncertainty (one standard error).
/// Pure functions of the record: no Qt, no I/O, deterministic.

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "core/IdentificationPlan.h"

namespace softcpm {

/// What the engine logged during the run, one entry per tick. Angles deg, pressures bar.
/// planTimeS is the IdentificationController's plan time of the tick (<= 0 before the plan).
struct IdentificationRecord {
    double samplePeriodS = 0.001;
    std::vector<double> planTimeS;
    std::vector<double> angleDeg;
    std::vector<double> pressureABar;  ///< measured
    std::vector<double> pressureBBar;
    std::vector<double> commandABar;  ///< valve command written in the same tick
    std::vector<double> commandBBar;

    /// Appends one tick. Off the loop (allocates).
    void append(double planTime, double angle, double pA, double pB, double cmdA, double cmdB);
    std::size_t size() const noexcept { return planTimeS.size(); }
};

/// A value and its standard error, in the value's unit.
struct Estimate {
    double value = std::numeric_limits<double>::quiet_NaN();
    double uncertainty = std::numeric_limits<double>::quiet_NaN();
};

/// First-order-plus-dead-time fit of one valve at one holding angle.
struct ValveFit {
    int angleIndex = -1;
    char muscle = 'a';
    double timeConstantS = 0.0;
    double deadTimeS = 0.0;
    double gain = 1.0;        ///< measured / commanded at steady state
    double offsetBar = 0.0;   ///< measured - gain * commanded at steady state
    double vafPercent = 0.0;  ///< on the held-out last part of the segment
};

/// Second-order fit of dp -> angle at one holding angle, on the samples where the joint slides:
/// x'' = b*dp + damping*x' + spring*(x - x_mean) + offset + friction*tanh(x'/(1 deg/s)).
struct ControlGainFit {
    double angleDeg = 0.0;     ///< mean measured angle of the segment
    Estimate gain;             ///< b, deg/s^2 per bar
    double dampingPerS = 0.0;  ///< coefficient of x' (negative: damping)
    double springPerS2 = 0.0;  ///< coefficient of x (negative: restoring)
    double frictionDegPerS2 = 0.0;
    double vafPercent = 0.0;
    double slidingPercent = 0.0;  ///< share of the segment's samples the fit could use
};

/// Static holding map from the quasi-static sweep, dp in bar against angle in deg.
struct StaticMap {
    std::vector<double> anglesDeg;     ///< bin centres where both strokes were seen
    std::vector<double> upBar;         ///< mean dp while moving up through the bin
    std::vector<double> downBar;       ///< ... and down
    std::vector<double> coefficients;  ///< hold dp = sum c_i * angle^i (mean of both strokes)
    Estimate frictionBar;              ///< half the up/down hysteresis: the dp that friction costs
    double vafPercent = 0.0;           ///< of the polynomial on held-out (odd) bins
    /// Holding dp at @p angleDeg from the polynomial. Any thread.
    double holdBar(double angleDeg) const noexcept;
    /// d(hold dp)/d(angle) at @p angleDeg, bar/deg. Any thread.
    double slopeBarPerDeg(double angleDeg) const noexcept;
};

/// The identified model of one machine.
struct IdentifiedModel {
    double samplePeriodS = 0.001;
    double nominalPressureBar = 2.94;
    Estimate valveTimeConstantS;  ///< mean over angles and both muscles
    Estimate valveDeadTimeS;
    double valveVafPercent = 0.0;  ///< the worst segment
    std::vector<ValveFit> valveFits;
    Estimate controlGain;  ///< b at 0 deg (line through the angles' estimates), deg/s^2/bar
    double controlGainVafPercent = 0.0;  ///< the worst angle
    std::vector<ControlGainFit> controlGainFits;
    double dampingPerS = 0.0;  ///< mean over angles
    StaticMap staticMap;
};

/// Acceptance thresholds (VAF %, on held-out data).
struct IdentificationCriteria {
    double minValveVafPercent = 90.0;
    double minControlGainVafPercent = 70.0;
    double minStaticMapVafPercent = 90.0;
};

/// Measured against model, for plots.
struct FitTrace {
    std::vector<double> timeS;
    std::vector<double> measured;
    std::vector<double> model;
    std::size_t heldOutFrom = 0;  ///< index where the held-out (validation) part starts
};

/// Everything one run produced. When !accepted, refusal says why in words and the model must
/// not be stored.
struct IdentificationResult {
    IdentifiedModel model;
    bool accepted = false;
    std::string refusal;
    FitTrace valveTrace;  ///< muscle a pressure at the middle angle, bar
    FitTrace
        accelerationTrace;  ///< smoothed acceleration while sliding at the middle angle, deg/s^2
};

/// Fits a first-order-plus-dead-time model y' = (g*u(t - D) - y)/tau + c with zero-order-hold
/// input, by output error: a grid over tau and D (sub-sample D exact for a held input),
/// refined by golden section, gain and offset by least squares. Samples [begin, fitEnd) are
/// fitted, [fitEnd, end) give the VAF. Samples before begin supply the delayed input.
/// Any thread.
ValveFit fitValve(const std::vector<double>& command, const std::vector<double>& measured,
                  std::size_t begin, std::size_t fitEnd, std::size_t end, double samplePeriodS,
                  std::vector<double>* modelOut = nullptr);

/// The second-order fit at one holding angle. Angle and dp are smoothed alike (zero phase, a
/// moving average three times, 5, 9 or 15 ms wide: whichever width's model predicts the held-out
/// part better) and differentiated centrally; only samples where the joint
/// slides (faster than 2.5 deg/s, with no slower sample within the smoothing's reach) enter,
/// because while friction holds the joint still it balances whatever dp does. Least squares on
/// the sliding samples of [begin, fitEnd), VAF on those of [fitEnd, end). The uncertainty of b
/// is the least-squares standard error with the residuals' correlation counted (effective
/// sample size). With too few sliding samples the gain is NaN and the VAF 0. @p traceOut
/// receives the sliding samples only (their times are not contiguous). Any thread.
ControlGainFit fitControlGain(const std::vector<double>& angleDeg,
                              const std::vector<double>& controlBar, std::size_t begin,
                              std::size_t fitEnd, std::size_t end, double samplePeriodS,
                              FitTrace* traceOut = nullptr);

/// Runs every estimator on the record of @p plan and checks the criteria. Any thread.
IdentificationResult identify(const IdentificationPlan& plan, const IdentificationRecord& record,
                              double nominalPressureBar,
                              const IdentificationCriteria& criteria = IdentificationCriteria{});

/// Variance accounted for, 100 * (1 - var(measured - model) / var(measured)). Any thread.
double varianceAccountedForPercent(const double* measured, const double* model, std::size_t n);

}  // namespace softcpm
