#include "core/Identification.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace softcpm {

namespace {

// Search range of the valve fit. A fit at its edge is refused (the truth lies outside).
constexpr double kMinTauS = 0.002;
constexpr double kMaxTauS = 0.4;
constexpr double kMaxDeadS = 0.02;

// Control-gain fit: the smoothing of angle and dp (a moving average three times), tried at
// three widths, and the speed above which the joint counts as sliding. The widest (about an
// 18 Hz low-pass) keeps the acceleration of a 12-bit angle out of its quantisation noise; the
// narrower ones reach less far, which leaves enough stick-free samples on a joint with four
// times the reference friction, whose slides are short.
constexpr double kSmoothingWidthsS[] = {0.005, 0.009, 0.015};
constexpr int kSmoothingPasses = 3;
constexpr double kSlidingSpeedDegPerS = 2.5;
/// Below this share of sliding samples at an angle the control-gain fit is refused.
constexpr double kMinSlidingPercent = 5.0;

/// Output-error simulation of the valve model for one (tau, D); returns the SSE on the fit
/// range and leaves gain/offset (least squares) in @p fit. @p unit receives the unit-gain
/// response over [begin, end).
double valveError(const std::vector<double>& u, const std::vector<double>& y, std::size_t begin,
                  std::size_t fitEnd, std::size_t end, double h, double tau, double dead,
                  std::vector<double>& unit, double& gain, double& offset) {
    const double a = std::exp(-h / tau);
    const double steps = dead / h;
    const auto n = static_cast<std::ptrdiff_t>(std::floor(steps));
    const double f = steps - static_cast<double>(n);
    const double a1f = std::exp(-(1.0 - f) * h / tau);
    auto input = [&](std::ptrdiff_t k) {
        return u[static_cast<std::size_t>(
            std::clamp<std::ptrdiff_t>(k, 0, static_cast<std::ptrdiff_t>(u.size()) - 1))];
    };
    unit.resize(end - begin);
    double z = y[begin];
    for (std::size_t k = begin; k < end; ++k) {
        unit[k - begin] = z;
        const auto kk = static_cast<std::ptrdiff_t>(k);
        z = a * z + (a1f - a) * input(kk - n - 1) + (1.0 - a1f) * input(kk - n);
    }
    // Least squares y ~ gain*z + offset on the fit range.
    double sz = 0, sy = 0, szz = 0, szy = 0;
    const double m = static_cast<double>(fitEnd - begin);
    for (std::size_t k = begin; k < fitEnd; ++k) {
        const double zk = unit[k - begin];
        sz += zk;
        sy += y[k];
        szz += zk * zk;
        szy += zk * y[k];
    }
    const double det = m * szz - sz * sz;
    if (std::abs(det) < 1e-12 * std::max(1.0, m * szz)) {
        gain = 1.0;
        offset = 0.0;
    } else {
        gain = (m * szy - sz * sy) / det;
        offset = (sy - gain * sz) / m;
    }
    double sse = 0.0;
    for (std::size_t k = begin; k < fitEnd; ++k) {
        const double r = y[k] - gain * unit[k - begin] - offset;
        sse += r * r;
    }
    return sse;
}

/// Golden-section minimum of @p cost on [lo, hi].
template <class F>
double goldenMinimum(F cost, double lo, double hi, int iterations) {
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double x1 = hi - g * (hi - lo);
    double x2 = lo + g * (hi - lo);
    double f1 = cost(x1);
    double f2 = cost(x2);
    for (int i = 0; i < iterations; ++i) {
        if (f1 < f2) {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - g * (hi - lo);
            f1 = cost(x1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + g * (hi - lo);
            f2 = cost(x2);
        }
    }
    return f1 < f2 ? x1 : x2;
}

/// Centred moving average of @p width (odd) samples, @p passes times; the window shrinks at the
/// ends. Three passes approximate a Gaussian with no phase shift.
std::vector<double> boxSmooth(std::vector<double> u, int width, int passes) {
    const std::size_t n = u.size();
    const auto half = static_cast<std::size_t>(width / 2);
    std::vector<double> prefix(n + 1);
    for (int pass = 0; pass < passes; ++pass) {
        prefix[0] = 0.0;
        for (std::size_t k = 0; k < n; ++k) {
            prefix[k + 1] = prefix[k] + u[k];
        }
        for (std::size_t k = 0; k < n; ++k) {
            const std::size_t lo = k >= half ? k - half : 0;
            const std::size_t hi = std::min(n, k + half + 1);
            u[k] = (prefix[hi] - prefix[lo]) / double(hi - lo);
        }
    }
    return u;
}

/// Effective number of independent residuals: n / (1 + 2*sum of the autocorrelation), the sum
/// stopped where the correlation first falls below 0.05.
double effectiveSamples(const std::vector<double>& r) {
    const std::size_t n = r.size();
    const double var = std::inner_product(r.begin(), r.end(), r.begin(), 0.0) / double(n);
    if (!(var > 0.0)) {
        return double(n);
    }
    double sum = 0.0;
    for (std::size_t lag = 1; lag < std::min<std::size_t>(n / 4, 500); ++lag) {
        double c = 0.0;
        for (std::size_t k = lag; k < n; ++k) {
            c += r[k] * r[k - lag];
        }
        const double rho = c / (double(n) * var);
        if (rho < 0.05) {
            break;
        }
        sum += rho;
    }
    return double(n) / (1.0 + 2.0 * sum);
}

std::string percent(double v) {
    std::ostringstream s;
    s.precision(3);
    s << v;
    return s.str();
}

/// Least-squares polynomial of degree @p degree through (x, y).
std::vector<double> polynomialFit(const std::vector<double>& x, const std::vector<double>& y,
                                  int degree) {
    Eigen::MatrixXd a(static_cast<Eigen::Index>(x.size()), degree + 1);
    Eigen::VectorXd b(static_cast<Eigen::Index>(x.size()));
    for (std::size_t i = 0; i < x.size(); ++i) {
        double p = 1.0;
        for (int j = 0; j <= degree; ++j) {
            a(static_cast<Eigen::Index>(i), j) = p;
            p *= x[i];
        }
        b(static_cast<Eigen::Index>(i)) = y[i];
    }
    const Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
    return {c.data(), c.data() + c.size()};
}

double polynomial(const std::vector<double>& c, double x) {
    double v = 0.0;
    for (auto it = c.rbegin(); it != c.rend(); ++it) {
        v = v * x + *it;
    }
    return v;
}

}  // namespace

void IdentificationRecord::append(double planTime, double angle, double pA, double pB, double cmdA,
                                  double cmdB) {
    planTimeS.push_back(planTime);
    angleDeg.push_back(angle);
    pressureABar.push_back(pA);
    pressureBBar.push_back(pB);
    commandABar.push_back(cmdA);
    commandBBar.push_back(cmdB);
}

double varianceAccountedForPercent(const double* measured, const double* model, std::size_t n) {
    if (n < 2) {
        return 0.0;
    }
    double mean = 0.0;
    double meanResidual = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        mean += measured[i];
        meanResidual += measured[i] - model[i];
    }
    mean /= double(n);
    meanResidual /= double(n);
    double var = 0.0;
    double varResidual = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        var += (measured[i] - mean) * (measured[i] - mean);
        const double r = measured[i] - model[i] - meanResidual;
        varResidual += r * r;
    }
    return var > 0.0 ? 100.0 * (1.0 - varResidual / var) : 0.0;
}

