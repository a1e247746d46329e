#pragma once
/// \file
/// Two-node axial elements on node positions (6 DOF: r_A, r_B): the linear truss (steady arm) and
/// the tension-only cable (dropper, slack in compression; methods.md §1.8). Both use the
/// engineering strain ε = l/L0 − 1 on their own unstrained length L0 and lump half their mass at
/// each end.

#include <Eigen/Core>

#include "ancat/core/types.hpp"

namespace ancat::elements {

/// Section data of a bar (per unstrained length).
struct BarSection {
  double axial_stiffness = 0.0;  ///< EA (N)
  double mass_per_length = 0.0;  ///< ρA per unstrained length (kg/m)
};

/// Force law of an axial element: N(ε) and dN/dε.
struct AxialLaw {
  double force = 0.0;      ///< N (N), tension positive
  double stiffness = 0.0;  ///< dN/dε (N)
};

/// Shared kinematics and matrices of two-node axial elements; `Law` maps strain to AxialLaw.
class AxialBar {
 public:
  static constexpr int dof_count = 6;          ///< r_A, r_B
  using Vector = Eigen::Matrix<double, 6, 1>;  ///< element DOF vector
  using Matrix = Eigen::Matrix<double, 6, 6>;  ///< element matrix

  /// Bar of unstrained length L0 (m, > 0).
  AxialBar(const BarSection& section, double unstrained_length);

  /// Current length l = ‖r_B − r_A‖ (m).
  double current_length(const Vector& e) const;
  /// Engineering strain ε = l/L0 − 1.
  double strain(const Vector& e) const;
  /// Lumped mass diag(ρA·L0/2) (kg).
  Matrix mass() const;
  /// Lumped gravity load ρA·L0·g/2 at each end (N).
  Vector gravity_force(const Vec3& gravity) const;
  /// ∂(gravity load)/∂L0 (N/m).
  Vector gravity_force_length_derivative(const Vec3& gravity) const;
  /// Unstrained length L0 (m).
  double unstrained_length() const { return length_; }
  /// Section data.
  const BarSection& section() const { return section_; }

 protected:
  /// Force [−N·n, N·n] for the law value at the current state.
  Vector force_for(const Vector& e, const AxialLaw& law) const;
  /// Tangent [k, −k; −k, k], k = (dN/dε / L0)·n nᵀ + (N/l)(I − n nᵀ).
  Matrix tangent_for(const Vector& e, const AxialLaw& law) const;
  /// ∂(force)/∂L0 at fixed positions: dN/dL0 = −(dN/dε)·l/L0².
  Vector length_derivative_for(const Vector& e, const AxialLaw& law) const;

  BarSection section_;
  double length_;
};

/// Linear truss, tension and compression (steady arm): N = EA·ε.
class Truss : public AxialBar {
 public:
  using AxialBar::AxialBar;
  /// Axial force N (N, tension positive).
  double axial_force(const Vector& e) const;
  /// Internal force (N).
  Vector internal_force(const Vector& e) const;
  /// Tangent stiffness (N/m).
  Matrix tangent(const Vector& e) const;
  /// ∂(internal force)/∂L0 (N/m).
  Vector internal_force_length_derivative(const Vector& e) const;

 private:
  AxialLaw law(const Vector& e) const;
};

/// Tension-only cable (dropper): N = EA·ε for ε > 0, and N = r·EA·ε for ε ≤ 0, where the slack
/// stiffness ratio r ≥ 0 (default 0) can keep a slack dropper's DOFs from becoming singular.
class TensionOnlyCable : public AxialBar {
 public:
  /// Cable with unstrained length L0 (m) and slack stiffness ratio r ∈ [0, 1).
  TensionOnlyCable(const BarSection& section, double unstrained_length, double slack_stiffness_ratio = 0.0);
  /// Axial force N (N, tension positive; r·EA·ε when slack).
  double axial_force(const Vector& e) const;
  /// True when the cable is slack (ε ≤ 0).
  bool is_slack(const Vector& e) const { return strain(e) <= 0.0; }
  /// Internal force (N).
  Vector internal_force(const Vector& e) const;
  /// Tangent stiffness (N/m); jumps at ε = 0, continuous elsewhere.
  Matrix tangent(const Vector& e) const;
  /// ∂(internal force)/∂L0 (N/m).
  Vector internal_force_length_derivative(const Vector& e) const;
  /// Slack stiffness ratio r.
  double slack_stiffness_ratio() const { return slack_ratio_; }

 private:
  AxialLaw law(const Vector& e) const;
  double slack_ratio_;
};

}  // namespace ancat::elements
