#include "core/RecordedTrajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace softcpm {

RecordedTrajectory::RecordedTrajectory(std::vector<double> positions, double samplePeriodS,
                                       double periodS)
    : m_samplePeriodS(samplePeriodS), m_periodS(periodS) {
    if (positions.size() < 2 || !(samplePeriodS > 0.0) || !(periodS > 0.0)) {
        throw std::invalid_argument(
            "recorded reference: needs two or more samples and positive periods");
    }
    for (double p : positions) {
        if (!std::isfinite(p)) {
            throw std::invalid_argument("recorded reference: a position is not finite");
        }
    }
    // A recorded reference is smooth already; a +/-5 sample moving average removes the
    // rounding of the file's decimals before it is differentiated twice.
    const std::size_t n = positions.size();
    const std::size_t w = 5;
    std::vector<double> smooth(n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t lo = i >= w ? i - w : 0;
        const std::size_t hi = std::min(n - 1, i + w);
        double sum = 0.0;
        for (std::size_t k = lo; k <= hi; ++k) {
            sum += positions[k];
        }
        smooth[i] = sum / double(hi - lo + 1);
    }
    m_samples.resize(n);
    const double h = samplePeriodS;
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t lo = i > 0 ? i - 1 : 0;
        const std::size_t hi = std::min(n - 1, i + 1);
        m_samples[i].positionDeg = positions[i];
        m_samples[i].velocityDegPerS = (smooth[hi] - smooth[lo]) / (double(hi - lo) * h);
    }
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t lo = i > 0 ? i - 1 : 0;
        const std::size_t hi = std::min(n - 1, i + 1);
        m_samples[i].accelerationDegPerS2 =
            (m_samples[hi].velocityDegPerS - m_samples[lo].velocityDegPerS) / (double(hi - lo) * h);
    }
}

double RecordedTrajectory::duration() const noexcept {
    return double(m_samples.size() - 1) * m_samplePeriodS;
}

ReferenceSample RecordedTrajectory::evaluate(double tS) const noexcept {
    if (!(tS > 0.0)) {
        return {m_samples.front().positionDeg, 0.0, 0.0};
    }
    const double x = tS / m_samplePeriodS;
    const auto i = static_cast<std::size_t>(x);
    if (i + 1 >= m_samples.size()) {
        return {m_samples.back().positionDeg, 0.0, 0.0};
    }
    const double f = x - double(i);
    const ReferenceSample& a = m_samples[i];
    const ReferenceSample& b = m_samples[i + 1];
    return {a.positionDeg + f * (b.positionDeg - a.positionDeg),
            a.velocityDegPerS + f * (b.velocityDegPerS - a.velocityDegPerS),
            a.accelerationDegPerS2 + f * (b.accelerationDegPerS2 - a.accelerationDegPerS2)};
}

}  // namespace softcpm
