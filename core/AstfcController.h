#pragma once
/// @file AstfcController.h
/// Adaptive self-tuning fuzzy controller (ASTFC): adaptive fuzzy sliding-mode control plus a
/// Fourier-series functional approximation of the unknown dynamics (see docs/controller.md).
///
///   s = e' + sigma*e,  e = x - x_d
///   u = (x_d'' - sigma*e' - f_hat - eta*sat(s/phi) - C^T xi(s)) / b_m
///   f_hat = W^T Z(t),  Z = [1, cos(w t), sin(w t), ..., cos(n w t), sin(n w t)],  w = 2 pi / T
///   W' = q * Z * s                      (paper: Q_f^-1 = q*I)
///   C' = gamma * s * xi - kappa * |s| * C
/// plus what the paper leaves out: |W| and |C_j| bounded by projection, optional leakage on W,
/// adaptation frozen while the valves saturate in the direction adaptation would push
/// (anti-windup), and e' from an alpha-beta observer on the quantised angle.
///
/// mode = 1 (extended, the default) adds two departures (docs/controller.md), both off in
/// mode = 0, the paper's law:
///   s = e' + sigma*e + sigma_i*I,  I' = e (bounded, frozen with the adaptation)
///   W' = q * Z(t - L) * s           (learning phase lead L for the loop's own delay)
///   Z holds only the harmonics k with k/T <= fa_max_frequency_hz (the learning low-pass)

#include <Eigen/Core>

#include "core/FuzzySurface13.h"
#include "core/TunableController.h"
#include "core/ValveLead.h"
#include "core/VelocityEstimator.h"

namespace softcpm {

/// ASTFC parameters; units in the names. Defaults are tuned for the reference plant.
struct AstfcParams {
    double slopePerS;                     ///< sigma: sliding-surface slope
    double robustGainDegPerS2;            ///< eta: switching (robustness) gain
    double boundaryLayerDegPerS;          ///< phi: boundary layer of sat(s/phi)
    double nominalGainDegPerS2PerBar;     ///< b_m: nominal control gain
    double faGainPerS;                    ///< q = Q_f^-1: FA adaptation gain
    double faHarmonics;                   ///< n: harmonics in Z (2n+1 terms)
    double faBasePeriodS;                 ///< T of the Fourier basis; 0 = reference period
    double faWeightLimitDegPerS2;         ///< projection radius for |W|
    double faLeakagePerS;                 ///< sigma-modification leakage on W (0 = none)
    double fuzzyInputScaleSPerDeg;        ///< maps s onto the fuzzy universe [-3, 3]
    double fuzzyGainPerS2;                ///< gamma: consequent adaptation gain
    double fuzzyLeakagePerDeg;            ///< kappa: consequent leakage
    double fuzzyConsequentLimitDegPerS2;  ///< projection bound for |C_j|
    double velocityBandwidthHz;           ///< alpha-beta observer bandwidth
    double antiWindup;                    ///< 1 = freeze adaptation while saturated outward
    double mode;                          ///< 0 = the paper's law, 1 = extended (below)
    double integralGainPerS2;             ///< sigma_i: weight of the error integral in s
    double integralLimitDegPerS;          ///< bound on |sigma_i * I|
    double faPhaseLeadS;                  ///< L: Z(t - L) in the Fourier adaptation
    double faMaxFrequencyHz;              ///< harmonics above this are left out (mode 1; 0 = all)
    double valveLeadTimeS;  ///< tau of the valve lead on the command (mode 1; 0 = off)
    double valveLeadRatio;  ///< N of the valve lead: its high-frequency gain
};

class AstfcController final : public TunableController<AstfcParams> {
public:
    static constexpr int kMaxHarmonics = 20;
    static constexpr int kMaxTerms = 2 * kMaxHarmonics + 1;
    using Basis = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxTerms, 1>;  // never on the heap

    AstfcController();

    /// The parameter table (names, units, ranges, meanings). Any thread.
    static const ParameterTable<AstfcParams>& parameterTable();

    std::string_view kind() const noexcept override { return "ASTFC"; }
    void configure(const ControllerContext& context) override;
    void reset() noexcept override;
    double update(const ControlInput& input) noexcept override;
    /// Puts the hold into the constant Fourier weight: f_hat = -b_m * controlBar.
    void presetOutput(double controlBar) noexcept override;
    const ControllerDiagnostics& diagnostics() const noexcept override { return m_diag; }

    /// Learnt Fourier weights W (size 2n+1). Off the loop or from the control thread.
    const Basis& faWeights() const noexcept { return m_weights; }
    /// Learnt fuzzy consequents C. Off the loop or from the control thread.
    const FuzzySurface13::Vector& fuzzyConsequents() const noexcept { return m_consequents; }

private:
    void fillBasis(double timeS, double dtS) noexcept;

    ControllerContext m_context;
    VelocityEstimator m_velocity;
    bool m_velocityInitialised = false;
    ValveLead m_valveLead;
    int m_terms = 1;  ///< 2n+1 for the harmonics in use (fa_harmonics, capped in frequency)
    double m_omega = 0.0;
    double m_basePeriod = 1.0;
    Basis m_basis;
    Basis m_learningBasis;  ///< Z(t - L), what the adaptation correlates with s
    Basis m_weights;
    Basis m_leadCos;  ///< cos(k*w*L) per harmonic k (index k)
    Basis m_leadSin;  ///< sin(k*w*L)
    // First harmonic advanced by rotation between consecutive ticks (one sin/cos per 1000).
    double m_basisTimeS = 0.0;
    double m_cos1 = 1.0;
    double m_sin1 = 0.0;
    double m_stepCos = 1.0;
    double m_stepSin = 0.0;
    int m_ticksSinceSync = -1;  ///< -1: the next tick computes sin/cos afresh
    double m_errorIntegralDegS = 0.0;
    FuzzySurface13::Vector m_consequents{};
    ControllerDiagnostics m_diag;
};

}  // namespace softcpm
