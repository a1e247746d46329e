#pragma once
/// \file
/// Gradient-deficient ANCF beam/cable element (3D, 12 DOF), the wire element of ancat.
///
/// Nodal coordinates e = [r_A, r'_A, r_B, r'_B] with r' = ∂r/∂x, x ∈ [0, L0] the unstrained
/// arc-length coordinate; cubic Hermite shape functions (Gerstmayr & Shabana, Nonlinear Dyn. 45,
/// 2006; methods.md §1.1). Strain energy U = ½∫EA·ε_G² dx + ½∫EI·κ² dx with
///  - Green–Lagrange axial strain ε_G = ½(r'·r' − 1), integrated exactly by 5 Gauss points;
///  - exact squared curvature κ² = ‖r'×r''‖²/‖r'‖⁶, smooth also for a straight wire, by 3 points.
/// The same measures must be used by shape finding and dynamics (methods.md §1.2);
/// docs/adr/0001-ancf-element.md gives the reasons.

#include <array>

#include <Eigen/Core>

#include "ancat/core/types.hpp"

namespace ancat::elements {

/// Cross-section data of a wire (per unstrained length).
struct AncfBeamSection {
  double axial_stiffness = 0.0;    ///< EA (N)
  double bending_stiffness = 0.0;  ///< EI (N·m²)
  double mass_per_length = 0.0;    ///< ρA per unstrained length (kg/m)
  /// No gravity load of its own (its weight is applied elsewhere, e.g. lumped at the attachment
  /// points of a contact wire); its mass is unchanged.
  bool weightless = false;
};

/// First and second x-derivatives of the four scalar Hermite shape functions at one point.
template <class T>
struct HermiteDerivatives {
  std::array<T, 4> first;   ///< dS_i/dx (S2, S4 carry the factor L0)
  std::array<T, 4> second;  ///< d²S_i/dx²
};

/// Hermite derivatives at ξ = x/L0 ∈ [0, 1] for an element of unstrained length L0 (m).
template <class T>
HermiteDerivatives<T> hermite_derivatives(double xi, const T& length) {
  HermiteDerivatives<T> d;
  const T inverse = T(1.0) / length;
  const T inverse_squared = inverse * inverse;
  d.first = {T((-6.0 * xi + 6.0 * xi * xi) * inverse), T(1.0 - 4.0 * xi + 3.0 * xi * xi),
             T((6.0 * xi - 6.0 * xi * xi) * inverse), T(3.0 * xi * xi - 2.0 * xi)};
  d.second = {T((-6.0 + 12.0 * xi) * inverse_squared), T((-4.0 + 6.0 * xi) * inverse),
              T((6.0 - 12.0 * xi) * inverse_squared), T((6.0 * xi - 2.0) * inverse)};
  return d;
}

/// ANCF cable/beam element: internal force, analytic tangent, ∂(force)/∂L0, consistent mass, gravity.
class AncfBeam {
 public:
  static constexpr int dof_count = 12;           ///< r_A, r'_A, r_B, r'_B
  using Vector = Eigen::Matrix<double, 12, 1>;   ///< element DOF vector
  using Matrix = Eigen::Matrix<double, 12, 12>;  ///< element matrix

  /// Element of unstrained length `unstrained_length` (m, > 0) with the given section.
  AncfBeam(const AncfBeamSection& section, double unstrained_length);

  /// Elastic force Q = ∂U/∂e (N) at nodal coordinates e.
  Vector internal_force(const Vector& e) const;
  /// Tangent stiffness ∂Q/∂e (N/m), analytic (methods.md §1.3), symmetric.
  Matrix tangent(const Vector& e) const;
  /// Q and ∂Q/∂e together (cheaper than two calls); used by assembly.
  void internal_force_and_tangent(const Vector& e, Vector& force, Matrix& stiffness) const;
  /// ∂Q/∂L0 at fixed e (N/m), by forward automatic differentiation of the same force routine.
  Vector internal_force_length_derivative(const Vector& e) const;
  /// Strain energy U (J) with the quadrature of internal_force().
  double strain_energy(const Vector& e) const;

  /// Consistent mass matrix ρA·∫SᵀS dx (kg), constant.
  Matrix mass() const;
  /// Consistent gravity load ρA·∫Sᵀg dx (N) for gravity vector g (m/s²).
  Vector gravity_force(const Vec3& gravity) const;
  /// ∂(gravity load)/∂L0 (N/m), for shape finding.
  Vector gravity_force_length_derivative(const Vec3& gravity) const;

  /// Axial force N = EA·ε_G·‖r'‖ (N, tension positive) at ξ ∈ [0, 1].
  double axial_force(const Vector& e, double xi) const;
  /// ∂N/∂e (N/m) of axial_force() at ξ.
  Vector axial_force_gradient(const Vector& e, double xi) const;
  /// ∂N/∂L0 (N/m) of axial_force() at ξ and fixed e.
  double axial_force_length_derivative(const Vector& e, double xi) const;
  /// Position r(ξ) (m) at ξ ∈ [0, 1].
  Vec3 position(const Vector& e, double xi) const;
  /// Hermite shape function values [S1, S2, S3, S4] at ξ for this element (S2, S4 in m).
  std::array<double, 4> shape_values(double xi) const;

  /// Unstrained length L0 (m).
  double unstrained_length() const { return length_; }
  /// Section data.
  const AncfBeamSection& section() const { return section_; }
  /// Nodal coordinates of a straight, stress-free element from `start` along unit `direction`.
  static Vector straight_configuration(const Vec3& start, const Vec3& direction, double length);

 private:
  AncfBeamSection section_;
  double length_;
  std::array<HermiteDerivatives<double>, 5> axial_points_;
  std::array<HermiteDerivatives<double>, 3> bending_points_;
};

}  // namespace ancat::elements
