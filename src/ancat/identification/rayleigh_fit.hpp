#pragma once
/// \file
/// Rayleigh damping from identified modes (methods.md §4.2): the ζ_j of modes at ω_j = 2πf_j are
/// fitted by ζ(ω) = α/(2ω) + βω/2 in weighted least squares with α, β ≥ 0 (the constrained optimum
/// is the best of the unconstrained fit and the two one-coefficient fits, the problem being convex
/// in two unknowns), with 95 % confidence intervals from the residual variance and Student's t
/// (Draper & Smith, Applied Regression Analysis, 3rd ed., §2.6): half-width
/// t_{0.975, m−p}·√(s²·[(AᵀWA)⁻¹]_kk), s² = Σ w_j r_j²/(m − p), p the free coefficients. With as
/// many modes as free coefficients (m = p) the fit is exact and no interval can be given.

#include <optional>
#include <vector>

#include "ancat/damping/rayleigh_coefficients.hpp"

namespace ancat::identification {

/// A fitted α, β.
struct RayleighFit {
  double alpha_per_s = 0.0;          ///< α (1/s)
  double beta_s = 0.0;               ///< β (s)
  std::optional<double> alpha_ci95;  ///< half-width of α's 95 % interval (1/s), if estimable
  std::optional<double> beta_ci95;   ///< half-width of β's 95 % interval (s), if estimable
  bool alpha_at_bound = false;       ///< α held at 0 by the constraint
  bool beta_at_bound = false;        ///< β held at 0 by the constraint
  double residual_rms = 0.0;         ///< √(Σ w r²/Σ w) of ζ
  int modes = 0;                     ///< modes used (m)
};

/// Fits α, β to (f_j, ζ_j) with weights w_j > 0 (empty: all 1). Needs at least one mode; throws
/// std::invalid_argument on mismatched sizes or f ≤ 0.
RayleighFit fit_rayleigh(const std::vector<double>& frequency_hz, const std::vector<double>& damping_ratio,
                         const std::vector<double>& weights = {});

/// ζ(f) = α/(4πf) + πβf of Rayleigh damping at f (Hz): damping's one formula.
using damping::rayleigh_damping_ratio;

}  // namespace ancat::identification
