#pragma once
/// \file
/// Event stepping: a step of the integrator that lands on the earliest change of contact state of
/// any pantograph (separation or re-attachment, |δ| < δ_critical; seed Fig. 5, methods.md §2.3),
/// located by the Illinois method on the step length (dynamics/event_location.hpp).

#include <string>
#include <vector>

#include "ancat/dynamics/generalized_alpha.hpp"
#include "ancat/simulation/interaction_problem.hpp"
#include "ancat/simulation/interaction_run.hpp"

namespace ancat::simulation {

/// Steps an interaction problem from contact event to contact event.
class EventStepper {
 public:
  /// For `problem` integrated by `integrator` (at most `max_iterations` Newton iterations a step,
  /// for messages), with δ_critical `tolerance` (m), starting at `initial`.
  EventStepper(InteractionProblem& problem, dynamics::GeneralizedAlpha& integrator, int max_iterations,
               double tolerance, const dynamics::State& initial);
  /// Advances `state` by h, or less to land on a contact event, into `next`; counts iterations,
  /// factorisations, trials and events in `result`. False with result.message set on failure.
  bool advance(const dynamics::State& state, double h, dynamics::State& next, RunResult& result);

 private:
  bool attempt(const dynamics::State& state, double step, dynamics::State& out, RunResult& result);
  bool changed_in(const dynamics::State& s, std::size_t p) const;

  InteractionProblem& problem_;
  dynamics::GeneralizedAlpha& integrator_;
  int max_iterations_;
  double tolerance_;
  // Contact state of each pantograph; it switches only at a located event, so a state landed on
  // |δ| < tolerance does not count as a new change in the next step.
  std::vector<char> contact_;
  dynamics::State trial_;
  bool last_finite_ = true;      // whether the last attempt's Newton corrections were finite
  bool last_factorized_ = true;  // whether the last attempt could factorise its iteration matrix
};

}  // namespace ancat::simulation
