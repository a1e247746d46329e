#pragma once
/// \file
/// The damping model interface. The integrator sees only the assembled matrix C, so constant
/// Rayleigh, spatially distributed and stochastic damping (issue #6) are models of one kind.

#include "ancat/assembly/system.hpp"
#include "ancat/damping/damping_profile.hpp"

namespace ancat::damping {

/// A damping model: assembles C on the system's pattern and states the α(η), β(η) it applies.
class DampingModel {
 public:
  virtual ~DampingModel() = default;
  /// C (N·s/m) on system.pattern(), about the static state q_static; fixed rows/columns zero.
  virtual void assemble(const assembly::System& system, const VectorX& q_static,
                        linalg::SparseMatrix& C) const = 0;
  /// The α(η), β(η) of each wire that the model applies (constant for Rayleigh damping).
  virtual DampingProfile profile() const = 0;
};

}  // namespace ancat::damping
