#pragma once
/// \file
/// A dynamic run: pantographs lifted into contact on the shape-found catenary, then integrated at
/// the train speed with a variable step that lands on every contact separation and re-attachment
/// (|δ| < δ_critical, seed Fig. 5; methods.md §2.3).

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "ancat/damping/rayleigh.hpp"
#include "ancat/dynamics/generalized_alpha.hpp"
#include "ancat/pantograph/pantograph.hpp"
#include "ancat/simulation/interaction_problem.hpp"
#include "ancat/simulation/shaped_catenary.hpp"

namespace ancat::simulation {

/// Where a pantograph's spring to ground (the frame's, e.g. 50 N/m in EN 50318:2002) is unloaded,
/// which sets the mean contact force through the force that spring carries (issue #16).
enum class StaticReference {
  /// at the static state at the start point: the contact force at rest there is the uplift force
  /// (static + aerodynamic) exactly, and the spring carries the wire's height changes from there on
  start_point,
  /// where the head touches the unloaded wire at the start point: the spring carries the wire's
  /// static lift there too, so the contact force at rest is U / (1 + k_g/k_s + k_g·(Σ 1/k_i + e)),
  /// e the wire's static lift per newton at the start point (k_g·e ≈ 0.025, about 3 N of 120 N, in
  /// EN 50318:2002) — the other convention found in the literature
  unloaded_wire
};

/// "start_point" or "unloaded_wire".
std::string to_string(StaticReference reference);

/// A pantograph of the train and where it starts.
struct PantographPlacement {
  pantograph::PantographSpec spec;  ///< model
  double start_x_m = 0.0;           ///< contact position at t = 0 (m)
  StaticReference preload = StaticReference::start_point;  ///< where the spring to ground is unloaded
  /// Contact position (m) where the pantograph is lowered (its uplift force reverses over
  /// kLoweringTime_s, the head drops from the wire and the catenary vibrates freely); +∞: never.
  double lower_at_m = std::numeric_limits<double>::infinity();
};

/// Settings of a run.
struct RunSpec {
  double speed_kmh = 300.0;                                                      ///< train speed (km/h)
  std::vector<PantographPlacement> pantographs;                                  ///< one or more
  double distance_m = 0.0;                                                       ///< distance travelled (m)
  double time_step_s = 5e-4;                                                     ///< nominal step (s)
  dynamics::AlphaParameters integrator = dynamics::AlphaParameters::hht(-0.05);  ///< scheme
  /// Catenary damping (damping::make_model); default: constant Rayleigh with EN 50318:2018's α, β.
  std::shared_ptr<const damping::DampingModel> damping =
      std::make_shared<const damping::RayleighDamping>(damping::kDefaultAlpha_per_s, damping::kDefaultBeta_s);
  double contact_tolerance_m = 1e-6;                 ///< δ_critical for event location (m)
  dynamics::StepOptions step;                        ///< Newton settings per step
  Formulation formulation = Formulation::nonlinear;  ///< catenary model
  Precision precision = Precision::double_precision;  ///< storage of the fast path's matrices
  bool planar = false;                  ///< hold lateral DOFs at the lifted static state ((x, z) reduction)
  /// Diagnostic (docs/validation.md §1): the messenger's tensioning device held at its static
  /// position during the run — a fixed termination instead of a constant-force one.
  bool fixed_messenger_end = false;
  std::vector<double> uplift_points_m;  ///< extra contact-wire points to record (m)
};

/// A contact separation or re-attachment.
struct ContactEvent {
  std::size_t pantograph = 0;  ///< which pantograph
  double t_s = 0.0;            ///< time (s)
  double x_m = 0.0;            ///< contact position (m)
  bool separation = true;      ///< true: contact lost; false: regained
  double penetration_m = 0.0;  ///< |δ| reached at the located instant (m)
};

/// Time series and events of a run (every accepted step).
struct RunResult {
  bool completed = false;                     ///< reached the distance
  bool interrupted = false;                   ///< stopped by SIGINT/SIGTERM (core/interrupt.hpp) at t_s.back()
  std::string message;                        ///< failure: where (time, position) and why
  std::vector<double> t_s;                    ///< time of each step (s)
  std::vector<std::vector<double>> x_m;       ///< [pantograph][step] contact position (m)
  std::vector<std::vector<double>> force_N;   ///< [pantograph][step] contact force (N)
  std::vector<std::vector<double>> head_z_m;  ///< [pantograph][step] head height (m)
  /// [pantograph][mass][step] displacement of each mass from its unloaded reference (m)
  std::vector<std::vector<std::vector<double>>> pantograph_displacement_m;
  std::vector<double> uplift_points_x_m;  ///< the chosen points (m)
  std::vector<std::vector<double>>
      point_uplift_m;  ///< [point][step] contact-wire uplift from the shape state (m)
  std::vector<std::vector<double>>
      support_uplift_m;                 ///< [support][step] registration uplift from the shape state (m)
  std::vector<int> slack_droppers;      ///< slack droppers at each step
  std::vector<ContactEvent> events;     ///< located contact events
  long steps = 0;                       ///< accepted steps
  long newton_iterations = 0;           ///< total Newton iterations
  long factorizations = 0;              ///< iteration-matrix factorisations
  long event_trials = 0;                ///< re-solved steps spent locating events
  double static_contact_force_N = 0.0;  ///< first pantograph's force at t = 0 (N)
  double wall_time_s = 0.0;             ///< run time without shape finding (s)
};

/// Called after every accepted step (and at t = 0) with the state (catenary DOFs first, in the
/// numbering of the shaped catenary's system, then the pantographs') and the result so far (its last
/// entries belong to this state). The run works in a moving-first numbering (dynamic_numbering.hpp)
/// and renumbers its state back for the observer: a copy of three vectors a step, so pass one
/// only when it is needed.
using RunObserver = std::function<void(const dynamics::State&, const RunResult&)>;

/// Runs the interaction on a shape-found catenary (read only: runs may share it across threads).
/// `progress` (may be empty) is called with the fraction done (every 0.1 %), `observe` (may be empty) after
/// every accepted step. `member` (may be null): the run's membership of a batch sharing the
/// iteration matrix (batched_runs.hpp); the results do not depend on it.
RunResult run_interaction(const ShapedCatenary& shaped, const RunSpec& spec,
                          const std::function<void(double)>& progress = {}, const RunObserver& observe = {},
                          SharedIterationMatrix::Member* member = nullptr);

}  // namespace ancat::simulation
