// `ancat validate [--case en50318-2002] [--out DIR] [--set key=value]...`: the EN 50318:2002
// reference case at 250 and 300 km/h against the standard's ranges.

#include <cmath>
#include <memory>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "ancat/core/error.hpp"
#include "ancat/core/version.hpp"
#include "ancat/io/catenary_config.hpp"
#include "ancat/io/json_output.hpp"
#include "ancat/io/run_config.hpp"
#include "ancat/postprocess/en50318_reference.hpp"
#include "ancat/simulation/interaction_run.hpp"
#include "command.hpp"
#include "run_figures.hpp"

namespace ancat::app {

std::string_view en50318_case();

namespace {

struct ValidateOptions {
  std::string case_name = "en50318-2002";
  std::string out;
  std::vector<std::string> overrides;
};

/// Central spans of the reference case (the 5th and 6th of 10, reference-models §1.3).
constexpr std::size_t kFirstSpan = 4, kLastSpan = 5;

int run_validate_command(const ValidateOptions& options) {
  if (options.case_name != "en50318-2002")
    throw core::ConfigError("--case", 0, "case", "unknown case '" + options.case_name + "' (en50318-2002)");
  const std::filesystem::path out =
      options.out.empty() ? std::filesystem::path("results/validate") : std::filesystem::path(options.out);
  nlohmann::json report{{"ancat_version", version_string},
                        {"case", options.case_name},
                        {"overrides", options.overrides},
                        {"analysis_spans", {kFirstSpan, kLastSpan}}};
  bool all_pass = true;
  fmt::print("ancat {} validate: EN 50318:2002 reference case, 0-20 Hz, spans {}-{} (0-based)\n",
             version_string, kFirstSpan, kLastSpan);
  for (double speed : {250.0, 300.0}) {
    std::vector<std::string> overrides = options.overrides;
    const io::ConfigDocument document =
        io::ConfigDocument::parse(en50318_case(), "<built-in en50318-2002>", overrides);
    const io::CatenaryCase input = io::read_catenary_case(document);
    const double x0 = input.spec.support_x(kFirstSpan), x1 = input.spec.support_x(kLastSpan + 1);
    io::RunCase run_case = io::read_run_case(document, input.spec, speed);
    simulation::RunSpec& run = run_case.run;
    // Run until the pantograph has left the analysis section by one span (boundary effects).
    if (!document.contains("run.distance_m"))
      run.distance_m =
          std::min(input.spec.support_x(kLastSpan + 2), input.spec.length()) - run.pantographs[0].start_x_m;
    simulation::ShapedCatenary shaped = simulation::shape_catenary(input.spec, input.shape);
    if (!shaped.shape.converged) throw core::NumericalError(shaped.shape.message);
    const simulation::RunResult result = simulation::run_interaction(shaped, run);
    if (!result.completed) throw core::NumericalError(result.message);
    std::vector<double> window;
    const nlohmann::json stats = filtered_statistics(result, run, 0, x0, x1, window).at("20Hz");
    double uplift = 0.0;
    for (std::size_t k = 0; k < shaped.catenary.supports.size(); ++k) {
      const double xs = shaped.catenary.supports[k].x_m;
      if (xs < x0 - 1e-9 || xs > x1 + 1e-9) continue;
      for (double u : result.support_uplift_m[k]) uplift = std::max(uplift, u);
    }
    nlohmann::json values = stats;
    values["uplift_max_mm"] = 1e3 * uplift;
    fmt::print("\n{:.0f} km/h ({} DOF, {}, dt {:g} s, wall {:.1f} s)\n", speed, shaped.system.dof_count(),
               run.formulation == simulation::Formulation::nonlinear ? "nonlinear" : "linearised",
               run.time_step_s, result.wall_time_s);
    fmt::print("  {:34s} {:>15s} {:>9s}  {:4s} result\n", "quantity", "range", "ancat", "tag");
    nlohmann::json rows = nlohmann::json::array();
    for (const postprocess::ReferenceRange& range : postprocess::en50318_2002_ranges(speed)) {
      const double value = values.at(range.quantity).get<double>();
      const bool pass = value >= range.low - 1e-9 && value <= range.high + 1e-9;
      all_pass = all_pass && pass;
      fmt::print("  {:34s} {:>7.1f}-{:<7.1f} {:9.2f}  {:4s} {}\n", range.label, range.low, range.high, value,
                 range.tag, pass ? "pass" : "FAIL");
      rows.push_back({{"quantity", range.quantity},
                      {"low", range.low},
                      {"high", range.high},
                      {"value", value},
                      {"tag", range.tag},
                      {"pass", pass}});
    }
    report["speeds"][fmt::format("{:.0f}", speed)] = {{"rows", rows},
                                                      {"statistics_20Hz", values},
                                                      {"wall_time_s", result.wall_time_s},
                                                      {"dof", shaped.system.dof_count()}};
  }
  report["pass"] = all_pass;
  io::write_json(out / "validation.json", report);
  fmt::print("\n{} — results in {}/validation.json\n",
             all_pass ? "all quantities in range" : "SOME QUANTITIES OUT OF RANGE", out.string());
  return all_pass ? 0 : 1;
}

}  // namespace

Command add_validate_command(CLI::App& app) {
  auto options = std::make_shared<ValidateOptions>();
  CLI::App* command = app.add_subcommand(
      "validate",
      "EN 50318:2002 reference case at 250 and 300 km/h against the standard's ranges; writes "
      "validation.json; exit 1 if a quantity is out of range");
  command->add_option("--case", options->case_name, "reference case (en50318-2002)");
  command->add_option("--out", options->out, "results folder (default results/validate/)");
  command
      ->add_option("--set", options->overrides,
                   "override a key of the built-in case, e.g. run.formulation=linearised")
      ->type_name("KEY=VALUE");
  return {command, [options] { return run_validate_command(*options); }};
}

}  // namespace ancat::app