double StaticMap::holdBar(double angleDeg) const noexcept {
    return polynomial(coefficients, angleDeg);
}

double StaticMap::slopeBarPerDeg(double angleDeg) const noexcept {
    double v = 0.0;
    for (std::size_t i = coefficients.size(); i-- > 1;) {
        v = v * angleDeg + double(i) * coefficients[i];
    }
    return v;
}

ValveFit fitValve(const std::vector<double>& command, const std::vector<double>& measured,
                  std::size_t begin, std::size_t fitEnd, std::size_t end, double h,
                  std::vector<double>* modelOut) {
    std::vector<double> unit;
    double gain = 1.0;
    double offset = 0.0;
    auto cost = [&](double tau, double dead) {
        return valveError(command, measured, begin, fitEnd, end, h, tau, dead, unit, gain, offset);
    };
    // Coarse grid: tau logarithmic, D in quarter samples.
    double bestTau = kMinTauS;
    double bestDead = 0.0;
    double best = std::numeric_limits<double>::infinity();
    const int tauSteps = 40;
    for (int i = 0; i <= tauSteps; ++i) {
        const double tau = kMinTauS * std::pow(kMaxTauS / kMinTauS, double(i) / tauSteps);
        for (double dead = 0.0; dead <= kMaxDeadS + 1e-12; dead += 0.5 * h) {
            const double c = cost(tau, dead);
            if (c < best) {
                best = c;
                bestTau = tau;
                bestDead = dead;
            }
        }
    }
    // Refine: alternate golden sections on log(tau) and D around the grid minimum.
    const double tauRatio = std::pow(kMaxTauS / kMinTauS, 1.0 / tauSteps);
    for (int round = 0; round < 3; ++round) {
        const double logTau = goldenMinimum([&](double lt) { return cost(std::exp(lt), bestDead); },
                                            std::log(std::max(kMinTauS, bestTau / tauRatio)),
                                            std::log(std::min(kMaxTauS, bestTau * tauRatio)), 30);
        bestTau = std::exp(logTau);
        bestDead = goldenMinimum([&](double d) { return cost(bestTau, d); },
                                 std::max(0.0, bestDead - 0.75 * h),
                                 std::min(kMaxDeadS, bestDead + 0.75 * h), 30);
    }
    cost(bestTau, bestDead);
    ValveFit fit;
    fit.timeConstantS = bestTau;
    fit.deadTimeS = bestDead;
    fit.gain = gain;
    fit.offsetBar = offset;
    std::vector<double> model(end - begin);
    for (std::size_t k = 0; k < model.size(); ++k) {
        model[k] = gain * unit[k] + offset;
    }
    const std::size_t held = fitEnd - begin;
    fit.vafPercent =
        varianceAccountedForPercent(measured.data() + fitEnd, model.data() + held, end - fitEnd);
    if (modelOut != nullptr) {
        *modelOut = std::move(model);
    }
    return fit;
}

