#include "ancat/dynamics/event_location.hpp"

#include <cmath>

namespace ancat::dynamics {

EventSearch locate_event(GeneralizedAlpha& integrator, SecondOrderProblem& problem, const State& state,
                         double h, double g0, double g1, const std::function<double(const State&)>& g,
                         double tolerance, State& located, int max_trials) {
  EventSearch search;
  double low = 0.0, high = h, g_low = g0, g_high = g1;
  int side = 0;
  for (int trial = 1; trial <= max_trials; ++trial) {
    double s = (low * g_high - high * g_low) / (g_high - g_low);
    if (!(s > low && s < high)) s = 0.5 * (low + high);
    search.trials = trial;
    if (!integrator.step(problem, state, s, located).converged) return search;
    const double value = g(located);
    search.step = s;
    search.residual = std::abs(value);
    if (search.residual < tolerance) {
      search.converged = true;
      return search;
    }
    if ((value > 0.0) == (g_low > 0.0)) {
      low = s;
      g_low = value;
      if (side == 1) g_high *= 0.5;  // Illinois: halve the stale end's value
      side = 1;
    } else {
      high = s;
      g_high = value;
      if (side == -1) g_low *= 0.5;
      side = -1;
    }
  }
  return search;
}

}  // namespace ancat::dynamics
