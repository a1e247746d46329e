#include "ancat/postprocess/en50367.hpp"

namespace ancat::postprocess {

En50367Flags en50367_flags(const ForceStatistics& s, double speed_kmh) {
  En50367Flags flags;
  flags.mean_target_N = 0.00097 * speed_kmh * speed_kmh + 70.0;
  flags.mean_within_target = s.mean_N <= flags.mean_target_N;
  flags.max_within_limit = s.max_N <= 350.0;
  flags.stat_min_positive = s.stat_min_N > 0.0;
  return flags;
}

}  // namespace ancat::postprocess
