#include "ancat/elements/ancf_beam.hpp"

#include <random>

#include <gtest/gtest.h>

#include "support/finite_difference.hpp"

namespace ancat::elements {
namespace {

using testing::central_jacobian;
using testing::relative_error;

constexpr double kLength = 0.7;  // m

/// A curved, stretched, randomly perturbed configuration: a straight element stretched by 0.2 %
/// plus perturbations of up to 2 cm in position and 0.05 in slope.
AncfBeam::Vector curved_stretched_state(unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Vec3 direction = Vec3(1.0, 0.3, -0.2).normalized();
  AncfBeam::Vector e = AncfBeam::straight_configuration(Vec3(1.0, -2.0, 5.0), 1.002 * direction, kLength);
  e.segment<3>(6) = e.segment<3>(0) + 1.002 * kLength * direction;
  for (int i = 0; i < 12; ++i) e(i) += ((i / 3) % 2 == 0 ? 0.02 : 0.05) * unit(generator);
  return e;
}

AncfBeamSection contact_wire() {
  return {1.5e7, 195.0, 1.35};
}

class AncfBeamTangent : public ::testing::TestWithParam<AncfBeamSection> {};

TEST_P(AncfBeamTangent, MatchesCentralDifferencesOfForce) {
  const AncfBeam beam(GetParam(), kLength);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const AncfBeam::Vector e = curved_stretched_state(seed);
    const auto fd =
        central_jacobian<12>([&](const AncfBeam::Vector& x) { return beam.internal_force(x); }, e);
    const AncfBeam::Matrix analytic = beam.tangent(e);
    EXPECT_LT(relative_error(analytic, fd), 1e-6) << "seed " << seed;
    EXPECT_LT(relative_error(analytic, AncfBeam::Matrix(analytic.transpose())), 1e-12);
  }
}

TEST_P(AncfBeamTangent, ForceIsGradientOfStrainEnergy) {
  const AncfBeam beam(GetParam(), kLength);
  const AncfBeam::Vector e = curved_stretched_state(11);
  Eigen::Matrix<double, 1, 12> gradient;
  for (int j = 0; j < 12; ++j) {
    const double h = 1e-6;
    AncfBeam::Vector plus = e, minus = e;
    plus(j) += h;
    minus(j) -= h;
    gradient(j) = (beam.strain_energy(plus) - beam.strain_energy(minus)) / (2.0 * h);
  }
  EXPECT_LT(relative_error(beam.internal_force(e).transpose(), gradient), 1e-6);
}

TEST_P(AncfBeamTangent, LengthDerivativeMatchesCentralDifferences) {
  const AncfBeamSection section = GetParam();
  const AncfBeam beam(section, kLength);
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const AncfBeam::Vector e = curved_stretched_state(seed);
    const double h = 1e-6 * kLength;
    const AncfBeam::Vector fd = (AncfBeam(section, kLength + h).internal_force(e) -
                                 AncfBeam(section, kLength - h).internal_force(e)) /
                                (2.0 * h);
    EXPECT_LT(relative_error(beam.internal_force_length_derivative(e), fd), 1e-6) << "seed " << seed;
  }
  const Vec3 g(0.0, 0.0, -9.81);
  const double h = 1e-6;
  const AncfBeam::Vector fd_gravity =
      (AncfBeam(section, kLength + h).gravity_force(g) - AncfBeam(section, kLength - h).gravity_force(g)) /
      (2.0 * h);
  EXPECT_LT(relative_error(beam.gravity_force_length_derivative(g), fd_gravity), 1e-8);
}

