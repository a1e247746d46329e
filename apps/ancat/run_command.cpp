// `ancat run FILE [--speed KMH] [--out DIR] [--set key=value]...`: a dynamic run.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <CLI/CLI.hpp>

#include "ancat/core/atomic_file.hpp"
#include "ancat/core/error.hpp"
#include "ancat/core/interrupt.hpp"
#include "ancat/core/version.hpp"
#include "ancat/io/catenary_config.hpp"
#include "ancat/io/json_output.hpp"
#include "ancat/io/run_config.hpp"
#include "ancat/io/run_summary.hpp"
#include "ancat/io/series_output.hpp"
#include "ancat/io/vtk_output.hpp"
#include "ancat/simulation/batched_runs.hpp"
#include "ancat/simulation/memory_estimate.hpp"
#include "command.hpp"
#include "progress.hpp"

namespace ancat::app {

namespace {

struct RunCommandOptions {
  CommonOptions common;
  std::string speed;   // as given: 300, 300km/h, 83.3m/s
  std::string speeds;  // several, comma-separated: one batch
  std::string max_memory;  // --max-memory, as given
};

/// The shape-found catenary, its line on the console (flushed: a log shows it at once).
simulation::ShapedCatenary shape_for_runs(const io::CatenaryCase& input) {
  simulation::ShapedCatenary shaped = simulation::shape_catenary(input.spec, input.shape);
  if (!shaped.shape.converged) throw core::NumericalError(shaped.shape.message);
  fmt::print("shape finding: {} ({} DOF, {:.2f} s)\n", shaped.shape.message, shaped.system.dof_count(),
             shaped.wall_time_s);
  flush_output();
  return shaped;
}

/// The statistics on the console and summary.json, series.h5 (series.csv) in `out`.
void write_run(const std::filesystem::path& out, const io::ConfigDocument& document, const io::CatenaryCase& input,
               const io::RunCase& run_case, const simulation::ShapedCatenary& shaped,
               const simulation::RunResult& result, std::size_t vtk_snapshots, bool batched) {
  core::create_folder(out);
  const nlohmann::json summary = io::run_summary(document, input, run_case, shaped, result);
  fmt::print("{}", io::statistics_text(summary, run_case.analysis));
  const io::AnalysisSpec& analysis = run_case.analysis;
  io::write_series_hdf5(out / "series.h5", result, run_case.run.time_step_s, analysis.cutoffs_hz,
                        analysis.filter_order);
  if (run_case.output_csv) io::write_series_csv(out / "series.csv", result);
  io::write_json(out / "summary.json", summary);
  if (batched)  // the runs of a batch share the wall time: the batch line gives it
    fmt::print("{} steps, {} events, {:.3f} s simulated\n", result.steps, result.events.size(),
               summary["simulated_time_s"].get<double>());
  else
    fmt::print("{} steps, {} events, wall {:.1f} s for {:.3f} s simulated (real-time factor {:.3f})\n",
               result.steps, result.events.size(), result.wall_time_s, summary["simulated_time_s"].get<double>(),
               summary["real_time_factor"].get<double>());
  fmt::print("results in {}/ (summary.json, series.h5{}{})\n", out.string(),
             run_case.output_csv ? ", series.csv" : "",
             vtk_snapshots > 0 ? fmt::format(", vtk/run.pvd with {} snapshots", vtk_snapshots) : "");
}

/// `ancat run --speeds`: the speeds as one batch sharing the iteration matrix (bitwise the runs
/// alone), each into out/<speed>kmh/.
int run_speeds(const RunCommandOptions& options, const io::ConfigDocument& document, const io::CatenaryCase& input) {
  const std::vector<double> speeds = parse_speed_list(options.speeds, 0.0);
  std::vector<io::RunCase> cases;
  std::vector<simulation::RunSpec> runs;
  for (double speed : speeds) {
    cases.push_back(io::read_run_case(document, input.spec, speed));
    if (cases.back().vtk_every_s > 0.0)
      throw core::ConfigError(options.common.file, 0, "run.vtk_every_s",
                              "snapshots are written by single-speed runs: drop --speeds or set 0");
    cases.back().run.damping = cases.front().run.damping;  // one model: one iteration matrix
    runs.push_back(cases.back().run);
  }
  print_warnings(cases.front().warnings);  // the same at every speed
  simulation::check_memory(simulation::estimate_memory(input.spec, runs), parse_memory_limit(options.max_memory),
                           "--max-memory");
  const std::filesystem::path out = results_folder(options.common, "run");
  const simulation::RunSpec& first = runs.front();
  fmt::print("ancat {} run: {}, {} speeds ({} km/h) as one batch, {} pantograph(s), {:.1f} m, dt {:g} s, {}\n",
             version_string, input.spec.name, speeds.size(), fmt::join(speeds, ", "), first.pantographs.size(),
             first.distance_m, first.time_step_s, first.integrator.name);
  flush_output();
  const simulation::ShapedCatenary shaped = shape_for_runs(input);
  // The batch's fraction done: its runs' simulated time over their total.
  std::vector<double> done(runs.size(), 0.0), duration;
  double total = 0.0;
  for (const simulation::RunSpec& run : runs) {
    duration.push_back(run.distance_m / (run.speed_kmh / 3.6));
    total += duration.back();
  }
  Progress progress("batch");
  simulation::BatchOptions batch;
  batch.progress = [&](std::size_t i, double fraction) {
    done[i] = fraction * duration[i];
    double sum = 0.0;
    for (double d : done) sum += d;
    progress.update(sum / total);
  };
  const auto began = std::chrono::steady_clock::now();
  const std::vector<simulation::RunResult> results = simulation::run_batched(shaped, runs, batch);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  progress.finish();
  std::string failure;
  double simulated = 0.0;
  for (std::size_t i = 0; i < results.size(); ++i) {
    fmt::print("--- {:g} km/h\n", speeds[i]);
    if (results[i].t_s.empty()) {  // failed before its first step (the static lift): no series to write
      fmt::print("failed before the first step: {}\n", results[i].message);
      if (failure.empty()) failure = fmt::format("{:g} km/h: {}", speeds[i], results[i].message);
      continue;
    }
    write_run(out / fmt::format("{:g}kmh", speeds[i]), document, input, cases[i], shaped, results[i], 0, true);
    if (!results[i].completed && failure.empty()) failure = fmt::format("{:g} km/h: {}", speeds[i], results[i].message);
    simulated += results[i].t_s.empty() ? 0.0 : results[i].t_s.back();
  }
  fmt::print("batch of {} runs: wall {:.1f} s for {:.3f} s simulated in all (real-time factor {:.3f})\n",
             results.size(), wall, simulated, simulated / wall);
  for (std::size_t i = 0; i < results.size(); ++i)
    if (results[i].interrupted)
      throw core::Interrupted(core::interrupt_signal(),
                              fmt::format("{}; what was simulated is in {}/<speed>kmh/ (summary.json \"status\": "
                                          "\"interrupted\")",
                                          results[i].message, out.string()));
  if (!failure.empty()) throw core::NumericalError(failure);
  return 0;
}

int run_run_command(const RunCommandOptions& options) {
  const core::InterruptScope interrupts;  // SIGINT/SIGTERM stop the run at the next step, results written
  const io::ConfigDocument document = io::ConfigDocument::load(options.common.file, options.common.overrides);
  const io::CatenaryCase input = io::read_catenary_case(document);
  if (!options.speeds.empty()) {
    if (!options.speed.empty())
      throw core::ConfigError("--speeds", 0, "speeds", "give --speed or --speeds, not both");
    return run_speeds(options, document, input);
  }
  const double speed_kmh = options.speed.empty() ? 0.0 : parse_speed_kmh(options.speed, "--speed");
  const io::RunCase run_case = io::read_run_case(document, input.spec, speed_kmh);
  const simulation::RunSpec& run = run_case.run;
  print_warnings(run_case.warnings);
  simulation::check_memory(simulation::estimate_memory(input.spec, {run}), parse_memory_limit(options.max_memory),
                           "--max-memory");
  const std::filesystem::path out = results_folder(options.common, "run");
  fmt::print("ancat {} run: {}, {:.0f} km/h, {} pantograph(s), {:.1f} m, dt {:g} s, {}\n", version_string,
             input.spec.name, run.speed_kmh, run.pantographs.size(), run.distance_m, run.time_step_s,
             run.integrator.name);
  flush_output();
  const simulation::ShapedCatenary shaped = shape_for_runs(input);
  // ParaView snapshots as the run goes (none unless run.vtk_every_s > 0).
  io::VtkRecorder vtk(out, shaped, run_case.vtk_every_s, run_case.vtk_scale);
  // Only with snapshots: an observer costs the run a copy of its state a step (interaction_run.hpp).
  simulation::RunObserver observe;
  if (run_case.vtk_every_s > 0.0)
    observe = [&vtk](const dynamics::State& state, const simulation::RunResult& so_far) { vtk.observe(state, so_far); };
  Progress progress("run");
  const simulation::RunResult result =
      simulation::run_interaction(shaped, run, [&progress](double f) { progress.update(f); }, observe);
  progress.finish();
  // A run that failed before its first step (the static lift of the pantographs) has no series:
  // nothing to write or summarise (before: the summary indexed the empty series, undefined).
  if (result.t_s.empty()) throw core::NumericalError(result.message);
  write_run(out, document, input, run_case, shaped, result, vtk.count(), false);
  if (result.interrupted)
    throw core::Interrupted(core::interrupt_signal(),
                            fmt::format("{}; what was simulated is in {}/ (summary.json \"status\": \"interrupted\")",
                                        result.message, out.string()));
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
  command
      ->add_option("--speeds", options->speeds,
                   "several speeds, comma-separated (160,190,220): run as one batch sharing the iteration "
                   "matrix (linearised), results in OUT/<speed>kmh/")
      ->type_name("LIST");
  add_memory_option(*command, options->max_memory);
  return {command, [options] { return run_run_command(*options); }};
}

}  // namespace ancat::app
