#pragma once
/// \file
/// Mesh of a tension section (model::CatenarySpec): ANCF contact, messenger and stitch wires with
/// nodes at every dropper, registration and stitch point and uniform subdivision in between;
/// tension-only droppers with clamp masses; steady arms as vertical springs with lumped masses;
/// messenger supports; anchors at the first support and tensioning devices at the last. Node
/// positions are a first guess (design contact-wire heights, parabolic messenger); shape finding
/// turns them into the equilibrium configuration.

#include <cstddef>
#include <vector>

#include "ancat/mesh/mesh.hpp"
#include "ancat/model/catenary_spec.hpp"

namespace ancat::mesh {

/// Wire ids stored in Node::wire.
enum WireId : int { contact_wire = 0, messenger_wire = 1, stitch_wire = 2 };

/// A stitch wire in the mesh.
struct StitchInMesh {
  std::size_t support = 0;   ///< support index it is centred on
  std::vector<Index> nodes;  ///< ascending x; the end nodes share position with messenger nodes
  std::vector<Index> beams;  ///< beam k joins nodes k and k + 1
};

/// A dropper in the mesh.
struct DropperInMesh {
  std::size_t span = 0;                   ///< span index
  std::size_t index = 0;                  ///< dropper index within the span
  double x_m = 0.0;                       ///< global x (m)
  Index cable = 0;                        ///< index into Mesh::cables
  Index lower_node = 0;                   ///< contact-wire node
  Index upper_node = 0;                   ///< messenger or stitch-wire node
  bool from_stitch = false;               ///< hangs from a stitch wire
  double design_height_m = 0.0;           ///< contact-wire design height at the dropper (m)
  double design_stiffness_N_per_m = 0.0;  ///< EA / design length (N/m)
};

/// A support in the mesh.
struct SupportInMesh {
  double x_m = 0.0;                 ///< global x (m)
  Index registration_node = 0;      ///< contact-wire node at the steady arm
  Index registration_spring = 0;    ///< index into Mesh::ground_springs (vertical steady-arm spring)
  Index messenger_node = 0;         ///< messenger-wire node at the support
  Index messenger_spring = -1;      ///< index into Mesh::ground_springs, −1 for a fixed support
  double contact_height_m = 0.0;    ///< design registration height (m)
  double messenger_height_m = 0.0;  ///< design messenger height (m)
};

/// The mesh with the bookkeeping that shape finding and the results need.
struct CatenaryMesh {
  Mesh mesh;                            ///< nodes and elements
  std::vector<Index> contact_nodes;     ///< ascending x
  std::vector<Index> contact_beams;     ///< beam k joins contact_nodes[k], [k + 1]
  std::vector<Index> messenger_nodes;   ///< ascending x
  std::vector<Index> messenger_beams;   ///< beam k joins messenger_nodes[k], [k + 1]
  std::vector<StitchInMesh> stitches;   ///< stitch wires
  std::vector<DropperInMesh> droppers;  ///< span by span, ascending x
  std::vector<SupportInMesh> supports;  ///< N + 1 supports
  double contact_stretch = 1.0;         ///< λ of the contact wire at its design tension
  double messenger_stretch = 1.0;       ///< λ of the messenger wire
  double stitch_stretch = 1.0;          ///< λ of the stitch wire
};

/// Contact-wire node positions (m): the breakpoints `keys` (supports, droppers; any order,
/// duplicates allowed) subdivided evenly at `mesh.contact_element_length_m` inside
/// `mesh.contact_fine_range_m` and at `mesh.element_length_m` outside it (ascending). Each end of
/// the range gets a node, moved outward by less than an element where a breakpoint lies within half
/// an element of it: no element is shorter than half the finer length (unless two breakpoints are),
/// and the fine elements cover at least the range given.
std::vector<double> subdivide_contact_wire(std::vector<double> keys, const model::MeshSpec& mesh);

/// Builds the mesh; the spec must have passed model::validate().
CatenaryMesh discretize_catenary(const model::CatenarySpec& spec);

/// Size of the mesh that discretize_catenary() builds, bounded from above from the spec alone
/// (no allocation, so a mistyped element length costs nothing; issue #15 item 4).
struct MeshSize {
  double nodes = 0.0;     ///< nodes (all ANCF)
  double elements = 0.0;  ///< beams, dropper cables and steady arms
  double dofs = 0.0;      ///< 6 per node (before fixed DOFs are removed)
};

/// The upper bound of `spec`'s mesh size (the spec must have passed model::validate()).
MeshSize estimate_mesh_size(const model::CatenarySpec& spec);

/// Uniform subdivision of the sorted breakpoints `keys` into pieces no longer than `target` (m).
std::vector<double> subdivide(const std::vector<double>& keys, double target);

}  // namespace ancat::mesh
