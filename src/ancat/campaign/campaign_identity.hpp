#pragma once
/// \file
/// The identity of a Monte Carlo campaign (`ancat mc`): what every run of it was computed with.
/// It is recorded as the first line of samples.jsonl and in campaign.json; `--resume` compares
/// it with the call's own and refuses any difference, so that runs of different settings are
/// never mixed into one campaign (issue #17). The speeds and the number of samples are not part
/// of it: a campaign may be extended by more samples or speeds.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "ancat/io/run_config.hpp"
#include "ancat/io/toml_config.hpp"
#include "ancat/model/catenary_spec.hpp"

namespace ancat::campaign {

/// The resolved settings of a run (defaults applied): io::run_settings and the Newton tolerance,
/// the pantographs, the damping's spline and distribution, the analysis section and filters.
nlohmann::json resolved_run_settings(const io::RunCase& run_case, const model::CatenarySpec& catenary);

/// The identity of a campaign on `document` (read from `input_file`) with the campaign `seed`:
/// {"format", "input", "input_sha256", "overrides", "seed", "damping_measurements" (file and
/// SHA-256, or null), "settings" (resolved_run_settings without the speed and the damping model,
/// which the campaign varies), "values" (ConfigDocument::values)}.
nlohmann::json campaign_identity(const io::ConfigDocument& document, const std::filesystem::path& input_file,
                                 const io::RunCase& run_case, const model::CatenarySpec& catenary,
                                 std::uint64_t seed);

/// The first difference between a recorded identity and the call's own, as a phrase naming the
/// setting and both values ("run.distance_m = 30 here but 40 in the campaign"); nullopt when the
/// two describe the same campaign. The input's name and the damping measurements' path may differ
/// (another working directory or machine): both files are compared by their SHA-256.
std::optional<std::string> campaign_difference(const nlohmann::json& recorded, const nlohmann::json& now);

}  // namespace ancat::campaign
