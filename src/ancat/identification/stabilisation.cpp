#include "ancat/identification/stabilisation.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace ancat::identification {

namespace {

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double deviation(const std::vector<double>& values) {
  if (values.size() < 2) return 0.0;
  double mean = 0.0;
  for (double v : values) mean += v / static_cast<double>(values.size());
  double squares = 0.0;
  for (double v : values) squares += (v - mean) * (v - mean);
  return std::sqrt(squares / static_cast<double>(values.size() - 1));
}

}  // namespace

std::string to_string(PoleStatus status) {
  switch (status) {
    case PoleStatus::spurious:
      return "spurious";
    case PoleStatus::unstable:
      return "new";
    case PoleStatus::frequency:
      return "f";
    case PoleStatus::frequency_damping:
      return "f+zeta";
    case PoleStatus::stable:
      return "stable";
  }
  return "unknown";
}

std::vector<PoleStatus> classify_poles(const SubspaceResult& result, const StabilityCriteria& criteria) {
  const auto physical = [&](const Pole& p) {
    return p.frequency_hz >= criteria.min_frequency_hz && p.frequency_hz <= criteria.max_frequency_hz &&
           p.damping_ratio > 0.0 && p.damping_ratio <= criteria.max_damping;
  };
  std::vector<PoleStatus> status(result.poles.size(), PoleStatus::spurious);
  // Poles grouped by order, in the order they were found.
  std::map<int, std::vector<std::size_t>> by_order;
  for (std::size_t k = 0; k < result.poles.size(); ++k) by_order[result.poles[k].order].push_back(k);
  const std::vector<std::size_t>* previous = nullptr;
  for (const auto& [order, members] : by_order) {
    for (std::size_t k : members) {
      const Pole& p = result.poles[k];
      if (!physical(p)) continue;
      status[k] = PoleStatus::unstable;
      if (previous == nullptr) continue;
      const Pole* best = nullptr;
      for (std::size_t j : *previous) {
        const Pole& q = result.poles[j];
        if (!physical(q)) continue;
        if (best == nullptr ||
            std::abs(q.frequency_hz - p.frequency_hz) < std::abs(best->frequency_hz - p.frequency_hz))
          best = &q;
      }
      if (best == nullptr ||
          std::abs(best->frequency_hz - p.frequency_hz) > criteria.frequency_tolerance * p.frequency_hz)
        continue;
      status[k] = PoleStatus::frequency;
      if (std::abs(best->damping_ratio - p.damping_ratio) > criteria.damping_tolerance * p.damping_ratio)
        continue;
      status[k] = PoleStatus::frequency_damping;
      if (result.channels > 1 && modal_assurance(best->shape, p.shape) < criteria.min_mac) continue;
      status[k] = PoleStatus::stable;
    }
    previous = &members;
  }
  return status;
}

std::vector<IdentifiedMode> select_modes(const SubspaceResult& result, const std::vector<PoleStatus>& status,
                                         const StabilityCriteria& criteria) {
  std::vector<std::size_t> stable;
  std::map<int, int> orders;
  for (std::size_t k = 0; k < result.poles.size(); ++k) {
    orders[result.poles[k].order] = 1;
    if (status[k] == PoleStatus::stable) stable.push_back(k);
  }
  std::sort(stable.begin(), stable.end(), [&](std::size_t a, std::size_t b) {
    return result.poles[a].frequency_hz < result.poles[b].frequency_hz;
  });
  // Groups of consecutive stable poles within the tolerance of the group's median.
  std::vector<std::vector<std::size_t>> groups;
  std::vector<double> group_frequencies;
  for (std::size_t k : stable) {
    const double f = result.poles[k].frequency_hz;
    if (!groups.empty() && std::abs(f - median(group_frequencies)) <= criteria.frequency_tolerance * f) {
      groups.back().push_back(k);
      group_frequencies.push_back(f);
    } else {
      groups.push_back({k});
      group_frequencies = {f};
    }
  }
  const double needed = criteria.min_stable_fraction * static_cast<double>(orders.size());
  std::vector<IdentifiedMode> modes;
  for (const std::vector<std::size_t>& group : groups) {
    std::vector<double> f, zeta;
    for (std::size_t k : group) f.push_back(result.poles[k].frequency_hz);
    const double f_median = median(f);
    // One pole per order: the closest to the median frequency.
    std::map<int, std::size_t> per_order;
    for (std::size_t k : group) {
      const int n = result.poles[k].order;
      auto found = per_order.find(n);
      if (found == per_order.end() || std::abs(result.poles[k].frequency_hz - f_median) <
                                          std::abs(result.poles[found->second].frequency_hz - f_median))
        per_order[n] = k;
    }
    if (static_cast<double>(per_order.size()) < needed || per_order.empty()) continue;
    f.clear();
    for (const auto& [n, k] : per_order) {
      f.push_back(result.poles[k].frequency_hz);
      zeta.push_back(result.poles[k].damping_ratio);
    }
    IdentifiedMode mode;
    mode.frequency_hz = median(f);
    mode.damping_ratio = median(zeta);
    mode.frequency_spread = deviation(f);
    mode.damping_spread = deviation(zeta);
    mode.stable_orders = static_cast<int>(per_order.size());
    double closest = 1e300;
    for (const auto& [n, k] : per_order) {
      const Pole& p = result.poles[k];
      const double distance = std::abs(p.frequency_hz / mode.frequency_hz - 1.0) +
                              std::abs(p.damping_ratio / mode.damping_ratio - 1.0);
      if (distance < closest) {
        closest = distance;
        mode.representative_order = n;
        mode.shape = p.shape;
      }
    }
    modes.push_back(std::move(mode));
  }
  return modes;
}

}  // namespace ancat::identification
