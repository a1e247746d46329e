#include "ancat/campaign/campaign_identity.hpp"

#include <set>

#include "ancat/core/sha256.hpp"
#include "ancat/io/run_summary.hpp"

namespace ancat::campaign {

namespace {

constexpr int kIdentityFormat = 1;

std::string shown(const nlohmann::json& value) {
  return value.is_string() ? value.get<std::string>() : value.dump();
}

std::string short_hash(const nlohmann::json& value) {
  return value.is_string() ? value.get<std::string>().substr(0, 12) + "…" : "none";
}

/// `object[key]`, or null when `object` is no object or lacks it: the recorded identity comes from
/// a file and may be anything (found by fuzzing, issue #15); the current one is always well formed.
nlohmann::json field(const nlohmann::json& object, const std::string& key) {
  return object.is_object() && object.contains(key) ? object[key] : nlohmann::json();
}

/// First key of two flat objects whose values differ, described with `label`.
std::optional<std::string> first_differing_key(const nlohmann::json& recorded_value, const nlohmann::json& now,
                                               const std::string& label) {
  const nlohmann::json recorded = recorded_value.is_object() ? recorded_value : nlohmann::json::object();
  std::set<std::string> keys;
  for (const auto& [key, value] : recorded.items()) keys.insert(key);
  for (const auto& [key, value] : now.items()) keys.insert(key);
  for (const std::string& key : keys) {
    const bool in_recorded = recorded.contains(key), in_now = now.contains(key);
    if (in_recorded && in_now && recorded[key] == now[key]) continue;
    if (!in_recorded) return label + key + " is " + shown(now[key]) + " here but not set in the campaign";
    if (!in_now) return label + key + " is not set here but " + shown(recorded[key]) + " in the campaign";
    return label + key + " is " + shown(now[key]) + " here but " + shown(recorded[key]) + " in the campaign";
  }
  return std::nullopt;
}

/// The damping measurements are compared by content (their SHA-256), wherever the file lies: a
/// campaign moved to another folder, or resumed on another machine, is the same campaign. So their
/// path is taken out of the values and the overrides before these are compared.
constexpr const char* kMeasurementsKey = "damping.measurements";

nlohmann::json values_without_measurements_path(const nlohmann::json& values) {
  nlohmann::json out = values;
  if (out.is_object()) out.erase(kMeasurementsKey);
  return out;
}

/// Whether an override "key = value" sets the damping measurements (spaces around the key allowed,
/// as ConfigDocument reads it).
bool sets_measurements(const nlohmann::json& entry) {
  if (!entry.is_string()) return false;
  const std::string& text = entry.get_ref<const std::string&>();
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos) return false;
  const std::size_t first = text.find_first_not_of(" \t");
  const std::size_t last = text.find_last_not_of(" \t", equals == 0 ? 0 : equals - 1);
  return first < equals && last != std::string::npos && text.substr(first, last - first + 1) == kMeasurementsKey;
}

nlohmann::json overrides_without_measurements_path(const nlohmann::json& overrides) {
  if (!overrides.is_array()) return overrides;
  nlohmann::json out = nlohmann::json::array();
  for (const nlohmann::json& entry : overrides)
    out.push_back(sets_measurements(entry) ? nlohmann::json(std::string(kMeasurementsKey) + "=(compared by content)")
                                           : entry);
  return out;
}

}  // namespace

