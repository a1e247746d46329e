#pragma once
/// \file
/// Reads the `[run]`, `[[run.pantograph]]` and `[damping]` sections of a catenary file into a
/// simulation::RunSpec. Keys (all optional):
///   [run]     speed_kmh (300), distance_m (leading pantograph to the last span), time_step_s (5e-4),
///             integrator ("hht" | "newmark" | "generalized_alpha"), hht_alpha (−0.05),
///             rho_infinity (0.8), contact_tolerance_m (1e-6), newton_tolerance_m (1e-7),
///             formulation ("nonlinear" | "linearised"), uplift_points_m ([]), output_csv (false),
///             vtk_every_s (0: no ParaView output), vtk_scale (20: displacement exaggeration);
///             the mesh comes from [mesh]
///   [[run.pantograph]]  model (preset "en50318-2002" | "dsa380"), start_m (first: the second
///             support; others required), and any of masses_kg, stiffness_N_per_m,
///             damping_Ns_per_m, static_force_N, aero_a0_N, aero_a1_N_per_kmh, aero_a2_N_per_kmh2,
///             contact_stiffness_N_per_m to change the preset; preload ("start_point" |
///             "unloaded_wire": where the spring to ground is unloaded)
///   [damping] model ("constant" | "spatial" | "stochastic"), alpha_per_s (0.0125), beta_s (1e-4);
///             spatial: measurements (CSV path), smoothing_p (csaps' rule), symmetric_part (false),
///             pin_supports (true), spline_weights ("stated" | "inverse_variance"); stochastic: also seed (1), sample (0),
///             distribution ("truncated_normal" | "lognormal")
///   [analysis] spans ([first, last], 0-based; default all but the first and last span) or
///             range_m ([x0, x1], overrides spans), cutoffs_Hz ([20, 200]), filter_order (4)

#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "ancat/damping/damping_spec.hpp"
#include "ancat/io/toml_config.hpp"
#include "ancat/model/catenary_spec.hpp"
#include "ancat/simulation/interaction_run.hpp"

namespace ancat::io {

/// Section and filters of the contact-force statistics (EN 50317/50318 practice: the central
/// spans, away from run-in and run-out).
struct AnalysisSpec {
  double start_m = 0.0;                         ///< first track position of the section (m)
  double end_m = 0.0;                           ///< last track position (m)
  std::vector<double> cutoffs_hz{20.0, 200.0};  ///< low-pass cut-offs (Hz)
  int filter_order = 4;                         ///< Butterworth order (each direction)
};

/// Reads `[damping]`; a relative measurement path is taken from the working directory, else from
/// the configuration file's folder.
damping::DampingSpec read_damping_spec(const ConfigDocument& document);

/// Run settings and output choices.
struct RunCase {
  simulation::RunSpec run;   ///< the run
  AnalysisSpec analysis;     ///< statistics section and filters
  damping::DampingSpec damping;  ///< damping section (run.damping is its model)
  bool output_csv = false;   ///< also write series.csv
  double vtk_every_s = 0.0;  ///< ParaView snapshots every this many seconds (0: none)
  double vtk_scale = 20.0;   ///< displacement exaggeration in the snapshots
  std::string band;          ///< run.band preset ("20Hz", "200Hz"), empty when none was chosen
  std::vector<std::string> warnings;  ///< what the run will do that its keys did not ask for (run_case_warnings)
};

/// "" when every pantograph of `run` presses the wire up at `speed_kmh` (static + aerodynamic
/// uplift > 0), else what is wrong, naming the pantograph ("pantograph 1: the uplift force at …").
/// read_run_case checks the file's speed; `ancat run --speeds` and `ancat mc` check each of theirs.
std::string uplift_problem(const simulation::RunSpec& run, double speed_kmh);

/// Valid settings that would not do what they seem to: a pantograph that never reaches the
/// analysis section (its statistics fall back to its whole run), a lower_at_m it never reaches, a
/// cut-off at or above 0.45/Δt (no statistics there). One line each, for the commands to print.
std::vector<std::string> run_case_warnings(const RunCase& run_case);

/// The statistics section [start, end] (m) of `[analysis]` (`spans` or `range_m`; default: the
/// line without its first and last span) on `catenary`; a ConfigError (file, line, key) when out of
/// the line.
std::pair<double, double> read_analysis_section(const ConfigDocument& document, const model::CatenarySpec& catenary);

/// Reads and validates the run settings for `catenary`; `speed_override_kmh` > 0 replaces
/// run.speed_kmh. Throws core::ConfigError naming file, line and key.
RunCase read_run_case(const ConfigDocument& document, const model::CatenarySpec& catenary,
                      double speed_override_kmh = 0.0);

/// Keys of the run sections, for the catenary reader's unknown-key check.
const std::set<std::string>& run_section_keys();

}  // namespace ancat::io
