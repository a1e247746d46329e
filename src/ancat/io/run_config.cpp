#include "ancat/io/run_config.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "ancat/core/error.hpp"
#include "ancat/io/band_preset.hpp"
#include "ancat/io/damping_data.hpp"
#include "ancat/io/run_parameters.hpp"

namespace ancat::io {

namespace {

pantograph::PantographSpec read_pantograph(const ConfigSection& section) {
  const std::string model = pantograph_parameters().string(section, "model");
  pantograph::PantographSpec p = pantograph::preset(model);
  if (p.name.empty())
    section.fail("model", "unknown pantograph model '" + model + "' (en50318-2002, dsa380)");
  p.masses_kg = section.numbers("masses_kg", p.masses_kg);
  p.stiffness_N_per_m = section.numbers("stiffness_N_per_m", p.stiffness_N_per_m);
  p.damping_Ns_per_m = section.numbers("damping_Ns_per_m", p.damping_Ns_per_m);
  p.static_force_N = section.number("static_force_N", p.static_force_N);
  p.aero_a0_N = section.number("aero_a0_N", p.aero_a0_N);
  p.aero_a1_N_per_kmh = section.number("aero_a1_N_per_kmh", p.aero_a1_N_per_kmh);
  p.aero_a2_N_per_kmh2 = section.number("aero_a2_N_per_kmh2", p.aero_a2_N_per_kmh2);
  p.contact_stiffness_N_per_m = section.number("contact_stiffness_N_per_m", p.contact_stiffness_N_per_m);
  for (const std::string& problem : pantograph::validate(p)) {
    const std::size_t colon = problem.find(':');
    section.fail(problem.substr(0, colon), problem.substr(colon + 2));
  }
  return p;
}

}  // namespace

damping::DampingSpec read_damping_spec(const ConfigDocument& document) {
  const ConfigSection damping = document.root().section("damping");
  const ParameterTable& keys = damping_parameters();
  damping::DampingSpec spec;
  const std::string model = keys.string(damping, "model");
  spec.kind = *damping::damping_kind(model);
  spec.seed = static_cast<std::uint64_t>(keys.number(damping, "seed"));
  spec.sample = static_cast<std::uint64_t>(keys.number(damping, "sample"));
  spec.alpha_per_s = keys.number(damping, "alpha_per_s");
  spec.beta_s = keys.number(damping, "beta_s");
  spec.symmetric_part = keys.boolean(damping, "symmetric_part");
  spec.pin_supports = keys.boolean(damping, "pin_supports");
  if (keys.string(damping, "spline_weights") == "inverse_variance")
    spec.spline_weights = damping::SplineWeights::inverse_variance;
  if (keys.string(damping, "distribution") == "lognormal")
    spec.distribution = damping::CoefficientDistribution::lognormal;
  if (damping.contains("smoothing_p")) spec.smoothing_p = keys.number(damping, "smoothing_p");
  if (spec.kind != damping::DampingKind::constant && !damping.contains("measurements"))
    damping.fail("measurements", "required for model = \"" + model + "\" (a CSV of measured alpha, beta)");
  if (damping.contains("measurements")) {  // also for ancat mc and ancat damping with model = "constant"
    std::filesystem::path file = damping.string("measurements", "");
    const std::filesystem::path base = std::filesystem::path(document.source_name()).parent_path();
    if (file.is_relative() && !std::filesystem::exists(file) && std::filesystem::exists(base / file))
      file = base / file;
    if (!std::filesystem::exists(file))
      damping.fail("measurements", "file '" + file.string() + "' not found");
    spec.measurements = read_damping_measurements(file);
  }
  return spec;
}

const std::set<std::string>& run_section_keys() {
  static const std::set<std::string> keys = run_dotted_keys();
  return keys;
}

std::pair<double, double> read_analysis_section(const ConfigDocument& document, const model::CatenarySpec& catenary) {
  const ConfigSection analysis = document.root().section("analysis");
  const std::size_t spans = catenary.spans.size();
  const double wire_end = catenary.length();
  double start = catenary.support_x(spans > 2 ? 1 : 0);
  double end = catenary.support_x(spans > 2 ? spans - 1 : spans);
  if (analysis.contains("spans")) {
    const std::vector<double> range = analysis.numbers("spans", {});
    if (range.size() != 2 || range[0] != std::floor(range[0]) || range[1] != std::floor(range[1]) ||
        !(range[0] >= 0.0 && range[0] <= range[1] && range[1] < static_cast<double>(spans)))
      analysis.fail("spans",
                    "must be [first, last] span indices with 0 <= first <= last < " + std::to_string(spans));
    start = catenary.support_x(static_cast<std::size_t>(range[0]));
    end = catenary.support_x(static_cast<std::size_t>(range[1]) + 1);
  }
  if (analysis.contains("range_m")) {
    const std::vector<double> range = analysis.numbers("range_m", {});
    constexpr double slack = 1e-6;  // m: the summed span lengths' rounding (1011.9999999999998 for 1012)
    if (range.size() != 2 || !(range[0] >= 0.0 && range[0] < range[1] && range[1] <= wire_end + slack))
      analysis.fail("range_m", fmt::format("must be [x0, x1] with 0 <= x0 < x1 <= {:g} m", wire_end));
    start = range[0];
    end = std::min(range[1], wire_end);
  }
  return {start, end};
}

namespace {

/// The first pantograph of `run` whose uplift force (static + aerodynamic) at `speed_kmh` is not
/// positive.
std::optional<std::size_t> pantograph_not_pressing(const simulation::RunSpec& run, double speed_kmh) {
  for (std::size_t k = 0; k < run.pantographs.size(); ++k)
    if (!(run.pantographs[k].spec.uplift_force(speed_kmh) > 0.0)) return k;
  return std::nullopt;
}

}  // namespace

std::string uplift_problem(const simulation::RunSpec& run, double speed_kmh) {
  const std::optional<std::size_t> k = pantograph_not_pressing(run, speed_kmh);
  if (!k) return "";
  return fmt::format("pantograph {}: the uplift force at {:g} km/h is {:.4g} N (static + aerodynamic): must be > 0 "
                     "(the pantograph presses the wire up)",
                     *k, speed_kmh, run.pantographs[*k].spec.uplift_force(speed_kmh));
}

std::vector<std::string> run_case_warnings(const RunCase& run_case) {
  std::vector<std::string> out;
  const simulation::RunSpec& run = run_case.run;
  const AnalysisSpec& a = run_case.analysis;
  for (std::size_t k = 0; k < run.pantographs.size(); ++k) {
    const simulation::PantographPlacement& p = run.pantographs[k];
    const double end = p.start_x_m + run.distance_m;
    if (!(std::min(end, a.end_m) > std::max(p.start_x_m, a.start_m)))
      out.push_back(fmt::format("pantograph {} runs {:g}–{:g} m and never reaches the analysis section {:g}–{:g} m: "
                                "its statistics are over its whole run, start included",
                                k, p.start_x_m, end, a.start_m, a.end_m));
    if (std::isfinite(p.lower_at_m) && p.lower_at_m > end)
      out.push_back(fmt::format("run.pantograph[{}].lower_at_m = {:g} m is never reached: the pantograph stops at {:g} m",
                                k, p.lower_at_m, end));
  }
  for (double cutoff : a.cutoffs_hz)
    if (cutoff >= 0.45 / run.time_step_s)
      out.push_back(fmt::format("analysis.cutoffs_Hz: {:g} Hz needs run.time_step_s below {:.3g} s (0.45 / cut-off): no "
                                "statistics at that cut-off",
                                cutoff, 0.45 / cutoff));
  return out;
}

RunCase read_run_case(const ConfigDocument& document, const model::CatenarySpec& catenary,
                      double speed_override_kmh) {
  RunCase result;
  simulation::RunSpec& run = result.run;
  const ConfigSection section = document.root().section("run");
  if (speed_override_kmh != 0.0 && !(speed_override_kmh > 0.0 && speed_override_kmh < 600.0))
    throw core::ConfigError("--speed", 0, "speed", "must be in (0, 600) km/h");
  const ParameterTable& keys = run_parameters();
  run.speed_kmh = speed_override_kmh > 0.0 ? speed_override_kmh : keys.number(section, "speed_kmh");
  const std::optional<BandPreset> band = band_preset(document);
  if (band) result.band = band->name;
  run.time_step_s = band && !section.contains("time_step_s") ? band->time_step_s : keys.number(section, "time_step_s");
  const std::string integrator = keys.string(section, "integrator");
  if (integrator == "hht")
    run.integrator = dynamics::AlphaParameters::hht(keys.number(section, "hht_alpha"));
  else if (integrator == "newmark")
    run.integrator = dynamics::AlphaParameters::newmark();
  else
    run.integrator = dynamics::AlphaParameters::generalized_alpha(keys.number(section, "rho_infinity"));
  run.contact_tolerance_m = keys.number(section, "contact_tolerance_m");
  run.step.tolerance = keys.number(section, "newton_tolerance_m");
  result.output_csv = keys.boolean(section, "output_csv");
  result.vtk_every_s = keys.number(section, "vtk_every_s");
  // Each snapshot is the whole mesh (and run.pvd lists them all): not one a step.
  if (result.vtk_every_s > 0.0 && result.vtk_every_s < 1e-3)
    section.fail("vtk_every_s", "must be 0 (no ParaView output) or >= 1e-3 s (each snapshot holds the whole mesh)");
  result.vtk_scale = keys.number(section, "vtk_scale");
  run.uplift_points_m = keys.numbers(section, "uplift_points_m");
  for (double x : run.uplift_points_m)
    if (!(x >= 0.0 && x <= catenary.length()))
      section.fail("uplift_points_m", "point " + std::to_string(x) + " m is not on the contact wire");
  run.formulation = keys.string(section, "formulation") == "nonlinear" ? simulation::Formulation::nonlinear
                                                                         : simulation::Formulation::linearised;
  run.planar = keys.boolean(section, "planar");
  run.fixed_messenger_end = keys.string(section, "messenger_end") == "fixed";
  if (keys.string(section, "precision") == "mixed") {
    if (run.formulation != simulation::Formulation::linearised)
      section.fail("precision", "\"mixed\" needs run.formulation = \"linearised\"");
    run.precision = simulation::Precision::mixed;
  }

  const double first_span = catenary.support_x(1);
  const double wire_end = catenary.length();
  const std::vector<ConfigSection> entries = section.sections("pantograph");
  if (entries.empty()) {
    run.pantographs.push_back({pantograph::en50318_2002(), first_span});
  } else {
    for (std::size_t k = 0; k < entries.size(); ++k) {
      const ConfigSection& entry = entries[k];
      entry.reject_unknown_keys(pantograph_parameters().keys());
      if (k > 0 && !entry.contains("start_m"))
        entry.fail("start_m", "required for every pantograph after the first");
      const double start = entry.number("start_m", first_span);
      if (!(start >= 0.0 && start < wire_end))
        entry.fail("start_m", "must lie on the contact wire [0, " + std::to_string(wire_end) + ") m");
      simulation::PantographPlacement placement{read_pantograph(entry), start};
      if (pantograph_parameters().string(entry, "preload") == "unloaded_wire")
        placement.preload = simulation::StaticReference::unloaded_wire;
      if (entry.contains("lower_at_m")) {
        placement.lower_at_m = entry.number("lower_at_m", 0.0);
        if (!(placement.lower_at_m > start && placement.lower_at_m < wire_end))
          entry.fail("lower_at_m", "must lie ahead of start_m on the contact wire (" + std::to_string(start) +
                                       ", " + std::to_string(wire_end) + ") m");
      }
      // Two pantographs of a train are metres apart: at one place their loads would simply add.
      for (std::size_t j = 0; j < run.pantographs.size(); ++j)
        if (std::abs(run.pantographs[j].start_x_m - start) < 1.0)
          entry.fail("start_m", fmt::format("{:g} m is within 1 m of pantograph {}'s start ({:g} m)", start, j,
                                            run.pantographs[j].start_x_m));
      run.pantographs.push_back(placement);
    }
  }
  double leading = 0.0;
  for (const auto& p : run.pantographs) leading = std::max(leading, p.start_x_m);
  const double room = catenary.support_x(catenary.spans.size() - 1) - leading;
  if (!section.contains("distance_m") && !(room > 0.0))
    section.fail("distance_m", fmt::format("no default: the leading pantograph starts at {:g} m, in the last span "
                                           "(the default runs to its start, {:g} m): give run.distance_m",
                                           leading, catenary.support_x(catenary.spans.size() - 1)));
  run.distance_m = section.number("distance_m", room);
  if (!(run.distance_m > 0.0 && leading + run.distance_m <= wire_end))
    section.fail("distance_m", fmt::format("the leading pantograph must stay on the wire: at most {:g} m",
                                           wire_end - leading));

  result.damping = read_damping_spec(document);
  run.damping = damping::make_model(result.damping, catenary);

  const ConfigSection analysis = document.root().section("analysis");
  AnalysisSpec& a = result.analysis;
  std::tie(a.start_m, a.end_m) = read_analysis_section(document, catenary);
  a.cutoffs_hz = analysis_parameters().numbers(analysis, "cutoffs_Hz");
  if (a.cutoffs_hz.empty()) analysis.fail("cutoffs_Hz", "needs at least one cut-off");
  // Each cut-off names its results ("20Hz" in summary.json, uniform_contact_force_20Hz_N in
  // series.h5): one given twice would collide there, after the whole run.
  for (std::size_t i = 0; i < a.cutoffs_hz.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (fmt::format("{:g}", a.cutoffs_hz[i]) == fmt::format("{:g}", a.cutoffs_hz[j]))
        analysis.fail("cutoffs_Hz", fmt::format("{:g} Hz is given twice", a.cutoffs_hz[i]));
  a.filter_order = analysis_parameters().integer(analysis, "filter_order");
  if (const std::optional<std::size_t> k = pantograph_not_pressing(run, run.speed_kmh)) {
    if (entries.empty()) section.fail("speed_kmh", uplift_problem(run, run.speed_kmh));
    entries[*k].fail("static_force_N", uplift_problem(run, run.speed_kmh));
  }
  result.warnings = run_case_warnings(result);
  return result;
}

}  // namespace ancat::io
