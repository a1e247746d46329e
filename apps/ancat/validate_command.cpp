// `ancat validate [--case en50318-2002] [--out DIR] [--set key=value]...`: the EN 50318:2002
// reference case at 250 and 300 km/h against the standard's ranges.

#include <memory>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "ancat/core/error.hpp"
#include "ancat/core/version.hpp"
#include "ancat/io/json_output.hpp"
#include "ancat/validation/en50318_validation.hpp"
#include "progress.hpp"
#include "command.hpp"

namespace ancat::app {

namespace {

struct ValidateOptions {
  std::string case_name = "en50318-2002";
  std::string out;
  std::vector<std::string> overrides;
};

void print_speed(const validation::SpeedValidation& v) {
  fmt::print("\n{:.0f} km/h ({} DOF, {}, dt {:g} s, wall {:.1f} s)\n", v.speed_kmh, v.dof, v.formulation,
             v.time_step_s, v.wall_time_s);
  fmt::print("  {:34s} {:>15s} {:>9s}  {:4s} result\n", "quantity", "range", "ancat", "tag");
  for (const validation::QuantityCheck& row : v.rows)
    fmt::print("  {:34s} {:>7.1f}-{:<7.1f} {:9.2f}  {:4s} {}\n", row.label, row.low, row.high, row.value, row.tag,
               row.pass ? "pass" : "FAIL");
}

int run_validate_command(const ValidateOptions& options) {
  if (options.case_name != "en50318-2002")
    throw core::ConfigError("--case", 0, "case", "unknown case '" + options.case_name + "' (en50318-2002)");
  const std::filesystem::path out =
      options.out.empty() ? std::filesystem::path("results/validate") : std::filesystem::path(options.out);
  fmt::print("ancat {} validate: EN 50318:2002 reference case, 0-20 Hz, spans {}-{} (0-based)\n", version_string,
             validation::kFirstSpan, validation::kLastSpan);
  flush_output();
  Progress progress("validate");
  const std::vector<validation::SpeedValidation> speeds = validation::validate_en50318_2002(
      options.overrides,
      [&progress](const validation::SpeedValidation& v) {
        progress.finish();  // the bar off the line before the table
        print_speed(v);
        flush_output();
      },
      [&progress](double fraction) { progress.update(fraction); });
  const bool pass = validation::all_pass(speeds);
  io::write_json(out / "validation.json", validation::validation_report(speeds, options.case_name, options.overrides));
  fmt::print("\n{} — results in {}/validation.json\n",
             pass ? "all quantities in range" : "SOME QUANTITIES OUT OF RANGE", out.string());
  // Say which failures are the documented deviations of this reconstructed case, and why.
  int known = 0, other = 0;
  for (const validation::SpeedValidation& v : speeds)
    for (const validation::QuantityCheck& row : v.rows) {
      if (row.pass) continue;
      const std::string why = validation::known_deviation(v.speed_kmh, row, options.overrides);
      if (why.empty()) {
        ++other;
        continue;
      }
      if (known++ == 0)
        fmt::print("known deviations of this reconstructed case (docs/validation.md §1; the exit code still "
                   "says out of range):\n");
      fmt::print("  {:.0f} km/h, {}: {}\n", v.speed_kmh, row.label, why);
    }
  if (other > 0)
    fmt::print("{} quantit{} out of range {}: not a documented deviation\n", other, other == 1 ? "y" : "ies",
               options.overrides.empty() ? "beyond those" : "with the --set overrides");
  return pass ? 0 : 1;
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
