#include "ancat/simulation/event_stepper.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "ancat/dynamics/event_location.hpp"

namespace ancat::simulation {

EventStepper::EventStepper(InteractionProblem& problem, dynamics::GeneralizedAlpha& integrator,
                           int max_iterations, double tolerance, const dynamics::State& initial)
    : problem_(problem), integrator_(integrator), max_iterations_(max_iterations), tolerance_(tolerance) {
  contact_.resize(problem.pantographs().size());
  for (std::size_t p = 0; p < contact_.size(); ++p) contact_[p] = problem.penetration(p, initial.t, initial.q) > 0.0;
}

bool EventStepper::attempt(const dynamics::State& state, double step, dynamics::State& out, RunResult& result) {
  const dynamics::StepReport report = integrator_.step(problem_, state, step, out);
  result.newton_iterations += report.iterations;
  result.factorizations += report.refactorized ? 1 : 0;
  last_finite_ = report.finite;
  last_factorized_ = report.factorized;
  return report.converged;
}

bool EventStepper::changed_in(const dynamics::State& s, std::size_t p) const {
  const double delta = problem_.penetration(p, s.t, s.q);
  return std::abs(delta) > tolerance_ && (delta > 0.0) != static_cast<bool>(contact_[p]);
}

bool EventStepper::advance(const dynamics::State& state, double h, dynamics::State& next, RunResult& result) {
  if (!attempt(state, h, next, result)) {
    const bool finite = last_finite_ && next.q.allFinite();  // a NaN never converges: say so, not blame Newton
    result.message = fmt::format(
        "time integration failed at t = {:.6f} s (x = {:.3f} m): {}; the run stopped at the last good state, t = "
        "{:.6f} s",
        state.t, contact_.empty() ? 0.0 : problem_.contact_x(0, state.t),
        !last_factorized_ ? std::string("the iteration matrix could not be factorised (not positive definite, "
                                        "singular or non-finite: check the stiffness, mass and damping data)")
        : finite          ? fmt::format("Newton did not converge in {} iterations", max_iterations_)
                          : std::string("the solution became non-finite (NaN or Inf)"),
        state.t);
    return false;
  }
  // Contact events: land on the earliest change of contact state (Illinois on the step length).
  std::vector<std::size_t> changed;
  for (std::size_t p = 0; p < contact_.size(); ++p)
    if (changed_in(next, p)) changed.push_back(p);
  if (changed.empty()) return true;
  double earliest = h;
  bool located_ok = true;
  for (std::size_t p : changed) {
    const auto g = [&](const dynamics::State& s) { return problem_.penetration(p, s.t, s.q); };
    // The bracket's start carries the current state's sign even when |δ| is at the tolerance.
    const double g0 = contact_[p] ? std::max(g(state), tolerance_) : std::min(g(state), -tolerance_);
    const dynamics::EventSearch search =
        dynamics::locate_event(integrator_, problem_, state, h, g0, g(next), g, tolerance_, trial_);
    result.event_trials += search.trials;
    located_ok = located_ok && search.converged;
    earliest = std::min(earliest, search.step);
  }
  if (!located_ok || !attempt(state, earliest, next, result)) {
    result.message = fmt::format(
        "contact event location failed at t = {:.6f} s (x = {:.3f} m): no step length met |delta| < {:g} m",
        state.t, problem_.contact_x(changed.front(), state.t), tolerance_);
    return false;
  }
  for (std::size_t p : changed) {
    const double delta = problem_.penetration(p, next.t, next.q);
    if (std::abs(delta) >= tolerance_ && !changed_in(next, p)) continue;  // another pantograph's event came first
    result.events.push_back({p, next.t, problem_.contact_x(p, next.t), static_cast<bool>(contact_[p]), std::abs(delta)});
    contact_[p] = !contact_[p];
  }
  return true;
}

}  // namespace ancat::simulation
