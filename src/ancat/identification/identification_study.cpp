#include "ancat/identification/identification_study.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace ancat::identification {

namespace {

/// The prepared signals of `group`; with several channels and automatic windows, every channel
/// is cut from the latest automatic start, so that all decimated samples lie on one grid.
std::vector<PreparedSignal> prepare_group(const std::vector<const IdentifyChannel*>& group,
                                          const UpliftRecord& record, PreprocessSettings pre) {
  std::vector<PreparedSignal> signals;
  for (const IdentifyChannel* channel : group)
    signals.push_back(prepare_signal(record.channels.at(channel->column), record.sample_rate_hz, record.start_s, pre));
  if (group.size() > 1 && !pre.window_s) {
    double latest = signals.front().start_s;
    for (const auto& signal : signals) latest = std::max(latest, signal.start_s);
    const std::size_t samples = record.channels.at(group.front()->column).size();
    pre.window_s = std::pair{latest, record.start_s + static_cast<double>(samples - 1) / record.sample_rate_hz};
    signals.clear();
    for (const IdentifyChannel* channel : group)
      signals.push_back(
          prepare_signal(record.channels.at(channel->column), record.sample_rate_hz, record.start_s, pre));
  }
  return signals;
}

/// The channels on the common part of their windows (one row each), and that window in `window`.
Record common_record(const std::vector<PreparedSignal>& signals, PreparedSignal& window) {
  double start = signals.front().start_s, end = signals.front().end_s;
  for (const auto& signal : signals) {
    start = std::max(start, signal.start_s);
    end = std::min(end, signal.end_s);
  }
  const double rate = signals.front().sample_rate_hz;
  const auto n = static_cast<Eigen::Index>(std::floor((end - start) * rate + 1e-6)) + 1;
  if (n < 2) throw std::invalid_argument("the channels' windows do not overlap");
  Record y(static_cast<Eigen::Index>(signals.size()), n);
  for (std::size_t c = 0; c < signals.size(); ++c) {
    const auto offset = static_cast<std::size_t>(std::llround((start - signals[c].start_s) * rate));
    for (Eigen::Index k = 0; k < n; ++k)
      y(static_cast<Eigen::Index>(c), k) = signals[c].values[offset + static_cast<std::size_t>(k)];
  }
  window = signals.front();
  window.start_s = start;
  window.end_s = end;
  return y;
}

void identify_group(const IdentifySpec& spec, const IdentifyPassage& passage, const UpliftRecord& record,
                    GroupIdentification& g) {
  PreprocessSettings pre = spec.preprocess;
  if (passage.window_s) pre.window_s = passage.window_s;
  const Record y = common_record(prepare_group(g.channels, record, pre), g.signal);
  g.poles = identify_poles({y}, g.signal.sample_rate_hz, spec.subspace);
  g.status = classify_poles(g.poles, spec.criteria);
  g.modes = select_modes(g.poles, g.status, spec.criteria);
  std::vector<double> f, zeta, weights;
  for (const IdentifiedMode& m : g.modes) {
    f.push_back(m.frequency_hz);
    zeta.push_back(m.damping_ratio);
    const double spread = std::max(m.damping_spread, 0.01 * m.damping_ratio);
    weights.push_back(1.0 / (spread * spread));
  }
  if (g.modes.empty())
    throw std::invalid_argument("no stable physical mode in " + fmt::format("[{:g}, {:g}] Hz",
                                                                            spec.criteria.min_frequency_hz,
                                                                            spec.criteria.max_frequency_hz));
  g.fit = fit_rayleigh(f, zeta, spec.weight_by_scatter ? weights : std::vector<double>{});
}

}  // namespace

std::vector<GroupIdentification> identify_passage(const IdentifySpec& spec, const IdentifyPassage& passage,
                                                  const UpliftRecord& record) {
  std::vector<GroupIdentification> groups;
  if (spec.joint) groups.emplace_back();
  for (const IdentifyChannel& channel : spec.channels) {
    if (!spec.joint) groups.emplace_back();
    groups.back().channels.push_back(&channel);
  }
  for (GroupIdentification& g : groups) {
    g.passage = passage.name;
    try {
      identify_group(spec, passage, record, g);
    } catch (const std::invalid_argument& error) {
      g.failure = error.what();
    }
  }
  return groups;
}

std::vector<PointSummary> summarise_points(const IdentifySpec& spec,
                                           const std::vector<GroupIdentification>& groups) {
  std::vector<PointSummary> points;
  for (const IdentifyChannel& channel : spec.channels) {
    std::vector<double> alpha, beta;
    for (const GroupIdentification& g : groups)
      if (g.failure.empty() && std::find(g.channels.begin(), g.channels.end(), &channel) != g.channels.end()) {
        alpha.push_back(g.fit.alpha_per_s);
        beta.push_back(g.fit.beta_s);
      }
    if (alpha.empty()) continue;
    points.push_back({&channel, alpha.size(), damping::mean_deviation(alpha), damping::mean_deviation(beta)});
  }
  return points;
}

}  // namespace ancat::identification
