#pragma once
/// \file
/// Preparation of an uplift record for identification (methods.md §4.1 step 1, §4.2): the window
/// of free vibration after the pantographs have passed, zero-phase low-pass filtering, decimation
/// and removal of the linear trend.
///   window: by time [t0, t1], or automatically from `guard_s` after the last sample whose
///     deviation from the record's median exceeds `threshold` × the largest deviation (the passage
///     of the last pantograph lifts the point most), to the end of the record;
///   filter: Butterworth low-pass of order `filter_order`, forward–backward (no phase shift, so the
///     decay is not distorted), over the whole record before cutting the window (no edge
///     transients inside it), cut-off by default 0.4 × the decimated rate (well below its Nyquist);
///   decimation: every k-th sample, k = ⌊f_s / target rate⌋ (1: none);
///   detrend: the least-squares line of the window is subtracted (quasi-static drift).

#include <optional>
#include <utility>
#include <vector>

namespace ancat::identification {

/// Settings of the preparation.
struct PreprocessSettings {
  std::optional<std::pair<double, double>> window_s;  ///< [t0, t1] (s); none: automatic
  double threshold = 0.3;                             ///< automatic window: share of the largest deviation
  double guard_s = 1.0;                               ///< automatic window: delay after the last passage (s)
  double target_rate_hz = 100.0;                      ///< rate after decimation (Hz)
  std::optional<double> cutoff_hz;                    ///< low-pass cut-off (Hz); default 0.4 × target rate
  int filter_order = 8;                               ///< Butterworth order
};

/// A prepared segment.
struct PreparedSignal {
  std::vector<double> values;   ///< filtered, decimated, detrended samples
  double sample_rate_hz = 0.0;  ///< rate of `values` (Hz)
  double start_s = 0.0;         ///< time of the first sample (s)
  double end_s = 0.0;           ///< time of the last sample (s)
};

/// Prepares `values` sampled uniformly at `sample_rate_hz` from `start_s`. Throws
/// std::invalid_argument if the window is empty, outside the record or shorter than 2 s.
PreparedSignal prepare_signal(const std::vector<double>& values, double sample_rate_hz, double start_s,
                              const PreprocessSettings& settings);

/// Subtracts the least-squares line (index as abscissa).
std::vector<double> detrend_linear(std::vector<double> values);

}  // namespace ancat::identification
