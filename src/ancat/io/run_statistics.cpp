#include "ancat/io/run_statistics.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "ancat/postprocess/en50367.hpp"
#include "ancat/postprocess/filters.hpp"
#include "ancat/postprocess/resample.hpp"
#include "ancat/postprocess/statistics.hpp"

namespace ancat::io {

nlohmann::json filtered_statistics(const simulation::RunResult& r, const simulation::RunSpec& run,
                                   std::size_t p, double x0, double x1, std::vector<double>& used_window,
                                   const std::vector<double>& cutoffs_hz, int order) {
  const double dt = run.time_step_s, rate = 1.0 / dt, speed = run.speed_kmh / 3.6;
  const double end_time = r.t_s.empty() ? 0.0 : r.t_s.back();
  double ta = std::clamp((x0 - run.pantographs[p].start_x_m) / speed, 0.0, end_time);
  double tb = std::clamp((x1 - run.pantographs[p].start_x_m) / speed, 0.0, end_time);
  if (tb - ta < 10.0 * dt) {  // the pantograph never reaches the window in a short run: use it all
    ta = 0.0;
    tb = end_time;
  }
  used_window = {run.pantographs[p].start_x_m + speed * ta, run.pantographs[p].start_x_m + speed * tb};
  const auto [grid, force] = postprocess::resample_uniform(r.t_s, r.force_N[p], dt);
  const auto [grid_z, height] = postprocess::resample_uniform(r.t_s, r.head_z_m[p], dt);
  const auto begin = static_cast<std::size_t>(std::ceil(ta / dt - 1e-9));
  const auto end = std::min(force.size(), static_cast<std::size_t>(std::floor(tb / dt + 1e-9)) + 1);
  std::vector<std::pair<double, bool>> events;
  for (const auto& e : r.events)
    if (e.pantograph == p) events.emplace_back(e.t_s, e.separation);
  const postprocess::ContactLoss loss = postprocess::contact_loss(events, ta, tb);
  nlohmann::json stats = nlohmann::json::object();
  for (double cutoff : cutoffs_hz) {
    if (cutoff >= 0.45 * rate || end <= begin) continue;
    const postprocess::ForceStatistics s =
        postprocess::force_statistics(force, rate, cutoff, begin, end, order);
    const std::vector<double> z = postprocess::lowpass_zero_phase(height, rate, cutoff, order);
    const auto [z_min, z_max] =
        std::minmax_element(z.begin() + static_cast<long>(begin), z.begin() + static_cast<long>(end));
    stats[fmt::format("{:g}Hz", cutoff)] = {{"mean_N", s.mean_N},
                                            {"std_N", s.std_N},
                                            {"max_N", s.max_N},
                                            {"min_N", s.min_N},
                                            {"stat_max_N", s.stat_max_N},
                                            {"stat_min_N", s.stat_min_N},
                                            {"std_0_5Hz_N", s.std_0_5Hz_N},
                                            {"std_5_20Hz_N", s.std_5_20Hz_N},
                                            {"contact_loss_percent", loss.percent},
                                            {"contact_losses", loss.count},
                                            {"longest_loss_s", loss.longest_s},
                                            {"height_range_m", *z_max - *z_min}};
    if (cutoff == 20.0) {
      const postprocess::En50367Flags flags = postprocess::en50367_flags(s, run.speed_kmh);
      stats["en50367"] = {
          {"mean_target_N", flags.mean_target_N},
          {"mean_within_target", flags.mean_within_target},
          {"max_within_350N", flags.max_within_limit},
          {"stat_min_positive", flags.stat_min_positive},
          {"reference", "EN 50367 (AC): Fm <= 0.00097 v^2 + 70 N, max <= 350 N, Fm - 3 sigma > 0 (tag G)"}};
    }
  }
  return stats;
}

}  // namespace ancat::io
