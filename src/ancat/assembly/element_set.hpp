#pragma once
/// \file
/// One contract for every element family of a mesh (Chrono's K/R/M-with-factors idea): a set knows
/// its elements' global DOFs and scatter map and adds their force, stiffness, mass, gravity, strain
/// energy and node-weighted damping to global arrays. assembly::System iterates a list of sets and
/// names no element kind; a new kind is a traits struct in element_kinds.hpp and one line in
/// make_element_sets() (element_sets.cpp).

#include <functional>
#include <memory>
#include <vector>

#include "ancat/core/types.hpp"
#include "ancat/mesh/dof_map.hpp"
#include "ancat/mesh/mesh.hpp"

namespace ancat::assembly {

/// Element families of a mesh, for per-element data.
enum class ElementKind { beam, cable, truss, lumped_mass, ground_spring, coupled_spring };

/// Rayleigh coefficients at one element node: α (1/s) scales the node's rows of M_e, β (s) of K_e.
struct NodeDamping {
  double alpha = 0.0;  ///< α (1/s)
  double beta = 0.0;   ///< β (s)
};

/// One node of one element, as a damping weight function sees it.
struct ElementNode {
  ElementKind kind = ElementKind::beam;  ///< family
  Index element = 0;                     ///< index in its family's list of the mesh
  int slot = 0;                          ///< node slot in the element (0 = first node)
  Index node = 0;                        ///< mesh node index
};

/// α, β of an element node (seed Fig. 8 procedure: each node's rows of M_e and K_e are scaled).
using NodeWeights = std::function<NodeDamping(const ElementNode&)>;

/// The elements of one family of a mesh, with their place in the global arrays.
class ElementSet {
 public:
  virtual ~ElementSet() = default;
  /// The family.
  virtual ElementKind kind() const = 0;
  /// DOFs per element.
  virtual int local_size() const = 0;
  /// True if the family carries mass (and gravity).
  virtual bool has_mass() const = 0;
  /// Number of elements.
  Index count() const { return static_cast<Index>(dofs_.size()) / local_size(); }
  /// Global DOFs, local_size() per element in element order.
  const std::vector<Index>& dofs() const { return dofs_; }
  /// Value-array positions per element, local (row, col) pairs column-major; −1 for fixed DOFs.
  const std::vector<int>& scatter_map() const { return map_; }
  /// Sets the scatter map (System, once its pattern is built).
  void set_scatter_map(std::vector<int> map) { map_ = std::move(map); }

  /// force += f_int(q) (if force) and values += stiffness_factor·K(q) (if values and the factor ≠ 0).
  virtual void add_force_and_stiffness(const mesh::Mesh& mesh, const VectorX& q, VectorX* force,
                                       double stiffness_factor, double* values) const = 0;
  /// values += M (kg) on the pattern.
  virtual void add_mass(const mesh::Mesh& mesh, double* values) const = 0;
  /// load += the gravity load (N) for gravity g (m/s²).
  virtual void add_gravity(const mesh::Mesh& mesh, const Vec3& gravity, VectorX& load) const = 0;
  /// Strain energy of the set (J) at q.
  virtual double strain_energy(const mesh::Mesh& mesh, const VectorX& q) const = 0;
  /// values += Σ_e (D_α,e·M_e + D_β,e·K_e(q)), the rows of each element node scaled by its weights.
  virtual void add_weighted_damping(const mesh::Mesh& mesh, const VectorX& q, const NodeWeights& weights,
                                    double* values) const = 0;

 protected:
  std::vector<Index> dofs_;  ///< see dofs()
  std::vector<int> map_;     ///< see scatter_map()
};

/// The sets of a mesh under a numbering, in assembly order (element_sets.cpp).
std::vector<std::shared_ptr<ElementSet>> make_element_sets(const mesh::Mesh& mesh, const mesh::DofMap& dofs);

}  // namespace ancat::assembly
