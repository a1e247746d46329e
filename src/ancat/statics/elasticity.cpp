#include "ancat/statics/elasticity.hpp"

#include <algorithm>
#include <cmath>

namespace ancat::statics {

namespace {

/// Contact-wire beam containing x (design positions) and the local coordinate ξ.
std::pair<Index, double> locate_on_contact_wire(const assembly::System& system,
                                                const mesh::CatenaryMesh& catenary, double x) {
  const auto& nodes = catenary.contact_nodes;
  const auto node_x = [&](std::size_t i) {
    return catenary.mesh.nodes[static_cast<std::size_t>(nodes[i])].position.x();
  };
  std::size_t k = 0;
  while (k + 2 < nodes.size() && node_x(k + 1) <= x) ++k;
  const double xi = std::clamp((x - node_x(k)) / (node_x(k + 1) - node_x(k)), 0.0, 1.0);
  (void)system;
  return {catenary.contact_beams[k], xi};
}

double height_at(const assembly::System& system, Index beam, double xi, const VectorX& q) {
  return system.mesh()
      .beams[static_cast<std::size_t>(beam)]
      .element.position(system.beam_coordinates(beam, q), xi)
      .z();
}

}  // namespace

ElasticityResult elasticity_curve(assembly::System& system, const mesh::CatenaryMesh& catenary,
                                  const VectorX& q0, double x_start, double x_end,
                                  const ElasticityOptions& options) {
  ElasticityResult result;
  const int count = static_cast<int>(std::floor((x_end - x_start) / options.step_m + 1e-9)) + 1;
  VectorX q = q0;
  VectorX load = VectorX::Zero(system.dof_count());
  for (int i = 0; i < count; ++i) {
    const double x = std::min(x_start + i * options.step_m, x_end);
    const auto [beam, xi] = locate_on_contact_wire(system, catenary, x);
    const std::array<double, 4> shape =
        system.mesh().beams[static_cast<std::size_t>(beam)].element.shape_values(xi);
    const Index* dofs = system.beam_dofs(beam);
    load.setZero();
    // Consistent nodal load of a point force: Sᵀ(ξ)·F·e_z on the z components of r_A, r'_A, r_B, r'_B.
    for (int k = 0; k < 4; ++k) load(dofs[3 * k + 2]) = shape[static_cast<std::size_t>(k)] * options.force_N;
    system.set_additional_load(load);
    const StaticResult solved = solve_static(system, q, options.newton);
    if (!solved.converged) {
      result.message = "elasticity: static solve failed with the force at x = " + std::to_string(x) +
                       " m: " + solved.message;
      system.set_additional_load(VectorX());
      return result;
    }
    q = solved.q;
    const double uplift = height_at(system, beam, xi, q) - height_at(system, beam, xi, q0);
    result.points.push_back({x, uplift, 1e3 * uplift / options.force_N});
  }
  system.set_additional_load(VectorX());
  double sum = 0.0;
  result.max_mm_per_N = -1e300;
  result.min_mm_per_N = 1e300;
  for (const ElasticityPoint& p : result.points) {
    sum += p.elasticity_mm_per_N;
    result.max_mm_per_N = std::max(result.max_mm_per_N, p.elasticity_mm_per_N);
    result.min_mm_per_N = std::min(result.min_mm_per_N, p.elasticity_mm_per_N);
  }
  result.mean_mm_per_N = sum / static_cast<double>(result.points.size());
  result.uniformity =
      (result.max_mm_per_N - result.min_mm_per_N) / (result.max_mm_per_N + result.min_mm_per_N);
  result.converged = true;
  return result;
}

}  // namespace ancat::statics
