#include "command.hpp"

#include <cmath>
#include <sstream>
#include <utility>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "ancat/core/error.hpp"
#include "ancat/simulation/memory_estimate.hpp"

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

void add_memory_option(CLI::App& command, std::string& text) {
  command
      .add_option("--max-memory", text,
                  "stop before starting when the model's estimated memory is above SIZE (16G, 500M; default 80 % "
                  "of the machine's memory)")
      ->type_name("SIZE");
}

void print_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& warning : warnings) fmt::print(stderr, "warning: {}\n", warning);
}

double parse_memory_limit(const std::string& text) {
  if (text.empty()) return simulation::default_memory_limit_bytes();
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  std::string unit = used > 0 ? text.substr(used) : "";
  unit.erase(0, unit.find_first_not_of(' '));
  static const std::vector<std::pair<std::string, double>> units{
      {"", 1.0},     {"B", 1.0},   {"K", 1e3},  {"KB", 1e3},  {"M", 1e6},  {"MB", 1e6},
      {"G", 1e9},    {"GB", 1e9},  {"T", 1e12}, {"TB", 1e12}, {"KiB", 1024.0}, {"MiB", 1048576.0},
      {"GiB", 1073741824.0}, {"TiB", 1099511627776.0}};
  for (const auto& [name, factor] : units)
    if (used > 0 && unit == name && value > 0.0 && std::isfinite(value)) return value * factor;
  throw core::ConfigError("--max-memory", 0, "max_memory",
                          "'" + text + "' is not a size: a number > 0 with K, M, G or T (16G, 500M)");
}

std::vector<double> parse_speed_list(const std::string& text, double fallback) {
  if (text.empty()) return {fallback};
  std::vector<double> speeds;
  std::stringstream stream(text);
  std::string item;
  std::vector<std::string> items;
  while (std::getline(stream, item, ',')) {
    const double speed = parse_speed_kmh(item, "--speeds");
    // Results are kept per speed (campaign.json's keys, ancat run's folders): a speed given twice
    // would be run twice and counted twice.
    for (std::size_t j = 0; j < speeds.size(); ++j)
      if (fmt::format("{:g}", speeds[j]) == fmt::format("{:g}", speed))
        throw core::ConfigError("--speeds", 0, "speeds",
                                fmt::format("{:g} km/h is given twice ('{}' and '{}')", speed, items[j], item));
    speeds.push_back(speed);
    items.push_back(item);
  }
  return speeds;
}

}  // namespace ancat::app
