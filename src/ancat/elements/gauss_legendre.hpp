#pragma once
/// \file
/// Gauss–Legendre rules on [0, 1] (abscissae and weights summing to 1); an n-point rule
/// integrates polynomials of degree 2n − 1 exactly (Abramowitz & Stegun, Table 25.4).

#include <array>
#include <cmath>

namespace ancat::elements {

/// n-point Gauss–Legendre rule mapped to [0, 1].
template <int N>
struct GaussRule {
  std::array<double, N> points;   ///< abscissae ξ ∈ (0, 1)
  std::array<double, N> weights;  ///< weights, Σ = 1
};

/// 3-point rule (exact to degree 5).
inline GaussRule<3> gauss_3() {
  const double a = std::sqrt(3.0 / 5.0);
  return {{0.5 * (1.0 - a), 0.5, 0.5 * (1.0 + a)}, {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0}};
}

/// 5-point rule (exact to degree 9).
inline GaussRule<5> gauss_5() {
  const double a = std::sqrt(5.0 - 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
  const double b = std::sqrt(5.0 + 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
  const double wa = (322.0 + 13.0 * std::sqrt(70.0)) / 900.0;
  const double wb = (322.0 - 13.0 * std::sqrt(70.0)) / 900.0;
  return {{0.5 * (1.0 - b), 0.5 * (1.0 - a), 0.5, 0.5 * (1.0 + a), 0.5 * (1.0 + b)},
          {0.5 * wb, 0.5 * wa, 0.5 * 128.0 / 225.0, 0.5 * wa, 0.5 * wb}};
}

}  // namespace ancat::elements