nlohmann::json resolved_run_settings(const io::RunCase& run_case, const model::CatenarySpec& catenary) {
  const simulation::RunSpec& run = run_case.run;
  const damping::DampingSpec& damping = run_case.damping;
  nlohmann::json pantographs = nlohmann::json::array();
  for (const simulation::PantographPlacement& p : run.pantographs)
    pantographs.push_back({{"model", p.spec.name},
                           {"start_m", p.start_x_m},
                           {"lower_at_m", std::isfinite(p.lower_at_m) ? nlohmann::json(p.lower_at_m) : nullptr},
                           {"masses_kg", p.spec.masses_kg},
                           {"stiffness_N_per_m", p.spec.stiffness_N_per_m},
                           {"damping_Ns_per_m", p.spec.damping_Ns_per_m},
                           {"static_force_N", p.spec.static_force_N},
                           {"aero_N", {p.spec.aero_a0_N, p.spec.aero_a1_N_per_kmh, p.spec.aero_a2_N_per_kmh2}},
                           {"contact_stiffness_N_per_m", p.spec.contact_stiffness_N_per_m}});
  for (std::size_t k = 0; k < run.pantographs.size(); ++k)  // only when not the default: older campaigns resume
    if (run.pantographs[k].preload != simulation::StaticReference::start_point)
      pantographs[k]["preload"] = simulation::to_string(run.pantographs[k].preload);
  nlohmann::json settings = io::run_settings(run_case, catenary);
  settings["newton_tolerance_m"] = run.step.tolerance;
  settings["pantographs"] = pantographs;
  settings["smoothing_p"] = damping.smoothing_p ? nlohmann::json(*damping.smoothing_p) : nullptr;
  settings["symmetric_part"] = damping.symmetric_part;
  if (!damping.pin_supports) settings["pin_supports"] = false;  // only when not the default: older campaigns resume
  settings["spline_weights"] =
      damping.spline_weights == damping::SplineWeights::inverse_variance ? "inverse_variance" : "stated";
  settings["distribution"] =
      damping.distribution == damping::CoefficientDistribution::lognormal ? "lognormal" : "truncated_normal";
  settings["analysis_range_m"] = {run_case.analysis.start_m, run_case.analysis.end_m};
  settings["cutoffs_Hz"] = run_case.analysis.cutoffs_hz;
  settings["filter_order"] = run_case.analysis.filter_order;
  return settings;
}

nlohmann::json campaign_identity(const io::ConfigDocument& document, const std::filesystem::path& input_file,
                                 const io::RunCase& run_case, const model::CatenarySpec& catenary,
                                 std::uint64_t seed) {
  nlohmann::json settings = resolved_run_settings(run_case, catenary);
  settings.erase("speed_kmh");      // the campaign's speeds
  settings.erase("damping_model");  // the campaign runs every model
  settings.erase("damping_measurements");  // compared by content below, wherever the file is
  nlohmann::json values = nlohmann::json::object();
  for (const auto& [key, text] : document.values()) values[key] = text;
  const std::string& measurements = run_case.damping.measurements.source;
  return {{"format", kIdentityFormat},
          {"input", document.source_name()},
          {"input_sha256", core::sha256_hex_of_file(input_file)},
          {"overrides", document.overrides()},
          {"seed", seed},
          {"damping_measurements",
           measurements.empty() ? nlohmann::json(nullptr)
                                : nlohmann::json{{"file", measurements},
                                                 {"sha256", core::sha256_hex_of_file(measurements)}}},
          {"settings", settings},
          {"values", values}};
}

std::optional<std::string> campaign_difference(const nlohmann::json& recorded, const nlohmann::json& now) {
  if (!recorded.is_object() || field(recorded, "format") != kIdentityFormat)
    return "the campaign's record is of another format (" + shown(field(recorded, "format")) + ")";
  if (field(recorded, "seed") != field(now, "seed"))
    return "the seed is " + shown(field(now, "seed")) + " here but " + shown(field(recorded, "seed")) +
           " in the campaign";
  if (auto d = first_differing_key(values_without_measurements_path(field(recorded, "values")),
                                   values_without_measurements_path(field(now, "values")), ""))
    return d;
  if (auto d = first_differing_key(field(recorded, "settings"), field(now, "settings"), "the resolved setting "))
    return d;
  const nlohmann::json recorded_hash = field(field(recorded, "damping_measurements"), "sha256");
  const nlohmann::json now_hash = field(field(now, "damping_measurements"), "sha256");
  if (recorded_hash != now_hash)
    return "the damping measurements differ (SHA-256 " + short_hash(now_hash) + " here, " +
           short_hash(recorded_hash) + " in the campaign)";
  if (field(recorded, "input_sha256") != field(now, "input_sha256"))
    return "the input file differs from the campaign's (SHA-256 " + short_hash(field(now, "input_sha256")) +
           " here, " + short_hash(field(recorded, "input_sha256")) + " in the campaign)";
  if (overrides_without_measurements_path(field(recorded, "overrides")) !=
      overrides_without_measurements_path(field(now, "overrides")))
    return "the --set overrides are " + field(now, "overrides").dump() + " here but " +
           field(recorded, "overrides").dump() + " in the campaign";
  return std::nullopt;
}

}  // namespace ancat::campaign
