#include "ancat/dynamics/generalized_alpha.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <Eigen/Dense>

namespace ancat::dynamics {
namespace {

/// Dense test system M·a + C·v + K·q + κ·q³ = 0 (κ: element-wise cubic stiffening).
class DenseOscillator final : public SecondOrderProblem {
 public:
  DenseOscillator(Eigen::MatrixXd mass, Eigen::MatrixXd damping, Eigen::MatrixXd stiffness,
                  double cubic = 0.0)
      : m_(std::move(mass)), c_(std::move(damping)), k_(std::move(stiffness)), cubic_(cubic) {}
  Index size() const override { return m_.rows(); }
  void force(double, const VectorX& q, VectorX& f) override {
    f = k_ * q + cubic_ * q.array().cube().matrix();
  }
  void mass_times(const VectorX& x, VectorX& out) const override { out = m_ * x; }
  void damping_times(const VectorX& x, VectorX& out) const override { out = c_ * x; }
  bool factorize(double, const VectorX& q, double c_K, double c_C, double c_M) override {
    Eigen::MatrixXd tangent = k_;
    tangent.diagonal() += 3.0 * cubic_ * q.array().square().matrix();
    lu_.compute(c_K * tangent + c_C * c_ + c_M * m_);
    return true;
  }
  void solve(const VectorX& r, VectorX& dx) const override { dx = lu_.solve(r); }
  void constrain(VectorX&) const override {}
  double energy(const State& s) const {
    return 0.5 * s.v.dot(m_ * s.v) + 0.5 * s.q.dot(k_ * s.q) + 0.25 * cubic_ * s.q.array().pow(4).sum();
  }

