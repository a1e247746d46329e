// `ancat run FILE [--speed KMH] [--out DIR] [--set key=value]...`: a dynamic run.

#include <cmath>
#include <cstdio>
#include <memory>

#include <unistd.h>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "ancat/core/error.hpp"
#include "ancat/core/version.hpp"
#include "ancat/io/catenary_config.hpp"
#include "ancat/io/json_output.hpp"
#include "ancat/io/run_config.hpp"
#include "ancat/io/series_output.hpp"
#include "ancat/io/vtk_output.hpp"
#include "ancat/postprocess/resample.hpp"
#include "ancat/postprocess/statistics.hpp"
#include "ancat/simulation/interaction_run.hpp"
#include "command.hpp"
#include "run_figures.hpp"

namespace ancat::app {

namespace {

struct RunCommandOptions {
  CommonOptions common;
  double speed_kmh = 0.0;
};

/// Raw contact-force figures of one pantograph over [x0, x1] (time-weighted; the filtered EN 50367
/// statistics come with the results module).
struct RawStatistics {
  double mean = 0.0, std = 0.0, max = -1e300, min = 1e300, loss_percent = 0.0;
  int losses = 0;
};

RawStatistics raw_statistics(const simulation::RunResult& r, std::size_t p, double x0, double x1) {
  RawStatistics s;
  double weight = 0.0, sum = 0.0, squares = 0.0;
  for (std::size_t i = 1; i < r.t_s.size(); ++i) {
    const double xa = r.x_m[p][i - 1], xb = r.x_m[p][i];
    if (xa < x0 || xb > x1) continue;
    const double dt = r.t_s[i] - r.t_s[i - 1];
    const double f = 0.5 * (r.force_N[p][i - 1] + r.force_N[p][i]);
    weight += dt;
    sum += f * dt;
    squares += 0.5 * (r.force_N[p][i - 1] * r.force_N[p][i - 1] + r.force_N[p][i] * r.force_N[p][i]) * dt;
    s.max = std::max(s.max, r.force_N[p][i]);
    s.min = std::min(s.min, r.force_N[p][i]);
  }
  if (weight <= 0.0) return s;
  s.mean = sum / weight;
  s.std = std::sqrt(std::max(0.0, squares / weight - s.mean * s.mean));
  double lost = 0.0, since = -1.0;
  for (const auto& e : r.events) {
    if (e.pantograph != p || e.x_m < x0 || e.x_m > x1) continue;
    if (e.separation) {
      since = e.t_s;
      ++s.losses;
    } else if (since >= 0.0) {
      lost += e.t_s - since;
      since = -1.0;
    }
  }
  s.loss_percent = 100.0 * lost / weight;
  return s;
}

/// Track positions of the supports and contact-wire droppers (for plots).
nlohmann::json layout_of(const mesh::CatenaryMesh& catenary) {
  std::vector<double> supports, droppers;
  for (const auto& s : catenary.supports) supports.push_back(s.x_m);
  for (const auto& d : catenary.droppers) droppers.push_back(d.x_m);
  return {{"supports_x_m", supports}, {"droppers_x_m", droppers}};
}

int run_run_command(const RunCommandOptions& options) {
  const io::ConfigDocument document = io::ConfigDocument::load(options.common.file, options.common.overrides);
  const io::CatenaryCase input = io::read_catenary_case(document);
  const io::RunCase run_case = io::read_run_case(document, input.spec, options.speed_kmh);
  const simulation::RunSpec& run = run_case.run;
  const std::filesystem::path out = results_folder(options.common, "run");
  fmt::print("ancat {} run: {}, {:.0f} km/h, {} pantograph(s), {:.1f} m, dt {:g} s, {}\n", version_string,
             input.spec.name, run.speed_kmh, run.pantographs.size(), run.distance_m, run.time_step_s,
             run.integrator.name);
  simulation::ShapedCatenary shaped = simulation::shape_catenary(input.spec, input.shape);
  if (!shaped.shape.converged) throw core::NumericalError(shaped.shape.message);
  fmt::print("shape finding: {} ({} DOF, {:.2f} s)\n", shaped.shape.message, shaped.system.dof_count(),
             shaped.wall_time_s);
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  const auto progress = [terminal](double fraction) {
    if (!terminal) return;
    const int filled = static_cast<int>(fraction * 40.0);
    std::fprintf(stderr, "\r[%s%s] %3.0f %%", std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(40 - filled), '.').c_str(), 100.0 * fraction);
    std::fflush(stderr);
  };
  // ParaView snapshots as the run goes (none unless run.vtk_every_s > 0).
  std::unique_ptr<io::VtkSeries> vtk;
  double next_snapshot = 0.0;
  std::vector<double> head_static;
  const auto observe = [&](const dynamics::State& state, const simulation::RunResult& so_far) {
    if (run_case.vtk_every_s <= 0.0 || state.t < next_snapshot - 1e-12) return;
    if (!vtk) {
      vtk = std::make_unique<io::VtkSeries>(out, shaped.system, shaped.catenary, shaped.shape.q,
                                            run_case.vtk_scale);
      for (const auto& heads : so_far.head_z_m) head_static.push_back(heads.back());
    }
    std::vector<io::PantographSnapshot> heads;
    for (std::size_t p = 0; p < so_far.x_m.size(); ++p)
      heads.push_back(
          {so_far.x_m[p].back(), so_far.head_z_m[p].back(), head_static[p], so_far.force_N[p].back()});
    vtk->write(state.t, state.q, heads);
    next_snapshot += run_case.vtk_every_s;
  };
  const simulation::RunResult result = simulation::run_interaction(shaped, run, progress, observe);
  if (terminal) std::fprintf(stderr, "\r%60s\r", "");

