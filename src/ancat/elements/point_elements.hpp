#pragma once
/// \file
/// Point elements: lumped masses (clamps, claws, steady-arm ends) and linear springs to ground or
/// between two DOFs (elastic supports).

#include <Eigen/Core>

#include "ancat/core/types.hpp"

namespace ancat::elements {

/// Lumped point mass on a node's three position DOFs.
struct LumpedMass {
  static constexpr int dof_count = 3;  ///< x, y, z
  double mass = 0.0;                   ///< m (kg)

  /// Mass matrix m·I3 (kg).
  Eigen::Matrix3d mass_matrix() const { return mass * Eigen::Matrix3d::Identity(); }
  /// Gravity load m·g (N).
  Vec3 gravity_force(const Vec3& gravity) const { return mass * gravity; }
};

/// Linear spring from one DOF to ground: f = k·(q − q_ref).
struct GroundSpring {
  static constexpr int dof_count = 1;  ///< the sprung DOF
  double stiffness = 0.0;              ///< k (N/m)
  double reference = 0.0;              ///< q_ref, the DOF value at zero force (m)

  /// Internal force k·(q − q_ref) (N).
  double internal_force(double q) const { return stiffness * (q - reference); }
  /// Tangent k (N/m).
  double tangent() const { return stiffness; }
};

/// Linear spring between two DOFs: f = k·(q_i − q_j − offset)·[1, −1].
struct CoupledSpring {
  static constexpr int dof_count = 2;  ///< q_i, q_j
  double stiffness = 0.0;              ///< k (N/m)
  double offset = 0.0;                 ///< q_i − q_j at zero force (m)

  /// Internal force on [q_i, q_j] (N).
  Eigen::Vector2d internal_force(double qi, double qj) const {
    const double f = stiffness * (qi - qj - offset);
    return {f, -f};
  }
  /// Tangent k·[1, −1; −1, 1] (N/m).
  Eigen::Matrix2d tangent() const {
    Eigen::Matrix2d k;
    k << stiffness, -stiffness, -stiffness, stiffness;
    return k;
  }
};

}  // namespace ancat::elements