 private:
  Eigen::MatrixXd m_, c_, k_;
  double cubic_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

State initial_state(DenseOscillator& problem, const VectorX& q, const VectorX& v) {
  State s{0.0, q, v, VectorX()};
  VectorX f, cv;
  problem.force(0.0, q, f);
  problem.damping_times(v, cv);
  Eigen::MatrixXd m(problem.size(), problem.size());
  for (Index j = 0; j < problem.size(); ++j) {
    VectorX e = VectorX::Unit(problem.size(), j), col;
    problem.mass_times(e, col);
    m.col(j) = col;
  }
  s.a = m.lu().solve(-(f + cv));
  return s;
}

/// Error at t = 1 s of the damped oscillator (m = 1, c = 0.4, k = (2π)²) with step h.
double damped_oscillator_error(const AlphaParameters& parameters, double h) {
  const double k = 4.0 * std::numbers::pi * std::numbers::pi, c = 0.4;
  DenseOscillator problem(Eigen::MatrixXd::Identity(1, 1), Eigen::MatrixXd::Constant(1, 1, c),
                          Eigen::MatrixXd::Constant(1, 1, k));
  State state = initial_state(problem, VectorX::Ones(1), VectorX::Zero(1));
  GeneralizedAlpha integrator(parameters);
  const int steps = static_cast<int>(std::lround(1.0 / h));
  State next;
  for (int i = 0; i < steps; ++i) {
    EXPECT_TRUE(integrator.step(problem, state, h, next).converged);
    state = next;
  }
  // Exact: q = e^{−ζωt}(cos ω_d t + ζω/ω_d sin ω_d t).
  const double omega = std::sqrt(k), zeta = c / (2 * omega), wd = omega * std::sqrt(1 - zeta * zeta);
  const double exact = std::exp(-zeta * omega) * (std::cos(wd) + zeta * omega / wd * std::sin(wd));
  return std::abs(state.q(0) - exact);
}

class SecondOrderAccuracy : public ::testing::TestWithParam<AlphaParameters> {};

TEST_P(SecondOrderAccuracy, ErrorFallsWithTheSquareOfTheStep) {
  const double e1 = damped_oscillator_error(GetParam(), 1.0 / 200);
  const double e2 = damped_oscillator_error(GetParam(), 1.0 / 400);
  const double e3 = damped_oscillator_error(GetParam(), 1.0 / 800);
  const double order1 = std::log2(e1 / e2), order2 = std::log2(e2 / e3);
  EXPECT_GT(order1, 1.9) << GetParam().name;
  EXPECT_GT(order2, 1.9) << GetParam().name;
  EXPECT_LT(e1, 5e-3);
}

INSTANTIATE_TEST_SUITE_P(Family, SecondOrderAccuracy,
                         ::testing::Values(AlphaParameters::newmark(), AlphaParameters::hht(-0.1),
                                           AlphaParameters::generalized_alpha(0.8)));

TEST(GeneralizedAlpha, UndampedNonlinearSystemConservesEnergyWithNewmark) {
  Eigen::MatrixXd k(2, 2);
  k << 2.0e4, -1.0e4, -1.0e4, 1.0e4;
  DenseOscillator problem(Eigen::Vector2d(1.0, 2.0).asDiagonal(), Eigen::MatrixXd::Zero(2, 2), k, 5.0e5);
  State state = initial_state(problem, Eigen::Vector2d(0.05, -0.02), Eigen::Vector2d(0.3, 0.0));
  const double e0 = problem.energy(state);
  GeneralizedAlpha integrator(AlphaParameters::newmark());
  State next;
  double worst = 0.0;
  for (int i = 0; i < 5000; ++i) {
    ASSERT_TRUE(integrator.step(problem, state, 1e-3, next).converged);
    state = next;
    worst = std::max(worst, std::abs(problem.energy(state) - e0) / e0);
  }
  // The trapezoidal rule conserves energy exactly for linear systems; with the cubic term the
  // drift stays bounded at the Newton tolerance level.
  EXPECT_LT(worst, 1e-3);
}

TEST(GeneralizedAlpha, NumericalDampingRemovesUnresolvedModesOnly) {
  // ρ∞ = 0.5: a mode with ω·h = 100 is damped within a few steps, one with ω·h = 0.05 is not.
  for (double omega : {1.0e5, 50.0}) {
    DenseOscillator problem(Eigen::MatrixXd::Identity(1, 1), Eigen::MatrixXd::Zero(1, 1),
                            Eigen::MatrixXd::Constant(1, 1, omega * omega));
    State state = initial_state(problem, VectorX::Ones(1), VectorX::Zero(1));
    GeneralizedAlpha integrator(AlphaParameters::generalized_alpha(0.5));
    State next;
    double energy0 = problem.energy(state);
    for (int i = 0; i < 40; ++i) {
      integrator.step(problem, state, 1e-3, next);
      state = next;
    }
    const double ratio = problem.energy(state) / energy0;
    if (omega > 1e4)
      EXPECT_LT(ratio, 1e-6);
    else
      EXPECT_GT(ratio, 0.999);
  }
}

}  // namespace
}  // namespace ancat::dynamics

#include "ancat/dynamics/event_location.hpp"

namespace ancat::dynamics {
namespace {

TEST(EventLocation, LandsOnTheAnalyticZeroCrossing) {
  // q = cos(ωt) crosses zero at t* = π/(2ω); with h = 1e-4 s Newmark's phase error is 3e-8·t*.
  const double omega = 2.0 * std::numbers::pi;
  DenseOscillator problem(Eigen::MatrixXd::Identity(1, 1), Eigen::MatrixXd::Zero(1, 1),
                          Eigen::MatrixXd::Constant(1, 1, omega * omega));
  State state = initial_state(problem, VectorX::Ones(1), VectorX::Zero(1));
  GeneralizedAlpha integrator(AlphaParameters::newmark());
  const double h = 1e-3;  // coarse steps, so the event falls well inside one
  const auto g = [](const State& s) { return s.q(0); };
  State next, located;
  for (;;) {
    ASSERT_TRUE(integrator.step(problem, state, h, next).converged);
    if (g(next) < 0.0) break;
    state = next;
  }
  const EventSearch search = locate_event(integrator, problem, state, h, g(state), g(next), g, 1e-9, located);
  ASSERT_TRUE(search.converged);
  EXPECT_LT(search.trials, 8);
  EXPECT_LT(std::abs(located.q(0)), 1e-9);
  // Newmark's period error at ωh = 6.3e-3 is (ωh)²/12 = 3.3e-6 relative: 8e-7 s at t* = 0.25 s.
  EXPECT_NEAR(located.t, 0.25, 1e-6);
  EXPECT_NEAR(located.t, 0.25 * (1.0 + omega * omega * h * h / 12.0), 1e-7);
}

}  // namespace
}  // namespace ancat::dynamics