namespace {

ControlGainFit fitControlGainSmoothed(const std::vector<double>& angleDeg,
                                      const std::vector<double>& controlBar, std::size_t begin,
                                      std::size_t fitEnd, std::size_t end, double h,
                                      double smoothingS, FitTrace* traceOut) {
    ControlGainFit fit;
    const std::size_t n = end - begin;
    fit.angleDeg =
        std::accumulate(angleDeg.begin() + long(begin), angleDeg.begin() + long(end), 0.0) /
        double(n);
    // Angle and dp through the same zero-phase smoothing (the record is offline, so it may look
    // ahead), then central differences: a linear relation between them survives the smoothing.
    const int width =
        std::max(3, 2 * static_cast<int>(std::floor(0.5 * smoothingS / h + 1e-9)) + 1);
    std::vector<double> x(angleDeg.begin() + long(begin), angleDeg.begin() + long(end));
    for (double& v : x) {
        v -= fit.angleDeg;
    }
    const std::vector<double> sx = boxSmooth(x, width, kSmoothingPasses);
    const std::vector<double> su = boxSmooth(
        std::vector<double>(controlBar.begin() + long(begin), controlBar.begin() + long(end)),
        width, kSmoothingPasses);
    std::vector<double> v(n, 0.0);
    std::vector<double> acc(n, 0.0);
    for (std::size_t k = 1; k + 1 < n; ++k) {
        v[k] = (sx[k + 1] - sx[k - 1]) / (2.0 * h);
        acc[k] = (sx[k + 1] - 2.0 * sx[k] + sx[k - 1]) / (h * h);
    }
    // Only where the joint slides, with no stick within the smoothing's reach: while friction
    // holds the joint still it balances whatever dp does, and such samples would pull b down.
    const std::size_t reach = std::size_t(kSmoothingPasses * (width / 2) + 1);
    std::vector<char> usable(n, 0);
    // The ends count as slow: their differences are not defined.
    std::size_t lastSlow = 0;
    for (std::size_t k = 0; k < n; ++k) {  // forwards: the last slow sample at or before k
        if (k == 0 || k + 1 == n || !(std::abs(v[k]) > kSlidingSpeedDegPerS)) {
            lastSlow = k;
        }
        usable[k] = static_cast<char>(k - lastSlow > reach);
    }
    std::size_t nextSlow = n - 1;
    for (std::size_t k = n; k-- > 0;) {  // backwards: the next slow sample at or after k
        if (k == 0 || k + 1 == n || !(std::abs(v[k]) > kSlidingSpeedDegPerS)) {
            nextSlow = k;
        }
        if (nextSlow - k <= reach) {
            usable[k] = 0;
        }
    }
    std::vector<std::size_t> fitRows;
    std::vector<std::size_t> checkRows;
    for (std::size_t k = 0; k < n; ++k) {
        if (usable[k] != 0) {
            (begin + k < fitEnd ? fitRows : checkRows).push_back(k);
        }
    }
    fit.slidingPercent = 100.0 * double(fitRows.size() + checkRows.size()) / double(n);
    constexpr int kRegressors = 5;
    if (fitRows.size() < 20 * kRegressors || checkRows.size() < 2 * kRegressors) {
        return fit;  // too little sliding to fit: gain stays NaN, VAF 0
    }
    auto row = [&](std::size_t k, Eigen::Index r, Eigen::MatrixXd& a) {
        a(r, 0) = su[k];
        a(r, 1) = v[k];
        a(r, 2) = sx[k];
        a(r, 3) = 1.0;
        a(r, 4) = std::tanh(v[k] / 1.0);
    };
    auto design = [&](const std::vector<std::size_t>& rows, Eigen::MatrixXd& a,
                      Eigen::VectorXd& y) {
        a.resize(Eigen::Index(rows.size()), kRegressors);
        y.resize(Eigen::Index(rows.size()));
        for (std::size_t i = 0; i < rows.size(); ++i) {
            row(rows[i], Eigen::Index(i), a);
            y(Eigen::Index(i)) = acc[rows[i]];
        }
    };
    Eigen::MatrixXd a;
    Eigen::VectorXd y;
    design(fitRows, a, y);
    const Eigen::VectorXd theta = a.colPivHouseholderQr().solve(y);
    const Eigen::VectorXd residual = y - a * theta;
    std::vector<double> r(residual.data(), residual.data() + residual.size());
    const double fitN = double(fitRows.size());
    const double sigma2 = residual.squaredNorm() / (fitN - kRegressors);
    const Eigen::MatrixXd cov = (a.transpose() * a).inverse() * sigma2;
    const double inflation = fitN / std::max(1.0, effectiveSamples(r));
    fit.gain.value = theta(0);
    fit.gain.uncertainty = std::sqrt(cov(0, 0) * inflation);
    fit.dampingPerS = theta(1);
    fit.springPerS2 = theta(2);
    fit.frictionDegPerS2 = theta(4);
    Eigen::MatrixXd ac;
    Eigen::VectorXd measured;
    design(checkRows, ac, measured);
    const Eigen::VectorXd predicted = ac * theta;
    fit.vafPercent = varianceAccountedForPercent(measured.data(), predicted.data(),
                                                 std::size_t(measured.size()));
    if (traceOut != nullptr) {
        *traceOut = FitTrace{};
        Eigen::MatrixXd one(1, kRegressors);
        for (const auto* rows : {&fitRows, &checkRows}) {
            for (std::size_t k : *rows) {
                row(k, 0, one);
                traceOut->timeS.push_back(double(begin + k) * h);
                traceOut->measured.push_back(acc[k]);
                traceOut->model.push_back((one * theta)(0));
            }
        }
        traceOut->heldOutFrom = fitRows.size();
    }
    return fit;
}

}  // namespace

