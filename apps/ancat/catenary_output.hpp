#pragma once
/// \file
/// Output of shape-finding results: JSON summary, dropper table, geometry, console report.

#include <filesystem>

#include <nlohmann/json.hpp>

#include "ancat/io/catenary_config.hpp"
#include "ancat/simulation/shaped_catenary.hpp"

namespace ancat::app {

/// shape.json content: settings, convergence, worst errors, per-span figures.
nlohmann::json shape_summary(const io::ConfigDocument& document, const io::CatenaryCase& input,
                             const simulation::ShapedCatenary& shaped);
/// droppers.csv: span,index,x_m,unstrained_length_m,installed_length_m,force_N.
void write_dropper_table(const std::filesystem::path& path, const statics::CatenaryShapeReport& report);
/// geometry.csv: wire,node,x_m,y_m,z_m.
void write_geometry(const std::filesystem::path& path, const simulation::ShapedCatenary& shaped);
/// Compact console table.
void print_shape_report(const io::CatenaryCase& input, const simulation::ShapedCatenary& shaped);

}  // namespace ancat::app
