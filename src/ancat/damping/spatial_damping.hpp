#pragma once
/// \file
/// Spatially distributed Rayleigh damping (the seed paper's method, its Fig. 8): every element
/// node gets α, β from its wire's profile at its normalised span position η — contact-wire nodes
/// between the adjacent steady arms, messenger and stitch nodes between the adjacent supports (the
/// same x here), η scaled to each span's own length (seed Eq. 14) — and C_e = D_α·M_e + D_β·K_e,
/// K_e at the static state, with the rows of each node scaled by its own α, β. Droppers take the
/// values of the wire at each of their ends; steady arms, clamps and support springs those of the
/// node they act on (a contact-wire or messenger node). The assembled C is not symmetric; the
/// option `symmetric_part` uses (C + Cᵀ)/2 instead, which keeps the symmetric solvers.

#include <vector>

#include "ancat/damping/damping_profile.hpp"
#include "ancat/damping/damping_model.hpp"

namespace ancat::damping {

/// Element-wise damping from a DampingProfile.
class SpatialDamping final : public DampingModel {
 public:
  /// `support_x` the support positions (m, ascending, N + 1 for N spans).
  SpatialDamping(DampingProfile profile, std::vector<double> support_x, bool symmetric_part = false);
  void assemble(const assembly::System& system, const VectorX& q_static,
                linalg::SparseMatrix& C) const override;
  /// η of track position x (m): (x − x_k)/(x_{k+1} − x_k) in the span holding x.
  double eta(double x) const;
  /// α, β of mesh node `node` (its wire's profile at η of its design x).
  assembly::NodeDamping node_damping(const mesh::Mesh& mesh, Index node) const;
  /// The profile.
  DampingProfile profile() const override { return profile_; }

 private:
  DampingProfile profile_;
  std::vector<double> support_x_;
  bool symmetric_part_;
};

/// Wire of a mesh node's wire id (mesh::WireId).
Wire wire_of_node(const mesh::Mesh& mesh, Index node);

}  // namespace ancat::damping
