#include "ancat/statics/elasticity.hpp"

#include <algorithm>
#include <cmath>

#include "ancat/contact/contact_wire.hpp"

namespace ancat::statics {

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
    result.points.push_back({x, uplift, 1e3 * uplift / options.force_N});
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
