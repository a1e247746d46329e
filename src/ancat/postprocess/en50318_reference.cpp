#include "ancat/postprocess/en50318_reference.hpp"

#include <cmath>

namespace ancat::postprocess {

std::vector<ReferenceRange> en50318_2002_ranges(double speed_kmh) {
  if (std::abs(speed_kmh - 250.0) < 1e-9)
    return {{"mean_N", "mean contact force Fm (N)", 110, 120, "C2"},
            {"std_N", "standard deviation (N)", 26, 31, "C2"},
            {"stat_max_N", "statistical maximum Fm+3s (N)", 190, 210, "C2"},
            {"stat_min_N", "statistical minimum Fm-3s (N)", 20, 40, "C2"},
            {"max_N", "actual maximum (N)", 175, 210, "S1"},
            {"min_N", "actual minimum (N)", 50, 75, "S1"},
            {"uplift_max_mm", "maximum uplift at support (mm)", 48, 55, "C2"},
            {"contact_loss_percent", "percentage of contact loss (%)", 0, 0, "C2"}};
  if (std::abs(speed_kmh - 300.0) < 1e-9)
    return {{"mean_N", "mean contact force Fm (N)", 110, 120, "C2"},
            {"std_N", "standard deviation (N)", 32, 40, "C2"},
            {"stat_max_N", "statistical maximum Fm+3s (N)", 210, 230, "C2"},
            {"stat_min_N", "statistical minimum Fm-3s (N)", -5, 20, "C2"},
            {"max_N", "actual maximum (N)", 190, 225, "S1"},
            {"min_N", "actual minimum (N)", 30, 55, "S1"},
            {"uplift_max_mm", "maximum uplift at support (mm)", 55, 65, "C2"},
            {"contact_loss_percent", "percentage of contact loss (%)", 0, 0, "C2"}};
  return {};
}

}  // namespace ancat::postprocess
