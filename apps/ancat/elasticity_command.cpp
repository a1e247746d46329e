// `ancat elasticity FILE [--force N] [--span K] [--step M] [--out DIR] [--set key=value]...`

#include <memory>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "ancat/core/atomic_file.hpp"
#include "ancat/core/error.hpp"
#include "ancat/core/version.hpp"
#include "ancat/io/catenary_config.hpp"
#include "ancat/io/catenary_output.hpp"
#include "ancat/io/json_output.hpp"
#include "ancat/simulation/shaped_catenary.hpp"
#include "ancat/statics/elasticity.hpp"
#include "progress.hpp"
#include "command.hpp"

namespace ancat::app {

namespace {

struct ElasticityCommandOptions {
  CommonOptions common;
  double force_N = 200.0;
  int span = -1;
  double step_m = 0.5;
};

int run_elasticity_command(const ElasticityCommandOptions& options) {
  const io::ConfigDocument document = io::ConfigDocument::load(options.common.file, options.common.overrides);
  const io::CatenaryCase input = io::read_catenary_case(document);
  const std::filesystem::path out = results_folder(options.common, "catenary");
  fmt::print("ancat {} elasticity: {}, force {:.0f} N, load every {:g} m\n", version_string, input.spec.name,
             options.force_N, options.step_m);
  flush_output();
  Progress progress("elasticity");
  const io::ElasticityStudy study = io::elasticity_study(input, options.span, options.force_N, options.step_m,
                                                         [&progress](double f) { progress.update(f); });
  progress.finish();
  const statics::ElasticityResult& result = study.result;
  core::write_file_atomically(out / "elasticity.csv", io::elasticity_table(study));
  io::write_json(out / "elasticity.json", io::elasticity_summary(document, study));
  fmt::print("span {} ({:.1f}–{:.1f} m), force {:.0f} N\n", study.span, study.x0_m, study.x1_m, options.force_N);
  fmt::print("  elasticity mean {:.4f}  max {:.4f}  min {:.4f} mm/N, uniformity {:.3f}\n",
             result.mean_mm_per_N, result.max_mm_per_N, result.min_mm_per_N, result.uniformity);
  std::size_t slack = 0;
  for (const statics::ElasticityPoint& p : result.points) slack += p.slack_dropper_x_m.empty() ? 0 : 1;
  if (slack > 0)
    fmt::print("  droppers slack under the force at {} of {} load positions (elasticity.json: slack_droppers); "
               "there the tension-only droppers carry nothing\n",
               slack, result.points.size());
  fmt::print("results in {}/ (elasticity.csv, elasticity.json)\n", out.string());
  return 0;
}

}  // namespace

Command add_elasticity_command(CLI::App& app) {
  auto options = std::make_shared<ElasticityCommandOptions>();
  CLI::App* command = app.add_subcommand(
      "elasticity",
      "Static elasticity: contact-wire uplift under a point force moved along a span in steps; "
      "writes elasticity.csv and elasticity.json");
  add_common_options(*command, options->common, true);
  command->add_option("--force", options->force_N, "upward force on the contact wire (N, default 200)");
  command->add_option("--span", options->span, "span index from 0 (default: the middle span)");
  command->add_option("--step", options->step_m, "spacing of the load positions (m, default 0.5)");
  return {command, [options] { return run_elasticity_command(*options); }};
}

}  // namespace ancat::app
