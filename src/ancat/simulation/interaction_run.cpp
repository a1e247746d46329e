#include "ancat/simulation/interaction_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "ancat/contact/contact_wire.hpp"
#include "ancat/core/error.hpp"
#include "ancat/core/interrupt.hpp"
#include "ancat/damping/rayleigh.hpp"
#include "ancat/simulation/dynamic_numbering.hpp"
#include "ancat/simulation/event_stepper.hpp"
#include "ancat/simulation/interaction_problem.hpp"
#include "ancat/simulation/run_recorder.hpp"
#include "ancat/statics/newton_solver.hpp"

namespace ancat::simulation {

namespace {

/// Static equilibrium of the catenary under the contact forces `force_N` (N) of the pantographs
/// at their start points, Newton from `q_start`.
VectorX static_lift(const assembly::System& system, const contact::ContactWire& wire,
                    const std::vector<PantographOnTrack>& list, const std::vector<double>& force_N,
                    const VectorX& q_start, std::string& failure) {
  VectorX load = VectorX::Zero(system.dof_count());
  for (std::size_t k = 0; k < list.size(); ++k) {
    const contact::WirePoint point = wire.locate(list[k].start_x_m);
    for (std::size_t i = 0; i < 4; ++i) load(point.z_dofs[i]) += force_N[k] * point.shape[i];
  }
  const statics::StaticResult solved = statics::solve_static(system, q_start, {}, load);
  if (!solved.converged) failure = "static lift of the pantographs failed: " + solved.message;
  return solved.q;
}

/// The static state of the catenary at t = 0 and each pantograph's contact force at rest (N):
/// the uplift force where the spring to ground is unloaded at the start point; for
/// StaticReference::unloaded_wire the force F solving F·(1 + k_g/k_s + k_g·Σ 1/k_i) + k_g·w(F) = U,
/// w(F) the wire's static lift at the start point under the forces (secant iteration on w/F; its
/// contraction is k_g·e ≈ 0.03, so a few iterations reach 1e-10 N).
VectorX preload(const assembly::System& system, const contact::ContactWire& wire,
                const std::vector<PantographOnTrack>& list, const std::vector<PantographPlacement>& placements,
                const VectorX& q_shape, std::vector<double>& force_N, std::string& failure) {
  force_N.clear();
  for (const PantographOnTrack& p : list) force_N.push_back(p.uplift_force_N);
  VectorX q = static_lift(system, wire, list, force_N, q_shape, failure);
  bool any = false;
  for (const PantographPlacement& p : placements) any = any || p.preload == StaticReference::unloaded_wire;
  if (!any || !failure.empty()) return q;
  std::vector<double> unloaded_z;
  for (const PantographOnTrack& p : list) unloaded_z.push_back(wire.height(wire.locate(p.start_x_m), q_shape));
  for (int iteration = 0; iteration < 50; ++iteration) {
    double change = 0.0;
    for (std::size_t k = 0; k < list.size(); ++k) {
      if (placements[k].preload != StaticReference::unloaded_wire) continue;
      const pantograph::PantographSpec& spec = list[k].spec;
      const double k_ground = spec.stiffness_N_per_m.back();
      double chain = 1.0 / spec.contact_stiffness_N_per_m;
      for (std::size_t j = 0; j + 1 < spec.stiffness_N_per_m.size(); ++j) chain += 1.0 / spec.stiffness_N_per_m[j];
      const double lift = wire.height(wire.locate(list[k].start_x_m), q) - unloaded_z[k];
      const double per_newton = force_N[k] != 0.0 ? lift / force_N[k] : 0.0;
      const double updated = list[k].uplift_force_N / (1.0 + k_ground * (chain + per_newton));
      change = std::max(change, std::abs(updated - force_N[k]));
      force_N[k] = updated;
    }
    q = static_lift(system, wire, list, force_N, q, failure);
    if (!failure.empty()) return q;
    if (change <= 1e-10 * std::max(1.0, std::abs(list[0].uplift_force_N))) return q;
  }
  failure = "static lift of the pantographs: the contact force with the spring to ground unloaded at the unloaded "
            "wire did not converge in 50 iterations";
  return q;
}

/// The guard against a blown-up solution (issue #15 item 5): a state is refused when a DOF is NaN
/// or infinite, or moves from the initial state by more than `limit` (m; slopes alike). The
/// pantographs' DOFs are checked at every step, the catenary's every `full_every` steps and at the
/// end: a NaN reaches every DOF of the coupled solve in the step it appears (the solve of the
/// envelope factor carries it through every row), so the pantographs show it at once, and a runaway
/// grows over many steps.
class RunawayGuard {
 public:
  /// Why a state was refused, and where.
  struct Refusal {
    std::string why;      ///< empty: accepted
    int pantograph = -1;  ///< the pantograph whose DOF it was (-1: the catenary's)
  };

