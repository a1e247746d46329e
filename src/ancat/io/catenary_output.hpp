#pragma once
/// \file
/// Output of the static studies of a catenary, as text in memory and written atomically:
///   `ancat shape`       shape.json (settings, convergence, worst errors, per-span figures),
///                       droppers.csv (span,index,x_m,unstrained_length_m,installed_length_m,force_N),
///                       geometry.csv (wire,node,x_m,y_m,z_m);
///   `ancat elasticity`  elasticity.csv (x_m,uplift_m,elasticity_mm_per_N) and elasticity.json.

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "ancat/io/catenary_config.hpp"
#include "ancat/simulation/shaped_catenary.hpp"
#include "ancat/statics/elasticity.hpp"

namespace ancat::io {

/// shape.json content.
nlohmann::json shape_summary(const ConfigDocument& document, const CatenaryCase& input,
                             const simulation::ShapedCatenary& shaped);
/// droppers.csv's text.
std::string dropper_table(const statics::CatenaryShapeReport& report);
/// geometry.csv's text.
std::string geometry_table(const simulation::ShapedCatenary& shaped);
/// Writes shape.json, droppers.csv and geometry.csv into `out`.
void write_shape(const std::filesystem::path& out, const ConfigDocument& document, const CatenaryCase& input,
                 const simulation::ShapedCatenary& shaped);

/// An elasticity study: the force moved along one span of the shape-found line.
struct ElasticityStudy {
  std::size_t span = 0;             ///< span index
  double x0_m = 0.0, x1_m = 0.0;    ///< its supports (m)
  double force_N = 200.0;           ///< the upward force (N)
  double step_m = 0.5;              ///< spacing of the load positions (m)
  statics::ElasticityResult result;  ///< the curve
};

/// The study of span `span` (< 0: the middle one) with `force_N` every `step_m`. Throws
/// core::ConfigError naming --span, --force or --step, core::NumericalError if a solve fails.
ElasticityStudy elasticity_study(const CatenaryCase& input, int span, double force_N, double step_m,
                                 const std::function<void(double)>& progress = {});
/// elasticity.json content.
nlohmann::json elasticity_summary(const ConfigDocument& document, const ElasticityStudy& study);
/// elasticity.csv's text.
std::string elasticity_table(const ElasticityStudy& study);

}  // namespace ancat::io