ControlGainFit fitControlGain(const std::vector<double>& angleDeg,
                              const std::vector<double>& controlBar, std::size_t begin,
                              std::size_t fitEnd, std::size_t end, double h, FitTrace* traceOut) {
    // Of the widths whose fit has enough sliding samples, the one whose model predicts the
    // held-out part best; when none has, the one that found the most sliding (for the reason).
    ControlGainFit best;
    FitTrace bestTrace;
    bool haveBest = false;
    auto acceptable = [](const ControlGainFit& f) {
        return std::isfinite(f.gain.value) && f.slidingPercent >= kMinSlidingPercent;
    };
    for (double width : kSmoothingWidthsS) {
        FitTrace trace;
        const ControlGainFit fit = fitControlGainSmoothed(angleDeg, controlBar, begin, fitEnd, end,
                                                          h, width, traceOut ? &trace : nullptr);
        const bool better =
            !haveBest ||
            (acceptable(fit) && (!acceptable(best) || fit.vafPercent > best.vafPercent)) ||
            (!acceptable(fit) && !acceptable(best) && fit.slidingPercent > best.slidingPercent);
        if (better) {
            best = fit;
            bestTrace = std::move(trace);
            haveBest = true;
        }
    }
    if (traceOut != nullptr) {
        *traceOut = std::move(bestTrace);
    }
    return best;
}

