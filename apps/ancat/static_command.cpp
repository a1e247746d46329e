// `ancat static [FILE] [--out DIR] [--set key=value]...`: the tensioned-wire case
// (statics::analyse_tensioned_wire) with its analytic references; summary.json and geometry.csv.

#include "command.hpp"

#include <chrono>
#include <filesystem>
#include <memory>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "ancat/core/error.hpp"
#include "ancat/core/version.hpp"
#include "ancat/io/json_output.hpp"
#include "ancat/io/wire_config.hpp"
#include "ancat/io/wire_output.hpp"
#include "ancat/statics/wire_analysis.hpp"

namespace ancat::app {

namespace {

void print_results(const statics::WireAnalysis& a, const model::WireSpec& spec) {
  fmt::print("mid-span sag        {:.6f} m   parabola w·L²/(8T) {:.6f} m\n", a.midspan_sag_m, a.parabolic_sag_m);
  fmt::print("largest wire force  {:.1f} N (design tension {:.1f} N)\n", a.max_axial_force_N, spec.tension_N);
  if (a.frequencies_hz.empty()) return;
  fmt::print(
      "natural frequencies about the static state (reference: pinned tensioned beam without sag;\n"
      "lateral modes follow it, vertical symmetric modes differ by the sag effect)\n");
  fmt::print("  mode  ancat (Hz)  beam formula, n = mode pair (Hz)\n");
  for (std::size_t k = 0; k < a.frequencies_hz.size(); ++k)
    fmt::print("  {:4d}  {:10.4f}  {:10.4f}\n", k + 1, a.frequencies_hz[k], a.beam_frequencies_hz[k]);
}

int run_static_command(const CommonOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const io::ConfigDocument document =
      options.file.empty() ? io::ConfigDocument::parse(io::default_wire_example(), "<built-in tensioned-wire>",
                                                       options.overrides)
                           : io::ConfigDocument::load(options.file, options.overrides);
  const io::WireStaticCase input = io::read_wire_static_case(document);
  const std::filesystem::path out = results_folder(options, "tensioned-wire");
  const auto seconds = [&start] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const statics::WireAnalysis a = statics::analyse_tensioned_wire(input.spec, input.newton);
  fmt::print("ancat {} static: tensioned wire {} m, {} N, {} elements, {} DOF\n", version_string,
             input.spec.span_length_m, input.spec.tension_N, input.spec.element_count, a.dof);
  fmt::print("static solve: {} (residual {:.2e} N, tolerance {:.2e} N, solver {})\n", a.state.message,
             a.state.residual_norm, a.state.tolerance, a.state.linear_solver);
  nlohmann::json summary = io::wire_summary(document, input, a);
  if (!a.state.converged) {
    summary["wall_time_s"] = seconds();
    io::write_json(out / "summary.json", summary);
    throw core::NumericalError(a.state.message);
  }
  print_results(a, input.spec);
  io::write_wire_geometry(out / "geometry.csv", a);
  summary["wall_time_s"] = seconds();
  io::write_json(out / "summary.json", summary);
  fmt::print("results in {}/ (summary.json, geometry.csv), {:.3f} s\n", out.string(), summary["wall_time_s"].get<double>());
  return 0;
}

}  // namespace

Command add_static_command(CLI::App& app) {
  auto options = std::make_shared<CommonOptions>();
  CLI::App* command = app.add_subcommand(
      "static",
      "Static equilibrium and natural frequencies of a tensioned wire (the built-in example "
      "when FILE is omitted); writes summary.json and geometry.csv");
  add_common_options(*command, *options, false);
  return {command, [options] { return run_static_command(*options); }};
}

}  // namespace ancat::app
