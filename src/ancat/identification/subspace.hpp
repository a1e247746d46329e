#pragma once
/// \file
/// Output-only subspace identification of modal parameters (methods.md §4.1): covariance-driven
/// stochastic subspace identification, Cov-SSI (Peeters & De Roeck, Mech. Syst. Signal Process. 13,
/// 1999; Rainieri & Fabbrocino, Operational Modal Analysis of Civil Engineering Structures, 2014,
/// §4.5), and, for records of a free decay, the same realisation from the block Hankel matrix of
/// the samples themselves (the Eigensystem Realisation Algorithm, Juang & Pappa, J. Guid. Control
/// Dyn. 8, 1985; Cov-SSI is ERA on output covariances, "NExT-ERA").
///
/// Data: one or several records (passages or segments) of l channels sampled at f_s, pooled.
///   covariance: R_k = Σ_records Σ_t y_{t+k} y_tᵀ / Σ_records (N_r − k), k = 1 … 2i − 1 (the unbiased
///               estimate, right for a stationary response), block Toeplitz T_{1|i}: block (p, q) =
///               R_{i+p−q} (p, q = 1 … i);
///   covariance_decay: the same with R_k = Σ Σ_t y_{t+k} y_tᵀ / Σ N_r. For a free decay that dies
///               out within the record, Σ_t y_{t+k} y_tᵀ = C A^k Σ_t x_t x_tᵀ Cᵀ holds exactly, so the
///               poles are the structure's; the unbiased 1/(N − k) would multiply R_k by ≈ e^{k/N}
///               and bias every decay rate by −1/T (ζ by −1/(ωT), T the record length);
///   free_decay: block Hankel H: block (p, q) = y_{p+q−2} of each record, records side by side
///               (exact for a free decay of any length, with no stationarity assumption).
/// Then T = U S Vᵀ (SVD) and, for each model order n, O = U₁ S₁^{1/2} (first n singular triplets),
/// C = the first l rows of O, A = (O↑)⁺ O↓ (shift invariance, least squares), A = Ψ Λ Ψ⁻¹, and per
/// complex pole μ: λ = ln(μ)·f_s, f = |λ|/2π, ζ = −Re λ/|λ|, mode shape φ = C ψ.

#include <complex>
#include <limits>
#include <vector>

#include <Eigen/Dense>

namespace ancat::identification {

/// Which data matrix is factorised.
enum class SubspaceMethod {
  covariance,        ///< Cov-SSI, R_k = Σ/Σ(N_r − k): unbiased for a stationary (ambient) response
  covariance_decay,  ///< Cov-SSI, R_k = Σ/ΣN_r: exact poles for records of complete free decays
  free_decay         ///< ERA: block Hankel of the samples (free vibration of any length)
};

/// Settings of the identification.
struct SubspaceSettings {
  SubspaceMethod method = SubspaceMethod::covariance;  ///< data matrix
  int block_rows = 0;             ///< i (block rows); 0: max(⌈f_s/(2 f_min)⌉, ⌈max_order/l⌉ + 1)
  double min_frequency_hz = 0.5;  ///< lowest frequency of interest (for the default i)
  int min_order = 2;              ///< first model order n
  int max_order = 40;             ///< last model order (≤ l·i)
  int order_step = 2;             ///< order increment
  /// Bound on the data matrix and its SVD (bytes): above it identify_poles refuses before
  /// building them (a block_rows or record too large for the machine). Default: none.
  double memory_limit_bytes = std::numeric_limits<double>::infinity();
};

/// One pole of one model order (one of each complex-conjugate pair).
struct Pole {
  int order = 0;               ///< model order n
  double frequency_hz = 0.0;   ///< f = |λ|/2π (Hz)
  double damping_ratio = 0.0;  ///< ζ = −Re λ/|λ| (may be negative for a spurious pole)
  Eigen::VectorXcd shape;      ///< φ = C ψ, scaled to unit largest component
};

/// Poles of all orders and the singular values of the data matrix.
struct SubspaceResult {
  std::vector<Pole> poles;              ///< by order, then frequency
  std::vector<double> singular_values;  ///< of T (or H), descending
  int block_rows = 0;                   ///< i used
  int channels = 0;                     ///< l
  double sample_rate_hz = 0.0;          ///< f_s
};

/// One record: rows are channels (l), columns are samples at f_s.
using Record = Eigen::MatrixXd;

/// Identifies the poles of `records` (each l × N, the same l; at least one) sampled at
/// `sample_rate_hz`. Throws std::invalid_argument if the records are too short for the block rows
/// or the orders exceed l·i.
SubspaceResult identify_poles(const std::vector<Record>& records, double sample_rate_hz,
                              const SubspaceSettings& settings);

/// Modal assurance criterion |φ₁ᴴφ₂|²/((φ₁ᴴφ₁)(φ₂ᴴφ₂)) ∈ [0, 1] (Allemang & Brown, 1982).
double modal_assurance(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b);

}  // namespace ancat::identification