TEST_P(AncfBeamTangent, AxialForceDerivativesMatchCentralDifferences) {
  const AncfBeamSection section = GetParam();
  const AncfBeam beam(section, kLength);
  const AncfBeam::Vector e = curved_stretched_state(7);
  if (section.axial_stiffness == 0.0) {  // no axial force, no derivative
    EXPECT_EQ(beam.axial_force_gradient(e, 0.4).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(beam.axial_force_length_derivative(e, 0.4), 0.0);
    return;
  }
  for (double xi : {0.0, 0.37, 1.0}) {
    AncfBeam::Vector fd;
    for (int j = 0; j < 12; ++j) {
      AncfBeam::Vector plus = e, minus = e;
      plus(j) += 1e-7;
      minus(j) -= 1e-7;
      fd(j) = (beam.axial_force(plus, xi) - beam.axial_force(minus, xi)) / 2e-7;
    }
    EXPECT_LT(relative_error(beam.axial_force_gradient(e, xi), fd), 1e-6);
    const double h = 1e-7;
    const double fd_length = (AncfBeam(section, kLength + h).axial_force(e, xi) -
                              AncfBeam(section, kLength - h).axial_force(e, xi)) /
                             (2 * h);
    EXPECT_NEAR(beam.axial_force_length_derivative(e, xi), fd_length, 1e-6 * std::abs(fd_length));
  }
}

INSTANTIATE_TEST_SUITE_P(Sections, AncfBeamTangent,
                         ::testing::Values(contact_wire(),                      // axial + bending
                                           AncfBeamSection{1.5e7, 0.0, 1.0},    // axial only
                                           AncfBeamSection{0.0, 195.0, 1.0}));  // bending only

TEST(AncfBeam, TangentMatchesFiniteDifferencesOnStraightWire) {
  // κ² is smooth at zero curvature, so the tangent is exact also for a straight wire.
  const AncfBeam beam(AncfBeamSection{0.0, 195.0, 1.0}, kLength);
  const AncfBeam::Vector e = AncfBeam::straight_configuration(Vec3::Zero(), Vec3(1.001, 0, 0), kLength);
  const auto fd = central_jacobian<12>([&](const AncfBeam::Vector& x) { return beam.internal_force(x); }, e);
  EXPECT_LT(relative_error(beam.tangent(e), fd), 1e-6);
}

TEST(AncfBeam, StressFreeAndRigidlyRotatedStatesCarryNoForce) {
  const AncfBeam beam(contact_wire(), kLength);
  const Vec3 direction = Vec3(0.2, -0.5, 0.8).normalized();
  const AncfBeam::Vector e = AncfBeam::straight_configuration(Vec3(3.0, 1.0, -2.0), direction, kLength);
  EXPECT_LT(beam.internal_force(e).cwiseAbs().maxCoeff(), 1e-6);  // N, with EA = 1.5e7 N
  EXPECT_NEAR(beam.strain_energy(e), 0.0, 1e-12);
}

TEST(AncfBeam, UniformStretchGivesGreenStrainTension) {
  const AncfBeamSection section = contact_wire();
  const AncfBeam beam(section, kLength);
  const double stretch = 1.0015;
  const AncfBeam::Vector e = AncfBeam::straight_configuration(Vec3::Zero(), Vec3(stretch, 0, 0), kLength);
  const double expected = section.axial_stiffness * 0.5 * (stretch * stretch - 1.0) * stretch;
  EXPECT_NEAR(beam.axial_force(e, 0.3), expected, 1e-9 * expected);
  // The end forces are ∓N along x.
  EXPECT_NEAR(beam.internal_force(e)(6), expected, 1e-9 * expected);
  EXPECT_NEAR(beam.internal_force(e)(0), -expected, 1e-9 * expected);
}

TEST(AncfBeam, MassAndGravityConserveTotalMass) {
  const AncfBeamSection section = contact_wire();
  const AncfBeam beam(section, kLength);
  const double total = section.mass_per_length * kLength;
  // A unit rigid translation along z has kinetic-energy mass uᵀMu = total mass.
  AncfBeam::Vector translation = AncfBeam::Vector::Zero();
  translation(2) = translation(8) = 1.0;
  EXPECT_NEAR(translation.dot(beam.mass() * translation), total, 1e-12);
  const AncfBeam::Vector gravity = beam.gravity_force(Vec3(0, 0, -9.81));
  EXPECT_NEAR(gravity(2) + gravity(8), -9.81 * total, 1e-12);
  // Consistent gravity equals M times the uniform acceleration field (positions only).
  EXPECT_LT((beam.mass() * (-9.81 * translation) - gravity).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(relative_error(beam.mass(), AncfBeam::Matrix(beam.mass().transpose())), 1e-15);
}

TEST(AncfBeam, HermiteInterpolationReproducesCubic) {
  const AncfBeam beam(contact_wire(), 2.0);
  // r(x) = (x, x², x³) on x ∈ [0, 2]: nodal values and slopes give it exactly.
  AncfBeam::Vector e;
  e << 0, 0, 0, 1, 0, 0, 2, 4, 8, 1, 4, 12;
  const double x = 0.74;
  const Vec3 r = beam.position(e, x / 2.0);
  EXPECT_NEAR(r.x(), x, 1e-14);
  EXPECT_NEAR(r.y(), x * x, 1e-14);
  EXPECT_NEAR(r.z(), x * x * x, 1e-14);
}

}  // namespace
}  // namespace ancat::elements
