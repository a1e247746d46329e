#pragma once
/// \file
/// Output of `ancat static`: summary.json (settings, the static solve, sag and force against the
/// cable formula, natural frequencies) and geometry.csv (x, y, z of every node).

#include <filesystem>

#include <nlohmann/json.hpp>

#include "ancat/io/wire_config.hpp"
#include "ancat/statics/wire_analysis.hpp"

namespace ancat::io {

/// summary.json of the analysis `a` of `input` (from `document`), without the wall time; with
/// "results" only when the static solve converged.
nlohmann::json wire_summary(const ConfigDocument& document, const WireStaticCase& input,
                            const statics::WireAnalysis& a);

/// geometry.csv: node, x_m, y_m, z_m of the solved state (atomic).
void write_wire_geometry(const std::filesystem::path& path, const statics::WireAnalysis& a);

}  // namespace ancat::io