  /// `new_index`: the numbering of q (dynamic_numbering.hpp), whose DOFs it names in the old one;
  /// `pantograph_dofs`: each pantograph's DOF count, in order after the catenary's.
  RunawayGuard(const VectorX& q0, Index catenary_dofs, double limit, const std::vector<Index>& new_index,
               std::vector<Index> pantograph_dofs)
      : q0_(q0), catenary_(catenary_dofs), limit_(limit), old_index_(new_index.size()),
        pantograph_dofs_(std::move(pantograph_dofs)) {
    for (std::size_t i = 0; i < new_index.size(); ++i) old_index_[static_cast<std::size_t>(new_index[i])] = static_cast<Index>(i);
  }

  /// Why `q` after step `step` is refused (empty: accepted); `final` forces the full check.
  Refusal check(const VectorX& q, long step, bool final) const {
    Index begin = catenary_;
    for (std::size_t k = 0; k < pantograph_dofs_.size(); ++k) {
      const Index end = begin + pantograph_dofs_[k];
      if (std::string why = check_range(q, begin, end); !why.empty()) return {why + fmt::format(" of pantograph {}", k), static_cast<int>(k)};
      begin = end;
    }
    if (final || step % full_every == 0)
      if (std::string why = check_range(q, 0, catenary_); !why.empty()) return {why + " of the catenary", -1};
    return {};
  }

  /// The limit (m).
  double limit() const { return limit_; }

 private:
  static constexpr long full_every = 16;

  std::string check_range(const VectorX& q, Index begin, Index end) const {
    double largest = 0.0;
    Index where = begin;
    for (Index i = begin; i < end; ++i) {
      const double d = std::abs(q[i] - q0_[i]);
      if (!(d <= largest)) {  // also true for a NaN
        if (!std::isfinite(d))
          return i >= catenary_ ? fmt::format("a non-finite value (NaN or Inf) at masses_kg[{}]", i - begin)
                                : fmt::format("a non-finite value (NaN or Inf) in DOF {}", old_dof(i));
        largest = d;
        where = i;
      }
    }
    if (largest > limit_)
      return where >= catenary_
                 ? fmt::format("a displacement of {:.3g} m (over the limit {:.3g} m: 10 x the system height) of masses_kg[{}]",
                               largest, limit_, where - begin)
                 : fmt::format("a displacement of {:.3g} m (over the limit {:.3g} m: 10 x the system height) in DOF {}",
                               largest, limit_, old_dof(where));
    return "";
  }

  Index old_dof(Index i) const { return i < static_cast<Index>(old_index_.size()) ? old_index_[static_cast<std::size_t>(i)] : i; }

