#pragma once
/// \file
/// Static elasticity of the contact wire: uplift under a vertical point force moved along a span
/// (EN 50318 / EN 50119 practice), from the shape-found state with lengths frozen; slack droppers
/// included (each position is a nonlinear static solve, continued from the previous one).

#include <functional>
#include <string>
#include <vector>

#include "ancat/mesh/catenary_mesh.hpp"
#include "ancat/statics/newton_solver.hpp"

namespace ancat::statics {

/// Settings of the elasticity sweep.
struct ElasticityOptions {
  double force_N = 200.0;  ///< upward point force on the contact wire (N)
  double step_m = 0.5;     ///< spacing of the load positions (m)
  NewtonOptions newton;    ///< static solver settings
  std::function<void(double)> progress;  ///< called with the fraction of positions done (may be empty)
};

/// Uplift at one load position.
struct ElasticityPoint {
  double x_m = 0.0;                  ///< load position (m, global)
  double uplift_m = 0.0;             ///< contact-wire uplift under the load (m)
  double elasticity_mm_per_N = 0.0;  ///< uplift / force (mm/N)
  /// Droppers slack (not longer than their unstrained length) under the force here, by their x (m):
  /// a tension-only dropper that the force pushes together carries nothing, so the contact wire is
  /// softer there than a linear model with droppers that also push (docs/validation.md §1).
  std::vector<double> slack_dropper_x_m;
};

/// The elasticity curve of one span.
struct ElasticityResult {
  bool converged = false;               ///< every position solved
  std::string message;                  ///< failure reason, if any
  std::vector<ElasticityPoint> points;  ///< in x order
  double mean_mm_per_N = 0.0;           ///< mean elasticity
  double max_mm_per_N = 0.0;            ///< largest
  double min_mm_per_N = 0.0;            ///< smallest
  double uniformity = 0.0;              ///< (e_max − e_min)/(e_max + e_min)
};

/// Sweeps the force over [x_start, x_end] (m) of the contact wire.
ElasticityResult elasticity_curve(const assembly::System& system, const mesh::CatenaryMesh& catenary,
                                  const VectorX& q0, double x_start, double x_end,
                                  const ElasticityOptions& options = {});

}  // namespace ancat::statics
