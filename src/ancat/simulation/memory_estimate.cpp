#include "ancat/simulation/memory_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <unistd.h>

#include "ancat/core/error.hpp"
#include "ancat/damping/rayleigh.hpp"
#include "ancat/mesh/catenary_mesh.hpp"

namespace ancat::simulation {

namespace {

// Calibration (issue #15 item 4): peak RSS of `ancat run` (/usr/bin/time, Release) on the
// Gardermoen line at 200 Hz settings (57 240 DOF): 265 MB linearised, 221 MB nonlinear; on the EN
// 50318 line (28 812 DOF): 119 MB nonlinear, 133 MB linearised planar; on the three-span line
// (5 484 DOF) 40 MB — about 30 MB of program and 4.1-4.6 kB per DOF (matrices, the factor's
// envelope, the shape-finding system). 120 000 steps of one pantograph took 12.8 MB more, 1.2 times
// the recorded doubles: the estimate counts them twice.
// The dynamic phase's moving-first copy of the system (dynamic_numbering.hpp: its pattern, mass,
// scatter maps) added about 0.7 kB per DOF: Gardermoen, 200 Hz settings, 93 570 DOF, linearised,
// constant damping, 3D 423 → 493 MB, planar 391 → 460 MB (December 2026).
constexpr double program_bytes = 30e6;
constexpr double bytes_per_dof = 5.0e3;  // per DOF of the upper bound, a little above the true count
// Element-wise (spatial) damping: C is not symmetric, so the residual pass keeps every entry of M, C
// and K (column panels, ADR 0006) and the factor is an LU. Peak RSS on the Gardermoen line, 200 Hz
// settings, 93 570 DOF, linearised: 3D 481 MB spatial against 423 MB constant, planar 417 against
// 391 MB (December 2026): 4.8 kB per DOF; with the moving-first copy 3D 550 MB, planar 469 MB: 5.6 kB.
constexpr double bytes_per_dof_element_wise = 5.7e3;
constexpr double series_copies = 2.0;

}  // namespace

MemoryEstimate estimate_memory(const model::CatenarySpec& catenary, const std::vector<RunSpec>& runs,
                               int concurrent) {
  MemoryEstimate estimate;
  const mesh::MeshSize size = mesh::estimate_mesh_size(catenary);
  estimate.dofs = size.dofs;
  const bool element_wise = std::any_of(runs.begin(), runs.end(), [](const RunSpec& run) {
    return run.damping && !dynamic_cast<const damping::RayleighDamping*>(run.damping.get());
  });
  estimate.matrix_bytes = size.dofs * (element_wise ? bytes_per_dof_element_wise : bytes_per_dof);
  double per_batch = 0.0;
  for (const RunSpec& run : runs) {
    const double speed = run.speed_kmh / 3.6;
    const double steps = speed > 0.0 && run.time_step_s > 0.0 ? run.distance_m / speed / run.time_step_s : 0.0;
    estimate.steps = std::max(estimate.steps, steps);
    double per_step = 2.0 + static_cast<double>(catenary.supports.size()) +
                      static_cast<double>(run.uplift_points_m.size());  // t, slack droppers, uplifts
    for (const PantographPlacement& p : run.pantographs) per_step += 3.0 + static_cast<double>(p.spec.size());
    per_batch += steps * per_step * 8.0 * series_copies;
  }
  estimate.series_bytes = per_batch * std::max(1, concurrent);
  estimate.matrix_bytes = program_bytes + estimate.matrix_bytes * std::max(1, concurrent);
  return estimate;
}

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

double default_memory_limit_bytes() {
  const double physical = physical_memory_bytes();
  return physical > 0.0 ? 0.8 * physical : std::numeric_limits<double>::infinity();
}

std::string bytes_text(double bytes) {
  if (bytes >= 1e12) return fmt::format("{:.3g} TB", bytes / 1e12);
  if (bytes >= 1e9) return fmt::format("{:.3g} GB", bytes / 1e9);
  return fmt::format("{:.3g} MB", bytes / 1e6);
}

void check_memory(const MemoryEstimate& estimate, double limit_bytes, const std::string& option) {
  if (!(estimate.total_bytes() > limit_bytes)) return;
  throw core::ConfigError(
      option, 0, "max_memory",
      fmt::format("the model needs about {} ({:.3g} DOF: matrices and factor {}; {:.3g} steps of time series: {}), "
                  "over the limit of {}: coarsen mesh.element_length_m / contact_element_length_m (or narrow "
                  "mesh.contact_fine_range_m), shorten run.distance_m, use fewer --threads, or raise --max-memory",
                  bytes_text(estimate.total_bytes()), estimate.dofs, bytes_text(estimate.matrix_bytes),
                  estimate.steps, bytes_text(estimate.series_bytes), bytes_text(limit_bytes)));
}

}  // namespace ancat::simulation
