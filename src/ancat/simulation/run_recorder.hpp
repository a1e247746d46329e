#pragma once
/// \file
/// What a run records at every accepted step: per pantograph the contact position, force, head
/// height and mass displacements; the contact-wire uplift at chosen points and at the supports'
/// registration points; the number of slack droppers.

#include <vector>

#include "ancat/contact/contact_wire.hpp"
#include "ancat/dynamics/second_order_problem.hpp"
#include "ancat/simulation/interaction_problem.hpp"
#include "ancat/simulation/interaction_run.hpp"
#include "ancat/simulation/shaped_catenary.hpp"

namespace ancat::simulation {

/// Appends each accepted state to a RunResult.
class RunRecorder {
 public:
  /// Sizes `result`'s series for `problem`'s pantographs, the `uplift_points_m` (m) on `wire` and
  /// the supports of `shaped`; uplifts are measured from the shape-found state.
  RunRecorder(const ShapedCatenary& shaped, const contact::ContactWire& wire, const InteractionProblem& problem,
              const std::vector<double>& uplift_points_m, RunResult& result);
  /// Records the state s.
  void record(const dynamics::State& s);

 private:
  const assembly::System& system_;
  const contact::ContactWire& wire_;
  const InteractionProblem& problem_;
  RunResult& result_;
  std::vector<contact::WirePoint> uplift_points_;
  std::vector<double> uplift_points_z0_;
  std::vector<Index> registration_z_;
  std::vector<double> registration_z0_;
};

}  // namespace ancat::simulation
