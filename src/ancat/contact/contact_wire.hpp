#pragma once
/// \file
/// The moving contact point on the contact wire and the penalty law f_c = k_s·δ for δ > 0
/// (seed Eqs. 10–11). The point at track position x is taken at the material point whose design
/// position is x (the wire's axial displacements are millimetres); the wire height there is
/// evaluated with the ANCF shape functions of the element under it, which are C¹ across nodes.

#include <array>
#include <vector>

#include "ancat/assembly/system.hpp"

namespace ancat::contact {

/// Where the contact point is on the wire.
struct WirePoint {
  Index beam = 0;                 ///< beam index in the mesh
  double xi = 0.0;                ///< local coordinate ξ ∈ [0, 1]
  std::array<Index, 4> z_dofs{};  ///< z components of r_A, r'_A, r_B, r'_B
  std::array<double, 4> shape{};  ///< S_1..S_4(ξ) (S_2, S_4 in m)
};

/// Lookup of contact-wire points by track position.
class ContactWire {
 public:
  /// The contact wire given by its nodes (ascending x) and beams (beam k joins nodes k, k + 1).
  ContactWire(const assembly::System& system, std::vector<Index> nodes, std::vector<Index> beams);
  /// The point at track position x (m), clamped to the wire.
  WirePoint locate(double x) const;
  /// Wire height at the point for configuration q (m).
  double height(const WirePoint& point, const VectorX& q) const;
  /// First and last design x of the wire (m).
  double start() const { return x_.front(); }
  /// Last design x (m).
  double end() const { return x_.back(); }

 private:
  const assembly::System& system_;
  std::vector<Index> beams_;
  std::vector<double> x_;
};

/// Penalty contact force k_s·max(δ, 0) (N) for penetration δ (m).
inline double penalty_force(double stiffness, double penetration) {
  return penetration > 0.0 ? stiffness * penetration : 0.0;
}

}  // namespace ancat::contact
