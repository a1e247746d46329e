#pragma once
/// \file
/// Central finite differences for verifying analytic derivatives in tests.

#include <Eigen/Core>

namespace ancat::testing {

/// Central-difference Jacobian ∂f/∂x (columns j = (f(x + h e_j) − f(x − h e_j))/2h), with the step
/// h_j = relative_step·max(|x_j|, 1).
template <int N, class Function>
Eigen::Matrix<double, N, N> central_jacobian(const Function& f, const Eigen::Matrix<double, N, 1>& x,
                                             double relative_step = 1e-6) {
  Eigen::Matrix<double, N, N> jacobian;
  for (int j = 0; j < N; ++j) {
    const double h = relative_step * std::max(std::abs(x(j)), 1.0);
    Eigen::Matrix<double, N, 1> plus = x, minus = x;
    plus(j) += h;
    minus(j) -= h;
    jacobian.col(j) = (f(plus) - f(minus)) / (2.0 * h);
  }
  return jacobian;
}

/// ‖a − b‖_max / ‖b‖_max, the relative error measure of the derivative tests.
template <class A, class B>
double relative_error(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

}  // namespace ancat::testing
