// `ancat validate [--case en50318-2002] [--out DIR] [--set key=value]... [--spread[=N]] [--threads T]`:
// the EN 50318:2002 reference case at 250 and 300 km/h against the standard's ranges, and with
// --spread how far each figure moves with the start point alone (issue #16).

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
  int spread = 0;   // start points of the spread (0: none)
  int threads = 1;  // spread runs at once
};

void print_spread(const std::vector<validation::SpeedValidation>& speeds) {
  for (const validation::SpeedValidation& v : speeds) {
    if (v.spread_start_m.empty()) continue;
    fmt::print("\n{:.0f} km/h: start-point spread ({} start points {:.1f}-{:.1f} m; the verdict is the nominal "
               "run's, at {:.1f} m)\n",
               v.speed_kmh, v.spread_start_m.size(), v.spread_start_m.front(), v.spread_start_m.back(),
               v.spread_start_m.front());
    fmt::print("  {:34s} {:>15s} {:>9s} {:>17s}  {}\n", "quantity", "range", "nominal", "spread min-max",
               "spread inside range");
    for (const validation::QuantityCheck& row : v.rows) {
      const auto [low, high] = validation::spread_range(row);
      const bool inside = low >= row.low - 1e-9 && high <= row.high + 1e-9;
      const bool outside = high < row.low - 1e-9 || low > row.high + 1e-9;
      fmt::print("  {:34s} {:>7.1f}-{:<7.1f} {:9.2f} {:>8.2f}-{:<8.2f}  {}\n", row.label, row.low, row.high, row.value,
                 low, high, inside ? "all" : outside ? "none" : "partly");
    }
  }
}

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
      [&progress](double fraction) { progress.update(fraction); }, {options.spread, options.threads});
  progress.finish();
  print_spread(speeds);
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
  if (known > 0 && options.spread == 0)
    fmt::print("  `ancat validate --spread` shows how far each figure moves with the start point alone\n");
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
  command
      ->add_flag("--spread{6}", options->spread,
                 "also run the case from N start points over one span (default 6, the nominal first) and show "
                 "each figure's min-max over them; the verdict stays the nominal run's")
      ->check(CLI::Range(2, 60));
  command->add_option("--threads", options->threads, "spread runs at once (results do not depend on it)")
      ->check(CLI::Range(1, 256));
  return {command, [options] { return run_validate_command(*options); }};
}

}  // namespace ancat::app
