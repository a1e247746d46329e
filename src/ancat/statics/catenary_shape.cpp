#include "ancat/statics/catenary_shape.hpp"

#include <algorithm>
#include <cmath>

namespace ancat::statics {

namespace {

using mesh::Component;

/// Wire element k ↔ x of its far node (the first node is anchored or pinned).
void add_wire_conditions(const mesh::Mesh& mesh, const std::vector<Index>& nodes,
                         const std::vector<Index>& beams, bool last_node_pinned, ShapeProblem& problem) {
  for (std::size_t k = 0; k < beams.size(); ++k) {
    const bool last = k + 1 == beams.size();
    problem.unknowns.push_back({DesignUnknown::Kind::beam_length, beams[k]});
    if (last && last_node_pinned) continue;  // the extra stitch condition stands in for it
    const Index node = nodes[k + 1];
    problem.conditions.push_back({DesignCondition::Kind::dof_value,
                                  {node, Component::x},
                                  0,
                                  0.5,
                                  mesh.nodes[static_cast<std::size_t>(node)].position.x()});
  }
}

}  // namespace

ShapeProblem catenary_shape_problem(const mesh::CatenaryMesh& catenary, const model::CatenarySpec& spec) {
  ShapeProblem problem;
  const mesh::Mesh& mesh = catenary.mesh;
  add_wire_conditions(mesh, catenary.contact_nodes, catenary.contact_beams, false, problem);
  add_wire_conditions(mesh, catenary.messenger_nodes, catenary.messenger_beams, false, problem);
  for (const mesh::StitchInMesh& stitch : catenary.stitches) {
    add_wire_conditions(mesh, stitch.nodes, stitch.beams, true, problem);
    // Tension at the stitch centre (the element starting at the support point).
    std::size_t centre = 0;
    const double xs = catenary.supports[stitch.support].x_m;
    for (std::size_t k = 0; k < stitch.beams.size(); ++k)
      if (std::abs(mesh.nodes[static_cast<std::size_t>(stitch.nodes[k])].position.x() - xs) < 1e-6)
        centre = k;
    problem.conditions.push_back(
        {DesignCondition::Kind::beam_axial_force, {}, stitch.beams[centre], 0.0, spec.stitch.tension_N});
  }
  for (const mesh::DropperInMesh& dropper : catenary.droppers) {
    problem.unknowns.push_back({DesignUnknown::Kind::cable_length, dropper.cable});
    problem.conditions.push_back({DesignCondition::Kind::dof_value,
                                  {dropper.lower_node, Component::z},
                                  0,
                                  0.5,
                                  dropper.design_height_m});
  }
  for (const mesh::SupportInMesh& support : catenary.supports) {
    problem.unknowns.push_back({DesignUnknown::Kind::spring_reference, support.registration_spring});
    problem.conditions.push_back({DesignCondition::Kind::dof_value,
                                  {support.registration_node, Component::z},
                                  0,
                                  0.5,
                                  support.contact_height_m});
    if (support.messenger_spring >= 0) {
      problem.unknowns.push_back({DesignUnknown::Kind::spring_reference, support.messenger_spring});
      problem.conditions.push_back({DesignCondition::Kind::dof_value,
                                    {support.messenger_node, Component::z},
                                    0,
                                    0.5,
                                    support.messenger_height_m});
    }
  }
  return problem;
}

CatenaryShapeReport report_catenary_shape(const assembly::System& system, const mesh::CatenaryMesh& catenary,
                                          const model::CatenarySpec& spec, const VectorX& q) {
  CatenaryShapeReport report;
  const mesh::Mesh& mesh = system.mesh();
  const mesh::DofMap& dofs = system.dofs();
  auto z = [&](Index node) { return q(dofs.dof(node, 2)); };
  auto x = [&](Index node) { return q(dofs.dof(node, 0)); };
  const double g = -mesh.gravity.z();

  for (const std::vector<Index>* nodes : {&catenary.contact_nodes, &catenary.messenger_nodes})
    for (Index node : *nodes)
      report.max_x_error_m =
          std::max(report.max_x_error_m,
                   std::abs(x(node) - catenary.mesh.nodes[static_cast<std::size_t>(node)].position.x()));

  report.spans.resize(spec.spans.size());
  for (std::size_t s = 0; s < spec.spans.size(); ++s) {
    report.spans[s].span = s;
    report.spans[s].length_m = spec.spans[s].length_m;
    report.spans[s].min_dropper_length_m = 1e300;
  }
  for (const mesh::DropperInMesh& d : catenary.droppers) {
    const auto& cable = mesh.cables[static_cast<std::size_t>(d.cable)].element;
    const auto e = system.cable_coordinates(d.cable, q);
    DropperResult row{
        d.span, d.index, d.x_m, cable.unstrained_length(), cable.current_length(e), cable.axial_force(e)};
    report.droppers.push_back(row);
    const double error = std::abs(z(d.lower_node) - d.design_height_m);
    report.max_height_error_m = std::max(report.max_height_error_m, error);
    SpanResult& span = report.spans[d.span];
    span.max_height_error_m = std::max(span.max_height_error_m, error);
    span.min_dropper_length_m = std::min(span.min_dropper_length_m, row.installed_length_m);
    span.max_dropper_length_m = std::max(span.max_dropper_length_m, row.installed_length_m);
    // Vertical force of the dropper on the contact wire (upward) and the lower clamp's share.
    const Vec3 axis = (e.segment<3>(3) - e.segment<3>(0)).normalized();
    report.contact_support_N += row.force_N * axis.z();
    report.contact_weight_N += (0.5 * cable.section().mass_per_length * cable.unstrained_length() +
                                spec.droppers.contact_clamp_mass_kg) *
                               g;
  }
  for (std::size_t i = 0; i < catenary.supports.size(); ++i) {
    const mesh::SupportInMesh& support = catenary.supports[i];
    report.max_height_error_m = std::max(report.max_height_error_m,
                                         std::abs(z(support.registration_node) - support.contact_height_m));
    report.max_messenger_height_error_m =
        std::max(report.max_messenger_height_error_m,
                 std::abs(z(support.messenger_node) - support.messenger_height_m));
    const auto& spring = mesh.ground_springs[static_cast<std::size_t>(support.registration_spring)].spring;
    report.contact_support_N -= spring.internal_force(z(support.registration_node));
    report.contact_weight_N += spec.supports[i].steady_arm_mass_kg * g;
  }
  for (Index beam : catenary.contact_beams) {
    const auto& element = mesh.beams[static_cast<std::size_t>(beam)].element;
    report.contact_weight_N += element.section().mass_per_length * element.unstrained_length() * g;
  }
  for (std::size_t s = 0; s < spec.spans.size(); ++s) {
    const double x_mid = spec.support_x(s) + 0.5 * spec.spans[s].length_m;
    const mesh::SupportInMesh& a = catenary.supports[s];
    const mesh::SupportInMesh& b = catenary.supports[s + 1];
    Index nearest = catenary.messenger_nodes.front();
    for (Index node : catenary.messenger_nodes)
      if (std::abs(x(node) - x_mid) < std::abs(x(nearest) - x_mid)) nearest = node;
    const double xi = (x(nearest) - a.x_m) / (b.x_m - a.x_m);
    report.spans[s].messenger_midspan_sag_m =
        z(a.messenger_node) + xi * (z(b.messenger_node) - z(a.messenger_node)) - z(nearest);
  }

  // Tensions: the pull of the last element on the tensioning device's node, and the stitch-wire
  // axial force where its condition holds. The horizontal force through each contact-wire element
  // is the x-component of its nodal force at its far end.
  auto device_force = [&](const std::vector<Index>& beams) {
    const auto& element = mesh.beams[static_cast<std::size_t>(beams.back())].element;
    return element.internal_force(system.beam_coordinates(beams.back(), q))(6);
  };
  report.max_tension_error_rel = std::max(
      std::abs(device_force(catenary.contact_beams) - spec.contact.tension_N) / spec.contact.tension_N,
      std::abs(device_force(catenary.messenger_beams) - spec.messenger.tension_N) / spec.messenger.tension_N);
  for (const mesh::StitchInMesh& stitch : catenary.stitches)
    for (std::size_t k = 0; k < stitch.beams.size(); ++k)
      if (std::abs(x(stitch.nodes[k]) - catenary.supports[stitch.support].x_m) < 1e-6) {
        const auto& element = mesh.beams[static_cast<std::size_t>(stitch.beams[k])].element;
        const double force = element.axial_force(system.beam_coordinates(stitch.beams[k], q), 0.0);
        report.max_tension_error_rel = std::max(
            report.max_tension_error_rel, std::abs(force - spec.stitch.tension_N) / spec.stitch.tension_N);
      }
  report.horizontal_tension_min_N = 1e300;
  for (Index beam : catenary.contact_beams) {
    const auto& element = mesh.beams[static_cast<std::size_t>(beam)].element;
    const double horizontal = element.internal_force(system.beam_coordinates(beam, q))(6);
    report.horizontal_tension_min_N = std::min(report.horizontal_tension_min_N, horizontal);
    report.horizontal_tension_max_N = std::max(report.horizontal_tension_max_N, horizontal);
  }
  return report;
}

}  // namespace ancat::statics
