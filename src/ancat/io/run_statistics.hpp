#pragma once
/// \file
/// Filtered contact-force figures of a run in an analysis window (`ancat run`, `ancat validate`
/// and every run of a campaign), as the JSON of summary.json and samples.jsonl.

#include <vector>

#include <nlohmann/json.hpp>

#include "ancat/simulation/interaction_run.hpp"

namespace ancat::io {

/// stats["<cutoff>Hz"] (issue #5 keys, plus height_range_m: max − min of the filtered head height,
/// i.e. of the contact point while in contact) of pantograph p over track positions [x0, x1] (the
/// whole run if it never gets there), for each cut-off below 0.45 of the sample rate, with a
/// zero-phase Butterworth filter of the given order; stats["en50367"] from the 20 Hz figures.
/// `used_window` receives the window in metres.
nlohmann::json filtered_statistics(const simulation::RunResult& r, const simulation::RunSpec& run,
                                   std::size_t p, double x0, double x1, std::vector<double>& used_window,
                                   const std::vector<double>& cutoffs_hz = {20.0, 200.0}, int order = 4);

}  // namespace ancat::io
