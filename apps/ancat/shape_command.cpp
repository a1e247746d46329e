// `ancat shape FILE [--out DIR] [--set key=value]...`: shape finding of a tension section.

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
#include "command.hpp"

namespace ancat::app {

namespace {

/// Compact console table.
void print_shape_report(const io::CatenaryCase& input, const simulation::ShapedCatenary& shaped) {
  const statics::CatenaryShapeReport& r = shaped.report;
  fmt::print("shape finding: {} ({} DOF, {} unknowns, {:.2f} s)\n", shaped.shape.message,
             shaped.system.dof_count(), shaped.shape.unknowns.size(), shaped.wall_time_s);
  fmt::print("  equilibrium residual   {:.2e} N ({:.1e} of the tension)\n", shaped.shape.force_residual,
             shaped.shape.force_residual / input.shape.reference_force);
  fmt::print("  worst height error     {:.2e} m (contact wire at droppers and registrations)\n",
             r.max_height_error_m);
  fmt::print("  worst tension error    {:.2e} (tensioning devices, stitch wires)\n", r.max_tension_error_rel);
  fmt::print("  contact-wire weight    {:.1f} N carried by droppers + steady arms {:.1f} N\n",
             r.contact_weight_N, r.contact_support_N);
  fmt::print("  span  length_m  messenger_sag_m  dropper_length_m (min..max)\n");
  for (const statics::SpanResult& s : r.spans)
    fmt::print("  {:4d}  {:8.2f}  {:15.4f}  {:.4f} .. {:.4f}\n", s.span, s.length_m,
               s.messenger_midspan_sag_m, s.min_dropper_length_m, s.max_dropper_length_m);
}

int run_shape_command(const CommonOptions& options) {
  const io::ConfigDocument document = io::ConfigDocument::load(options.file, options.overrides);
  const io::CatenaryCase input = io::read_catenary_case(document);
  const std::filesystem::path out = results_folder(options, "catenary");
  fmt::print("ancat {} shape: {} ({} spans, {:.1f} m)\n", version_string, input.spec.name,
             input.spec.spans.size(), input.spec.length());
  const simulation::ShapedCatenary shaped = simulation::shape_catenary(input.spec, input.shape);
  io::write_json(out / "shape.json", io::shape_summary(document, input, shaped));
  if (!shaped.shape.converged) throw core::NumericalError(shaped.shape.message);
  core::write_file_atomically(out / "droppers.csv", io::dropper_table(shaped.report));
  core::write_file_atomically(out / "geometry.csv", io::geometry_table(shaped));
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
