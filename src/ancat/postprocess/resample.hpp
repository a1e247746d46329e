#pragma once
/// \file
/// Resampling of variable-step output onto a uniform grid (methods.md §6: resample before filtering).

#include <utility>
#include <vector>

namespace ancat::postprocess {

/// Linear interpolation of (t, y), t ascending, on the grid t.front() + i·dt up to t.back().
std::pair<std::vector<double>, std::vector<double>> resample_uniform(const std::vector<double>& t,
                                                                     const std::vector<double>& y, double dt);

}  // namespace ancat::postprocess
