#include "ancat/io/run_summary.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "ancat/core/version.hpp"
#include "ancat/io/band_preset.hpp"
#include "ancat/io/run_statistics.hpp"
#include "ancat/postprocess/statistics.hpp"

namespace ancat::io {

namespace {

/// Track positions of the supports and contact-wire droppers (for plots).
nlohmann::json layout_of(const mesh::CatenaryMesh& catenary) {
  std::vector<double> supports, droppers;
  for (const auto& s : catenary.supports) supports.push_back(s.x_m);
  for (const auto& d : catenary.droppers) droppers.push_back(d.x_m);
  return {{"supports_x_m", supports}, {"droppers_x_m", droppers}};
}

nlohmann::json pantograph_entry(const RunCase& run_case, const simulation::RunResult& result, std::size_t p) {
  const simulation::RunSpec& run = run_case.run;
  const AnalysisSpec& analysis = run_case.analysis;
  nlohmann::json events = nlohmann::json::array();
  std::vector<postprocess::LocatedEvent> located;
  for (const auto& e : result.events)
    if (e.pantograph == p) {
      events.push_back({{"t_s", e.t_s},
                        {"x_m", e.x_m},
                        {"type", e.separation ? "separation" : "reattachment"},
                        {"penetration_m", e.penetration_m}});
      located.push_back({e.t_s, e.x_m, e.separation});
    }
  const postprocess::RawForceStatistics raw = postprocess::raw_force_statistics(
      result.t_s, result.x_m[p], result.force_N[p], located, analysis.start_m, analysis.end_m);
  std::vector<double> window;
  const nlohmann::json stats = filtered_statistics(result, run, p, analysis.start_m, analysis.end_m, window,
                                                   analysis.cutoffs_hz, analysis.filter_order);
  // The stretch the raw figures cover: where this pantograph ran inside the analysis section.
  nlohmann::json stretch = nullptr;
  if (!result.x_m[p].empty()) {
    const double from = std::max(analysis.start_m, result.x_m[p].front());
    const double to = std::min(analysis.end_m, result.x_m[p].back());
    if (to > from) stretch = {from, to};
  }
  return {{"model", run.pantographs[p].spec.name},
          {"stats", stats},
          {"analysis_window_m", window},
          {"contact_events", events},
          {"start_m", run.pantographs[p].start_x_m},
          {"uplift_force_N", run.pantographs[p].spec.uplift_force(run.speed_kmh)},
          {"preload", simulation::to_string(run.pantographs[p].preload)},
          {"rest_contact_force_N", result.force_N[p].empty() ? nlohmann::json(nullptr)
                                                              : nlohmann::json(result.force_N[p].front())},
          {"raw",
           {{"mean_N", raw.mean},
            {"std_N", raw.std},
            {"max_N", raw.max},
            {"min_N", raw.min},
            {"contact_losses", raw.losses},
            {"contact_loss_percent", raw.loss_percent},
            {"range_m", stretch}}}};
}

/// Maximum uplift of each steady arm in the analysis section, over the whole run.
nlohmann::json uplift_of(const RunCase& run_case, const simulation::ShapedCatenary& shaped,
                         const simulation::RunResult& result) {
  nlohmann::json uplift = nlohmann::json::array();
  for (std::size_t k = 0; k < shaped.catenary.supports.size(); ++k) {
    const double xs = shaped.catenary.supports[k].x_m;
    if (xs < run_case.analysis.start_m - 1e-9 || xs > run_case.analysis.end_m + 1e-9) continue;
    const std::vector<double>& series = result.support_uplift_m[k];
    uplift.push_back(
        {{"support", k},
         {"x_m", xs},
         {"uplift_max_m", series.empty() ? 0.0 : *std::max_element(series.begin(), series.end())}});
  }
  return uplift;
}

}  // namespace

nlohmann::json run_settings(const RunCase& run_case, const model::CatenarySpec& catenary) {
  const simulation::RunSpec& run = run_case.run;
  nlohmann::json settings = {{"speed_kmh", run.speed_kmh},
          {"distance_m", run.distance_m},
          {"time_step_s", run.time_step_s},
          {"integrator", run.integrator.name},
          {"alpha_m", run.integrator.alpha_m},
          {"alpha_f", run.integrator.alpha_f},
          {"formulation", run.formulation == simulation::Formulation::nonlinear ? "nonlinear" : "linearised"},
          {"planar", run.planar},
          {"rayleigh_alpha_per_s", run_case.damping.alpha_per_s},
          {"rayleigh_beta_s", run_case.damping.beta_s},
          {"damping_model", damping::to_string(run_case.damping.kind)},
          {"damping_measurements", run_case.damping.measurements.source},
          {"contact_tolerance_m", run.contact_tolerance_m},
          {"contact_element_length_m", catenary.mesh.contact_element_length_m},
          {"element_length_m", catenary.mesh.element_length_m}};
  if (!run_case.band.empty()) settings["band"] = run_case.band;  // the preset the lengths and step came from
  // Only when not the default, so that the settings of earlier runs and campaigns read the same.
  if (run.precision == simulation::Precision::mixed) settings["precision"] = "mixed";
  if (run.fixed_messenger_end) settings["messenger_end"] = "fixed";
  if (catenary.mesh.contact_fine_range_m) {
    settings["contact_fine_range_m"] = *catenary.mesh.contact_fine_range_m;
    settings["line_length_m"] = catenary.length();
  }
  return settings;
}

namespace {

/// Per cut-off ("20Hz", …): whether the mesh and step are adequate for statistics up to it.
nlohmann::json band_adequacy_of(const RunCase& run_case, const model::CatenarySpec& catenary) {
  nlohmann::json out = nlohmann::json::object();
  for (double cutoff : run_case.analysis.cutoffs_hz) {
    const BandAdequacy a = band_adequacy(cutoff, catenary.mesh, catenary.length(), run_case.analysis.start_m,
                                         run_case.analysis.end_m, run_case.run.time_step_s);
    out[fmt::format("{:g}Hz", cutoff)] = a.adequate ? nlohmann::json{{"adequate", true}}
                                                    : nlohmann::json{{"adequate", false}, {"reason", a.reason}};
  }
  return out;
}

}  // namespace

nlohmann::json run_summary(const ConfigDocument& document, const CatenaryCase& input, const RunCase& run_case,
                           const simulation::ShapedCatenary& shaped, const simulation::RunResult& result) {
  const simulation::RunSpec& run = run_case.run;
  const AnalysisSpec& analysis = run_case.analysis;
  const double simulated = result.t_s.empty() ? 0.0 : result.t_s.back();
  nlohmann::json pantographs = nlohmann::json::array();
  for (std::size_t p = 0; p < run.pantographs.size(); ++p) pantographs.push_back(pantograph_entry(run_case, result, p));
  return {
      {"ancat_version", version_string},
      {"command", "run"},
      {"input", document.source_name()},
      {"overrides", document.overrides()},
      {"completed", result.completed},
      {"status", result.completed ? "completed" : result.interrupted ? "interrupted" : "failed"},
      {"time_reached_s", simulated},
      {"message", result.message},
      {"settings", run_settings(run_case, input.spec)},
      {"dof", shaped.system.dof_count()},
      {"shape_wall_time_s", shaped.wall_time_s},
      {"wall_time_s", result.wall_time_s},
      {"simulated_time_s", simulated},
      {"real_time_factor", result.wall_time_s > 0.0 ? simulated / result.wall_time_s : 0.0},
      {"steps", result.steps},
      {"newton_iterations", result.newton_iterations},
      {"factorizations", result.factorizations},
      {"event_trials", result.event_trials},
      {"contact_events", result.events.size()},
      {"pantographs", pantographs},
      {"analysis",
       {{"range_m", {analysis.start_m, analysis.end_m}},
        {"cutoffs_Hz", analysis.cutoffs_hz},
        {"filter_order", analysis.filter_order}}},
      {"band_adequacy", band_adequacy_of(run_case, input.spec)},
      {"uplift_max_m", uplift_of(run_case, shaped, result)},
      {"layout", layout_of(shaped.catenary)}};
}

std::string statistics_text(const nlohmann::json& summary, const AnalysisSpec& analysis) {
  std::string out;
  const nlohmann::json& pantographs = summary["pantographs"];
  out += fmt::format("contact force, raw (unfiltered), where each pantograph ran in the analysis section {:.1f}-{:.1f} m:\n",
                     analysis.start_m, analysis.end_m);
  out += fmt::format("  pantograph  model         stretch_m          mean_N   std_N   max_N   min_N  losses  loss_%\n");
  for (std::size_t p = 0; p < pantographs.size(); ++p) {
    const nlohmann::json& s = pantographs[p]["raw"];
    if (!s.contains("range_m") || s["range_m"].is_null()) {
      out += fmt::format("  {:10d}  {:12s}  (not in the analysis section)\n", p, pantographs[p]["model"].get<std::string>());
      continue;
    }
    const std::string stretch = fmt::format("{:.1f}-{:.1f}", s["range_m"][0].get<double>(), s["range_m"][1].get<double>());
    out += fmt::format("  {:10d}  {:12s}  {:17s} {:7.1f} {:7.1f} {:7.1f} {:7.1f} {:7d} {:7.3f}\n", p,
               pantographs[p]["model"].get<std::string>(), stretch, s["mean_N"].get<double>(), s["std_N"].get<double>(),
               s["max_N"].get<double>(), s["min_N"].get<double>(), s["contact_losses"].get<int>(),
               s["contact_loss_percent"].get<double>());
  }
  for (double cutoff : analysis.cutoffs_hz) {
    const std::string key = fmt::format("{:g}Hz", cutoff);
    if (pantographs.empty() || !pantographs[0]["stats"].contains(key)) continue;
    out += fmt::format("contact force, 0-{:g} Hz (zero-phase Butterworth, order {}) in each analysis window:\n", cutoff,
               analysis.filter_order);
    if (summary.contains("band_adequacy") && summary["band_adequacy"].contains(key) &&
        !summary["band_adequacy"][key]["adequate"].get<bool>())
      out += fmt::format("  NOT ADEQUATE for 0-{:g} Hz: {}\n", cutoff,
                         summary["band_adequacy"][key]["reason"].get<std::string>());
    out += fmt::format(
        "  pantograph  window_m          mean_N   std_N   max_N   min_N  Fm+3s_N  Fm-3s_N  loss_%  dz_mm\n");
    for (std::size_t p = 0; p < pantographs.size(); ++p) {
      const nlohmann::json& entry = pantographs[p];
      if (!entry["stats"].contains(key)) continue;
      const nlohmann::json& s = entry["stats"][key];
      out += fmt::format("  {:10d}  {:6.1f}-{:<8.1f} {:7.1f} {:7.1f} {:7.1f} {:7.1f} {:8.1f} {:8.1f} {:7.3f} {:6.1f}\n", p,
                 entry["analysis_window_m"][0].get<double>(), entry["analysis_window_m"][1].get<double>(),
                 s["mean_N"].get<double>(), s["std_N"].get<double>(), s["max_N"].get<double>(),
                 s["min_N"].get<double>(), s["stat_max_N"].get<double>(), s["stat_min_N"].get<double>(),
                 s["contact_loss_percent"].get<double>(), 1e3 * s["height_range_m"].get<double>());
    }
  }
  return out;
}

}  // namespace ancat::io
