#include "ancat/damping/damping_spec.hpp"

#include <stdexcept>

#include "ancat/core/error.hpp"
#include "ancat/damping/rayleigh.hpp"
#include "ancat/damping/spatial_damping.hpp"

namespace ancat::damping {

std::string to_string(DampingKind kind) {
  switch (kind) {
    case DampingKind::constant:
      return "constant";
    case DampingKind::spatial:
      return "spatial";
    case DampingKind::stochastic:
      return "stochastic";
  }
  return "constant";
}

std::optional<DampingKind> damping_kind(const std::string& name) {
  for (DampingKind kind : {DampingKind::constant, DampingKind::spatial, DampingKind::stochastic})
    if (to_string(kind) == name) return kind;
  return std::nullopt;
}

std::shared_ptr<const DampingModel> make_model(const DampingSpec& spec, const model::CatenarySpec& catenary) {
  if (spec.kind == DampingKind::constant) return std::make_shared<RayleighDamping>(spec.alpha_per_s, spec.beta_s);
  std::vector<double> supports;
  for (std::size_t i = 0; i <= catenary.spans.size(); ++i) supports.push_back(catenary.support_x(i));
  DampingProfile profile;
  try {
    profile = fit_profile(spec.kind == DampingKind::stochastic
                              ? sample_point_coefficients(spec.measurements, spec.seed, spec.sample,
                                                          spec.distribution, spec.spline_weights)
                              : point_means(spec.measurements, spec.spline_weights),
                          spec.smoothing_p, spec.pin_supports);
  } catch (const std::invalid_argument& error) {
    throw core::ConfigError(spec.measurements.source, 0, "measurements", error.what());
  }
  return std::make_shared<SpatialDamping>(std::move(profile), std::move(supports), spec.symmetric_part);
}

}  // namespace ancat::damping
