#pragma once
/// \file
/// What damping a run simulates, as plain data, and the one function that turns it into a model:
/// constant Rayleigh (α, β), the spatial model of the seed paper (per-point means, smoothing
/// splines along the span) or one sample of its stochastic model (seed §III–IV).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "ancat/damping/damping_model.hpp"
#include "ancat/damping/damping_profile.hpp"
#include "ancat/damping/rayleigh_coefficients.hpp"
#include "ancat/damping/stochastic_damping.hpp"
#include "ancat/model/catenary_spec.hpp"

namespace ancat::damping {

/// The kinds of damping model.
enum class DampingKind {
  constant,   ///< Rayleigh α, β everywhere
  spatial,    ///< α(η), β(η) through the per-point means of the measurements
  stochastic  ///< α(η), β(η) through one sample of the per-point distributions
};

/// "constant", "spatial" or "stochastic".
std::string to_string(DampingKind kind);
/// The kind named `name`; nullopt for another name.
std::optional<DampingKind> damping_kind(const std::string& name);

/// The `[damping]` section: the kind and what it needs.
struct DampingSpec {
  DampingKind kind = DampingKind::constant;  ///< model
  double alpha_per_s = kDefaultAlpha_per_s;  ///< constant: α (1/s)
  double beta_s = kDefaultBeta_s;            ///< constant: β (s)
  DampingMeasurements measurements;          ///< spatial, stochastic: the measured points
  std::optional<double> smoothing_p;         ///< spline smoothing (default: csaps' rule)
  bool symmetric_part = false;               ///< use (C + Cᵀ)/2
  bool pin_supports = true;  ///< the profile passes through the support value at both ends (damping_profile.hpp)
  SplineWeights spline_weights = SplineWeights::stated;  ///< w_i of the spline fit
  CoefficientDistribution distribution = CoefficientDistribution::truncated_normal;  ///< stochastic
  std::uint64_t seed = 1;    ///< stochastic: campaign seed
  std::uint64_t sample = 0;  ///< stochastic: sample index (the same sample as ancat mc's)
};

/// The model of `spec` on `catenary`'s spans. Throws core::ConfigError naming the measurements
/// when they cannot be fitted (two points at one η, a lognormal coefficient with mean 0).
std::shared_ptr<const DampingModel> make_model(const DampingSpec& spec, const model::CatenarySpec& catenary);

}  // namespace ancat::damping
