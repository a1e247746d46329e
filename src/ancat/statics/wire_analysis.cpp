#include "ancat/statics/wire_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "ancat/core/error.hpp"
#include "ancat/mesh/wire_mesh.hpp"

namespace ancat::statics {

double tensioned_beam_frequency(const model::WireSpec& s, int n) {
  const double k = n * std::numbers::pi / s.span_length_m;
  return n / (2.0 * s.span_length_m) * std::sqrt(s.tension_N / s.mass_per_length_kg_per_m) *
         std::sqrt(1.0 + k * k * s.bending_stiffness_Nm2 / s.tension_N);
}

WireAnalysis analyse_tensioned_wire(const model::WireSpec& spec, const NewtonOptions& newton) {
  mesh::Mesh mesh = mesh::discretize_wire(spec);
  mesh::DofMap dofs = mesh::number_dofs_along_track(mesh);
  const assembly::System system(std::move(mesh), std::move(dofs));
  WireAnalysis a;
  a.state = solve_static(system, system.initial_coordinates(), newton);
  a.dof = system.dof_count();
  if (!a.state.converged) return a;
  const VectorX& q = a.state.q;
  const mesh::DofMap& map = system.dofs();
  const Index last = spec.element_count, middle = last / 2;
  a.span_m = q(map.dof(last, 0)) - q(map.dof(0, 0));
  a.midspan_sag_m = -q(map.dof(middle, 2));
  a.parabolic_sag_m =
      (spec.gravity ? spec.mass_per_length_kg_per_m * standard_gravity : 0.0) * a.span_m * a.span_m / (8.0 * spec.tension_N);
  for (Index k = 0; k < static_cast<Index>(system.mesh().beams.size()); ++k) {
    const auto& beam = system.mesh().beams[static_cast<std::size_t>(k)].element;
    const auto e = system.beam_coordinates(k, q);
    a.max_axial_force_N = std::max({a.max_axial_force_N, beam.axial_force(e, 0.0), beam.axial_force(e, 1.0)});
  }
  if (spec.mode_count > 0) {
    ModalOptions modal_options;
    modal_options.mode_count = spec.mode_count;
    const ModalResult modal = modal_analysis(system, q, modal_options);
    if (!modal.converged) throw core::NumericalError(modal.message);
    for (Index k = 0; k < modal.frequencies_hz.size(); ++k) {
      a.frequencies_hz.push_back(modal.frequencies_hz(k));
      a.beam_frequencies_hz.push_back(tensioned_beam_frequency(spec, static_cast<int>(k / 2) + 1));
    }
  }
  for (Index node = 0; node <= last; ++node)
    a.node_positions_m.push_back({q(map.dof(node, 0)), q(map.dof(node, 1)), q(map.dof(node, 2))});
  return a;
}

}  // namespace ancat::statics
