// `ancat config --print-defaults`, `ancat config --reference` and `ancat config --check FILE [--set key=value]...`

#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "ancat/core/error.hpp"
#include "ancat/io/catenary_config.hpp"
#include "ancat/io/configuration_keys.hpp"
#include "ancat/io/run_config.hpp"
#include "ancat/io/run_parameters.hpp"
#include "command.hpp"

namespace ancat::app {

namespace {

struct ConfigCommandOptions {
  bool print_defaults = false;
  bool reference = false;
  std::string check;
  std::vector<std::string> overrides;
};

int run_config_command(const ConfigCommandOptions& options) {
  if (options.print_defaults) {
    std::cout << io::configuration_template();
    return 0;
  }
  if (options.reference) {
    std::cout << io::configuration_reference();
    return 0;
  }
  if (options.check.empty())
    throw core::ConfigError("ancat config", 0, "", "give --print-defaults, --reference or --check FILE");
  const io::ConfigDocument document = io::ConfigDocument::load(options.check, options.overrides);
  const io::CatenaryCase input = io::read_catenary_case(document);
  std::size_t droppers = 0;
  for (const auto& span : input.spec.spans) droppers += span.dropper_positions_m.size();
  // The run half too ([run], [[run.pantograph]], [damping] with its measurements, [analysis]), as
  // `ancat run` and `ancat mc` read it: a file that passes here does not fail there on its input.
  const io::RunCase run = io::read_run_case(document, input.spec);
  print_warnings(run.warnings);
  fmt::print("{}: valid catenary '{}': {} spans, {:.1f} m, {} droppers; run at {:g} km/h, {} pantograph(s), "
             "{}{}, time step {:g} s{}\n",
             options.check, input.spec.name, input.spec.spans.size(), input.spec.length(), droppers,
             run.run.speed_kmh, run.run.pantographs.size(),
             run.run.formulation == simulation::Formulation::nonlinear ? "nonlinear" : "linearised",
             run.run.planar ? " planar" : "", run.run.time_step_s, run.band.empty() ? "" : ", band " + run.band);
  return 0;
}

}  // namespace

Command add_config_command(CLI::App& app) {
  auto options = std::make_shared<ConfigCommandOptions>();
  CLI::App* command =
      app.add_subcommand("config", "Input files: print a fully commented template, or check a file (catenary and run)");
  auto* print = command->add_flag("--print-defaults", options->print_defaults,
                                  "print the template with every key and default");
  auto* check = command->add_option("--check", options->check, "validate FILE and exit (0 valid, 2 invalid)")
                    ->type_name("FILE");
  auto* reference = command->add_flag("--reference", options->reference,
                                      "print the reference of every input key: type, default, range, unit (Markdown)");
  print->excludes(check);
  reference->excludes(check);
  reference->excludes(print);
  command->add_option("--set", options->overrides, "override a config key by its dotted path")
      ->type_name("KEY=VALUE");
  return {command, [options] { return run_config_command(*options); }};
}

}  // namespace ancat::app
