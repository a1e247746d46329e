#pragma once
/// \file
/// The assembled structure. The sparsity pattern and each element set's scatter map are built
/// once; residual, tangent, mass and the integrators' combination c_K·K + c_M·M then cost one pass
/// over the element sets (Chrono's K/R/M-with-factors idea), which name no element kind
/// (element_set.hpp). Fixed DOFs are eliminated in place: their rows and columns are
/// dropped from the pattern, their diagonal is 1 in stiffness-type matrices and their residual is 0.

#include <memory>
#include <vector>

#include "ancat/assembly/element_set.hpp"
#include "ancat/core/types.hpp"
#include "ancat/linalg/sparse_matrix.hpp"
#include "ancat/mesh/dof_map.hpp"
#include "ancat/mesh/mesh.hpp"

namespace ancat::assembly {

/// Global residual, tangent and mass of a mesh under a DOF numbering.
class System {
 public:
  /// Builds DOF lists, the pattern and the scatter maps. Keeps a copy of the mesh.
  System(mesh::Mesh mesh, mesh::DofMap dofs);
  /// The same system under new DOF indices (DOF i becomes `new_index[i]`, a permutation): entry for
  /// entry what System(mesh(), dofs().renumbered(new_index)) builds, with its parameters as they are
  /// now, its pattern, scatter maps, mass and loads permuted instead of assembled anew.
  System renumbered(const std::vector<Index>& new_index) const;

  /// Number of global DOFs (fixed ones included).
  Index dof_count() const { return dofs_.dof_count(); }
  /// The mesh and numbering this system was built from.
  const mesh::Mesh& mesh() const { return mesh_; }
  /// The DOF numbering.
  const mesh::DofMap& dofs() const { return dofs_; }
  /// Initial DOF vector (node reference coordinates).
  VectorX initial_coordinates() const { return mesh::initial_coordinates(mesh_, dofs_); }

  /// 1 for fixed DOFs, 0 for free ones.
  const std::vector<char>& fixed_mask() const { return fixed_; }
  /// Indices of the free DOFs, ascending.
  std::vector<Index> free_dofs() const;

  /// External loads that act in full (tensioning forces), N.
  const VectorX& constant_load() const { return constant_load_; }
  /// External loads scaled by the load factor (gravity, ramped nodal loads), N.
  const VectorX& ramped_load() const { return ramped_load_; }

  /// Internal (elastic and spring) force f_int(q) (N); zero on fixed DOFs.
  void internal_force(const VectorX& q, VectorX& force) const;
  /// Total potential energy (J): strain energy of all elements and springs minus the work of the
  /// external loads at load factor λ (gravity and nodal loads are dead loads) and of `extra_load`.
  double potential_energy(const VectorX& q, double load_factor, const VectorX& extra_load = VectorX()) const;
  /// Residual R = f_int(q) − f_constant − λ·f_ramped − f_extra (N); zero on fixed DOFs. `extra_load`
  /// (N, all DOFs; empty: none) is a further dead load in full, e.g. a test force or the pantographs'
  /// uplift while they are lifted into contact.
  void residual(const VectorX& q, double load_factor, VectorX& residual, const VectorX& extra_load = VectorX()) const;
  /// Residual (with `extra_load` as in residual()) and tangent K = ∂f_int/∂q in one pass; `tangent`
  /// takes pattern() and is overwritten.
  void residual_and_tangent(const VectorX& q, double load_factor, VectorX& residual, linalg::SparseMatrix& tangent,
                            const VectorX& extra_load = VectorX()) const;
  /// Tangent of the droppers alone at q into `matrix` (overwritten, pattern(); no fixed diagonal).
  void cable_tangent(const VectorX& q, linalg::SparseMatrix& matrix) const;
  /// c_K·K(q) + c_M·M into `matrix` (overwritten, pattern()); fixed diagonal = 1.
  void combined_matrix(const VectorX& q, double stiffness_factor, double mass_factor,
                       linalg::SparseMatrix& matrix) const;
  /// Mass matrix M (kg) into `matrix`; fixed rows/columns are zero, including the diagonal.
  void mass_matrix(linalg::SparseMatrix& matrix) const;
  /// Element-wise Rayleigh damping C = Σ_e (D_α,e·M_e + D_β,e·K_e(q)) into `matrix` (pattern(),
  /// overwritten; fixed rows and columns zero): the rows of each element node are scaled by that
  /// node's α and β from `weights` (seed Fig. 8 procedure). Not symmetric when α, β vary between
  /// an element's nodes.
  void weighted_damping(const VectorX& q, const NodeWeights& weights, linalg::SparseMatrix& matrix) const;

  /// Replaces the unstrained length L0 (m) of beam `k`; call refresh_loads() after a batch of changes.
  void set_beam_length(Index k, double unstrained_length);
  /// Replaces the unstrained length L0 (m) of cable (dropper) `k`; call refresh_loads() after.
  void set_cable_length(Index k, double unstrained_length);
  /// Replaces the zero-force reference value of ground spring `k` (m).
  void set_ground_spring_reference(Index k, double reference);
  /// Recomputes gravity loads and the mass matrix after length changes.
  void refresh_loads();

  /// Global DOFs of beam `k` (12: r_A, r'_A, r_B, r'_B).
  const Index* beam_dofs(Index k) const { return &beams_->dofs()[static_cast<std::size_t>(12 * k)]; }
  /// Global DOFs of cable `k` (6: r_A, r_B).
  const Index* cable_dofs(Index k) const { return &cables_->dofs()[static_cast<std::size_t>(6 * k)]; }
  /// Element coordinates of beam `k` gathered from the global vector q.
  elements::AncfBeam::Vector beam_coordinates(Index k, const VectorX& q) const;
  /// Element coordinates of cable `k` gathered from q.
  elements::AxialBar::Vector cable_coordinates(Index k, const VectorX& q) const;
  /// Global DOF of ground spring `k`.
  Index ground_spring_dof(Index k) const { return set(ElementKind::ground_spring).dofs()[static_cast<std::size_t>(k)]; }
  /// The element set of a family.
  const ElementSet& set(ElementKind kind) const;

  /// The sparsity pattern (values zero): all element couplings among free DOFs plus the diagonal.
  const linalg::SparseMatrix& pattern() const { return pattern_; }

 private:
  System(const System& from, const std::vector<Index>& new_index);  // renumbered()
  void accumulate(const VectorX& q, VectorX* force, double stiffness_factor, double mass_factor,
                  linalg::SparseMatrix* matrix) const;
  void build_pattern();
  void build_loads();
  void build_mass();
  void apply_fixed_diagonal(linalg::SparseMatrix& matrix, double value) const;
  void subtract_loads(double load_factor, const VectorX& extra_load, VectorX& residual) const;

  mesh::Mesh mesh_;
  mesh::DofMap dofs_;
  std::vector<char> fixed_;
  std::vector<std::shared_ptr<ElementSet>> sets_;  // in assembly order (make_element_sets)
  const ElementSet* beams_ = nullptr;               // the wires (hot lookups)
  const ElementSet* cables_ = nullptr;              // the droppers
  std::vector<int> diagonal_position_;
  linalg::SparseMatrix pattern_;
  std::vector<double> mass_values_;  // M on pattern_, fixed rows/columns zero
  VectorX constant_load_;
  VectorX ramped_load_;
};

}  // namespace ancat::assembly
