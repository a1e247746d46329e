#pragma once
/// \file
/// Shared pieces of the subcommands: the common options and the results folder convention.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace ancat::app {

/// `FILE [--out DIR] [--set key=value]...`, common to the subcommands.
struct CommonOptions {
  std::string file;                    ///< TOML input
  std::string out;                     ///< results folder; empty: results/<file stem>/
  std::vector<std::string> overrides;  ///< --set key=value
};

/// Adds FILE (required or not), --out and --set to `command`.
void add_common_options(CLI::App& command, CommonOptions& options, bool file_required);

/// The results folder: --out, or results/<stem of FILE, or `fallback_stem`>.
std::filesystem::path results_folder(const CommonOptions& options, const std::string& fallback_stem);

/// A speed given on the command line as km/h: "300", "300km/h", "300 km/h" or "83.3m/s"; a bare
/// number is km/h. ConfigError naming `option` unless in (0, 600) km/h.
double parse_speed_kmh(const std::string& text, const std::string& option);
/// The speeds (km/h) of a comma-separated `--speeds` list, each as parse_speed_kmh; `fallback`
/// alone when the list is empty. Throws core::ConfigError naming `--speeds` for a bad item or a
/// speed given twice (equal to 6 significant digits, as results are keyed).
std::vector<double> parse_speed_list(const std::string& text, double fallback);

/// `--max-memory SIZE` on `command` (issue #15 item 4), stored as given in `text`.
void add_memory_option(CLI::App& command, std::string& text);
/// The limit of `--max-memory` in bytes: "16G", "500M", "2T", "1.5GB" (K, M, G, T: powers of 1000;
/// KiB, MiB, GiB, TiB: of 1024) or a number of bytes; empty: 80 % of the machine's memory.
/// Throws core::ConfigError naming --max-memory.
/// Prints `warnings` (io::run_case_warnings) to stderr, one "warning: …" line each.
void print_warnings(const std::vector<std::string>& warnings);

double parse_memory_limit(const std::string& text);

/// A registered subcommand: its parsed CLI object and the function that runs it (returns the exit
/// code; throws core::ConfigError / IoError / NumericalError).
struct Command {
  CLI::App* app = nullptr;   ///< set by the register function
  std::function<int()> run;  ///< runs the command
};

/// Registration functions, one per subcommand file.
Command add_static_command(CLI::App& app);
/// `ancat shape`.
Command add_shape_command(CLI::App& app);
/// `ancat elasticity`.
Command add_elasticity_command(CLI::App& app);
/// `ancat run`.
Command add_run_command(CLI::App& app);
/// `ancat validate`.
Command add_validate_command(CLI::App& app);
/// `ancat config`.
Command add_config_command(CLI::App& app);
/// `ancat damping`.
Command add_damping_command(CLI::App& app);
/// `ancat mc`.
Command add_mc_command(CLI::App& app);
/// `ancat identify`: Rayleigh damping from measured uplift (issue #7).
Command add_identify_command(CLI::App& app);
/// `ancat plot DIR`: figures of a results folder (Python, matplotlib; issue #8).
Command add_plot_command(CLI::App& app);
/// `ancat report DIR`: the HTML report of a results folder (issue #8).
Command add_report_command(CLI::App& app);

}  // namespace ancat::app
