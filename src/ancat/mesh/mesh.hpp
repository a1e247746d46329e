#pragma once
/// \file
/// The discretised structure as plain data: nodes, placed elements, supports, loads. Produced by
/// the mesh generators, consumed by assembly. Elements are stored as their parameter objects
/// together with the node indices they connect (docs/adr/0002-module-order.md).

#include <array>
#include <vector>

#include "ancat/core/types.hpp"
#include "ancat/elements/ancf_beam.hpp"
#include "ancat/elements/axial_bar.hpp"
#include "ancat/elements/point_elements.hpp"

namespace ancat::mesh {

/// Kind of a node: a point (3 position DOFs) or an ANCF node (position and slope, 6 DOFs).
enum class NodeKind { point, ancf };

/// Component of a nodal DOF: position x, y, z, then (ANCF nodes only) slope x', y', z'.
enum class Component : int { x = 0, y = 1, z = 2, slope_x = 3, slope_y = 4, slope_z = 5 };

/// A node with its reference (initial) coordinates.
struct Node {
  NodeKind kind = NodeKind::ancf;  ///< DOF layout
  Vec3 position = Vec3::Zero();    ///< r (m)
  Vec3 slope = Vec3::UnitX();      ///< r' = ∂r/∂x (–), ANCF nodes only
  int wire = 0;                    ///< wire/group id (tie-break of along-track numbering)
  /// −1, or the node whose position DOFs this node shares (a pin joint: same position, own slope;
  /// e.g. a stitch-wire end clamped to the messenger wire).
  Index shares_position_with = -1;
};

/// A DOF addressed by node and component.
struct DofRef {
  Index node = 0;                      ///< node index
  Component component = Component::x;  ///< which coordinate
};

/// An element together with the nodes it connects (in element DOF order).
template <class Element, int NodeCount>
struct Placed {
  Element element;                       ///< element parameters
  std::array<Index, NodeCount> nodes{};  ///< node indices
};

/// A linear spring from a DOF to ground.
struct GroundSpringAt {
  DofRef dof;                     ///< sprung DOF
  elements::GroundSpring spring;  ///< stiffness and reference value
};

/// A linear spring between two DOFs.
struct CoupledSpringAt {
  DofRef first;                    ///< q_i
  DofRef second;                   ///< q_j
  elements::CoupledSpring spring;  ///< stiffness and offset
};

/// A nodal force on one DOF (N). Ramped loads are scaled by the load factor during load
/// stepping; the others (e.g. tensioning-device forces) act in full from the start.
struct NodalLoad {
  DofRef dof;          ///< loaded DOF
  double force = 0.0;  ///< value (N)
  bool ramped = true;  ///< scaled by the load factor
};

/// The discretised structure.
struct Mesh {
  std::vector<Node> nodes;                                    ///< all nodes
  std::vector<Placed<elements::AncfBeam, 2>> beams;           ///< wires (contact, messenger, stitch)
  std::vector<Placed<elements::TensionOnlyCable, 2>> cables;  ///< droppers
  std::vector<Placed<elements::Truss, 2>> trusses;            ///< steady arms
  std::vector<Placed<elements::LumpedMass, 1>> masses;        ///< clamps, claws
  std::vector<GroundSpringAt> ground_springs;                 ///< elastic supports
  std::vector<CoupledSpringAt> coupled_springs;               ///< springs between DOFs
  std::vector<DofRef> fixed;                                  ///< DOFs held at their initial value
  std::vector<NodalLoad> loads;                               ///< nodal forces
  Vec3 gravity = Vec3(0.0, 0.0, -standard_gravity);           ///< gravity (m/s²), ramped

  /// Appends a node and returns its index.
  Index add_node(const Node& node) {
    nodes.push_back(node);
    return static_cast<Index>(nodes.size()) - 1;
  }
};

/// Number of DOFs of a node kind (3 or 6).
inline int dofs_per_node(NodeKind kind) {
  return kind == NodeKind::ancf ? 6 : 3;
}

}  // namespace ancat::mesh
