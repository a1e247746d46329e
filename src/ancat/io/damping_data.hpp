#pragma once
/// \file
/// Damping measurement files: CSV with the header `wire,point,eta,passage,alpha_per_s,beta_s`
/// (../shared/data/damping-measurements-example.csv), one row per point and passage; wire is
/// contact, messenger or stitch, η ∈ [0, 1] from the support, α ≥ 0 (1/s), β ≥ 0 (s).

#include <filesystem>

#include "ancat/damping/damping_profile.hpp"

namespace ancat::io {

/// Reads the file; rows of the same (wire, point) are that point's passages, in file order.
/// Throws core::ConfigError "file:line: column: reason" on any bad row, core::IoError if unreadable.
damping::DampingMeasurements read_damping_measurements(const std::filesystem::path& path);

/// Parses CSV text named `source` (for tests).
damping::DampingMeasurements parse_damping_measurements(const std::string& text, const std::string& source);

}  // namespace ancat::io
