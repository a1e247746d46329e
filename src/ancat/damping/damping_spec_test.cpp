#include "ancat/damping/damping_spec.hpp"

#include <numbers>

#include <gtest/gtest.h>

#include "ancat/core/error.hpp"
#include "ancat/damping/spatial_damping.hpp"

namespace ancat::damping {
namespace {

DampingMeasurements two_points_per_wire() {
  DampingMeasurements m;
  m.source = "test.csv";
  m.points = {{Wire::contact, "SA", 0.0, {0.02, 0.03, 0.025}, {1e-4, 2e-4, 1.5e-4}},
              {Wire::contact, "D3", 0.5, {0.05, 0.04, 0.045}, {3e-4, 2e-4, 2.5e-4}},
              {Wire::messenger, "S", 0.0, {0.01, 0.02, 0.015}, {5e-5, 6e-5, 7e-5}},
              {Wire::messenger, "M", 0.5, {0.03, 0.02, 0.025}, {2e-4, 1e-4, 1.5e-4}}};
  return m;
}

model::CatenarySpec three_spans() {
  model::CatenarySpec spec;
  spec.spans.assign(3, model::SpanSpec{});
  spec.supports.assign(4, model::SupportSpec{});
  return spec;
}

TEST(DampingSpec, KindsHaveOneNameEach) {
  for (DampingKind kind : {DampingKind::constant, DampingKind::spatial, DampingKind::stochastic})
    EXPECT_EQ(damping_kind(to_string(kind)), kind);
  EXPECT_EQ(damping_kind("Spatial"), std::nullopt);
}

TEST(DampingSpec, DefaultsAreEn50318Constants) {
  const DampingSpec spec;
  EXPECT_EQ(spec.kind, DampingKind::constant);
  EXPECT_EQ(spec.alpha_per_s, 0.0125);  // EN 50318:2018 reference catenary
  EXPECT_EQ(spec.beta_s, 1e-4);
}

TEST(DampingSpec, EveryKindMakesAModelWhoseProfileIsWhatItApplies) {
  DampingSpec spec;
  spec.alpha_per_s = 0.02;
  spec.beta_s = 3e-4;
  spec.measurements = two_points_per_wire();
  const model::CatenarySpec catenary = three_spans();
  // Constant: α, β everywhere, whatever the measurements.
  const DampingProfile constant = make_model(spec, catenary)->profile();
  for (double eta : {0.0, 0.3, 1.0}) {
    EXPECT_EQ(constant.contact.at(eta).alpha, 0.02);
    EXPECT_EQ(constant.stitch.at(eta).beta, 3e-4);
  }
  // Spatial: the profile through the per-point means.
  spec.kind = DampingKind::spatial;
  spec.smoothing_p = 1.0;  // interpolating splines
  const auto spatial = make_model(spec, catenary);
  const DampingProfile means = fit_profile(point_means(spec.measurements), 1.0);
  EXPECT_EQ(spatial->profile().contact.at(0.25).alpha, means.contact.at(0.25).alpha);
  EXPECT_NEAR(spatial->profile().contact.at(0.5).alpha, 0.045, 1e-9);  // the mean of D3's passages
  EXPECT_NE(dynamic_cast<const SpatialDamping*>(spatial.get()), nullptr);
  // Stochastic: sample k of seed s, the same as the sampler's.
  spec.kind = DampingKind::stochastic;
  spec.seed = 7;
  spec.sample = 3;
  const DampingProfile sample = make_model(spec, catenary)->profile();
  const DampingProfile expected =
      fit_profile(sample_point_coefficients(spec.measurements, 7, 3), 1.0);
  EXPECT_EQ(sample.messenger.at(0.4).beta, expected.messenger.at(0.4).beta);
  EXPECT_NE(sample.messenger.at(0.4).beta, means.messenger.at(0.4).beta);
}

TEST(DampingSpec, MeasurementsThatCannotBeFittedNameTheirFile) {
  DampingSpec spec;
  spec.kind = DampingKind::spatial;
  spec.measurements = two_points_per_wire();
  spec.measurements.points[1].eta = 0.0;  // two contact-wire points at one η
  try {
    make_model(spec, three_spans());
    FAIL() << "expected ConfigError";
  } catch (const core::ConfigError& error) {
    EXPECT_EQ(error.file(), "test.csv");
    EXPECT_EQ(error.key(), "measurements");
  }
}

TEST(RayleighCoefficients, DampingRatioIsAlphaOver2OmegaPlusBetaOmegaOver2) {
  const double alpha = 0.0125, beta = 1e-4;
  for (double f : {0.5, 2.0, 20.0, 200.0}) {
    const double omega = 2.0 * std::numbers::pi * f;
    EXPECT_NEAR(rayleigh_damping_ratio(alpha, beta, f), alpha / (2.0 * omega) + beta * omega / 2.0, 1e-15);
  }
  // The minimum sits at ω = √(α/β) with ζ = √(αβ).
  const double f_min = std::sqrt(alpha / beta) / (2.0 * std::numbers::pi);
  EXPECT_NEAR(rayleigh_damping_ratio(alpha, beta, f_min), std::sqrt(alpha * beta), 1e-15);
  EXPECT_GT(rayleigh_damping_ratio(alpha, beta, 1.01 * f_min), std::sqrt(alpha * beta));
}

}  // namespace
}  // namespace ancat::damping
