#pragma once
/// \file
/// `ancat static [FILE] [--out DIR] [--set key=value]...`: static equilibrium and natural
/// frequencies of a tensioned wire, compared with the analytic references.

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace ancat::app {

/// Command-line options of `ancat static`.
struct StaticCommandOptions {
  std::string file;                    ///< TOML input; empty: the built-in example
  std::string out;                     ///< results folder; empty: results/<file stem>/
  std::vector<std::string> overrides;  ///< --set key=value
};

/// Registers the subcommand on `app`; returns its options, filled by parsing.
StaticCommandOptions& add_static_command(CLI::App& app);

/// Runs it; returns the process exit code (0 ok, 1 numerical failure). Throws ConfigError/IoError.
int run_static_command(const StaticCommandOptions& options);

}  // namespace ancat::app
