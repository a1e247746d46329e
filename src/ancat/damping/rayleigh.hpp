#pragma once
/// \file
/// Constant Rayleigh damping of the whole catenary.

#include "ancat/damping/damping_model.hpp"
#include "ancat/damping/rayleigh_coefficients.hpp"

namespace ancat::damping {

/// Constant Rayleigh damping C = α·M + β·K, K the tangent at the static state (EN 50318:2018
/// defaults kDefaultAlpha_per_s, kDefaultBeta_s; seed Eq. 1).
class RayleighDamping final : public DampingModel {
 public:
  /// α (1/s), β (s).
  RayleighDamping(double alpha, double beta) : alpha_(alpha), beta_(beta) {}
  void assemble(const assembly::System& system, const VectorX& q_static,
                linalg::SparseMatrix& C) const override;
  /// The same α, β on every wire.
  DampingProfile profile() const override;

 private:
  double alpha_;
  double beta_;
};

}  // namespace ancat::damping