namespace {

/// Sample index range [first, last) whose plan time lies in [startS, endS).
std::pair<std::size_t, std::size_t> samplesIn(const IdentificationRecord& r, double startS,
                                              double endS) {
    const auto first = std::lower_bound(r.planTimeS.begin(), r.planTimeS.end(), startS);
    const auto last = std::lower_bound(first, r.planTimeS.end(), endS);
    return {std::size_t(first - r.planTimeS.begin()), std::size_t(last - r.planTimeS.begin())};
}

StaticMap fitStaticMap(const IdentificationPlan& plan, const IdentificationRecord& r,
                       const std::vector<double>& dp) {
    StaticMap map;
    const double lo = plan.lowestDeg();
    const double hi = plan.highestDeg();
    const int bins = std::max(1, static_cast<int>(std::floor(hi - lo)));
    const double width = (hi - lo) / bins;
    std::vector<double> sum[2], count[2];
    for (auto& v : sum) v.assign(std::size_t(bins), 0.0);
    for (auto& v : count) v.assign(std::size_t(bins), 0.0);
    const double edge = 1.5;  // the holding loop catches up with the ramp near the ends
    for (const IdentificationSegment& s : plan.segments()) {
        if (s.phase != IdentificationPhase::SweepDown && s.phase != IdentificationPhase::SweepUp) {
            continue;
        }
        const int stroke = s.phase == IdentificationPhase::SweepUp ? 1 : 0;
        const auto [first, last] = samplesIn(r, s.startS, s.endS);
        for (std::size_t k = first; k < last; ++k) {
            const double angle = r.angleDeg[k];
            if (angle < lo + edge || angle > hi - edge || !std::isfinite(dp[k])) {
                continue;
            }
            const int bin = std::clamp(static_cast<int>((angle - lo) / width), 0, bins - 1);
            sum[stroke][std::size_t(bin)] += dp[k];
            count[stroke][std::size_t(bin)] += 1.0;
        }
    }
    std::vector<double> hold;
    std::vector<double> half;
    for (int b = 0; b < bins; ++b) {
        const auto i = std::size_t(b);
        if (count[0][i] < 20 || count[1][i] < 20) {
            continue;
        }
        const double down = sum[0][i] / count[0][i];
        const double up = sum[1][i] / count[1][i];
        map.anglesDeg.push_back(lo + (b + 0.5) * width);
        map.downBar.push_back(down);
        map.upBar.push_back(up);
        hold.push_back(0.5 * (up + down));
        half.push_back(0.5 * (up - down));
    }
    const std::size_t m = map.anglesDeg.size();
    if (m < 4) {
        return map;
    }
    const int degree = m >= 12 ? 3 : (m >= 6 ? 2 : 1);
    std::vector<double> xe, ye;
    std::vector<double> xo, yo;
    for (std::size_t i = 0; i < m; ++i) {
        (i % 2 == 0 ? xe : xo).push_back(map.anglesDeg[i]);
        (i % 2 == 0 ? ye : yo).push_back(hold[i]);
    }
    const std::vector<double> even =
        polynomialFit(xe, ye, std::min<int>(degree, int(xe.size()) - 1));
    std::vector<double> predicted(xo.size());
    for (std::size_t i = 0; i < xo.size(); ++i) {
        predicted[i] = polynomial(even, xo[i]);
    }
    map.vafPercent = varianceAccountedForPercent(yo.data(), predicted.data(), yo.size());
    map.coefficients = polynomialFit(map.anglesDeg, hold, degree);
    const double meanHalf = std::accumulate(half.begin(), half.end(), 0.0) / double(m);
    double var = 0.0;
    for (double v : half) {
        var += (v - meanHalf) * (v - meanHalf);
    }
    map.frictionBar.value = meanHalf;
    map.frictionBar.uncertainty = std::sqrt(var / double(m - 1) / double(m));
    return map;
}

}  // namespace

