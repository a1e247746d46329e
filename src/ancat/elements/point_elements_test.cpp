#include "ancat/elements/point_elements.hpp"

#include <gtest/gtest.h>

namespace ancat::elements {
namespace {

TEST(GroundSpring, ForceAndTangent) {
  const GroundSpring spring{2.0e5, 0.1};
  EXPECT_DOUBLE_EQ(spring.internal_force(0.15), 2.0e5 * 0.05);
  const double h = 1e-6;
  EXPECT_NEAR((spring.internal_force(0.15 + h) - spring.internal_force(0.15 - h)) / (2 * h), spring.tangent(),
              1e-6 * spring.tangent());
}

TEST(CoupledSpring, ForceIsEqualAndOppositeAndTangentMatchesDifferences) {
  const CoupledSpring spring{3.0e4, 0.02};
  const Eigen::Vector2d f = spring.internal_force(0.5, 0.4);
  EXPECT_DOUBLE_EQ(f(0), 3.0e4 * 0.08);
  EXPECT_DOUBLE_EQ(f(0) + f(1), 0.0);
  const double h = 1e-6;
  const Eigen::Vector2d column0 =
      (spring.internal_force(0.5 + h, 0.4) - spring.internal_force(0.5 - h, 0.4)) / (2 * h);
  EXPECT_NEAR((column0 - spring.tangent().col(0)).norm(), 0.0, 1e-6 * 3.0e4);
  const Eigen::Vector2d column1 =
      (spring.internal_force(0.5, 0.4 + h) - spring.internal_force(0.5, 0.4 - h)) / (2 * h);
  EXPECT_NEAR((column1 - spring.tangent().col(1)).norm(), 0.0, 1e-6 * 3.0e4);
}

TEST(LumpedMass, MassAndGravity) {
  const LumpedMass clamp{0.195};
  EXPECT_DOUBLE_EQ(clamp.mass_matrix().trace(), 3 * 0.195);
  EXPECT_DOUBLE_EQ(clamp.gravity_force(Vec3(0, 0, -9.81)).z(), -9.81 * 0.195);
}

}  // namespace
}  // namespace ancat::elements
