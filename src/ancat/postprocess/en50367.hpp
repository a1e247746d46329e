#pragma once
/// \file
/// EN 50367 assessment flags of a 0–20 Hz contact force (reference-models §4, tag G: verify
/// against the standard): mean force within the AC target curve Fm ≤ 0.00097·v² + 70 N (v in km/h),
/// maximum ≤ 350 N, statistical minimum Fm − 3σ > 0.

#include "ancat/postprocess/statistics.hpp"

namespace ancat::postprocess {

/// The flags and the values they compare.
struct En50367Flags {
  double mean_target_N = 0.0;       ///< 0.00097·v² + 70 (N)
  bool mean_within_target = false;  ///< Fm ≤ target
  bool max_within_limit = false;    ///< max ≤ 350 N
  bool stat_min_positive = false;   ///< Fm − 3σ > 0
};

/// Flags for 0–20 Hz statistics at speed v (km/h), AC lines.
En50367Flags en50367_flags(const ForceStatistics& statistics_20hz, double speed_kmh);

}  // namespace ancat::postprocess
