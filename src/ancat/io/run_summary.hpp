#pragma once
/// \file
/// summary.json of a dynamic run (`ancat run`): settings, sizes and timings, per pantograph the
/// raw and the filtered contact-force figures (run_statistics.hpp) with its located events, the
/// maximum uplift of each steady arm in the analysis section and the layout (supports, droppers).

#include <nlohmann/json.hpp>

#include "ancat/io/catenary_config.hpp"
#include "ancat/io/run_config.hpp"
#include "ancat/simulation/interaction_run.hpp"

namespace ancat::io {

/// The run settings that summary.json records (speed, distance, step, integrator, formulation,
/// planar, damping model and coefficients, contact tolerance, element lengths).
nlohmann::json run_settings(const RunCase& run_case, const model::CatenarySpec& catenary);

/// The summary of `result`, a run of `run_case` on `shaped` (from `document`).
nlohmann::json run_summary(const ConfigDocument& document, const CatenaryCase& input, const RunCase& run_case,
                           const simulation::ShapedCatenary& shaped, const simulation::RunResult& result);

/// The console tables of a run's summary: raw contact-force figures, then the filtered ones per
/// cut-off in each pantograph's analysis window (what `ancat run` prints).
std::string statistics_text(const nlohmann::json& summary, const AnalysisSpec& analysis);

}  // namespace ancat::io
