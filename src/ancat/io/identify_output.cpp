#include "ancat/io/identify_output.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "ancat/core/atomic_file.hpp"
#include "ancat/core/error.hpp"
#include "ancat/core/version.hpp"
#include "ancat/io/json_output.hpp"

namespace ancat::io {

namespace {

using identification::GroupIdentification;
using identification::IdentifyChannel;

/// η as the shortest text that reads back to the same double (the stream's 6 digits moved a
/// point given as 0.12345678 in the measurement file ancat damping reads).
std::string eta_text(double eta) { return fmt::format("{}", eta); }

std::string optional_number(const std::optional<double>& value) {
  return value ? fmt::format("{:.8g}", *value) : "";
}

/// The diagram and the modes, group by group.
void poles_and_modes(const identification::IdentifySpec& spec, const std::vector<GroupIdentification>& groups,
                     IdentificationFiles& files) {
  std::ostringstream diagram, modes;
  diagram << "wire,point,passage,order,f_Hz,zeta,status\n";
  modes << "wire,point,eta,passage,order,f_Hz,zeta,stable,zeta_spread,f_spread_Hz\n";
  for (const GroupIdentification& g : groups) {
    const IdentifyChannel& first = *g.channels.front();
    const std::string wire = spec.joint ? "all" : damping::to_string(first.wire);
    const std::string point = spec.joint ? "joint" : first.point;
    const std::string eta = spec.joint ? "" : eta_text(first.eta);
    for (std::size_t k = 0; k < g.poles.poles.size(); ++k) {
      const identification::Pole& p = g.poles.poles[k];
      diagram << wire << ',' << point << ',' << g.passage << ',' << p.order << ','
              << fmt::format("{:.8g},{:.8g}", p.frequency_hz, p.damping_ratio) << ','
              << identification::to_string(g.status[k]) << '\n';
    }
    for (const identification::IdentifiedMode& m : g.modes)
      modes << wire << ',' << point << ',' << eta << ',' << g.passage << ',' << m.representative_order << ','
            << fmt::format("{:.8g},{:.8g},{},{:.4g},{:.4g}", m.frequency_hz, m.damping_ratio, m.stable_orders,
                           m.damping_spread, m.frequency_spread)
            << '\n';
  }
  files.csv.emplace_back("stabilisation.csv", diagram.str());
  files.csv.emplace_back("modes.csv", modes.str());
}

nlohmann::json fit_entry(const IdentifyChannel& channel, const GroupIdentification& g) {
  nlohmann::json entry{{"wire", damping::to_string(channel.wire)},
                       {"point", channel.point},
                       {"eta", channel.eta},
                       {"passage", g.passage}};
  if (!g.failure.empty()) {
    entry["status"] = "failed";
    entry["message"] = g.failure;
    return entry;
  }
  entry["status"] = "ok";
  entry["alpha_per_s"] = g.fit.alpha_per_s;
  entry["beta_s"] = g.fit.beta_s;
  entry["alpha_ci95_per_s"] = g.fit.alpha_ci95 ? nlohmann::json(*g.fit.alpha_ci95) : nlohmann::json();
  entry["beta_ci95_s"] = g.fit.beta_ci95 ? nlohmann::json(*g.fit.beta_ci95) : nlohmann::json();
  entry["window_s"] = {g.signal.start_s, g.signal.end_s};
  nlohmann::json modes = nlohmann::json::array();
  for (const auto& m : g.modes) modes.push_back({{"f_Hz", m.frequency_hz}, {"zeta", m.damping_ratio}});
  entry["modes"] = modes;
  return entry;
}

}  // namespace

IdentificationFiles identification_files(const std::string& input, const identification::IdentifySpec& spec,
                                         const std::vector<GroupIdentification>& groups,
                                         const std::vector<identification::PointSummary>& points) {
  IdentificationFiles files;
  poles_and_modes(spec, groups, files);
  // The damping measurement file (ancat damping / ancat mc) and the fits with their intervals:
  // every point of a group gets the group's fit (joint: one modal model, one α, β).
  std::ostringstream damping_csv, fits_csv;
  damping_csv << "wire,point,eta,passage,alpha_per_s,beta_s\n";
  fits_csv << "wire,point,eta,passage,alpha_per_s,alpha_ci95_per_s,beta_s,beta_ci95_s,modes,zeta_rms,"
              "alpha_at_bound,beta_at_bound,window_start_s,window_end_s\n";
  nlohmann::json fits = nlohmann::json::array();
  std::vector<std::string> curve_header{"f_Hz"};
  std::vector<const identification::RayleighFit*> fitted;
  std::map<std::string, int> passage_numbers;  // 1, 2, … in order of appearance
  int passage_count = 0;
  for (const GroupIdentification& g : groups)
    for (const IdentifyChannel* channel : g.channels) {
      if (!passage_numbers.count(g.passage)) passage_numbers[g.passage] = ++passage_count;
      fits.push_back(fit_entry(*channel, g));
      if (!g.failure.empty()) continue;
      const std::string wire = damping::to_string(channel->wire);
      damping_csv << wire << ',' << channel->point << ',' << eta_text(channel->eta) << ',' << passage_numbers[g.passage] << ','
                  << fmt::format("{:.8g},{:.8g}", g.fit.alpha_per_s, g.fit.beta_s) << '\n';
      fits_csv << wire << ',' << channel->point << ',' << eta_text(channel->eta) << ',' << g.passage << ','
               << fmt::format("{:.8g},{},{:.8g},{},{},{:.4g},{},{},{:.6g},{:.6g}", g.fit.alpha_per_s,
                              optional_number(g.fit.alpha_ci95), g.fit.beta_s, optional_number(g.fit.beta_ci95),
                              g.fit.modes, g.fit.residual_rms, g.fit.alpha_at_bound, g.fit.beta_at_bound,
                              g.signal.start_s, g.signal.end_s)
               << '\n';
      curve_header.push_back(wire + "_" + channel->point + "_" + g.passage);
      fitted.push_back(&g.fit);
    }
  files.fitted = !fitted.empty();
  if (files.fitted) {
    files.csv.emplace_back("damping.csv", damping_csv.str());
    files.csv.emplace_back("rayleigh.csv", fits_csv.str());
    std::vector<std::vector<double>> curve;
    for (int i = 1; i <= 400; ++i) {
      const double f = 0.5 * i;
      std::vector<double> row{f};
      for (const identification::RayleighFit* fit : fitted)
        row.push_back(damping::rayleigh_damping_ratio(fit->alpha_per_s, fit->beta_s, f));
      curve.push_back(row);
    }
    files.csv.emplace_back("zeta_curve.csv", csv_text(curve_header, curve));
  }

  // summary.json also when nothing was fitted: the failures and their reasons, for the report (a
  // point without a fit has passages 0 and null moments).
  nlohmann::json point_list = nlohmann::json::array();
  for (const identification::PointSummary& p : points)
    point_list.push_back({{"wire", damping::to_string(p.channel->wire)},
                          {"point", p.channel->point},
                          {"eta", p.channel->eta},
                          {"passages", p.passages},
                          {"alpha_mean_per_s", p.alpha.mean},
                          {"alpha_std_per_s", p.alpha.deviation},
                          {"beta_mean_s", p.beta.mean},
                          {"beta_std_s", p.beta.deviation}});
  files.summary = {{"ancat_version", version_string},
              {"command", "identify"},
              {"input", input},
              {"method", spec.method_name},
              {"frequency_range_Hz", {spec.criteria.min_frequency_hz, spec.criteria.max_frequency_hz}},
              {"orders", {spec.subspace.min_order, spec.subspace.max_order, spec.subspace.order_step}},
              {"rayleigh_weights", spec.weight_by_scatter ? "scatter" : "uniform"},
              {"fitted", files.fitted},
              {"fits", fits},
              {"points", point_list}};
  return files;
}

void write_identification(const std::filesystem::path& out, const std::string& input,
                          const identification::IdentifySpec& spec, const std::vector<GroupIdentification>& groups,
                          const std::vector<identification::PointSummary>& points) {
  const IdentificationFiles files = identification_files(input, spec, groups, points);
  for (const auto& [name, text] : files.csv) core::write_file_atomically(out / name, text);
  // A file this study did not write is an earlier study's: removed, so that no figure, report or
  // `ancat damping` mixes it with this one (a study without a fit writes no damping.csv).
  for (const char* name : {"damping.csv", "rayleigh.csv", "zeta_curve.csv"})
    if (std::none_of(files.csv.begin(), files.csv.end(), [&](const auto& file) { return file.first == name; })) {
      std::error_code ignored;
      std::filesystem::remove(out / name, ignored);
    }
  write_json(out / "summary.json", files.summary);
  if (!files.fitted) throw core::NumericalError("no point and passage gave a Rayleigh fit (see the warnings above)");
}

}  // namespace ancat::io
