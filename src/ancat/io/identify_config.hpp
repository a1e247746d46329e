#pragma once
/// \file
/// Input of `ancat identify` (issue #7): a TOML file describing the uplift records and the
/// settings, and the records themselves.
///   [identify]  method ("era" | "cov-ssi" | "cov-ssi-decay"; default "era"), time_column ("time_s"),
///               window_s ([t0, t1]; default automatic), threshold (0.3), guard_s (1.0),
///               rate_Hz (100, after decimation), cutoff_Hz (0.4 × rate_Hz), filter_order (8),
///               frequency_range_Hz ([0.5, 20]), min_order (2), max_order (40), order_step (2),
///               block_rows (0: automatic), frequency_tolerance (0.01), damping_tolerance (0.05),
///               min_mac (0.98), max_damping (0.1), min_stable_fraction (0.3),
///               rayleigh_weights ("uniform" | "scatter": 1/spread² of ζ over the stable poles),
///               joint (false; true: all channels of a passage identified together, l > 1, which
///               separates closely spaced modes by their shapes and gives one α, β per passage)
///   [[identify.channel]]  column (name in the records), point (e.g. "SA"), wire ("contact" |
///               "messenger" | "stitch"), eta (normalised position in [0, 1])
///   [[identify.passage]]  file (CSV or HDF5, relative to the TOML file), name (default "1", "2", …),
///               window_s (this passage's window, overrides [identify] window_s)
/// Records: CSV with a header (the time column, then one column per channel; '#' lines skipped),
/// or HDF5 (.h5/.hdf5) with one 1-D double dataset per column at the root. The time must be
/// uniformly sampled (relative jitter below 1e-6).

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ancat/identification/identification_study.hpp"
#include "ancat/io/toml_config.hpp"

namespace ancat::io {

/// Reads the [identify] tables. Throws core::ConfigError naming file, line and key.
identification::IdentifySpec read_identify_spec(const ConfigDocument& document);

/// Reads `columns` (and the time column) of a CSV or HDF5 record. Throws core::ConfigError
/// "file:line: column: reason" for bad content, core::IoError if unreadable.
identification::UpliftRecord read_uplift_record(const std::filesystem::path& path, const std::string& time_column,
                                const std::vector<std::string>& columns);

}  // namespace ancat::io