  const double simulated = result.t_s.empty() ? 0.0 : result.t_s.back();
  nlohmann::json pantographs = nlohmann::json::array();
  const io::AnalysisSpec& analysis = run_case.analysis;
  const double x0 = analysis.start_m, x1 = analysis.end_m;
  fmt::print("contact force, raw (unfiltered), positions {:.1f}-{:.1f} m:\n", x0, x1);
  fmt::print("  pantograph  model          mean_N   std_N   max_N   min_N  losses  loss_%\n");
  for (std::size_t p = 0; p < run.pantographs.size(); ++p) {
    const RawStatistics s = raw_statistics(result, p, x0, x1);
    fmt::print("  {:10d}  {:12s} {:7.1f} {:7.1f} {:7.1f} {:7.1f} {:7d} {:7.3f}\n", p,
               run.pantographs[p].spec.name, s.mean, s.std, s.max, s.min, s.losses, s.loss_percent);
    nlohmann::json events = nlohmann::json::array();
    for (const auto& e : result.events)
      if (e.pantograph == p)
        events.push_back({{"t_s", e.t_s},
                          {"x_m", e.x_m},
                          {"type", e.separation ? "separation" : "reattachment"},
                          {"penetration_m", e.penetration_m}});
    std::vector<double> window;
    const nlohmann::json stats =
        filtered_statistics(result, run, p, x0, x1, window, analysis.cutoffs_hz, analysis.filter_order);
    pantographs.push_back({{"model", run.pantographs[p].spec.name},
                           {"stats", stats},
                           {"analysis_window_m", window},
                           {"contact_events", events},
                           {"start_m", run.pantographs[p].start_x_m},
                           {"uplift_force_N", run.pantographs[p].spec.uplift_force(run.speed_kmh)},
                           {"raw",
                            {{"mean_N", s.mean},
                             {"std_N", s.std},
                             {"max_N", s.max},
                             {"min_N", s.min},
                             {"contact_losses", s.losses},
                             {"contact_loss_percent", s.loss_percent}}}});
  }
  for (double cutoff : analysis.cutoffs_hz) {
    const std::string key = fmt::format("{:g}Hz", cutoff);
    if (pantographs.empty() || !pantographs[0]["stats"].contains(key)) continue;
    fmt::print("contact force, 0-{:g} Hz (zero-phase Butterworth, order {}) in each analysis window:\n",
               cutoff, analysis.filter_order);
    fmt::print(
        "  pantograph  window_m          mean_N   std_N   max_N   min_N  Fm+3s_N  Fm-3s_N  loss_%  dz_mm\n");
    for (std::size_t p = 0; p < pantographs.size(); ++p) {
      const nlohmann::json& entry = pantographs[p];
      if (!entry["stats"].contains(key)) continue;
      const nlohmann::json& s = entry["stats"][key];
      fmt::print(
          "  {:10d}  {:6.1f}-{:<8.1f} {:7.1f} {:7.1f} {:7.1f} {:7.1f} {:8.1f} {:8.1f} {:7.3f} {:6.1f}\n", p,
          entry["analysis_window_m"][0].get<double>(), entry["analysis_window_m"][1].get<double>(),
          s["mean_N"].get<double>(), s["std_N"].get<double>(), s["max_N"].get<double>(),
          s["min_N"].get<double>(), s["stat_max_N"].get<double>(), s["stat_min_N"].get<double>(),
          s["contact_loss_percent"].get<double>(), 1e3 * s["height_range_m"].get<double>());
    }
  }
  // Maximum uplift of each steady arm in the analysis section, over the whole run.
  nlohmann::json uplift = nlohmann::json::array();
  for (std::size_t k = 0; k < shaped.catenary.supports.size(); ++k) {
    const double xs = shaped.catenary.supports[k].x_m;
    if (xs < x0 - 1e-9 || xs > x1 + 1e-9) continue;
    const std::vector<double>& series = result.support_uplift_m[k];
    uplift.push_back(
        {{"support", k},
         {"x_m", xs},
         {"uplift_max_m", series.empty() ? 0.0 : *std::max_element(series.begin(), series.end())}});
  }
  nlohmann::json summary{
      {"ancat_version", version_string},
      {"command", "run"},
      {"input", document.source_name()},
      {"overrides", document.overrides()},
      {"completed", result.completed},
      {"message", result.message},
      {"settings",
       {{"speed_kmh", run.speed_kmh},
        {"distance_m", run.distance_m},
        {"time_step_s", run.time_step_s},
        {"integrator", run.integrator.name},
        {"alpha_m", run.integrator.alpha_m},
        {"alpha_f", run.integrator.alpha_f},
        {"formulation", run.formulation == simulation::Formulation::nonlinear ? "nonlinear" : "linearised"},
        {"planar", run.planar},
        {"rayleigh_alpha_per_s", run.rayleigh_alpha_per_s},
        {"rayleigh_beta_s", run.rayleigh_beta_s},
        {"damping_model", run_case.damping.model},
        {"damping_measurements", run_case.damping.measurements.source},
        {"contact_tolerance_m", run.contact_tolerance_m},
        {"contact_element_length_m", input.spec.mesh.contact_element_length_m},
        {"element_length_m", input.spec.mesh.element_length_m}}},
      {"dof", shaped.system.dof_count()},
      {"shape_wall_time_s", shaped.wall_time_s},
      {"wall_time_s", result.wall_time_s},
      {"simulated_time_s", simulated},
      {"real_time_factor", result.wall_time_s > 0.0 ? simulated / result.wall_time_s : 0.0},
      {"steps", result.steps},
      {"newton_iterations", result.newton_iterations},
      {"factorizations", result.factorizations},
      {"event_trials", result.event_trials},
      {"contact_events", result.events.size()},
      {"pantographs", pantographs},
      {"analysis",
       {{"range_m", {x0, x1}}, {"cutoffs_Hz", analysis.cutoffs_hz}, {"filter_order", analysis.filter_order}}},
      {"uplift_max_m", uplift},
      {"layout", layout_of(shaped.catenary)}};
  io::write_series_hdf5(out / "series.h5", result, run.time_step_s, analysis.cutoffs_hz,
                        analysis.filter_order);
  if (run_case.output_csv) io::write_series_csv(out / "series.csv", result);
  io::write_json(out / "summary.json", summary);
  fmt::print("{} steps, {} events, wall {:.1f} s for {:.3f} s simulated (real-time factor {:.3f})\n",
             result.steps, result.events.size(), result.wall_time_s, simulated,
             result.wall_time_s > 0.0 ? simulated / result.wall_time_s : 0.0);
  fmt::print("results in {}/ (summary.json, series.h5{}{})\n", out.string(),
             run_case.output_csv ? ", series.csv" : "",
             vtk ? fmt::format(", vtk/run.pvd with {} snapshots", vtk->count()) : "");
  if (!result.completed) throw core::NumericalError(result.message);
  return 0;
}

}  // namespace

Command add_run_command(CLI::App& app) {
  auto options = std::make_shared<RunCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "run",
      "Dynamic pantograph-catenary run: shape finding, pantographs lifted into contact, implicit "
      "integration with located contact events; writes summary.json and series.h5");
  add_common_options(*command, options->common, true);
  command->add_option("--speed", options->speed_kmh, "train speed (km/h), overrides run.speed_kmh");
  return {command, [options] { return run_run_command(*options); }};
}

}  // namespace ancat::app
