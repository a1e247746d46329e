#include "command.hpp"

#include <sstream>

#include <CLI/CLI.hpp>

#include "ancat/core/error.hpp"

namespace ancat::app {

void add_common_options(CLI::App& command, CommonOptions& options, bool file_required) {
  auto* file = command.add_option("FILE", options.file, "TOML input");
  if (file_required) file->required();
  command.add_option("--out", options.out, "results folder (default results/<file stem>/)");
  command
      .add_option("--set", options.overrides,
                  "override a config key by its dotted path, e.g. wires.contact.tension_N=22000")
      ->type_name("KEY=VALUE");
}

std::filesystem::path results_folder(const CommonOptions& options, const std::string& fallback_stem) {
  if (!options.out.empty()) return options.out;
  const std::string stem =
      options.file.empty() ? fallback_stem : std::filesystem::path(options.file).stem().string();
  return std::filesystem::path("results") / stem;
}

double parse_speed_kmh(const std::string& text, const std::string& option) {
  // A number, optionally followed by its unit: "300", "300km/h", "300 km/h", "83.3m/s".
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  std::string unit = used > 0 ? text.substr(used) : "";
  unit.erase(0, unit.find_first_not_of(' '));
  if (used == 0 || (!unit.empty() && unit != "km/h" && unit != "m/s"))
    throw core::ConfigError(option, 0, "speed", "'" + text + "' is not a speed: a number (km/h), 300km/h or 83.3m/s");
  const double kmh = unit == "m/s" ? 3.6 * value : value;
  if (!(kmh > 0.0 && kmh < 600.0))
    throw core::ConfigError(option, 0, "speed", "must be in (0, 600) km/h (got '" + text + "')");
  return kmh;
}

std::vector<double> parse_speed_list(const std::string& text, double fallback) {
  if (text.empty()) return {fallback};
  std::vector<double> speeds;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) speeds.push_back(parse_speed_kmh(item, "--speeds"));
  return speeds;
}

}  // namespace ancat::app
