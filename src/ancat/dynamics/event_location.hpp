#pragma once
/// \file
/// Landing a step on an event g(state) = 0 inside [t_n, t_n + h]: the step is re-solved from t_n
/// with trial lengths chosen by the Illinois variant of regula falsi until |g| < tolerance
/// (methods.md §2.3; Dowell & Jarratt, BIT 12, 1972). Each trial is one integrator step.

#include <functional>

#include "ancat/dynamics/generalized_alpha.hpp"

namespace ancat::dynamics {

/// Result of an event search.
struct EventSearch {
  bool converged = false;  ///< |g| < tolerance reached
  double step = 0.0;       ///< step length landing on the event (s)
  double residual = 0.0;   ///< |g| at the located state
  int trials = 0;          ///< re-solved steps
};

/// Finds h* ∈ (0, h) with |g(state after h*)| < tolerance, given that g changes sign between
/// `state` (g0) and the state after h (g1). `located` receives the state after h*.
EventSearch locate_event(GeneralizedAlpha& integrator, SecondOrderProblem& problem, const State& state,
                         double h, double g0, double g1, const std::function<double(const State&)>& g,
                         double tolerance, State& located, int max_trials = 60);

}  // namespace ancat::dynamics
