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
#include "ancat/io/run_summary.hpp"
#include "ancat/io/series_output.hpp"
#include "ancat/io/vtk_output.hpp"
#include "ancat/simulation/interaction_run.hpp"
#include "command.hpp"

namespace ancat::app {

namespace {

struct RunCommandOptions {
  CommonOptions common;
  double speed_kmh = 0.0;
};

/// The console tables: raw figures, then the filtered ones per cut-off.
void print_statistics(const nlohmann::json& summary, const io::AnalysisSpec& analysis) {
  const nlohmann::json& pantographs = summary["pantographs"];
  fmt::print("contact force, raw (unfiltered), positions {:.1f}-{:.1f} m:\n", analysis.start_m, analysis.end_m);
  fmt::print("  pantograph  model          mean_N   std_N   max_N   min_N  losses  loss_%\n");
  for (std::size_t p = 0; p < pantographs.size(); ++p) {
    const nlohmann::json& s = pantographs[p]["raw"];
    fmt::print("  {:10d}  {:12s} {:7.1f} {:7.1f} {:7.1f} {:7.1f} {:7d} {:7.3f}\n", p,
               pantographs[p]["model"].get<std::string>(), s["mean_N"].get<double>(), s["std_N"].get<double>(),
               s["max_N"].get<double>(), s["min_N"].get<double>(), s["contact_losses"].get<int>(),
               s["contact_loss_percent"].get<double>());
  }
  for (double cutoff : analysis.cutoffs_hz) {
    const std::string key = fmt::format("{:g}Hz", cutoff);
    if (pantographs.empty() || !pantographs[0]["stats"].contains(key)) continue;
    fmt::print("contact force, 0-{:g} Hz (zero-phase Butterworth, order {}) in each analysis window:\n", cutoff,
               analysis.filter_order);
    fmt::print(
        "  pantograph  window_m          mean_N   std_N   max_N   min_N  Fm+3s_N  Fm-3s_N  loss_%  dz_mm\n");
    for (std::size_t p = 0; p < pantographs.size(); ++p) {
      const nlohmann::json& entry = pantographs[p];
      if (!entry["stats"].contains(key)) continue;
      const nlohmann::json& s = entry["stats"][key];
      fmt::print("  {:10d}  {:6.1f}-{:<8.1f} {:7.1f} {:7.1f} {:7.1f} {:7.1f} {:8.1f} {:8.1f} {:7.3f} {:6.1f}\n", p,
                 entry["analysis_window_m"][0].get<double>(), entry["analysis_window_m"][1].get<double>(),
                 s["mean_N"].get<double>(), s["std_N"].get<double>(), s["max_N"].get<double>(),
                 s["min_N"].get<double>(), s["stat_max_N"].get<double>(), s["stat_min_N"].get<double>(),
                 s["contact_loss_percent"].get<double>(), 1e3 * s["height_range_m"].get<double>());
    }
  }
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
  io::VtkRecorder vtk(out, shaped, run_case.vtk_every_s, run_case.vtk_scale);
  const auto observe = [&vtk](const dynamics::State& state, const simulation::RunResult& so_far) {
    vtk.observe(state, so_far);
  };
  const simulation::RunResult result = simulation::run_interaction(shaped, run, progress, observe);
  if (terminal) std::fprintf(stderr, "\r%60s\r", "");

  const nlohmann::json summary = io::run_summary(document, input, run_case, shaped, result);
  print_statistics(summary, run_case.analysis);
  const io::AnalysisSpec& analysis = run_case.analysis;
  io::write_series_hdf5(out / "series.h5", result, run.time_step_s, analysis.cutoffs_hz,
                        analysis.filter_order);
  if (run_case.output_csv) io::write_series_csv(out / "series.csv", result);
  io::write_json(out / "summary.json", summary);
  fmt::print("{} steps, {} events, wall {:.1f} s for {:.3f} s simulated (real-time factor {:.3f})\n",
             result.steps, result.events.size(), result.wall_time_s, summary["simulated_time_s"].get<double>(),
             summary["real_time_factor"].get<double>());
  fmt::print("results in {}/ (summary.json, series.h5{}{})\n", out.string(),
             run_case.output_csv ? ", series.csv" : "",
             vtk.count() > 0 ? fmt::format(", vtk/run.pvd with {} snapshots", vtk.count()) : "");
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
