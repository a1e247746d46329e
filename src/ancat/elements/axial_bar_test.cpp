#include "ancat/elements/axial_bar.hpp"

#include <gtest/gtest.h>

#include "support/finite_difference.hpp"

namespace ancat::elements {
namespace {

using testing::central_jacobian;
using testing::relative_error;

constexpr double kBarLength = 1.3;          // m
const BarSection kDropper{1.3e5, 0.11};  // EA (N), ρA (kg/m): 10 mm² bronze-like dropper

/// Bar state along a skew axis with strain `strain` and a small lateral offset.
AxialBar::Vector state_with_strain(double strain) {
  const Vec3 a(0.3, -0.1, 5.0);
  const Vec3 axis = Vec3(0.05, 0.02, -1.0).normalized();
  AxialBar::Vector e;
  e << a, a + (1.0 + strain) * kBarLength * axis;
  return e;
}

TEST(Truss, TangentMatchesCentralDifferencesInTensionAndCompression) {
  const Truss truss(kDropper, kBarLength);
  for (double strain : {2e-3, -1.5e-3}) {
    const AxialBar::Vector e = state_with_strain(strain);
    const auto fd =
        central_jacobian<6>([&](const AxialBar::Vector& x) { return truss.internal_force(x); }, e);
    EXPECT_LT(relative_error(truss.tangent(e), fd), 1e-6) << "strain " << strain;
    EXPECT_NEAR(truss.axial_force(e), kDropper.axial_stiffness * strain, 1e-9);
  }
}

TEST(Truss, LengthDerivativeMatchesCentralDifferences) {
  const AxialBar::Vector e = state_with_strain(1e-3);
  const double h = 1e-7;
  const AxialBar::Vector fd =
      (Truss(kDropper, kBarLength + h).internal_force(e) - Truss(kDropper, kBarLength - h).internal_force(e)) /
      (2 * h);
  EXPECT_LT(relative_error(Truss(kDropper, kBarLength).internal_force_length_derivative(e), fd), 1e-6);
}

TEST(TensionOnlyCable, TautCableTangentAndLengthDerivativeMatchCentralDifferences) {
  const TensionOnlyCable cable(kDropper, kBarLength);
  const AxialBar::Vector e = state_with_strain(1e-3);
  const auto fd = central_jacobian<6>([&](const AxialBar::Vector& x) { return cable.internal_force(x); }, e);
  EXPECT_LT(relative_error(cable.tangent(e), fd), 1e-6);
  const double h = 1e-7;
  const AxialBar::Vector fd_length = (TensionOnlyCable(kDropper, kBarLength + h).internal_force(e) -
                                      TensionOnlyCable(kDropper, kBarLength - h).internal_force(e)) /
                                     (2 * h);
  EXPECT_LT(relative_error(cable.internal_force_length_derivative(e), fd_length), 1e-6);
}

TEST(TensionOnlyCable, SlackCableCarriesNoCompression) {
  const TensionOnlyCable cable(kDropper, kBarLength);
  for (double strain : {-1e-6, -1e-3, -0.2}) {
    const AxialBar::Vector e = state_with_strain(strain);
    EXPECT_TRUE(cable.is_slack(e));
    EXPECT_EQ(cable.axial_force(e), 0.0);
    EXPECT_EQ(cable.internal_force(e).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(cable.tangent(e).cwiseAbs().maxCoeff(), 0.0);
  }
  EXPECT_GT(cable.axial_force(state_with_strain(1e-6)), 0.0);
}

TEST(TensionOnlyCable, TangentIsContinuousAwayFromZeroStrain) {
  for (double ratio : {0.0, 1e-3}) {
    const TensionOnlyCable cable(kDropper, kBarLength, ratio);
    for (double strain : {1e-4, -1e-4, 5e-3, -5e-3}) {
      const AxialBar::Vector e = state_with_strain(strain);
      // The analytic tangent equals the difference quotient of the force on either side, ...
      const auto fd =
          central_jacobian<6>([&](const AxialBar::Vector& x) { return cable.internal_force(x); }, e, 1e-9);
      if (ratio == 0.0 && strain < 0.0) {
        EXPECT_EQ(fd.cwiseAbs().maxCoeff(), 0.0);
      } else {
        EXPECT_LT(relative_error(cable.tangent(e), fd), 1e-6) << "strain " << strain << " ratio " << ratio;
      }
      // ... and changes by O(Δε) under a small change of strain on the same side.
      const double delta = 1e-3 * std::abs(strain);
      const AxialBar::Matrix k0 = cable.tangent(e);
      const AxialBar::Matrix k1 = cable.tangent(state_with_strain(strain + delta));
      const double scale = std::max(k0.cwiseAbs().maxCoeff(), 1.0);
      EXPECT_LT((k1 - k0).cwiseAbs().maxCoeff() / scale, 1e-2);
    }
  }
}

TEST(TensionOnlyCable, SlackStiffnessRatioGivesReducedCompressiveStiffness) {
  const TensionOnlyCable cable(kDropper, kBarLength, 1e-3);
  EXPECT_NEAR(cable.axial_force(state_with_strain(-1e-2)), -1e-3 * kDropper.axial_stiffness * 1e-2, 1e-12);
}

TEST(AxialBar, LumpedMassAndGravity) {
  const Truss truss(kDropper, kBarLength);
  const double total = kDropper.mass_per_length * kBarLength;
  EXPECT_NEAR(truss.mass().trace(), 3.0 * total, 1e-14);
  const AxialBar::Vector g = truss.gravity_force(Vec3(0, 0, -9.81));
  EXPECT_NEAR(g(2) + g(5), -9.81 * total, 1e-14);
  const double h = 1e-6;
  const AxialBar::Vector fd = (Truss(kDropper, kBarLength + h).gravity_force(Vec3(0, 0, -9.81)) -
                               Truss(kDropper, kBarLength - h).gravity_force(Vec3(0, 0, -9.81))) /
                              (2 * h);
  EXPECT_LT(relative_error(truss.gravity_force_length_derivative(Vec3(0, 0, -9.81)), fd), 1e-8);
}

}  // namespace
}  // namespace ancat::elements
