#include "ancat/simulation/interaction_run.hpp"

#include <algorithm>
#include <chrono>
#include <utility>

#include "ancat/contact/contact_wire.hpp"
#include "ancat/core/error.hpp"
#include "ancat/damping/rayleigh.hpp"
#include "ancat/simulation/event_stepper.hpp"
#include "ancat/simulation/interaction_problem.hpp"
#include "ancat/simulation/run_recorder.hpp"
#include "ancat/statics/newton_solver.hpp"

namespace ancat::simulation {

namespace {

/// Static equilibrium of the catenary under the pantographs' uplift forces at their start points.
VectorX preload(const assembly::System& system, const contact::ContactWire& wire,
                const std::vector<PantographOnTrack>& list, const VectorX& q_shape, std::string& failure) {
  VectorX load = VectorX::Zero(system.dof_count());
  for (const PantographOnTrack& p : list) {
    const contact::WirePoint point = wire.locate(p.start_x_m);
    for (std::size_t i = 0; i < 4; ++i) load(point.z_dofs[i]) += p.uplift_force_N * point.shape[i];
  }
  const statics::StaticResult solved = statics::solve_static(system, q_shape, {}, load);
  if (!solved.converged) failure = "static lift of the pantographs failed: " + solved.message;
  return solved.q;
}

}  // namespace

RunResult run_interaction(const ShapedCatenary& shaped, const RunSpec& spec,
                          const std::function<void(double)>& progress, const RunObserver& observe,
                          SharedIterationMatrix::Member* member) {
  const auto start = std::chrono::steady_clock::now();
  RunResult result;
  const assembly::System& system = shaped.system;
  const contact::ContactWire wire(system, shaped.catenary.contact_nodes, shaped.catenary.contact_beams);
  const double speed = spec.speed_kmh / 3.6;

  std::vector<PantographOnTrack> list;
  for (const PantographPlacement& placement : spec.pantographs)
    list.push_back({placement.spec, placement.start_x_m, placement.spec.uplift_force(spec.speed_kmh), 0.0,
                    placement.lower_at_m});
  std::string failure;
  const VectorX q_static = preload(system, wire, list, shaped.shape.q, failure);
  if (!failure.empty()) {
    result.message = failure;
    return result;
  }
  // Heads in contact with the static force: δ₀ = F/k_s, lower masses from the chain's statics.
  VectorX q0(system.dof_count());
  Index total = system.dof_count();
  for (const PantographOnTrack& p : list) total += p.spec.size();
  q0.resize(total);
  q0.head(system.dof_count()) = q_static;
  Index offset = system.dof_count();
  for (PantographOnTrack& p : list) {
    const Eigen::VectorXd u = p.spec.static_displacements(p.uplift_force_N);
    const double wire_z = wire.height(wire.locate(p.start_x_m), q_static);
    p.reference_z_m = wire_z + p.uplift_force_N / p.spec.contact_stiffness_N_per_m - u(0);
    q0.segment(offset, p.spec.size()) = u;
    offset += p.spec.size();
  }

  linalg::SparseMatrix damping;
  ANCAT_ASSERT(spec.damping);
  spec.damping->assemble(system, shaped.shape.q, damping);
  InteractionProblem problem(system, wire, list, std::move(damping), speed, spec.formulation, shaped.shape.q,
                             spec.planar, q_static, spec.precision);
  problem.share_iteration_matrix(member);
  dynamics::GeneralizedAlpha integrator(spec.integrator, spec.step);

  dynamics::State state{0.0, q0, VectorX::Zero(total), VectorX::Zero(total)};  // static equilibrium: a₀ = 0
  const double end_time = spec.distance_m / speed;
  RunRecorder recorder(shaped, wire, problem, spec.uplift_points_m, result);
  recorder.record(state);
  if (observe) observe(state, result);
  result.static_contact_force_N = result.force_N.empty() ? 0.0 : result.force_N[0].front();

  EventStepper stepper(problem, integrator, spec.step.max_iterations, spec.contact_tolerance_m, state);
  dynamics::State next;
  double reported = 0.0;
  while (state.t < end_time - 1e-12) {
    if (!stepper.advance(state, std::min(spec.time_step_s, end_time - state.t), next, result)) break;
    std::swap(state, next);  // next is overwritten by the next step
    ++result.steps;
    recorder.record(state);
    if (observe) observe(state, result);
    if (progress && state.t - reported >= 0.001 * end_time) {  // every 0.1 %
      reported = state.t;
      progress(state.t / end_time);
    }
  }
  result.completed = state.t >= end_time - 1e-12 && result.message.empty();
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace ancat::simulation
