#pragma once
/// \file
/// Catenary damping models. The integrator sees only the assembled matrix C, so per-element
/// damping (issue #6) plugs in as another DampingModel.

#include "ancat/assembly/system.hpp"

namespace ancat::damping {

/// A damping model: assembles C on the system's pattern.
class DampingModel {
 public:
  virtual ~DampingModel() = default;
  /// C (N·s/m) on system.pattern(), about the static state q_static; fixed rows/columns zero.
  virtual void assemble(const assembly::System& system, const VectorX& q_static,
                        linalg::SparseMatrix& C) const = 0;
};

/// Constant Rayleigh damping C = α·M + β·K, K the tangent at the static state (EN 50318:2018
/// defaults α = 0.0125 s⁻¹, β = 1e-4 s; seed Eq. 1).
class RayleighDamping final : public DampingModel {
 public:
  /// α (1/s), β (s).
  RayleighDamping(double alpha, double beta) : alpha_(alpha), beta_(beta) {}
  void assemble(const assembly::System& system, const VectorX& q_static,
                linalg::SparseMatrix& C) const override;
  /// ζ(f) = α/(4πf) + πβf, the damping ratio implied at frequency f (Hz).
  double damping_ratio(double frequency_hz) const;

 private:
  double alpha_;
  double beta_;
};

}  // namespace ancat::damping
