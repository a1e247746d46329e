// ancat command line: parses arguments, calls the library, maps errors to exit codes
// (0 success, 1 numerical failure, 2 bad input or usage).

#include <iostream>
#include <vector>

#include <CLI/CLI.hpp>

#include "ancat/core/error.hpp"
#include "ancat/core/version.hpp"
#include "command.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "ancat: pantograph-catenary dynamic interaction simulator (ANCF catenary, "
      "spatially distributed damping).\nConventions: ancat <subcommand> FILE [--out DIR] "
      "[--set key=value]...; exit codes 0 success, 1 numerical failure, 2 bad input or usage.",
      "ancat"};
  app.set_version_flag("--version", std::string("ancat ") + ancat::version_string);
  app.require_subcommand(1);
  const std::vector<ancat::app::Command> commands{
      ancat::app::add_run_command(app),        ancat::app::add_shape_command(app),
      ancat::app::add_elasticity_command(app), ancat::app::add_config_command(app),
      ancat::app::add_validate_command(app),   ancat::app::add_static_command(app),
      ancat::app::add_damping_command(app),    ancat::app::add_mc_command(app),
      ancat::app::add_identify_command(app)};

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "ancat: " << e.what() << " (see ancat --help)\n";
    return 2;
  }

  try {
    for (const ancat::app::Command& command : commands)
      if (command.app->parsed()) return command.run();
  } catch (const ancat::core::ConfigError& e) {
    std::cerr << "ancat: " << e.what() << "\n";
    return 2;
  } catch (const ancat::core::IoError& e) {
    std::cerr << "ancat: " << e.what() << "\n";
    return 2;
  } catch (const ancat::core::NumericalError& e) {
    std::cerr << "ancat: numerical failure: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "ancat: internal error: " << e.what() << "\n";
    return 1;
  }
  return 2;
}