IdentificationResult identify(const IdentificationPlan& plan, const IdentificationRecord& r,
                              double nominalPressureBar, const IdentificationCriteria& criteria) {
    IdentificationResult result;
    IdentifiedModel& model = result.model;
    model.samplePeriodS = r.samplePeriodS;
    model.nominalPressureBar = nominalPressureBar;
    const double h = r.samplePeriodS;
    std::vector<double> dp(r.size());
    for (std::size_t k = 0; k < r.size(); ++k) {
        dp[k] = 0.5 * (r.pressureABar[k] - r.pressureBBar[k]);
    }
    auto refuse = [&](const std::string& why) {
        result.accepted = false;
        result.refusal = why;
        return result;
    };
    const std::vector<double>& angles = plan.config().anglesDeg;
    const int middle = static_cast<int>(angles.size() / 2);
    std::vector<double> taus;
    std::vector<double> deads;
    double worstValve = 100.0;
    std::string worstValveWhere;
    double worstGain = 100.0;
    std::string worstGainWhere;
    for (const IdentificationSegment& s : plan.segments()) {
        if (s.phase != IdentificationPhase::Excite) {
            continue;
        }
        const auto [first, last] = samplesIn(r, s.startS, s.endS);
        if (last - first < static_cast<std::size_t>(0.8 * (s.endS - s.startS) / h)) {
            return refuse("the record misses most of the excitation at " +
                          percent(angles[std::size_t(s.angleIndex)]) + " deg");
        }
        const std::size_t split = first + (last - first) * 7 / 10;
        for (char muscle : {'a', 'b'}) {
            std::vector<double> trace;
            ValveFit fit =
                fitValve(muscle == 'a' ? r.commandABar : r.commandBBar,
                         muscle == 'a' ? r.pressureABar : r.pressureBBar, first, split, last, h,
                         muscle == 'a' && s.angleIndex == middle ? &trace : nullptr);
            fit.angleIndex = s.angleIndex;
            fit.muscle = muscle;
            const std::string where = std::string("muscle ") + muscle + " at " +
                                      percent(angles[std::size_t(s.angleIndex)]) + " deg";
            if (fit.timeConstantS >= kMaxTauS * 0.99 || fit.deadTimeS >= kMaxDeadS * 0.99) {
                return refuse("valve fit of " + where +
                              " ended at the edge of its search range (time constant up to " +
                              percent(kMaxTauS) + " s, dead time up to " + percent(kMaxDeadS) +
                              " s): the valve does not follow its command as a lag");
            }
            if (fit.vafPercent < worstValve) {
                worstValve = fit.vafPercent;
                worstValveWhere = where;
            }
            taus.push_back(fit.timeConstantS);
            deads.push_back(fit.deadTimeS);
            model.valveFits.push_back(fit);
            if (!trace.empty()) {
                FitTrace& t = result.valveTrace;
                for (std::size_t k = first; k < last; ++k) {
                    t.timeS.push_back(r.planTimeS[k]);
                    t.measured.push_back(r.pressureABar[k]);
                    t.model.push_back(trace[k - first]);
                }
                t.heldOutFrom = split - first;
            }
        }
        FitTrace accel;
        ControlGainFit g = fitControlGain(r.angleDeg, dp, first, split, last, h,
                                          s.angleIndex == middle ? &accel : nullptr);
        if (s.angleIndex == middle) {
            result.accelerationTrace = std::move(accel);
        }
        if (g.slidingPercent < kMinSlidingPercent || !std::isfinite(g.gain.value)) {
            model.controlGainFits.push_back(g);
            return refuse("the joint slid on only " + percent(g.slidingPercent) +
                          " % of the excitation at " + percent(angles[std::size_t(s.angleIndex)]) +
                          " deg (at least " + percent(kMinSlidingPercent) +
                          " % is needed to fit the control gain): friction holds it still under "
                          "up to +/-" +
                          percent(plan.config().prbsAmplitudeBar) +
                          " bar of excitation; nothing stored");
        }
        if (g.vafPercent < worstGain) {
            worstGain = g.vafPercent;
            worstGainWhere = percent(angles[std::size_t(s.angleIndex)]) + " deg";
        }
        model.controlGainFits.push_back(g);
    }
    auto meanAndError = [](const std::vector<double>& v) {
        Estimate e;
        const double n = double(v.size());
        e.value = std::accumulate(v.begin(), v.end(), 0.0) / n;
        double var = 0.0;
        for (double x : v) {
            var += (x - e.value) * (x - e.value);
        }
        e.uncertainty = std::sqrt(var / std::max(1.0, n - 1.0) / n);
        return e;
    };
    if (taus.size() < 3) {
        return refuse("fewer than three excitation segments were recorded");
    }
    model.valveTimeConstantS = meanAndError(taus);
    model.valveDeadTimeS = meanAndError(deads);
    model.valveVafPercent = worstValve;
    model.controlGainVafPercent = worstGain;
    // b against angle: weighted line through the angles' estimates, evaluated at 0 deg (or the
    // nearest end of the identified range).
    {
        Eigen::MatrixXd a(Eigen::Index(model.controlGainFits.size()), 2);
        Eigen::VectorXd y(a.rows());
        double damping = 0.0;
        for (Eigen::Index i = 0; i < a.rows(); ++i) {
            const ControlGainFit& g = model.controlGainFits[std::size_t(i)];
            const double w = 1.0 / std::max(1e-9, g.gain.uncertainty);
            a(i, 0) = w;
            a(i, 1) = w * g.angleDeg;
            y(i) = w * g.gain.value;
            damping += g.dampingPerS;
        }
        model.dampingPerS = damping / double(a.rows());
        const Eigen::Vector2d c = a.colPivHouseholderQr().solve(y);
        const Eigen::Matrix2d cov = (a.transpose() * a).inverse();
        const double at = std::clamp(0.0, model.controlGainFits.front().angleDeg,
                                     model.controlGainFits.back().angleDeg);
        const Eigen::Vector2d v(1.0, at);
        model.controlGain.value = c(0) + c(1) * at;
        // Weighted residual scatter scales the formal covariance when it exceeds 1.
        const double dof = std::max(1.0, double(a.rows()) - 2.0);
        const double scatter = std::max(1.0, (y - a * c).squaredNorm() / dof);
        model.controlGain.uncertainty = std::sqrt(v.dot(cov * v) * scatter);
    }
    model.staticMap = fitStaticMap(plan, r, dp);

    if (worstValve < criteria.minValveVafPercent) {
        return refuse("valve fit of " + worstValveWhere + ": VAF " + percent(worstValve) +
                      " % on the held-out part is below the required " +
                      percent(criteria.minValveVafPercent) + " %; nothing stored");
    }
    if (worstGain < criteria.minControlGainVafPercent) {
        return refuse("control gain fit at " + worstGainWhere + ": VAF " + percent(worstGain) +
                      " % on the held-out part is below the required " +
                      percent(criteria.minControlGainVafPercent) + " %; nothing stored");
    }
    if (!(model.controlGain.value > 0.0)) {
        return refuse("the control gain b came out " + percent(model.controlGain.value) +
                      " deg/s^2/bar: raising dp does not raise the angle (muscles swapped?)");
    }
    if (model.staticMap.anglesDeg.size() < 4) {
        return refuse("the quasi-static sweep covered fewer than 4 angle bins in both directions");
    }
    if (model.staticMap.vafPercent < criteria.minStaticMapVafPercent) {
        return refuse("static holding map: VAF " + percent(model.staticMap.vafPercent) +
                      " % on held-out angles is below the required " +
                      percent(criteria.minStaticMapVafPercent) + " %; nothing stored");
    }
    result.accepted = true;
    return result;
}

}  // namespace softcpm
