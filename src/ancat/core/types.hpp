#pragma once
/// \file
/// Small vector types and index conventions shared by all modules. SI units throughout; frame:
/// x along the track, y lateral, z vertical up.

#include <Eigen/Core>

namespace ancat {

/// Index type of DOFs, nodes and matrix entries (Eigen's signed index).
using Index = Eigen::Index;
/// 3D vector (m, N, m/s, ... by context).
using Vec3 = Eigen::Vector3d;
/// Dynamically sized vector (global DOF vectors).
using VectorX = Eigen::VectorXd;

/// Largest absolute entry of v (the ∞-norm); 0 for an empty vector (units of v).
inline double infinity_norm(const VectorX& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; }

/// Standard gravity (m/s²), ISO 80000-3.
inline constexpr double standard_gravity = 9.80665;

}  // namespace ancat
