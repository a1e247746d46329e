#include "ancat/mesh/wire_mesh.hpp"

#include <algorithm>
#include <cmath>

namespace ancat::mesh {

double stretch_for_tension(double tension, double axial_stiffness) {
  // Newton on g(λ) = ½(λ³ − λ) − T/EA, monotone for λ ≥ 1.
  const double target = tension / axial_stiffness;
  double lambda = 1.0 + target;
  for (int iteration = 0; iteration < 50; ++iteration) {
    const double g = 0.5 * (lambda * lambda * lambda - lambda) - target;
    const double dg = 0.5 * (3.0 * lambda * lambda - 1.0);
    const double step = g / dg;
    lambda -= step;
    if (std::abs(step) < 1e-15) break;
  }
  return lambda;
}

Mesh discretize_wire(const model::WireSpec& spec) {
  Mesh mesh;
  const int n = spec.element_count;
  const double lambda = stretch_for_tension(spec.tension_N, spec.axial_stiffness_N);
  const double element_length = spec.span_length_m / n;
  for (int i = 0; i <= n; ++i) {
    Node node;
    node.kind = NodeKind::ancf;
    node.position = Vec3(i * element_length, 0.0, 0.0);
    node.slope = Vec3(lambda, 0.0, 0.0);
    mesh.add_node(node);
  }
  const elements::AncfBeamSection section{spec.axial_stiffness_N, spec.bending_stiffness_Nm2,
                                          spec.mass_per_length_kg_per_m * lambda};
  for (int i = 0; i < n; ++i)
    mesh.beams.push_back({elements::AncfBeam(section, element_length / lambda), {i, i + 1}});
  const Index last = n;
  mesh.fixed = {
      {0, Component::x}, {0, Component::y}, {0, Component::z}, {last, Component::y}, {last, Component::z}};
  mesh.loads.push_back({{last, Component::x}, spec.tension_N, false});
  if (spec.point_load_N != 0.0)
    mesh.loads.push_back(
        {{wire_node_nearest(spec, spec.point_load_position_m), Component::z}, spec.point_load_N, true});
  mesh.gravity = spec.gravity ? Vec3(0.0, 0.0, -standard_gravity) : Vec3::Zero();
  return mesh;
}

Index wire_node_nearest(const model::WireSpec& spec, double x) {
  const double h = spec.span_length_m / spec.element_count;
  const auto node = static_cast<Index>(std::lround(x / h));
  return std::clamp<Index>(node, 0, spec.element_count);
}

}  // namespace ancat::mesh
