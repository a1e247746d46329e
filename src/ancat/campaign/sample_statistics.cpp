#include "ancat/campaign/sample_statistics.hpp"

#include <algorithm>
#include <cmath>

namespace ancat::campaign {

namespace {
double quantile(const std::vector<double>& sorted, double p) {
  const double position = p * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (position - static_cast<double>(below)) * (sorted[above] - sorted[below]);
}
}  // namespace

Summary summarize(std::vector<double> values) {
  Summary s;
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  s.count = static_cast<int>(values.size());
  const double n = static_cast<double>(values.size());
  for (double v : values) s.mean += v / n;
  if (values.size() > 1) {
    for (double v : values) s.variance += (v - s.mean) * (v - s.mean) / (n - 1.0);
  }
  s.std = std::sqrt(s.variance);
  s.min = values.front();
  s.max = values.back();
  s.q1 = quantile(values, 0.25);
  s.median = quantile(values, 0.5);
  s.q3 = quantile(values, 0.75);
  s.spread_low = s.mean - 3.0 * s.std;
  s.spread_high = s.mean + 3.0 * s.std;
  s.standard_error = s.std / std::sqrt(n);
  if (values.size() >= 4) {
    double m4 = 0.0;
    for (double v : values) m4 += std::pow(v - s.mean, 4) / n;
    const double var_of_variance = m4 / n - s.variance * s.variance * (n - 3.0) / (n * (n - 1.0));
    s.variance_standard_error = std::sqrt(std::max(var_of_variance, 0.0));
  }
  return s;
}

}  // namespace ancat::campaign
