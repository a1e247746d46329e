#include "ancat/postprocess/resample.hpp"

#include <algorithm>
#include <cmath>

namespace ancat::postprocess {

std::pair<std::vector<double>, std::vector<double>> resample_uniform(const std::vector<double>& t,
                                                                     const std::vector<double>& y,
                                                                     double dt) {
  std::vector<double> grid, values;
  if (t.empty()) return {grid, values};
  if (t.size() == 1) return {{t.front()}, {y.front()}};
  const auto count = static_cast<std::size_t>(std::floor((t.back() - t.front()) / dt + 1e-9)) + 1;
  grid.reserve(count);
  values.reserve(count);
  std::size_t k = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const double ti = t.front() + static_cast<double>(i) * dt;
    while (k + 2 < t.size() && t[k + 1] < ti) ++k;
    const double w = std::clamp((ti - t[k]) / (t[k + 1] - t[k]), 0.0, 1.0);
    grid.push_back(ti);
    values.push_back((1.0 - w) * y[k] + w * y[k + 1]);
  }
  return {grid, values};
}

}  // namespace ancat::postprocess
