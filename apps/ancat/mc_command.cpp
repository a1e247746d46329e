// `ancat mc FILE --samples N [--seed S] [--threads T] [--speeds 160,190,...] [--resume] --out DIR`:
// the Monte Carlo campaign of campaign::run_campaign (samples.jsonl line by line, resumable;
// campaign.json), with its progress and the 0-20 Hz standard deviations printed.

#include <cstdio>
#include <memory>

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "ancat/campaign/campaign.hpp"
#include "ancat/campaign/campaign_identity.hpp"
#include "ancat/core/error.hpp"
#include "ancat/core/interrupt.hpp"
#include "ancat/core/version.hpp"
#include "ancat/io/catenary_config.hpp"
#include "ancat/simulation/memory_estimate.hpp"
#include "command.hpp"
#include "progress.hpp"

namespace ancat::app {

namespace {

struct McOptions {
  CommonOptions common;
  int samples = 10;
  std::uint64_t seed = 1;
  int threads = 1;
  std::string speeds;
  bool resume = false;
  std::string max_memory;  // --max-memory, as given
};

void print_progress(const campaign::CampaignStarted& s, const std::string& name, const McOptions& options,
                    std::size_t speeds) {
  if (s.rank != 0) return;
  fmt::print("ancat {} mc: {}, {} speed(s), {} samples each, seed {}, {} thread(s); {} run(s) to do{}\n",
             version_string, name, speeds, options.samples, options.seed, options.threads, s.to_do,
             s.already_done == 0 ? "" : fmt::format(" ({} already in samples.jsonl)", s.already_done));
  if (s.ranks > 1) fmt::print("  spread over {} MPI ranks\n", s.ranks);
  std::fflush(stdout);
}

void print_run(const campaign::RunFinished& r) {
  fmt::print("{}[{}/{}] {:g} km/h {} #{}: {} ({:.1f} s), about {} left\n",
             r.ranks > 1 ? fmt::format("rank {} ", r.rank) : "", r.finished, r.mine, r.speed_kmh, r.kind, r.index,
             r.status, r.wall_time_s, clock_text(r.seconds_left));
  std::fflush(stdout);
}

void print_deviations(const nlohmann::json& summary, const std::vector<double>& speeds) {
  fmt::print("standard deviation of the 0-20 Hz contact force over the stochastic samples (mean ± MC error):\n");
  for (double speed : speeds)
    for (const auto& [p, cutoffs] : summary["speeds"][fmt::format("{:g}", speed)]["stochastic"]["pantographs"].items()) {
      if (!cutoffs.contains("20Hz")) continue;
      const nlohmann::json& std_n = cutoffs["20Hz"]["std_N"];
      fmt::print("  {:6g} km/h  pantograph {}  {:8.3f} ± {:.3f} N  (min {:.3f}, max {:.3f}, {} samples)\n", speed,
                 p, std_n["mean"].get<double>(), std_n["standard_error"].get<double>(), std_n["min"].get<double>(),
                 std_n["max"].get<double>(), std_n["count"].get<int>());
    }
}

int run_mc_command(const McOptions& options) {
  const io::ConfigDocument document = io::ConfigDocument::load(options.common.file, options.common.overrides);
  const io::CatenaryCase input = io::read_catenary_case(document);
  campaign::CampaignSpec spec{input.spec, input.shape, io::read_run_case(document, input.spec), {},
                              options.samples, options.seed, document.source_name(), {}};
  spec.speeds_kmh = parse_speed_list(options.speeds, spec.run.run.speed_kmh);
  for (double speed : spec.speeds_kmh)
    if (const std::string problem = io::uplift_problem(spec.run.run, speed); !problem.empty())
      throw core::ConfigError("--speeds", 0, "speeds", problem);
  print_warnings(spec.run.warnings);
  if (spec.run.vtk_every_s > 0.0 || spec.run.output_csv)  // a campaign keeps each run's statistics only
    fmt::print(stderr,
               "warning: ancat mc writes no time series: {} ignored (replay one sample with ancat run --set "
               "damping.model=stochastic --set damping.seed={} --set damping.sample=K for its series)\n",
               spec.run.vtk_every_s > 0.0 && spec.run.output_csv ? "run.vtk_every_s and run.output_csv are"
               : spec.run.output_csv                             ? "run.output_csv is"
                                                                 : "run.vtk_every_s is",
               options.seed);
  spec.identity = campaign::campaign_identity(document, options.common.file, spec.run, input.spec, options.seed);
  std::vector<simulation::RunSpec> batch;  // a batch per thread: one run per speed
  for (double speed : spec.speeds_kmh) {
    batch.push_back(spec.run.run);
    batch.back().speed_kmh = speed;
  }
  simulation::check_memory(simulation::estimate_memory(input.spec, batch, options.threads),
                           parse_memory_limit(options.max_memory), "--max-memory");
  const campaign::CampaignOptions where{results_folder(options.common, "mc"), options.threads, options.resume};
  const campaign::CampaignSink sink{
      [&](const campaign::CampaignStarted& s) { print_progress(s, input.spec.name, options, spec.speeds_kmh.size()); },
      print_run};
  const core::InterruptScope interrupts;  // SIGINT/SIGTERM: finished runs stay on disk, --resume goes on
  const nlohmann::json summary = campaign::run_campaign(spec, where, sink);
  if (summary.is_null()) return 0;  // MPI ranks other than 0
  print_deviations(summary, spec.speeds_kmh);
  fmt::print("results in {}/ (samples.jsonl, campaign.json)\n", where.out.string());
  return 0;
}

}  // namespace

Command add_mc_command(CLI::App& app) {
  auto options = std::make_shared<McOptions>();
  CLI::App* command = app.add_subcommand(
      "mc",
      "Monte Carlo over the stochastic damping: per speed the constant and mean-spatial reference runs "
      "and N samples; samples.jsonl line by line (resumable), campaign.json with the statistics");
  add_common_options(*command, options->common, true);
  command->add_option("--samples", options->samples, "stochastic samples per speed")->capture_default_str();
  command->add_option("--seed", options->seed, "campaign seed; sample i is a pure function of (seed, i)")
      ->capture_default_str();
  command->add_option("--threads", options->threads, "worker threads (results do not depend on it)")
      ->capture_default_str();
  command->add_option("--speeds", options->speeds, "comma-separated speeds (km/h); default run.speed_kmh");
  command->add_flag("--resume", options->resume, "continue DIR/samples.jsonl, skipping finished runs");
  add_memory_option(*command, options->max_memory);
  return {command, [options] { return run_mc_command(*options); }};
}

}  // namespace ancat::app
