// `ancat damping FILE [--out DIR] [--set key=value]...`: the damping a run would simulate — the
// α(η), β(η) profiles, the per-element node values and the damping ratio ζ(f) implied at each
// measurement point (issue #6 item 4).

#include <cmath>
#include <memory>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "ancat/core/version.hpp"
#include "ancat/damping/damping_spec.hpp"
#include "ancat/io/catenary_config.hpp"
#include "ancat/io/damping_output.hpp"
#include "ancat/io/run_config.hpp"
#include "command.hpp"

namespace ancat::app {

namespace {

int run_damping_command(const CommonOptions& options) {
  const io::ConfigDocument document = io::ConfigDocument::load(options.file, options.overrides);
  const io::CatenaryCase input = io::read_catenary_case(document);
  const damping::DampingSpec spec = io::read_damping_spec(document);
  const bool measured = spec.kind != damping::DampingKind::constant;
  const std::filesystem::path out = results_folder(options, "damping");
  const damping::DampingProfile profile = damping::make_model(spec, input.spec)->profile();
  io::write_damping_tables(out, spec, input.spec, profile);
  const std::vector<damping::Wire> wires{damping::Wire::contact, damping::Wire::messenger,
                                         damping::Wire::stitch};
  fmt::print("ancat {} damping: {}, model {}{}\n", version_string, input.spec.name, damping::to_string(spec.kind),
             measured ? fmt::format(" ({} points from {})", spec.measurements.points.size(),
                                                    spec.measurements.source)
                                      : "");
  fmt::print("  wire        alpha_min  alpha_max   beta_min   beta_max   (over eta in [0, 1])\n");
  for (damping::Wire wire : wires) {
    double a_min = 1e300, a_max = 0.0, b_min = 1e300, b_max = 0.0;
    for (int i = 0; i <= 200; ++i) {
      const assembly::NodeDamping d = profile.of(wire).at(i / 200.0);
      a_min = std::min(a_min, d.alpha);
      a_max = std::max(a_max, d.alpha);
      b_min = std::min(b_min, d.beta);
      b_max = std::max(b_max, d.beta);
    }
    fmt::print("  {:10s} {:10.5f} {:10.5f} {:10.3e} {:10.3e}\n", damping::to_string(wire), a_min, a_max,
               b_min, b_max);
  }
  fmt::print("results in {}/ (damping_profile.csv, damping_elements.csv, damping_ratio.csv{})\n",
             out.string(), measured ? ", damping_points.csv" : "");
  return 0;
}

}  // namespace

Command add_damping_command(CLI::App& app) {
  auto options = std::make_shared<CommonOptions>();
  CLI::App* command = app.add_subcommand(
      "damping",
      "The damping a run simulates: alpha/beta profiles along the span (smoothing splines of the "
      "[damping] measurements), element node values and the damping ratio of each point");
  add_common_options(*command, *options, true);
  return {command, [options] { return run_damping_command(*options); }};
}

}  // namespace ancat::app
