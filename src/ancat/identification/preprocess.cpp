#include "ancat/identification/preprocess.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "ancat/postprocess/filters.hpp"

namespace ancat::identification {

std::vector<double> detrend_linear(std::vector<double> values) {
  const std::size_t n = values.size();
  if (n < 2) return values;
  const double mean_x = 0.5 * static_cast<double>(n - 1);
  double mean_y = 0.0;
  for (double v : values) mean_y += v / static_cast<double>(n);
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double dx = static_cast<double>(k) - mean_x;
    sxy += dx * (values[k] - mean_y);
    sxx += dx * dx;
  }
  const double slope = sxy / sxx;
  for (std::size_t k = 0; k < n; ++k) values[k] -= mean_y + slope * (static_cast<double>(k) - mean_x);
  return values;
}

PreparedSignal prepare_signal(const std::vector<double>& values, double sample_rate_hz, double start_s,
                              const PreprocessSettings& settings) {
  if (values.size() < 4 || !(sample_rate_hz > 0.0)) throw std::invalid_argument("record too short");
  const int factor =
      std::max(1, static_cast<int>(std::floor(sample_rate_hz / settings.target_rate_hz + 1e-9)));
  const double rate = sample_rate_hz / factor;
  const double cutoff = settings.cutoff_hz.value_or(0.4 * rate);
  if (!(cutoff > 0.0 && cutoff < 0.5 * sample_rate_hz))
    throw std::invalid_argument("low-pass cut-off " + std::to_string(cutoff) +
                                " Hz must lie below half the rate " + std::to_string(sample_rate_hz) + " Hz");

  // Window (sample indices, inclusive first, exclusive last).
  const std::size_t n = values.size();
  std::size_t first = 0, last = n;
  if (settings.window_s) {
    const auto [t0, t1] = *settings.window_s;
    const double k0 = std::ceil((t0 - start_s) * sample_rate_hz - 1e-9);
    const double k1 = std::floor((t1 - start_s) * sample_rate_hz + 1e-9) + 1.0;
    if (!(t1 > t0) || k0 < 0.0 || k1 > static_cast<double>(n))
      throw std::invalid_argument("window [" + std::to_string(t0) + ", " + std::to_string(t1) +
                                  "] s is not inside the record");
    first = static_cast<std::size_t>(k0);
    last = static_cast<std::size_t>(k1);
  } else {
    std::vector<double> sorted = values;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(n / 2), sorted.end());
    const double median = sorted[n / 2];
    double largest = 0.0;
    for (double v : values) largest = std::max(largest, std::abs(v - median));
    std::size_t last_passage = 0;
    for (std::size_t k = 0; k < n; ++k)
      if (std::abs(values[k] - median) >= settings.threshold * largest) last_passage = k;
    first = last_passage + static_cast<std::size_t>(std::llround(settings.guard_s * sample_rate_hz));
  }
  if (first >= last || static_cast<double>(last - first) / sample_rate_hz < 2.0)
    throw std::invalid_argument(
        "the free-vibration window is shorter than 2 s (" +
        std::to_string(static_cast<double>(last > first ? last - first : 0) / sample_rate_hz) + " s)");

  const std::vector<double> filtered =
      postprocess::lowpass_zero_phase(values, sample_rate_hz, cutoff, settings.filter_order);
  PreparedSignal out;
  out.sample_rate_hz = rate;
  out.start_s = start_s + static_cast<double>(first) / sample_rate_hz;
  for (std::size_t k = first; k < last; k += static_cast<std::size_t>(factor))
    out.values.push_back(filtered[k]);
  out.end_s = out.start_s + static_cast<double>(out.values.size() - 1) / rate;
  out.values = detrend_linear(std::move(out.values));
  return out;
}

}  // namespace ancat::identification
