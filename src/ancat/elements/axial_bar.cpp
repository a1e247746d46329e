#include "ancat/elements/axial_bar.hpp"

#include "ancat/core/error.hpp"

namespace ancat::elements {

namespace {
Vec3 axis(const AxialBar::Vector& e) {
  return e.segment<3>(3) - e.segment<3>(0);
}
}  // namespace

AxialBar::AxialBar(const BarSection& section, double unstrained_length)
    : section_(section), length_(unstrained_length) {
  ANCAT_ASSERT(unstrained_length > 0.0);
}

double AxialBar::current_length(const Vector& e) const {
  return axis(e).norm();
}

double AxialBar::strain(const Vector& e) const {
  return current_length(e) / length_ - 1.0;
}

AxialBar::Matrix AxialBar::mass() const {
  return Matrix::Identity() * (0.5 * section_.mass_per_length * length_);
}

AxialBar::Vector AxialBar::gravity_force(const Vec3& gravity) const {
  Vector f;
  f << gravity, gravity;
  return 0.5 * section_.mass_per_length * length_ * f;
}

AxialBar::Vector AxialBar::gravity_force_length_derivative(const Vec3& gravity) const {
  Vector f;
  f << gravity, gravity;
  return 0.5 * section_.mass_per_length * f;
}

AxialBar::Vector AxialBar::force_for(const Vector& e, const AxialLaw& law) const {
  const Vec3 d = axis(e);
  const Vec3 n = d / d.norm();
  Vector f;
  f << -law.force * n, law.force * n;
  return f;
}

AxialBar::Matrix AxialBar::tangent_for(const Vector& e, const AxialLaw& law) const {
  const Vec3 d = axis(e);
  const double l = d.norm();
  const Vec3 n = d / l;
  const Eigen::Matrix3d nn = n * n.transpose();
  const Eigen::Matrix3d k =
      (law.stiffness / length_) * nn + (law.force / l) * (Eigen::Matrix3d::Identity() - nn);
  Matrix out;
  out << k, -k, -k, k;
  return out;
}

AxialBar::Vector AxialBar::length_derivative_for(const Vector& e, const AxialLaw& law) const {
  const Vec3 d = axis(e);
  const double l = d.norm();
  const Vec3 n = d / l;
  const double dforce = -law.stiffness * l / (length_ * length_);
  Vector f;
  f << -dforce * n, dforce * n;
  return f;
}

AxialLaw Truss::law(const Vector& e) const {
  const double k = section_.axial_stiffness;
  return {k * strain(e), k};
}

double Truss::axial_force(const Vector& e) const {
  return law(e).force;
}
Truss::Vector Truss::internal_force(const Vector& e) const {
  return force_for(e, law(e));
}
Truss::Matrix Truss::tangent(const Vector& e) const {
  return tangent_for(e, law(e));
}
Truss::Vector Truss::internal_force_length_derivative(const Vector& e) const {
  return length_derivative_for(e, law(e));
}

TensionOnlyCable::TensionOnlyCable(const BarSection& section, double unstrained_length,
                                   double slack_stiffness_ratio)
    : AxialBar(section, unstrained_length), slack_ratio_(slack_stiffness_ratio) {
  ANCAT_ASSERT(slack_stiffness_ratio >= 0.0 && slack_stiffness_ratio < 1.0);
}

AxialLaw TensionOnlyCable::law(const Vector& e) const {
  const double eps = strain(e);
  const double k = eps > 0.0 ? section_.axial_stiffness : slack_ratio_ * section_.axial_stiffness;
  return {k * eps, k};
}

double TensionOnlyCable::axial_force(const Vector& e) const {
  return law(e).force;
}
TensionOnlyCable::Vector TensionOnlyCable::internal_force(const Vector& e) const {
  return force_for(e, law(e));
}
TensionOnlyCable::Matrix TensionOnlyCable::tangent(const Vector& e) const {
  return tangent_for(e, law(e));
}
TensionOnlyCable::Vector TensionOnlyCable::internal_force_length_derivative(const Vector& e) const {
  return length_derivative_for(e, law(e));
}

}  // namespace ancat::elements
