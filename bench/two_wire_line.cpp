#include "two_wire_line.hpp"

#include <cmath>

#include "ancat/mesh/wire_mesh.hpp"

namespace ancat::bench {

mesh::Mesh two_wire_line(double length_m, double element_length_m, double dropper_spacing_m) {
  mesh::Mesh mesh;
  const int elements = static_cast<int>(std::lround(length_m / element_length_m));
  const double heights[2] = {5.3, 6.5};  // contact, messenger (m)
  const elements::AncfBeamSection sections[2] = {{1.5e7, 195.0, 1.35}, {1.164e7, 131.7, 1.07}};
  const double tensions[2] = {20000.0, 16000.0};
  for (int wire = 0; wire < 2; ++wire) {
    const double lambda = mesh::stretch_for_tension(tensions[wire], sections[wire].axial_stiffness);
    const Index first = static_cast<Index>(mesh.nodes.size());
    for (int i = 0; i <= elements; ++i)
      mesh.add_node(
          {mesh::NodeKind::ancf, Vec3(i * element_length_m, 0.0, heights[wire]), Vec3(lambda, 0, 0), wire});
    for (int i = 0; i < elements; ++i)
      mesh.beams.push_back(
          {elements::AncfBeam(sections[wire], element_length_m / lambda), {first + i, first + i + 1}});
    for (int c = 0; c < 3; ++c) {
      mesh.fixed.push_back({first, static_cast<mesh::Component>(c)});
      mesh.fixed.push_back({first + elements, static_cast<mesh::Component>(c)});
    }
  }
  const Index messenger = elements + 1;
  const int dropper_step = std::max(1, static_cast<int>(std::lround(dropper_spacing_m / element_length_m)));
  for (int i = dropper_step; i < elements; i += dropper_step)
    mesh.cables.push_back({elements::TensionOnlyCable({1.3e5, 0.11}, 1.2), {i, messenger + i}});
  const int support_step = static_cast<int>(std::lround(60.0 / element_length_m));
  for (int i = support_step; i < elements; i += support_step)
    mesh.ground_springs.push_back({{messenger + i, mesh::Component::z}, {2.0e6, heights[1]}});
  return mesh;
}

}  // namespace ancat::bench
