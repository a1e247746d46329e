#pragma once
/// \file
/// Measured Rayleigh coefficients along a span and the smooth profiles α(η), β(η) built from them
/// (seed Eq. 13, methods.md §5): one cubic smoothing spline per wire and coefficient over the
/// normalised span position η ∈ [0, 1], with the point measured at the support (η = 0) standing for
/// η = 1 too (the next support of a periodic span). By default (`pin_supports`) both support sites
/// get the weight 10⁸ against the stated ones of the others, so the smoothed profile passes through
/// the support's value at both ends and is continuous from span to span; without pinning it is the
/// plain smoothing spline of the seed's Eq. 13 over the points (the support point at η = 0 and 1 with
/// its stated weight), which smooths the support value too and so may jump at the supports by the
/// difference of its two ends. The stitch wire takes the mean of its
/// measurement points, constant along it. Values are clipped at zero: damping cannot be negative.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ancat/assembly/system.hpp"
#include "ancat/damping/rayleigh_coefficients.hpp"
#include "ancat/damping/smoothing_spline.hpp"

namespace ancat::damping {

/// Wires that carry their own damping profile.
enum class Wire { contact, messenger, stitch };

/// "contact", "messenger", "stitch".
std::string to_string(Wire wire);

/// Mean and sample standard deviation of a list (σ = 0 for one value).
struct MeanDeviation {
  double mean = 0.0;       ///< mean
  double deviation = 0.0;  ///< sample standard deviation (n − 1)
};
/// Mean and sample standard deviation of `values` (not empty).
MeanDeviation mean_deviation(const std::vector<double>& values);

/// One measurement point: position, the coefficients identified at each passage (or their stated
/// mean and standard deviation) and the point's weight w_i in the smoothing spline.
struct MeasurementPoint {
  Wire wire = Wire::contact;  ///< wire measured
  std::string name;           ///< e.g. "SA", "D3"
  double eta = 0.0;           ///< normalised position from the support (steady arm), [0, 1]
  std::vector<double> alpha;  ///< α (1/s) per passage (empty if stated as moments)
  std::vector<double> beta;   ///< β (s) per passage (empty if stated as moments)
  std::optional<MeanDeviation> alpha_stated =
      std::nullopt;  ///< stated mean and σ of α (1/s), instead of passages
  std::optional<MeanDeviation> beta_stated =
      std::nullopt;     ///< stated mean and σ of β (s), instead of passages
  double weight = 1.0;  ///< spline weight w_i (> 0; csaps' default 1)
  /// Mean and σ of α: the stated ones, else those of the passages.
  MeanDeviation alpha_moments() const { return alpha_stated ? *alpha_stated : mean_deviation(alpha); }
  /// Mean and σ of β: the stated ones, else those of the passages.
  MeanDeviation beta_moments() const { return beta_stated ? *beta_stated : mean_deviation(beta); }
};

/// A set of measurement points.
struct DampingMeasurements {
  std::vector<MeasurementPoint> points;  ///< in file order
  std::string source;                    ///< where they came from (file name)
};

/// α(η), β(η) of one wire.
class WireProfile {
 public:
  /// The same α, β everywhere.
  static WireProfile constant(double alpha, double beta);
  /// Splines through (η_i, α_i), (η_i, β_i) with smoothing p (default csaps' rule), the η = 0 value
  /// repeated at η = 1 when no point sits there; a single point gives a constant profile.
  /// `alpha_weights`, `beta_weights`: w_i of each point (empty: all 1). `pin_supports`: the two
  /// support sites (when the η = 0 value is repeated) weigh 10⁸, else their stated weight.
  static WireProfile fitted(std::vector<double> eta, std::vector<double> alpha, std::vector<double> beta,
                            std::optional<double> smoothing = std::nullopt,
                            std::vector<double> alpha_weights = {}, std::vector<double> beta_weights = {},
                            bool pin_supports = true);
  /// α, β at η (clipped to ≥ 0).
  assembly::NodeDamping at(double eta) const;

 private:
  std::optional<SmoothingSpline> alpha_, beta_;
  assembly::NodeDamping constant_;
};

/// Profiles of the three wires.
struct DampingProfile {
  WireProfile contact = WireProfile::constant(kDefaultAlpha_per_s, kDefaultBeta_s);    ///< contact wire
  WireProfile messenger = WireProfile::constant(kDefaultAlpha_per_s, kDefaultBeta_s);  ///< messenger wire
  WireProfile stitch = WireProfile::constant(kDefaultAlpha_per_s, kDefaultBeta_s);     ///< stitch wires
  /// Profile of `wire`.
  const WireProfile& of(Wire wire) const;
};

/// Per-point values the profile is fitted to (one α and β per measurement point).
struct PointCoefficients {
  Wire wire = Wire::contact;  ///< wire
  double eta = 0.0;           ///< position
  double alpha = 0.0;         ///< α (1/s)
  double beta = 0.0;          ///< β (s)
  double alpha_weight = 1.0;  ///< spline weight of α at this point
  double beta_weight = 1.0;   ///< spline weight of β at this point
};

/// How the spline weights w_i of the measurement points are chosen.
enum class SplineWeights {
  stated,           ///< each point's `weight` (1 unless the file gives a weight column; csaps' default)
  inverse_variance  ///< w_i ∝ 1/σ_i² of each coefficient, scaled to mean 1 over each wire's points
};

/// The spline weights of α and β at each point (in `measurements` order). Throws
/// std::invalid_argument for inverse-variance weights of a point with σ = 0.
std::vector<std::pair<double, double>> spline_weights(const DampingMeasurements& measurements,
                                                      SplineWeights choice);

/// Profile through the given per-point values (contact and messenger: splines; stitch: the mean);
/// a wire without points keeps the EN 50318:2018 constants; `pin_supports` as WireProfile::fitted.
/// Throws std::invalid_argument if a wire has two points at the same η.
DampingProfile fit_profile(const std::vector<PointCoefficients>& points, std::optional<double> smoothing,
                           bool pin_supports = true);

/// The per-point means of the measurements (the spatial model), with the chosen spline weights.
std::vector<PointCoefficients> point_means(const DampingMeasurements& measurements,
                                           SplineWeights weights = SplineWeights::stated);

}  // namespace ancat::damping
