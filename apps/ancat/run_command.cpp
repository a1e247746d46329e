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
  std::string speed;  // as given: 300, 300km/h, 83.3m/s
};

int run_run_command(const RunCommandOptions& options) {
  const io::ConfigDocument document = io::ConfigDocument::load(options.common.file, options.common.overrides);
  const io::CatenaryCase input = io::read_catenary_case(document);
  const double speed_kmh = options.speed.empty() ? 0.0 : parse_speed_kmh(options.speed, "--speed");
  const io::RunCase run_case = io::read_run_case(document, input.spec, speed_kmh);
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
  fmt::print("{}", io::statistics_text(summary, run_case.analysis));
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
  command->add_option("--speed", options->speed,
                      "train speed, overrides run.speed_kmh: 300 (km/h), 300km/h or 83.3m/s")
      ->type_name("SPEED");
  return {command, [options] { return run_run_command(*options); }};
}

}  // namespace ancat::app
