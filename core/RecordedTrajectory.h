#pragma once
/// @file RecordedTrajectory.h
/// A reference motion replayed from a record (what-if replay): positions sampled at a fixed
/// period, velocity and acceleration from central differences of a lightly smoothed copy.

#include <vector>

#include "core/Trajectory.h"

namespace softcpm {

class RecordedTrajectory final : public Trajectory {
public:
    /// @p positionsDeg sampled every @p samplePeriodS from t = 0; @p periodS is the motion's
    /// period for the Fourier basis (e.g. the CPM cycle). Throws std::invalid_argument on fewer
    /// than two samples, a non-positive period or a non-finite position. Off the loop.
    RecordedTrajectory(std::vector<double> positionsDeg, double samplePeriodS, double periodS);

    /// Linear interpolation between samples; at rest at the ends. Control thread.
    ReferenceSample evaluate(double tS) const noexcept override;
    double period() const noexcept override { return m_periodS; }
    double duration() const noexcept override;

private:
    std::vector<ReferenceSample> m_samples;
    double m_samplePeriodS;
    double m_periodS;
};

}  // namespace softcpm
