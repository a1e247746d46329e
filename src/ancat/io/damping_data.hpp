#pragma once
/// \file
/// Damping measurement files, CSV in one of two forms:
///   `wire,point,eta,passage,alpha_per_s,beta_s` — one row per point and passage
///     (../shared/data/damping-measurements-example.csv; the moments come from the passages);
///   `wire,point,eta,alpha_mean_per_s,alpha_std_per_s,beta_mean_s,beta_std_s` — one row per point
///     with the mean and standard deviation of α and β (e.g. from a published table);
/// either optionally followed by a `weight` column (spline weight w_i > 0, default 1; the same on
/// every passage of a point). wire is contact, messenger or stitch, η ∈ [0, 1] from the support,
/// 0 ≤ α ≤ 1000 (1/s), 0 ≤ β ≤ 1 (s) (far beyond any catenary's: a bound on unit mistakes). Lines starting with '#' and blank lines are skipped.

#include <filesystem>

#include "ancat/damping/damping_profile.hpp"

namespace ancat::io {

/// Reads the file; rows of the same (wire, point) are that point's passages, in file order.
/// Throws core::ConfigError "file:line: column: reason" on any bad row, core::IoError if unreadable.
damping::DampingMeasurements read_damping_measurements(const std::filesystem::path& path);

/// Parses CSV text named `source` (for tests).
damping::DampingMeasurements parse_damping_measurements(const std::string& text, const std::string& source);

}  // namespace ancat::io
