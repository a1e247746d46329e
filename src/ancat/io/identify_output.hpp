#pragma once
/// \file
/// Output of `ancat identify` (issue #7), written atomically into a results folder:
///   stabilisation.csv  every pole of every order and its status (the stabilisation diagram)
///   modes.csv          the stable physical modes of each point (or joint group) and passage
///   damping.csv        α, β per point and passage: the damping measurement format of [damping]
///   rayleigh.csv       the fits with their 95 % intervals, residuals and windows
///   zeta_curve.csv     ζ(f) of each fit, 0.5–200 Hz
///   summary.json       settings, fits (failures with their reason) and the per-point moments;
///                      "fitted": false when no point and passage has a fit (then damping.csv,
///                      rayleigh.csv and zeta_curve.csv are not written, and an earlier study's
///                      are removed)

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "ancat/identification/identification_study.hpp"

namespace ancat::io {

/// The outputs of a study in memory: each CSV file's name and text, and summary.json.
struct IdentificationFiles {
  std::vector<std::pair<std::string, std::string>> csv;  ///< file name → text, in writing order
  nlohmann::json summary;                                ///< summary.json
  bool fitted = false;  ///< some point and passage has a fit (else only the diagram and modes)
};

/// The outputs of a study on `input` (its name).
IdentificationFiles identification_files(const std::string& input, const identification::IdentifySpec& spec,
                                         const std::vector<identification::GroupIdentification>& groups,
                                         const std::vector<identification::PointSummary>& points);

/// Writes the results of a study on `input` (its name) into `out`. Throws core::NumericalError
/// when no point and passage has a fit (after writing the diagram, the modes and summary.json,
/// and removing an earlier study's fits from `out`).
void write_identification(const std::filesystem::path& out, const std::string& input,
                          const identification::IdentifySpec& spec,
                          const std::vector<identification::GroupIdentification>& groups,
                          const std::vector<identification::PointSummary>& points);

}  // namespace ancat::io
