#pragma once
/// \file
/// Filtered contact-force figures of a run in an analysis window (shared by `ancat run` and
/// `ancat validate`).

#include <vector>

#include <nlohmann/json.hpp>

#include "ancat/simulation/interaction_run.hpp"

namespace ancat::app {

/// stats["20Hz"], stats["200Hz"] (issue #5 keys) of pantograph p over track positions [x0, x1]
/// (the whole run if it never gets there); `used_window` receives the window in metres.
nlohmann::json filtered_statistics(const simulation::RunResult& r, const simulation::RunSpec& run,
                                   std::size_t p, double x0, double x1, std::vector<double>& used_window);

}  // namespace ancat::app
