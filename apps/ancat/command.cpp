#include "command.hpp"

#include <CLI/CLI.hpp>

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

}  // namespace ancat::app
