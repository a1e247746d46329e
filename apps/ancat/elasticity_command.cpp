// `ancat elasticity FILE [--force N] [--span K] [--step M] [--out DIR] [--set key=value]...`

#include <memory>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "ancat/core/error.hpp"
#include "ancat/core/version.hpp"
#include "ancat/io/catenary_config.hpp"
#include "ancat/io/json_output.hpp"
#include "ancat/simulation/shaped_catenary.hpp"
#include "ancat/statics/elasticity.hpp"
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
  const std::size_t spans = input.spec.spans.size();
  const std::size_t span = options.span < 0 ? spans / 2 : static_cast<std::size_t>(options.span);
  if (span >= spans)
    throw core::ConfigError("--span", 0, "span",
                            "no span " + std::to_string(options.span) + " (there are " +
                                std::to_string(spans) + ", numbered from 0)");
  if (!(options.force_N > 0.0 && options.force_N < 1e4))
    throw core::ConfigError("--force", 0, "force", "must be in (0, 10000) N");
  if (!(options.step_m > 0.0)) throw core::ConfigError("--step", 0, "step", "must be > 0 m");
  const std::filesystem::path out = results_folder(options.common, "catenary");
  simulation::ShapedCatenary shaped = simulation::shape_catenary(input.spec, input.shape);
  if (!shaped.shape.converged) throw core::NumericalError(shaped.shape.message);
  statics::ElasticityOptions elasticity_options;
  elasticity_options.force_N = options.force_N;
  elasticity_options.step_m = options.step_m;
  const double x0 = input.spec.support_x(span), x1 = input.spec.support_x(span + 1);
  const statics::ElasticityResult result =
      statics::elasticity_curve(shaped.system, shaped.catenary, shaped.shape.q, x0, x1, elasticity_options);
  if (!result.converged) throw core::NumericalError(result.message);

  std::vector<std::vector<double>> rows;
  for (const auto& p : result.points) rows.push_back({p.x_m, p.uplift_m, p.elasticity_mm_per_N});
  io::write_csv(out / "elasticity.csv", {"x_m", "uplift_m", "elasticity_mm_per_N"}, rows);
  io::write_json(out / "elasticity.json", {{"ancat_version", version_string},
                                           {"input", document.source_name()},
                                           {"overrides", document.overrides()},
                                           {"span", span},
                                           {"span_start_m", x0},
                                           {"span_end_m", x1},
                                           {"force_N", options.force_N},
                                           {"step_m", options.step_m},
                                           {"points", result.points.size()},
                                           {"mean_mm_per_N", result.mean_mm_per_N},
                                           {"max_mm_per_N", result.max_mm_per_N},
                                           {"min_mm_per_N", result.min_mm_per_N},
                                           {"uniformity", result.uniformity}});
  fmt::print("ancat {} elasticity: {}, span {} ({:.1f}–{:.1f} m), force {:.0f} N\n", version_string,
             input.spec.name, span, x0, x1, options.force_N);
  fmt::print("  elasticity mean {:.4f}  max {:.4f}  min {:.4f} mm/N, uniformity {:.3f}\n",
             result.mean_mm_per_N, result.max_mm_per_N, result.min_mm_per_N, result.uniformity);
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
