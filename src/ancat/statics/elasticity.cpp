#include "ancat/statics/elasticity.hpp"

#include <algorithm>
#include <cmath>

#include "ancat/contact/contact_wire.hpp"

namespace ancat::statics {

namespace {

/// x (m) of the droppers that are slack in state q.
std::vector<double> slack_droppers(const assembly::System& system, const mesh::CatenaryMesh& catenary, const VectorX& q) {
  std::vector<double> out;
  for (const mesh::DropperInMesh& d : catenary.droppers) {
    const auto& cable = system.mesh().cables[static_cast<std::size_t>(d.cable)];
    elements::TensionOnlyCable::Vector e;
    for (std::size_t n = 0; n < 2; ++n)
      for (int c = 0; c < 3; ++c) e(static_cast<Index>(3 * n) + c) = q(system.dofs().dof(cable.nodes[n], c));
    if (cable.element.is_slack(e)) out.push_back(d.x_m);
  }
  return out;
}

}  // namespace

ElasticityResult elasticity_curve(const assembly::System& system, const mesh::CatenaryMesh& catenary,
                                  const VectorX& q0, double x_start, double x_end,
                                  const ElasticityOptions& options) {
  ElasticityResult result;
  const int count = static_cast<int>(std::floor((x_end - x_start) / options.step_m + 1e-9)) + 1;
  VectorX q = q0;
  VectorX load = VectorX::Zero(system.dof_count());
  const contact::ContactWire wire(system, catenary.contact_nodes, catenary.contact_beams);
  for (int i = 0; i < count; ++i) {
    const double x = std::min(x_start + i * options.step_m, x_end);
    const contact::WirePoint point = wire.locate(x);
    load.setZero();
    // Consistent nodal load of a point force: Sᵀ(ξ)·F·e_z on the z components of r_A, r'_A, r_B, r'_B.
    for (std::size_t k = 0; k < 4; ++k) load(point.z_dofs[k]) = point.shape[k] * options.force_N;
    const StaticResult solved = solve_static(system, q, options.newton, load);
    if (!solved.converged) {
      result.message = "elasticity: static solve failed with the force at x = " + std::to_string(x) +
                       " m: " + solved.message;
      return result;
    }
    q = solved.q;
    if (options.progress) options.progress(static_cast<double>(i + 1) / count);
    const double uplift = wire.height(point, q) - wire.height(point, q0);
    result.points.push_back({x, uplift, 1e3 * uplift / options.force_N, slack_droppers(system, catenary, q)});
  }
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
