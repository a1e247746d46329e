#include "ancat/io/damping_data.hpp"

#include <gtest/gtest.h>

#include "ancat/core/error.hpp"

namespace ancat::io {
namespace {

const std::string kHeader = "wire,point,eta,passage,alpha_per_s,beta_s\n";

TEST(DampingData, ReadsTheExampleFile) {
  const damping::DampingMeasurements m =
      read_damping_measurements(std::string(ANCAT_SOURCE_DIR) + "/examples/damping-measurements-example.csv");
  ASSERT_EQ(m.points.size(), 14u);  // 7 contact, 5 messenger, 2 stitch points
  EXPECT_EQ(m.points[0].name, "SA");
  EXPECT_EQ(m.points[0].alpha.size(), 5u);
  EXPECT_DOUBLE_EQ(m.points[0].alpha[0], 0.01816);
  EXPECT_DOUBLE_EQ(m.points[0].beta[0], 1.0547e-04);
  const damping::MeanDeviation sa = damping::mean_deviation(m.points[0].alpha);
  EXPECT_NEAR(sa.mean, (0.01816 + 0.03164 + 0.02946 + 0.02522 + 0.03878) / 5.0, 1e-15);
  EXPECT_GT(sa.deviation, 0.0);
}

std::string error_of(const std::string& text) {
  try {
    parse_damping_measurements(text, "m.csv");
  } catch (const core::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(DampingData, BadRowsNameFileLineAndColumn) {
  EXPECT_EQ(error_of("wire,point,eta\n"),
            "m.csv:1: header: expected 'wire,point,eta,passage,alpha_per_s,beta_s'");
  EXPECT_EQ(error_of(kHeader + "contact,SA,0.0,1,0.01,1e-4\nfeeder,SA,0.0,1,0.01,1e-4\n"),
            "m.csv:3: wire: must be contact, messenger or stitch, got 'feeder'");
  EXPECT_EQ(error_of(kHeader + "contact,SA,1.5,1,0.01,1e-4\n"), "m.csv:2: eta: must be in [0, 1]");
  EXPECT_EQ(error_of(kHeader + "contact,SA,0.0,1,abc,1e-4\n"),
            "m.csv:2: alpha_per_s: expected a number, got 'abc'");
  EXPECT_EQ(error_of(kHeader + "contact,SA,0.0,1,0.01,-1e-4\n"), "m.csv:2: beta_s: must be >= 0");
  EXPECT_EQ(error_of(kHeader + "contact,SA,0.0,1,0.01\n"), "m.csv:2: row: expected 6 fields, got 5");
  EXPECT_EQ(error_of(kHeader + "contact,D1,0.1,1,0.01,1e-4\ncontact,D1,0.2,2,0.01,1e-4\n"),
            "m.csv:3: eta: point D1 was at eta = 0.100000 before");
  EXPECT_EQ(error_of(kHeader), "m.csv:1: rows: no measurement rows");
}

TEST(DampingProfile, SupportValueHoldsAtBothEndsAndStitchIsTheMean) {
  const damping::DampingMeasurements m =
      read_damping_measurements(std::string(ANCAT_SOURCE_DIR) + "/examples/damping-measurements-example.csv");
  const damping::DampingProfile profile = damping::fit_profile(damping::point_means(m), std::nullopt);
  for (damping::Wire wire : {damping::Wire::contact, damping::Wire::messenger}) {
    // Both ends hold the support point's mean (pinned to 1e-6 of it).
    const damping::MeasurementPoint& support = m.points[wire == damping::Wire::contact ? 0 : 7];
    ASSERT_EQ(support.eta, 0.0);
    for (double eta : {0.0, 1.0}) {
      EXPECT_NEAR(profile.of(wire).at(eta).alpha, damping::mean_deviation(support.alpha).mean, 1e-6 * 0.03);
      EXPECT_NEAR(profile.of(wire).at(eta).beta, damping::mean_deviation(support.beta).mean, 1e-6 * 1e-4);
    }
  }
  // Interpolating splines (p = 1) pass through the point means.
  const damping::DampingProfile exact = damping::fit_profile(damping::point_means(m), 1.0);
  for (const damping::MeasurementPoint& p : m.points) {
    if (p.wire == damping::Wire::stitch) continue;
    EXPECT_NEAR(exact.of(p.wire).at(p.eta).alpha, damping::mean_deviation(p.alpha).mean, 1e-12) << p.name;
    EXPECT_NEAR(exact.of(p.wire).at(p.eta).beta, damping::mean_deviation(p.beta).mean, 1e-16) << p.name;
  }
  double stitch_alpha = 0.0;
  for (const damping::MeasurementPoint& p : m.points)
    if (p.wire == damping::Wire::stitch) stitch_alpha += 0.5 * damping::mean_deviation(p.alpha).mean;
  EXPECT_NEAR(profile.stitch.at(0.3).alpha, stitch_alpha, 1e-15);
  EXPECT_NEAR(profile.stitch.at(0.9).alpha, stitch_alpha, 1e-15);
}

}  // namespace
}  // namespace ancat::io
