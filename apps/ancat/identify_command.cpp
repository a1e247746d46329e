// `ancat identify FILE [--out DIR] [--set key=value]...`: modal damping from measured uplift
// (issue #7). For every passage and measurement point: the free-vibration window, subspace
// identification over a range of model orders, the stabilisation diagram, the stable physical
// modes and the Rayleigh α, β fitted to their damping ratios; the result in the damping
// measurement format, ready for `ancat damping` and `ancat mc`.

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "ancat/core/atomic_file.hpp"
#include "ancat/core/error.hpp"
#include "ancat/core/version.hpp"
#include "ancat/damping/damping_profile.hpp"
#include "ancat/identification/rayleigh_fit.hpp"
#include "ancat/io/identify_config.hpp"
#include "ancat/io/json_output.hpp"
#include "command.hpp"

namespace ancat::app {

namespace {

/// One identified point and passage.
struct PointPassage {
  const io::IdentifyChannel* channel = nullptr;
  std::string passage;
  identification::PreparedSignal signal;
  std::vector<identification::IdentifiedMode> modes;
  identification::RayleighFit fit;
  std::string failure;  // empty when the fit exists
};

std::string optional_number(const std::optional<double>& value) {
  return value ? fmt::format("{:.8g}", *value) : "";
}

int run_identify_command(const CommonOptions& options) {
  const io::ConfigDocument document = io::ConfigDocument::load(options.file, options.overrides);
  const io::IdentifySpec spec = io::read_identify_spec(document);
  const std::filesystem::path out = results_folder(options, "identify");
  std::filesystem::create_directories(out);
  std::vector<std::string> columns;
  for (const io::IdentifyChannel& c : spec.channels) columns.push_back(c.column);

  std::ostringstream diagram, modes_csv;
  diagram << "wire,point,passage,order,f_Hz,zeta,status\n";
  modes_csv << "wire,point,eta,passage,order,f_Hz,zeta,stable,zeta_spread,f_spread_Hz\n";
  std::vector<PointPassage> results;
  fmt::print("ancat {} identify: {} point(s), {} passage(s), method {}\n", version_string,
             spec.channels.size(), spec.passages.size(), spec.method_name);
  for (const io::IdentifyPassage& passage : spec.passages) {
    const io::UpliftRecord record = io::read_uplift_record(passage.file, spec.time_column, columns);
    // Groups identified together: every channel alone, or all of them at once (joint).
    std::vector<std::vector<const io::IdentifyChannel*>> groups;
    if (spec.joint) groups.emplace_back();
    for (const io::IdentifyChannel& channel : spec.channels) {
      if (!spec.joint) groups.emplace_back();
      groups.back().push_back(&channel);
    }
    for (const auto& group : groups) {
      PointPassage r;
      r.passage = passage.name;
      const std::string wire = spec.joint ? "all" : damping::to_string(group.front()->wire);
      const std::string point = spec.joint ? "joint" : group.front()->point;
      const std::string eta = spec.joint ? "" : fmt::format("{:g}", group.front()->eta);
      try {
        identification::PreprocessSettings pre = spec.preprocess;
        if (passage.window_s) pre.window_s = passage.window_s;
        std::vector<identification::PreparedSignal> signals;
        for (const io::IdentifyChannel* channel : group)
          signals.push_back(identification::prepare_signal(record.channels.at(channel->column),
                                                           record.sample_rate_hz, record.start_s, pre));
        if (group.size() > 1 && !pre.window_s) {
          // Automatic windows differ per channel: cut every channel from the latest start, so that
          // all decimated samples lie on one grid.
          double latest = signals.front().start_s;
          for (const auto& signal : signals) latest = std::max(latest, signal.start_s);
          const std::size_t samples = record.channels.at(group.front()->column).size();
          pre.window_s =
              std::pair{latest, record.start_s + static_cast<double>(samples - 1) / record.sample_rate_hz};
          signals.clear();
          for (const io::IdentifyChannel* channel : group)
            signals.push_back(identification::prepare_signal(record.channels.at(channel->column),
                                                             record.sample_rate_hz, record.start_s, pre));
        }
        // A joint record spans the common part of the channels' windows (same sample grid).
        double start = signals.front().start_s, end = signals.front().end_s;
        for (const auto& signal : signals) {
          start = std::max(start, signal.start_s);
          end = std::min(end, signal.end_s);
        }
        const double rate = signals.front().sample_rate_hz;
        const auto n = static_cast<Eigen::Index>(std::floor((end - start) * rate + 1e-6)) + 1;
        if (n < 2) throw std::invalid_argument("the channels' windows do not overlap");
        identification::Record y(static_cast<Eigen::Index>(signals.size()), n);
        for (std::size_t c = 0; c < signals.size(); ++c) {
          const auto offset = static_cast<std::size_t>(std::llround((start - signals[c].start_s) * rate));
          for (Eigen::Index k = 0; k < n; ++k)
            y(static_cast<Eigen::Index>(c), k) = signals[c].values[offset + static_cast<std::size_t>(k)];
        }
        r.signal = signals.front();
        r.signal.start_s = start;
        r.signal.end_s = end;
        const identification::SubspaceResult poles = identification::identify_poles({y}, rate, spec.subspace);
        const std::vector<identification::PoleStatus> status =
            identification::classify_poles(poles, spec.criteria);
        for (std::size_t k = 0; k < poles.poles.size(); ++k) {
          const identification::Pole& p = poles.poles[k];
          diagram << wire << ',' << point << ',' << passage.name << ',' << p.order << ','
                  << fmt::format("{:.8g},{:.8g}", p.frequency_hz, p.damping_ratio) << ','
                  << identification::to_string(status[k]) << '\n';
        }
        r.modes = identification::select_modes(poles, status, spec.criteria);
        std::vector<double> f, zeta, weights;
        for (const identification::IdentifiedMode& m : r.modes) {
          modes_csv << wire << ',' << point << ',' << eta << ',' << passage.name << ','
                    << m.representative_order << ','
                    << fmt::format("{:.8g},{:.8g},{},{:.4g},{:.4g}", m.frequency_hz, m.damping_ratio,
                                   m.stable_orders, m.damping_spread, m.frequency_spread)
                    << '\n';
          f.push_back(m.frequency_hz);
          zeta.push_back(m.damping_ratio);
          const double spread = std::max(m.damping_spread, 0.01 * m.damping_ratio);
          weights.push_back(1.0 / (spread * spread));
        }
        if (r.modes.empty())
          throw std::invalid_argument(
              "no stable physical mode in " +
              fmt::format("[{:g}, {:g}] Hz", spec.criteria.min_frequency_hz, spec.criteria.max_frequency_hz));
        r.fit =
            identification::fit_rayleigh(f, zeta, spec.weight_by_scatter ? weights : std::vector<double>{});
      } catch (const std::invalid_argument& error) {
        r.failure = error.what();
      }
      // Every point of the group gets the group's fit (joint: one modal model, one α, β).
      for (const io::IdentifyChannel* channel : group) {
        PointPassage copy = r;
        copy.channel = channel;
        results.push_back(std::move(copy));
      }
    }
  }
  core::write_file_atomically(out / "stabilisation.csv", diagram.str());
  core::write_file_atomically(out / "modes.csv", modes_csv.str());

  // The damping measurement file (ancat damping / ancat mc) and the fits with their intervals.
  std::ostringstream damping_csv, fits_csv;
  damping_csv << "wire,point,eta,passage,alpha_per_s,beta_s\n";
  fits_csv << "wire,point,eta,passage,alpha_per_s,alpha_ci95_per_s,beta_s,beta_ci95_s,modes,zeta_rms,"
              "alpha_at_bound,beta_at_bound,window_start_s,window_end_s\n";
  nlohmann::json fits = nlohmann::json::array();
  std::vector<std::string> curve_header{"f_Hz"};
  std::vector<const PointPassage*> fitted;
  int passage_index = 0;
  std::map<std::string, int> passage_numbers;
  for (const PointPassage& r : results) {
    if (!passage_numbers.count(r.passage)) passage_numbers[r.passage] = ++passage_index;
    const std::string wire = damping::to_string(r.channel->wire);
    nlohmann::json entry{
        {"wire", wire}, {"point", r.channel->point}, {"eta", r.channel->eta}, {"passage", r.passage}};
    if (!r.failure.empty()) {
      entry["status"] = "failed";
      entry["message"] = r.failure;
      fits.push_back(entry);
      fmt::print(stderr, "warning: {} {} passage {}: {}\n", wire, r.channel->point, r.passage, r.failure);
      continue;
    }
    damping_csv << wire << ',' << r.channel->point << ',' << r.channel->eta << ','
                << passage_numbers[r.passage] << ','
                << fmt::format("{:.8g},{:.8g}", r.fit.alpha_per_s, r.fit.beta_s) << '\n';
    fits_csv << wire << ',' << r.channel->point << ',' << r.channel->eta << ',' << r.passage << ','
             << fmt::format("{:.8g},{},{:.8g},{},{},{:.4g},{},{},{:.6g},{:.6g}", r.fit.alpha_per_s,
                            optional_number(r.fit.alpha_ci95), r.fit.beta_s, optional_number(r.fit.beta_ci95),
                            r.fit.modes, r.fit.residual_rms, r.fit.alpha_at_bound, r.fit.beta_at_bound,
                            r.signal.start_s, r.signal.end_s)
             << '\n';
    entry["status"] = "ok";
    entry["alpha_per_s"] = r.fit.alpha_per_s;
    entry["beta_s"] = r.fit.beta_s;
    entry["alpha_ci95_per_s"] = r.fit.alpha_ci95 ? nlohmann::json(*r.fit.alpha_ci95) : nlohmann::json();
    entry["beta_ci95_s"] = r.fit.beta_ci95 ? nlohmann::json(*r.fit.beta_ci95) : nlohmann::json();
    entry["window_s"] = {r.signal.start_s, r.signal.end_s};
    nlohmann::json modes = nlohmann::json::array();
    for (const auto& m : r.modes) modes.push_back({{"f_Hz", m.frequency_hz}, {"zeta", m.damping_ratio}});
    entry["modes"] = modes;
    fits.push_back(entry);
    curve_header.push_back(wire + "_" + r.channel->point + "_" + r.passage);
    fitted.push_back(&r);
  }
  if (fitted.empty())
    throw core::NumericalError("no point and passage gave a Rayleigh fit (see the warnings above)");
  core::write_file_atomically(out / "damping.csv", damping_csv.str());
  core::write_file_atomically(out / "rayleigh.csv", fits_csv.str());
  std::vector<std::vector<double>> curve;
  for (int i = 1; i <= 400; ++i) {
    const double f = 0.5 * i;
    std::vector<double> row{f};
    for (const PointPassage* r : fitted)
      row.push_back(identification::rayleigh_damping_ratio(r->fit.alpha_per_s, r->fit.beta_s, f));
    curve.push_back(row);
  }
  io::write_csv(out / "zeta_curve.csv", curve_header, curve);

  // Per point: mean and standard deviation over the passages (the stochastic model's input).
  nlohmann::json points = nlohmann::json::array();
  fmt::print("  wire       point   passages  alpha (1/s) mean   std        beta (s) mean   std\n");
  for (const io::IdentifyChannel& channel : spec.channels) {
    std::vector<double> alpha, beta;
    for (const PointPassage* r : fitted)
      if (r->channel == &channel) {
        alpha.push_back(r->fit.alpha_per_s);
        beta.push_back(r->fit.beta_s);
      }
    if (alpha.empty()) continue;
    const damping::MeanDeviation a = damping::mean_deviation(alpha), b = damping::mean_deviation(beta);
    points.push_back({{"wire", damping::to_string(channel.wire)},
                      {"point", channel.point},
                      {"eta", channel.eta},
                      {"passages", alpha.size()},
                      {"alpha_mean_per_s", a.mean},
                      {"alpha_std_per_s", a.deviation},
                      {"beta_mean_s", b.mean},
                      {"beta_std_s", b.deviation}});
    fmt::print("  {:10s} {:7s} {:8d}  {:16.5f} {:10.5f}  {:14.4e} {:10.3e}\n",
               damping::to_string(channel.wire), channel.point, alpha.size(), a.mean, a.deviation, b.mean,
               b.deviation);
  }
  io::write_json(out / "summary.json",
                 {{"ancat_version", version_string},
                  {"command", "identify"},
                  {"input", document.source_name()},
                  {"method", spec.method_name},
                  {"frequency_range_Hz", {spec.criteria.min_frequency_hz, spec.criteria.max_frequency_hz}},
                  {"orders", {spec.subspace.min_order, spec.subspace.max_order, spec.subspace.order_step}},
                  {"rayleigh_weights", spec.weight_by_scatter ? "scatter" : "uniform"},
                  {"fits", fits},
                  {"points", points}});
  fmt::print(
      "results in {}/ (damping.csv, rayleigh.csv, modes.csv, stabilisation.csv, zeta_curve.csv, "
      "summary.json)\n",
      out.string());
  return 0;  // points or passages without a fit are warned about and listed as failed in summary.json
}

}  // namespace

Command add_identify_command(CLI::App& app) {
  auto options = std::make_shared<CommonOptions>();
  CLI::App* command = app.add_subcommand(
      "identify",
      "Rayleigh damping from measured uplift: free-vibration window, subspace identification "
      "(ERA / Cov-SSI), stabilisation diagram, stable modes, non-negative Rayleigh fit with 95 % intervals; "
      "writes damping.csv for ancat damping and ancat mc");
  add_common_options(*command, *options, true);
  return {command, [options] { return run_identify_command(*options); }};
}

}  // namespace ancat::app
