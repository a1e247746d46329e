#include "ancat/io/run_config.hpp"

#include <cmath>

#include "ancat/core/error.hpp"
#include "ancat/io/damping_data.hpp"

namespace ancat::io {

namespace {

pantograph::PantographSpec read_pantograph(const ConfigSection& section) {
  const std::string model = section.string("model", "en50318-2002");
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
  damping::DampingSpec spec;
  const std::string model = damping.string("model", damping::to_string(spec.kind));
  if (const auto kind = damping::damping_kind(model))
    spec.kind = *kind;
  else
    damping.fail("model", "must be \"constant\", \"spatial\" or \"stochastic\"");
  const double seed = damping.number("seed", 1.0), sample = damping.number("sample", 0.0);
  if (!(seed >= 0.0 && seed < 9.007e15 && seed == std::floor(seed)))
    damping.fail("seed", "must be an integer >= 0");
  if (!(sample >= 0.0 && sample < 9.007e15 && sample == std::floor(sample)))
    damping.fail("sample", "must be an integer >= 0");
  spec.seed = static_cast<std::uint64_t>(seed);
  spec.sample = static_cast<std::uint64_t>(sample);
  spec.alpha_per_s = damping.number("alpha_per_s", spec.alpha_per_s);
  spec.beta_s = damping.number("beta_s", spec.beta_s);
  if (!(spec.alpha_per_s >= 0.0)) damping.fail("alpha_per_s", "must be >= 0");
  if (!(spec.beta_s >= 0.0)) damping.fail("beta_s", "must be >= 0");
  spec.symmetric_part = damping.boolean("symmetric_part", false);
  const std::string weights = damping.string("spline_weights", "stated");
  if (weights == "inverse_variance")
    spec.spline_weights = damping::SplineWeights::inverse_variance;
  else if (weights != "stated")
    damping.fail("spline_weights", "must be \"stated\" or \"inverse_variance\"");
  const std::string distribution = damping.string("distribution", "truncated_normal");
  if (distribution == "lognormal")
    spec.distribution = damping::CoefficientDistribution::lognormal;
  else if (distribution != "truncated_normal")
    damping.fail("distribution", "must be \"truncated_normal\" or \"lognormal\"");
  if (damping.contains("smoothing_p")) {
    spec.smoothing_p = damping.number("smoothing_p", 1.0);
    if (!(*spec.smoothing_p >= 0.0 && *spec.smoothing_p <= 1.0))
      damping.fail("smoothing_p", "must be in [0, 1]");
  }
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
  static const std::set<std::string> keys{
      "run.speed_kmh",           "run.distance_m",         "run.time_step_s",
      "run.integrator",          "run.hht_alpha",          "run.rho_infinity",
      "run.contact_tolerance_m", "run.newton_tolerance_m", "run.output_csv",
      "run.vtk_every_s",         "run.vtk_scale",          "run.pantograph",
      "run.formulation",         "damping.model",          "damping.alpha_per_s",
      "damping.beta_s",          "run.uplift_points_m",    "run.planar",
      "analysis.spans",          "analysis.range_m",       "analysis.cutoffs_Hz",
      "analysis.filter_order",   "damping.measurements",   "damping.smoothing_p",
      "damping.symmetric_part",  "damping.seed",           "damping.sample",
      "damping.spline_weights",  "damping.distribution"};
  return keys;
}

RunCase read_run_case(const ConfigDocument& document, const model::CatenarySpec& catenary,
                      double speed_override_kmh) {
  RunCase result;
  simulation::RunSpec& run = result.run;
  const ConfigSection section = document.root().section("run");
  if (speed_override_kmh != 0.0 && !(speed_override_kmh > 0.0 && speed_override_kmh < 600.0))
    throw core::ConfigError("--speed", 0, "speed", "must be in (0, 600) km/h");
  run.speed_kmh = speed_override_kmh > 0.0 ? speed_override_kmh : section.number("speed_kmh", 300.0);
  if (!(run.speed_kmh > 0.0 && run.speed_kmh < 600.0)) section.fail("speed_kmh", "must be in (0, 600) km/h");
  run.time_step_s = section.number("time_step_s", 5e-4);
  if (!(run.time_step_s >= 1e-6 && run.time_step_s <= 1e-2))
    section.fail("time_step_s", "must be in [1e-6, 1e-2] s");
  const std::string integrator = section.string("integrator", "hht");
  if (integrator == "hht") {
    const double alpha = section.number("hht_alpha", -0.05);
    if (!(alpha >= -1.0 / 3.0 && alpha <= 0.0)) section.fail("hht_alpha", "must be in [-1/3, 0]");
    run.integrator = dynamics::AlphaParameters::hht(alpha);
  } else if (integrator == "newmark") {
    run.integrator = dynamics::AlphaParameters::newmark();
  } else if (integrator == "generalized_alpha") {
    const double rho = section.number("rho_infinity", 0.8);
    if (!(rho >= 0.0 && rho <= 1.0)) section.fail("rho_infinity", "must be in [0, 1]");
    run.integrator = dynamics::AlphaParameters::generalized_alpha(rho);
  } else {
    section.fail("integrator", "must be \"hht\", \"newmark\" or \"generalized_alpha\"");
  }
  run.contact_tolerance_m = section.number("contact_tolerance_m", 1e-6);
  if (!(run.contact_tolerance_m > 0.0 && run.contact_tolerance_m <= 1e-3))
    section.fail("contact_tolerance_m", "must be in (0, 1e-3] m");
  run.step.tolerance = section.number("newton_tolerance_m", run.step.tolerance);  // default 1e-7 m
  if (!(run.step.tolerance > 0.0 && run.step.tolerance <= 1e-5))
    section.fail("newton_tolerance_m", "must be in (0, 1e-5] m");
  result.output_csv = section.boolean("output_csv", false);
  result.vtk_every_s = section.number("vtk_every_s", 0.0);
  if (!(result.vtk_every_s >= 0.0)) section.fail("vtk_every_s", "must be >= 0 (0: no ParaView output)");
  result.vtk_scale = section.number("vtk_scale", 20.0);
  if (!(result.vtk_scale > 0.0)) section.fail("vtk_scale", "must be > 0");
  run.uplift_points_m = section.numbers("uplift_points_m", {});
  for (double x : run.uplift_points_m)
    if (!(x >= 0.0 && x <= catenary.length()))
      section.fail("uplift_points_m", "point " + std::to_string(x) + " m is not on the contact wire");
  const std::string formulation = section.string("formulation", "nonlinear");
  if (formulation == "nonlinear")
    run.formulation = simulation::Formulation::nonlinear;
  else if (formulation == "linearised")
    run.formulation = simulation::Formulation::linearised;
  else
    section.fail("formulation", "must be \"nonlinear\" or \"linearised\"");
  run.planar = section.boolean("planar", false);

  const double first_span = catenary.support_x(1);
  const double wire_end = catenary.length();
  const std::vector<ConfigSection> entries = section.sections("pantograph");
  if (entries.empty()) {
    run.pantographs.push_back({pantograph::en50318_2002(), first_span});
  } else {
    for (std::size_t k = 0; k < entries.size(); ++k) {
      const ConfigSection& entry = entries[k];
      entry.reject_unknown_keys({"model", "start_m", "masses_kg", "stiffness_N_per_m", "damping_Ns_per_m",
                                 "static_force_N", "aero_a0_N", "aero_a1_N_per_kmh", "aero_a2_N_per_kmh2",
                                 "contact_stiffness_N_per_m", "lower_at_m"});
      if (k > 0 && !entry.contains("start_m"))
        entry.fail("start_m", "required for every pantograph after the first");
      const double start = entry.number("start_m", first_span);
      if (!(start >= 0.0 && start < wire_end))
        entry.fail("start_m", "must lie on the contact wire [0, " + std::to_string(wire_end) + ") m");
      simulation::PantographPlacement placement{read_pantograph(entry), start};
      if (entry.contains("lower_at_m")) {
        placement.lower_at_m = entry.number("lower_at_m", 0.0);
        if (!(placement.lower_at_m > start && placement.lower_at_m < wire_end))
          entry.fail("lower_at_m", "must lie ahead of start_m on the contact wire (" + std::to_string(start) +
                                       ", " + std::to_string(wire_end) + ") m");
      }
      run.pantographs.push_back(placement);
    }
  }
  double leading = 0.0;
  for (const auto& p : run.pantographs) leading = std::max(leading, p.start_x_m);
  const double room = catenary.support_x(catenary.spans.size() - 1) - leading;
  run.distance_m = section.number("distance_m", room);
  if (!(run.distance_m > 0.0 && leading + run.distance_m <= wire_end))
    section.fail("distance_m", "the leading pantograph must stay on the wire: at most " +
                                   std::to_string(wire_end - leading) + " m");

  result.damping = read_damping_spec(document);
  run.damping = damping::make_model(result.damping, catenary);

  const ConfigSection analysis = document.root().section("analysis");
  const std::size_t spans = catenary.spans.size();
  AnalysisSpec& a = result.analysis;
  a.start_m = catenary.support_x(spans > 2 ? 1 : 0);
  a.end_m = catenary.support_x(spans > 2 ? spans - 1 : spans);
  if (analysis.contains("spans")) {
    const std::vector<double> range = analysis.numbers("spans", {});
    if (range.size() != 2 || range[0] != std::floor(range[0]) || range[1] != std::floor(range[1]) ||
        !(range[0] >= 0.0 && range[0] <= range[1] && range[1] < static_cast<double>(spans)))
      analysis.fail("spans",
                    "must be [first, last] span indices with 0 <= first <= last < " + std::to_string(spans));
    a.start_m = catenary.support_x(static_cast<std::size_t>(range[0]));
    a.end_m = catenary.support_x(static_cast<std::size_t>(range[1]) + 1);
  }
  if (analysis.contains("range_m")) {
    const std::vector<double> range = analysis.numbers("range_m", {});
    if (range.size() != 2 || !(range[0] >= 0.0 && range[0] < range[1] && range[1] <= wire_end))
      analysis.fail("range_m", "must be [x0, x1] with 0 <= x0 < x1 <= " + std::to_string(wire_end) + " m");
    a.start_m = range[0];
    a.end_m = range[1];
  }
  a.cutoffs_hz = analysis.numbers("cutoffs_Hz", a.cutoffs_hz);
  if (a.cutoffs_hz.empty()) analysis.fail("cutoffs_Hz", "needs at least one cut-off");
  for (double f : a.cutoffs_hz)
    if (!(f > 0.0 && f <= 1000.0)) analysis.fail("cutoffs_Hz", "cut-offs must be in (0, 1000] Hz");
  const double order = analysis.number("filter_order", 4.0);
  if (!(order >= 1.0 && order <= 10.0 && order == std::floor(order)))
    analysis.fail("filter_order", "must be an integer in [1, 10]");
  a.filter_order = static_cast<int>(order);
  return result;
}

}  // namespace ancat::io
