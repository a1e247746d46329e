#pragma once
/// \file
/// The element families of a mesh as traits for the generic ElementSet (element_sets.cpp). Each
/// names its list in mesh::Mesh, its DOFs and nodes, and the element functions it has; a family
/// without stiffness (lumped masses) or mass and gravity (springs) leaves them out.
///   kind, size (DOFs per element), nodes (per element), items(mesh), append_dofs, node(item, slot),
///   slot_of(local DOF), force_and_tangent / force, mass, gravity, energy (each optional).

#include <Eigen/Core>

#include "ancat/assembly/element_set.hpp"

namespace ancat::assembly::kinds {

/// ANCF beams (wires): r_A, r'_A, r_B, r'_B.
struct Beams {
  static constexpr ElementKind kind = ElementKind::beam;  ///< family
  static constexpr int size = 12;                         ///< DOFs per element
  static constexpr int nodes = 2;                         ///< nodes per element
  using Vector = Eigen::Matrix<double, size, 1>;          ///< element vector
  using Matrix = Eigen::Matrix<double, size, size>;       ///< element matrix
  /// The mesh's list.
  static const auto& items(const mesh::Mesh& mesh) { return mesh.beams; }
  /// Appends the element's global DOFs.
  static void append_dofs(const mesh::DofMap& dofs, const mesh::Placed<elements::AncfBeam, 2>& item,
                          std::vector<Index>& out) {
    for (const Index node : item.nodes)
      for (int c = 0; c < 6; ++c) out.push_back(dofs.dof(node, c));
  }
  /// Mesh node of a slot.
  static Index node(const mesh::Placed<elements::AncfBeam, 2>& item, int slot) {
    return item.nodes[static_cast<std::size_t>(slot)];
  }
  /// Node slot of a local DOF.
  static int slot_of(int local) { return local < 6 ? 0 : 1; }
  /// f_int (N).
  static Vector force(const mesh::Placed<elements::AncfBeam, 2>& item, const Vector& e) {
    return item.element.internal_force(e);
  }
  /// f_int and K in one pass.
  static void force_and_tangent(const mesh::Placed<elements::AncfBeam, 2>& item, const Vector& e, Vector& f,
                                Matrix& k) {
    item.element.internal_force_and_tangent(e, f, k);
  }
  /// M (kg).
  static Matrix mass(const mesh::Placed<elements::AncfBeam, 2>& item) { return item.element.mass(); }
  /// Gravity load (N).
  static Vector gravity(const mesh::Placed<elements::AncfBeam, 2>& item, const Vec3& g) {
    return item.element.gravity_force(g);
  }
  /// Strain energy (J).
  static double energy(const mesh::Placed<elements::AncfBeam, 2>& item, const Vector& e) {
    return item.element.strain_energy(e);
  }
};

/// Two-node axial bars (droppers: tension-only cables; steady arms: trusses), r_A, r_B.
template <class Element, ElementKind Kind, auto List>
struct Bars {
  static constexpr ElementKind kind = Kind;          ///< family
  static constexpr int size = 6;                     ///< DOFs per element
  static constexpr int nodes = 2;                    ///< nodes per element
  using Item = mesh::Placed<Element, 2>;             ///< placed element
  using Vector = Eigen::Matrix<double, size, 1>;     ///< element vector
  using Matrix = Eigen::Matrix<double, size, size>;  ///< element matrix
  /// The mesh's list.
  static const auto& items(const mesh::Mesh& mesh) { return mesh.*List; }
  /// Appends the element's global DOFs.
  static void append_dofs(const mesh::DofMap& dofs, const Item& item, std::vector<Index>& out) {
    for (const Index node : item.nodes)
      for (int c = 0; c < 3; ++c) out.push_back(dofs.dof(node, c));
  }
  /// Mesh node of a slot.
  static Index node(const Item& item, int slot) { return item.nodes[static_cast<std::size_t>(slot)]; }
  /// Node slot of a local DOF.
  static int slot_of(int local) { return local < 3 ? 0 : 1; }
  /// f_int (N).
  static Vector force(const Item& item, const Vector& e) { return item.element.internal_force(e); }
  /// f_int and K.
  static void force_and_tangent(const Item& item, const Vector& e, Vector& f, Matrix& k) {
    f = item.element.internal_force(e);
    k = item.element.tangent(e);
  }
  /// M (kg).
  static Matrix mass(const Item& item) { return item.element.mass(); }
  /// Gravity load (N).
  static Vector gravity(const Item& item, const Vec3& g) { return item.element.gravity_force(g); }
  /// Strain energy ½·EA·ε²·L0 (J), with the slack stiffness r·EA of a slack cable.
  static double energy(const Item& item, const Vector& e) {
    const double force = item.element.axial_force(e);
    const double stiffness = force != 0.0 ? force / item.element.strain(e) : 0.0;
    const double strain = item.element.strain(e);
    return 0.5 * stiffness * strain * strain * item.element.unstrained_length();
  }
};

/// Droppers.
using Cables = Bars<elements::TensionOnlyCable, ElementKind::cable, &mesh::Mesh::cables>;
/// Steady arms.
using Trusses = Bars<elements::Truss, ElementKind::truss, &mesh::Mesh::trusses>;

/// Lumped masses (clamps, claws) on a node's x, y, z.
struct LumpedMasses {
  static constexpr ElementKind kind = ElementKind::lumped_mass;  ///< family
  static constexpr int size = 3;                                 ///< DOFs per element
  static constexpr int nodes = 1;                                ///< nodes per element
  using Item = mesh::Placed<elements::LumpedMass, 1>;            ///< placed element
  using Vector = Eigen::Matrix<double, size, 1>;                 ///< element vector
  using Matrix = Eigen::Matrix<double, size, size>;              ///< element matrix
  /// The mesh's list.
  static const auto& items(const mesh::Mesh& mesh) { return mesh.masses; }
  /// Appends the element's global DOFs.
  static void append_dofs(const mesh::DofMap& dofs, const Item& item, std::vector<Index>& out) {
    for (int c = 0; c < 3; ++c) out.push_back(dofs.dof(item.nodes[0], c));
  }
  /// Mesh node of the slot.
  static Index node(const Item& item, int /*slot*/) { return item.nodes[0]; }
  /// Node slot of a local DOF.
  static int slot_of(int /*local*/) { return 0; }
  /// M = m·I (kg).
  static Matrix mass(const Item& item) { return item.element.mass_matrix(); }
  /// Gravity load m·g (N).
  static Vector gravity(const Item& item, const Vec3& g) { return item.element.gravity_force(g); }
};

/// Linear springs from a DOF to ground (elastic supports).
struct GroundSprings {
  static constexpr ElementKind kind = ElementKind::ground_spring;  ///< family
  static constexpr int size = 1;                                   ///< DOFs per element
  static constexpr int nodes = 1;                                  ///< nodes per element
  using Vector = Eigen::Matrix<double, 1, 1>;                      ///< element vector
  using Matrix = Eigen::Matrix<double, 1, 1>;                      ///< element matrix
  /// The mesh's list.
  static const auto& items(const mesh::Mesh& mesh) { return mesh.ground_springs; }
  /// Appends the sprung DOF.
  static void append_dofs(const mesh::DofMap& dofs, const mesh::GroundSpringAt& item, std::vector<Index>& out) {
    out.push_back(dofs.dof(item.dof));
  }
  /// Mesh node of the sprung DOF.
  static Index node(const mesh::GroundSpringAt& item, int /*slot*/) { return item.dof.node; }
  /// Node slot of a local DOF.
  static int slot_of(int /*local*/) { return 0; }
  /// f = k·(q − q_ref) (N).
  static Vector force(const mesh::GroundSpringAt& item, const Vector& e) {
    return Vector(item.spring.internal_force(e(0)));
  }
  /// f and k.
  static void force_and_tangent(const mesh::GroundSpringAt& item, const Vector& e, Vector& f, Matrix& k) {
    f = force(item, e);
    k(0, 0) = item.spring.tangent();
  }
  /// ½·k·(q − q_ref)² (J).
  static double energy(const mesh::GroundSpringAt& item, const Vector& e) {
    const double stretch = e(0) - item.spring.reference;
    return 0.5 * item.spring.stiffness * stretch * stretch;
  }
};

/// Linear springs between two DOFs.
struct CoupledSprings {
  static constexpr ElementKind kind = ElementKind::coupled_spring;  ///< family
  static constexpr int size = 2;                                    ///< DOFs per element
  static constexpr int nodes = 2;                                   ///< nodes per element
  using Vector = Eigen::Matrix<double, 2, 1>;                       ///< element vector
  using Matrix = Eigen::Matrix<double, 2, 2>;                       ///< element matrix
  /// The mesh's list.
  static const auto& items(const mesh::Mesh& mesh) { return mesh.coupled_springs; }
  /// Appends q_i, q_j.
  static void append_dofs(const mesh::DofMap& dofs, const mesh::CoupledSpringAt& item, std::vector<Index>& out) {
    out.push_back(dofs.dof(item.first));
    out.push_back(dofs.dof(item.second));
  }
  /// Mesh node of q_i (slot 0) or q_j (slot 1).
  static Index node(const mesh::CoupledSpringAt& item, int slot) {
    return slot == 0 ? item.first.node : item.second.node;
  }
  /// Node slot of a local DOF.
  static int slot_of(int local) { return local; }
  /// f = k·(q_i − q_j − offset)·[1, −1] (N).
  static Vector force(const mesh::CoupledSpringAt& item, const Vector& e) {
    return item.spring.internal_force(e(0), e(1));
  }
  /// f and K.
  static void force_and_tangent(const mesh::CoupledSpringAt& item, const Vector& e, Vector& f, Matrix& k) {
    f = force(item, e);
    k = item.spring.tangent();
  }
  /// ½·k·(q_i − q_j − offset)² (J).
  static double energy(const mesh::CoupledSpringAt& item, const Vector& e) {
    const double stretch = e(0) - e(1) - item.spring.offset;
    return 0.5 * item.spring.stiffness * stretch * stretch;
  }
};

}  // namespace ancat::assembly::kinds
