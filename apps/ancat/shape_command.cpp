// `ancat shape FILE [--out DIR] [--set key=value]...`: shape finding of a tension section.

#include <memory>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "ancat/core/error.hpp"
#include "ancat/core/version.hpp"
#include "ancat/io/catenary_config.hpp"
#include "ancat/io/json_output.hpp"
#include "ancat/simulation/shaped_catenary.hpp"
#include "catenary_output.hpp"
#include "command.hpp"

namespace ancat::app {

namespace {

int run_shape_command(const CommonOptions& options) {
  const io::ConfigDocument document = io::ConfigDocument::load(options.file, options.overrides);
  const io::CatenaryCase input = io::read_catenary_case(document);
  const std::filesystem::path out = results_folder(options, "catenary");
  fmt::print("ancat {} shape: {} ({} spans, {:.1f} m)\n", version_string, input.spec.name,
             input.spec.spans.size(), input.spec.length());
  const simulation::ShapedCatenary shaped = simulation::shape_catenary(input.spec, input.shape);
  nlohmann::json summary = shape_summary(document, input, shaped);
  io::write_json(out / "shape.json", summary);
  if (!shaped.shape.converged) throw core::NumericalError(shaped.shape.message);
  write_dropper_table(out / "droppers.csv", shaped.report);
  write_geometry(out / "geometry.csv", shaped);
  print_shape_report(input, shaped);
  fmt::print("results in {}/ (shape.json, droppers.csv, geometry.csv)\n", out.string());
  return 0;
}

}  // namespace

Command add_shape_command(CLI::App& app) {
  auto options = std::make_shared<CommonOptions>();
  CLI::App* command = app.add_subcommand(
      "shape",
      "Shape finding: the initial configuration and dropper lengths of a catenary from its design; "
      "writes shape.json, droppers.csv and geometry.csv");
  add_common_options(*command, *options, true);
  return {command, [options] { return run_shape_command(*options); }};
}

}  // namespace ancat::app