  const VectorX& q0_;
  Index catenary_;
  double limit_;
  std::vector<Index> old_index_;
  std::vector<Index> pantograph_dofs_;
};

/// The runaway limit: 10 × the largest system height (m).
double runaway_limit(const ShapedCatenary& shaped) {
  double height = 0.0;
  for (const mesh::SupportInMesh& s : shaped.catenary.supports)
    height = std::max(height, s.messenger_height_m - s.contact_height_m);
  return 10.0 * std::max(height, 0.1);
}

}  // namespace

std::string to_string(StaticReference reference) {
  return reference == StaticReference::unloaded_wire ? "unloaded_wire" : "start_point";
}

RunResult run_interaction(const ShapedCatenary& found, const RunSpec& spec,
                          const std::function<void(double)>& progress, const RunObserver& observe,
                          SharedIterationMatrix::Member* member) {
  const auto start = std::chrono::steady_clock::now();
  RunResult result;
  const double speed = spec.speed_kmh / 3.6;
  // The dynamic phase numbers the moving DOFs first (dynamic_numbering.hpp); the static lift is
  // solved in the numbering the catenary was shape-found in, and its result renumbered.
  std::vector<Index> found_held;  // the messenger's device end, lengthwise
  if (spec.fixed_messenger_end) found_held.push_back(found.system.dofs().dof(found.catenary.messenger_nodes.back(), 0));
  const std::vector<Index> new_index = moving_first_numbering(held_dofs(found.system, spec.planar, found_held));
  const contact::ContactWire found_wire(found.system, found.catenary.contact_nodes, found.catenary.contact_beams);
  const ShapedCatenary shaped = renumbered(found, new_index);
  const assembly::System& system = shaped.system;
  const contact::ContactWire wire(system, shaped.catenary.contact_nodes, shaped.catenary.contact_beams);

  std::vector<PantographOnTrack> list;
  for (const PantographPlacement& placement : spec.pantographs)
    list.push_back({placement.spec, placement.start_x_m, placement.spec.uplift_force(spec.speed_kmh), 0.0,
                    placement.lower_at_m});
  std::string failure;
  std::vector<double> rest_force_N;  // each pantograph's contact force at rest (N)
  const VectorX q_static = renumbered(
      preload(found.system, found_wire, list, spec.pantographs, found.shape.q, rest_force_N, failure), new_index);
  if (!failure.empty()) {  // no step taken: the series stay empty (callers write nothing)
    std::string where;
    for (const PantographOnTrack& p : list)
      where += fmt::format("{}{:g} N at {:g} m", where.empty() ? "" : ", ", p.uplift_force_N, p.start_x_m);
    result.message = failure + " (pantographs' uplift forces and start positions: " + where + ")";
    return result;
  }
  // Heads in contact with the static force: δ₀ = F/k_s, lower masses from the chain's statics.
  VectorX q0(system.dof_count());
  Index total = system.dof_count();
  for (const PantographOnTrack& p : list) total += p.spec.size();
  q0.resize(total);
  q0.head(system.dof_count()) = q_static;
  Index offset = system.dof_count();
  for (std::size_t k = 0; k < list.size(); ++k) {
    PantographOnTrack& p = list[k];
    const Eigen::VectorXd u = p.spec.static_displacements(rest_force_N[k], p.uplift_force_N);
    const double wire_z = wire.height(wire.locate(p.start_x_m), q_static);
    p.reference_z_m = wire_z + rest_force_N[k] / p.spec.contact_stiffness_N_per_m - u(0);
    q0.segment(offset, p.spec.size()) = u;
    offset += p.spec.size();
  }

  linalg::SparseMatrix damping;
  ANCAT_ASSERT(spec.damping);
  spec.damping->assemble(system, shaped.shape.q, damping);
  std::vector<Index> also_held;
  for (const Index dof : found_held) also_held.push_back(new_index[static_cast<std::size_t>(dof)]);
  InteractionProblem problem(system, wire, list, std::move(damping), speed, spec.formulation, shaped.shape.q,
                             spec.planar, q_static, spec.precision, also_held);
  problem.share_iteration_matrix(member);
  dynamics::GeneralizedAlpha integrator(spec.integrator, spec.step);

  dynamics::State state{0.0, q0, VectorX::Zero(total), VectorX::Zero(total)};  // static equilibrium: a₀ = 0
  const double end_time = spec.distance_m / speed;
  RunRecorder recorder(shaped, wire, problem, spec.uplift_points_m, result);
  recorder.record(state);
  // An observer sees the state in the numbering of `found` (its system and configuration).
  dynamics::State observed;
  const auto show = [&](const dynamics::State& s) {
    observed.t = s.t;
    numbered_back(s.q, new_index, observed.q);
    numbered_back(s.v, new_index, observed.v);
    numbered_back(s.a, new_index, observed.a);
    observe(observed, result);
  };
  if (observe) show(state);
  result.static_contact_force_N = result.force_N.empty() ? 0.0 : result.force_N[0].front();

  EventStepper stepper(problem, integrator, spec.step.max_iterations, spec.contact_tolerance_m, state);
  std::vector<Index> pantograph_dofs;
  for (const PantographOnTrack& p : list) pantograph_dofs.push_back(p.spec.size());
  const RunawayGuard guard(q0, system.dof_count(), runaway_limit(shaped), new_index, pantograph_dofs);
  dynamics::State next;
  double reported = 0.0;
  while (state.t < end_time - 1e-12) {
    if (const int signal = core::interrupt_signal(); signal != 0) {
      result.interrupted = true;
      result.message = fmt::format("interrupted by {} at t = {:.6f} s (x = {:.3f} m)", core::signal_name(signal),
                                   state.t, list.empty() ? 0.0 : problem.contact_x(0, state.t));
      break;
    }
    if (!stepper.advance(state, std::min(spec.time_step_s, end_time - state.t), next, result)) break;
    const bool last = next.t >= end_time - 1e-12;
    if (const RunawayGuard::Refusal refusal = guard.check(next.q, result.steps + 1, last); !refusal.why.empty()) {
      // The position of the pantograph that ran away (of the first one when the catenary did).
      const std::size_t k = refusal.pantograph >= 0 ? static_cast<std::size_t>(refusal.pantograph) : 0;
      const double x = list.empty() ? 0.0 : problem.contact_x(k, next.t);
      // A lowered pantograph is held up by its spring to ground alone: a soft one lets it fall,
      // which a shorter step does not change.
      const std::string advice =
          refusal.pantograph >= 0 && x >= list[k].lower_at_m
              ? fmt::format("pantograph {} was lowered at {:g} m and its spring to ground ({:g} N/m) does not hold it "
                            "up: end the run sooner (run.distance_m) or give it a stiffer last stiffness_N_per_m",
                            k, list[k].lower_at_m, list[k].spec.stiffness_N_per_m.back())
              : "reduce run.time_step_s, or check the pantograph and damping data";
      result.message = fmt::format(
          "the solution blew up at t = {:.6f} s (x = {:.3f} m{}): {}; the run stopped at the last good state, t = "
          "{:.6f} s ({})",
          next.t, x, refusal.pantograph >= 0 ? fmt::format(", pantograph {}", k) : "", refusal.why, state.t, advice);
      break;
    }
    std::swap(state, next);  // next is overwritten by the next step
    ++result.steps;
    recorder.record(state);
    if (observe) show(state);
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
