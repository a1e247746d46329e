#include "ancat/simulation/interaction_run.hpp"

#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "ancat/contact/contact_wire.hpp"
#include "ancat/core/error.hpp"
#include "ancat/damping/rayleigh.hpp"
#include "ancat/dynamics/event_location.hpp"
#include "ancat/simulation/interaction_problem.hpp"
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
                          const std::function<void(double)>& progress, const RunObserver& observe) {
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
                             spec.planar, q_static);
  dynamics::GeneralizedAlpha integrator(spec.integrator, spec.step);

  dynamics::State state{0.0, q0, VectorX::Zero(total), VectorX::Zero(total)};  // static equilibrium: a₀ = 0
  const double end_time = spec.distance_m / speed;
  const std::size_t pantographs = list.size();
  result.x_m.assign(pantographs, {});
  result.force_N.assign(pantographs, {});
  result.head_z_m.assign(pantographs, {});
  result.pantograph_displacement_m.resize(pantographs);
  for (std::size_t p = 0; p < pantographs; ++p)
    result.pantograph_displacement_m[p].assign(static_cast<std::size_t>(list[p].spec.size()), {});
  std::vector<contact::WirePoint> uplift_points;
  std::vector<double> uplift_points_z0;
  for (double x : spec.uplift_points_m) {
    uplift_points.push_back(wire.locate(x));
    uplift_points_z0.push_back(wire.height(uplift_points.back(), shaped.shape.q));
  }
  result.uplift_points_x_m = spec.uplift_points_m;
  result.point_uplift_m.assign(uplift_points.size(), {});
  result.support_uplift_m.assign(shaped.catenary.supports.size(), {});
  std::vector<Index> registration_z;
  std::vector<double> registration_z0;
  for (const auto& support : shaped.catenary.supports) {
    registration_z.push_back(system.dofs().dof(support.registration_node, 2));
    registration_z0.push_back(shaped.shape.q(registration_z.back()));
  }

  auto record = [&](const dynamics::State& s) {
    result.t_s.push_back(s.t);
    for (std::size_t p = 0; p < pantographs; ++p) {
      result.x_m[p].push_back(problem.contact_x(p, s.t));
      result.force_N[p].push_back(problem.contact_force(p, s.t, s.q));
      result.head_z_m[p].push_back(problem.head_height(p, s.q));
      for (std::size_t m = 0; m < result.pantograph_displacement_m[p].size(); ++m)
        result.pantograph_displacement_m[p][m].push_back(
            s.q(problem.pantograph_offset(p) + static_cast<Index>(m)));
    }
    for (std::size_t k = 0; k < uplift_points.size(); ++k)
      result.point_uplift_m[k].push_back(wire.height(uplift_points[k], s.q) - uplift_points_z0[k]);
    for (std::size_t k = 0; k < registration_z.size(); ++k)
      result.support_uplift_m[k].push_back(s.q(registration_z[k]) - registration_z0[k]);
    int slack = 0;
    for (Index c = 0; c < static_cast<Index>(system.mesh().cables.size()); ++c) {
      slack +=
          system.mesh().cables[static_cast<std::size_t>(c)].element.is_slack(system.cable_coordinates(c, s.q))
              ? 1
              : 0;
    }
    result.slack_droppers.push_back(slack);
  };
  record(state);
  if (observe) observe(state, result);
  result.static_contact_force_N = result.force_N.empty() ? 0.0 : result.force_N[0].front();

  // Contact state of each pantograph; it switches only at a located event, so a state landed on
  // |δ| < tolerance does not count as a new change in the next step.
  const double tolerance = spec.contact_tolerance_m;
  std::vector<char> contact(pantographs);
  for (std::size_t p = 0; p < pantographs; ++p) contact[p] = problem.penetration(p, state.t, state.q) > 0.0;
  auto changed_in = [&](const dynamics::State& s, std::size_t p) {
    const double delta = problem.penetration(p, s.t, s.q);
    return std::abs(delta) > tolerance && (delta > 0.0) != static_cast<bool>(contact[p]);
  };
  dynamics::State next, trial;
  double reported = 0.0;
  while (state.t < end_time - 1e-12) {
    const double h = std::min(spec.time_step_s, end_time - state.t);
    auto attempt = [&](double step, dynamics::State& out) {
      const dynamics::StepReport report = integrator.step(problem, state, step, out);
      result.newton_iterations += report.iterations;
      result.factorizations += report.refactorized ? 1 : 0;
      return report.converged;
    };
    if (!attempt(h, next)) {
      result.message = fmt::format(
          "time integration failed at t = {:.6f} s (x = {:.3f} m): Newton did not converge "
          "in {} iterations",
          state.t, pantographs ? problem.contact_x(0, state.t) : 0.0, spec.step.max_iterations);
      break;
    }
    // Contact events: land on the earliest change of contact state (Illinois on the step length).
    std::vector<std::size_t> changed;
    for (std::size_t p = 0; p < pantographs; ++p)
      if (changed_in(next, p)) changed.push_back(p);
    if (!changed.empty()) {
      double earliest = h;
      bool located_ok = true;
      for (std::size_t p : changed) {
        const auto g = [&](const dynamics::State& s) { return problem.penetration(p, s.t, s.q); };
        // The bracket's start carries the current state's sign even when |δ| is at the tolerance.
        const double g0 = contact[p] ? std::max(g(state), tolerance) : std::min(g(state), -tolerance);
        const dynamics::EventSearch search =
            dynamics::locate_event(integrator, problem, state, h, g0, g(next), g, tolerance, trial);
        result.event_trials += search.trials;
        located_ok = located_ok && search.converged;
        earliest = std::min(earliest, search.step);
      }
      if (!located_ok || !attempt(earliest, next)) {
        result.message = fmt::format(
            "contact event location failed at t = {:.6f} s (x = {:.3f} m): no step "
            "length met |delta| < {:g} m",
            state.t, problem.contact_x(changed.front(), state.t), tolerance);
        break;
      }
      for (std::size_t p : changed) {
        const double delta = problem.penetration(p, next.t, next.q);
        if (std::abs(delta) >= tolerance && !changed_in(next, p))
          continue;  // another pantograph's event came first
        result.events.push_back(
            {p, next.t, problem.contact_x(p, next.t), static_cast<bool>(contact[p]), std::abs(delta)});
        contact[p] = !contact[p];
      }
    }
    state = next;
    ++result.steps;
    record(state);
    if (observe) observe(state, result);
    if (progress && state.t - reported >= 0.01 * end_time) {
      reported = state.t;
      progress(state.t / end_time);
    }
  }
  result.completed = state.t >= end_time - 1e-12 && result.message.empty();
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace ancat::simulation
