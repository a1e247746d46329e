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

std::vector<double> parse_speed_list(const std::string& text, double fallback) {
  if (text.empty()) return {fallback};
  std::vector<double> speeds;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || !(value > 0.0 && value < 600.0))
      throw core::ConfigError("--speeds", 0, "speeds", "'" + item + "' is not a speed in (0, 600) km/h");
    speeds.push_back(value);
  }
  return speeds;
}

}  // namespace ancat::app
