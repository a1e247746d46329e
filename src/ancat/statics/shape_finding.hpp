#pragma once
/// \file
/// Shape finding: static equilibrium under gravity together with design conditions, with
/// unstrained lengths and support settings as unknowns (seed paper Eqs. 7–8; methods.md §1.9).
/// Newton on the augmented system [K, ∂R/∂p; ∂g/∂q, ∂g/∂p]·[Δq; Δp] = −[R; g], solved by sparse LU.

#include <string>
#include <vector>

#include "ancat/assembly/system.hpp"
#include "ancat/mesh/mesh.hpp"

namespace ancat::statics {

/// A design unknown: a parameter of one element of the system.
struct DesignUnknown {
  /// Which parameter.
  enum class Kind {
    beam_length,       ///< L0 of beam `element` (m)
    cable_length,      ///< L0 of cable `element` (m)
    spring_reference,  ///< zero-force value of ground spring `element` (m)
  };
  Kind kind = Kind::beam_length;  ///< parameter kind
  Index element = 0;              ///< element index in its set
};

/// A design condition g = 0.
struct DesignCondition {
  /// Which condition.
  enum class Kind {
    dof_value,         ///< q(dof) = target (m)
    beam_axial_force,  ///< axial force of beam `element` at ξ = `xi` equals target (N)
  };
  Kind kind = Kind::dof_value;  ///< condition kind
  mesh::DofRef dof;             ///< for dof_value
  Index element = 0;            ///< for beam_axial_force
  double xi = 0.5;              ///< for beam_axial_force
  double target = 0.0;          ///< design value (m or N)
};

/// Unknowns and as many conditions.
struct ShapeProblem {
  std::vector<DesignUnknown> unknowns;      ///< p
  std::vector<DesignCondition> conditions;  ///< g(q, p) = 0, same count
};

/// Settings of shape finding.
struct ShapeOptions {
  double force_tolerance = 1e-9;    ///< ‖R‖∞ ≤ tol·reference force (N/N), or the round-off floor
  double reference_force = 1.0;     ///< e.g. the largest wire tension (N)
  double length_tolerance = 1e-10;  ///< |q − target| for dof conditions (m)
  int max_iterations = 40;          ///< Newton iterations
};

/// One Newton iteration.
struct ShapeIterate {
  int iteration = 0;                ///< 1-based
  double force_residual = 0.0;      ///< ‖R‖∞ (N)
  double condition_residual = 0.0;  ///< largest |g| of dof conditions (m)
  double step_length = 1.0;         ///< line-search factor
};

/// Result of shape finding; on success the system holds the found parameters.
struct ShapeResult {
  bool converged = false;                 ///< tolerances met
  std::string message;                    ///< summary or reason of failure
  VectorX q;                              ///< configuration
  std::vector<double> unknowns;           ///< final p
  int iterations = 0;                     ///< Newton iterations
  double force_residual = 0.0;            ///< final ‖R‖∞ (N)
  double force_tolerance = 0.0;           ///< tolerance used (N)
  double condition_residual = 0.0;        ///< final largest |g| of dof conditions (m)
  double force_condition_residual = 0.0;  ///< final largest |g| of force conditions (N)
  std::vector<ShapeIterate> history;      ///< every iteration
};

/// Solves the shape-finding problem from `q_guess`; updates the system's element parameters.
ShapeResult find_shape(assembly::System& system, const ShapeProblem& problem, const VectorX& q_guess,
                       const ShapeOptions& options = {});

}  // namespace ancat::statics
