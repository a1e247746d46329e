#include "ancat/elements/ancf_beam.hpp"

#include <Eigen/Geometry>
#include <unsupported/Eigen/AutoDiff>

#include "ancat/core/error.hpp"
#include "ancat/elements/gauss_legendre.hpp"

namespace ancat::elements {

namespace {

using Vector12 = AncfBeam::Vector;
using Matrix12 = AncfBeam::Matrix;

template <class T>
using Vec3T = Eigen::Matrix<T, 3, 1>;

/// Σ_i d_i·e_i: a field derivative (r' or r'') from the four nodal 3-vectors of e.
template <class T>
Vec3T<T> combine(const Vector12& e, const std::array<T, 4>& d) {
  Vec3T<T> out = Vec3T<T>::Zero();
  for (int i = 0; i < 4; ++i) out += d[static_cast<std::size_t>(i)] * e.segment<3>(3 * i).cast<T>();
  return out;
}

/// Adds scale·ε_G·u (u = S_xᵀ r') at one Gauss point; scale = w·L0·EA.
template <class T>
void add_axial_force(const Vector12& e, const HermiteDerivatives<T>& d, const T& scale,
                     Eigen::Matrix<T, 12, 1>& force) {
  const Vec3T<T> a = combine(e, d.first);
  const T strain = 0.5 * (a.dot(a) - 1.0);
  for (int i = 0; i < 4; ++i) {
    const T coefficient = scale * strain * d.first[static_cast<std::size_t>(i)];
    force.template segment<3>(3 * i) += coefficient * a;
  }
}

/// Adds scale·∂(κ²)/∂e at one Gauss point; scale = w·L0·EI/2 (methods.md §1.3).
template <class T>
void add_bending_force(const Vector12& e, const HermiteDerivatives<T>& d, const T& scale,
                       Eigen::Matrix<T, 12, 1>& force) {
  const Vec3T<T> a = combine(e, d.first);
  const Vec3T<T> b = combine(e, d.second);
  const T aa = a.dot(a);
  const T bb = b.dot(b);
  const T ab = a.dot(b);
  const T f = aa * bb - ab * ab;
  const T inv_aa3 = 1.0 / (aa * aa * aa);
  const T inv_aa4 = inv_aa3 / aa;
  for (int i = 0; i < 4; ++i) {
    const T s1 = d.first[static_cast<std::size_t>(i)];
    const T s2 = d.second[static_cast<std::size_t>(i)];
    // ∂f/∂e_i = 2BB·u_i + 2AA·v_i − 2AB·w_i with u_i = s1·a, v_i = s2·b, w_i = s1·b + s2·a.
    const T ca = scale * (inv_aa3 * (2.0 * bb * s1 - 2.0 * ab * s2) - 6.0 * f * inv_aa4 * s1);
    const T cb = scale * inv_aa3 * (2.0 * aa * s2 - 2.0 * ab * s1);
    force.template segment<3>(3 * i) += ca * a + cb * b;
  }
}

template <class T>
Eigen::Matrix<T, 12, 1> elastic_force(const Vector12& e, const AncfBeamSection& section, const T& length) {
  Eigen::Matrix<T, 12, 1> force = Eigen::Matrix<T, 12, 1>::Zero();
  const GaussRule<5> axial = gauss_5();
  for (std::size_t g = 0; g < 5; ++g) {
    const T scale = axial.weights[g] * section.axial_stiffness * length;
    add_axial_force(e, hermite_derivatives(axial.points[g], length), scale, force);
  }
  if (section.bending_stiffness != 0.0) {
    const GaussRule<3> bending = gauss_3();
    for (std::size_t g = 0; g < 3; ++g) {
      const T scale = 0.5 * bending.weights[g] * section.bending_stiffness * length;
      add_bending_force(e, hermite_derivatives(bending.points[g], length), scale, force);
    }
  }
  return force;
}

/// Adds P ⊗ I3 for a 4×4 scalar matrix P.
void add_kronecker_identity(const Eigen::Matrix4d& p, Matrix12& k) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) k.block<3, 3>(3 * i, 3 * j).diagonal().array() += p(i, j);
}

Eigen::Vector4d as_vector(const std::array<double, 4>& values) {
  return Eigen::Vector4d(values[0], values[1], values[2], values[3]);
}

/// 12-vector s ⊗ c (block i = s_i·c).
Vector12 spread(const Eigen::Vector4d& s, const Vec3& c) {
  Vector12 out;
  for (int i = 0; i < 4; ++i) out.segment<3>(3 * i) = s(i) * c;
  return out;
}

}  // namespace

AncfBeam::AncfBeam(const AncfBeamSection& section, double unstrained_length)
    : section_(section), length_(unstrained_length) {
  ANCAT_ASSERT(unstrained_length > 0.0);
  const GaussRule<5> axial = gauss_5();
  for (std::size_t g = 0; g < 5; ++g) axial_points_[g] = hermite_derivatives(axial.points[g], length_);
  const GaussRule<3> bending = gauss_3();
  for (std::size_t g = 0; g < 3; ++g) bending_points_[g] = hermite_derivatives(bending.points[g], length_);
}

AncfBeam::Vector AncfBeam::internal_force(const Vector& e) const {
  Vector force = Vector::Zero();
  const GaussRule<5> axial = gauss_5();
  for (std::size_t g = 0; g < 5; ++g)
    add_axial_force(e, axial_points_[g], axial.weights[g] * section_.axial_stiffness * length_, force);
  if (section_.bending_stiffness != 0.0) {
    const GaussRule<3> bending = gauss_3();
    for (std::size_t g = 0; g < 3; ++g)
      add_bending_force(e, bending_points_[g],
                        0.5 * bending.weights[g] * section_.bending_stiffness * length_, force);
  }
  return force;
}

void AncfBeam::internal_force_and_tangent(const Vector& e, Vector& force, Matrix& stiffness) const {
  force.setZero();
  stiffness.setZero();
  const GaussRule<5> axial = gauss_5();
  for (std::size_t g = 0; g < 5; ++g) {
    const Eigen::Vector4d s1 = as_vector(axial_points_[g].first);
    const Vec3 a = combine(e, axial_points_[g].first);
    const double scale = axial.weights[g] * section_.axial_stiffness * length_;
    const double strain = 0.5 * (a.dot(a) - 1.0);
    const Vector12 u = spread(s1, a);
    force.noalias() += (scale * strain) * u;
    // K_a = EA·(u uᵀ + ε_G·S_xᵀS_x)
    stiffness.noalias() += scale * u * u.transpose();
    add_kronecker_identity((scale * strain) * s1 * s1.transpose(), stiffness);
  }
  if (section_.bending_stiffness == 0.0) return;
  const GaussRule<3> bending = gauss_3();
  for (std::size_t g = 0; g < 3; ++g) {
    const Eigen::Vector4d s1 = as_vector(bending_points_[g].first);
    const Eigen::Vector4d s2 = as_vector(bending_points_[g].second);
    const Vec3 a = combine(e, bending_points_[g].first);
    const Vec3 b = combine(e, bending_points_[g].second);
    const double scale = 0.5 * bending.weights[g] * section_.bending_stiffness * length_;
    const double aa = a.dot(a);
    const double bb = b.dot(b);
    const double ab = a.dot(b);
    const double f = aa * bb - ab * ab;
    const double inv_aa3 = 1.0 / (aa * aa * aa);
    const double inv_aa4 = inv_aa3 / aa;
    const double inv_aa5 = inv_aa4 / aa;
    const Vector12 u = spread(s1, a);
    const Vector12 v = spread(s2, b);
    const Vector12 w = spread(s1, b) + spread(s2, a);
    const Vector12 df = 2.0 * bb * u + 2.0 * aa * v - 2.0 * ab * w;
    force.noalias() += scale * (inv_aa3 * df - 6.0 * f * inv_aa4 * u);
    // ∂²κ² = H_f/AA³ − 6(∂f uᵀ + u ∂fᵀ)/AA⁴ + 48 f u uᵀ/AA⁵ − 6 f S_xᵀS_x/AA⁴, with
    // H_f = 2BB S_xᵀS_x + 2AA S_xxᵀS_xx + 4(u vᵀ + v uᵀ) − 2 w wᵀ − 2AB (S_xᵀS_xx + S_xxᵀS_x).
    const Vector12 uv = 4.0 * inv_aa3 * v - 6.0 * inv_aa4 * df;  // pairs with u (symmetrised)
    stiffness.noalias() += scale * (u * uv.transpose() + uv * u.transpose());
    stiffness.noalias() -= (scale * 2.0 * inv_aa3) * w * w.transpose();
    stiffness.noalias() += (scale * 48.0 * f * inv_aa5) * u * u.transpose();
    const Eigen::Matrix4d cross = s1 * s2.transpose() + s2 * s1.transpose();
    const Eigen::Matrix4d p = (2.0 * bb * inv_aa3 - 6.0 * f * inv_aa4) * s1 * s1.transpose() +
                              (2.0 * aa * inv_aa3) * s2 * s2.transpose() - (2.0 * ab * inv_aa3) * cross;
    add_kronecker_identity(scale * p, stiffness);
  }
}

AncfBeam::Matrix AncfBeam::tangent(const Vector& e) const {
  Vector force;
  Matrix stiffness;
  internal_force_and_tangent(e, force, stiffness);
  return stiffness;
}

AncfBeam::Vector AncfBeam::internal_force_length_derivative(const Vector& e) const {
  using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  const Dual length(length_, 1, 0);
  const Eigen::Matrix<Dual, 12, 1> force = elastic_force(e, section_, length);
  Vector derivative;
  for (int i = 0; i < 12; ++i) derivative(i) = force(i).derivatives()(0);
  return derivative;
}

double AncfBeam::strain_energy(const Vector& e) const {
  double energy = 0.0;
  const GaussRule<5> axial = gauss_5();
  for (std::size_t g = 0; g < 5; ++g) {
    const Vec3 a = combine(e, axial_points_[g].first);
    const double strain = 0.5 * (a.dot(a) - 1.0);
    energy += 0.5 * axial.weights[g] * length_ * section_.axial_stiffness * strain * strain;
  }
  const GaussRule<3> bending = gauss_3();
  for (std::size_t g = 0; g < 3; ++g) {
    const Vec3 a = combine(e, bending_points_[g].first);
    const Vec3 b = combine(e, bending_points_[g].second);
    const double aa = a.dot(a);
    const double curvature_squared = a.cross(b).squaredNorm() / (aa * aa * aa);
    energy += 0.5 * bending.weights[g] * length_ * section_.bending_stiffness * curvature_squared;
  }
  return energy;
}

AncfBeam::Matrix AncfBeam::mass() const {
  const double l = length_;
  Eigen::Matrix4d p;
  p << 13.0 / 35.0, 11.0 * l / 210.0, 9.0 / 70.0, -13.0 * l / 420.0,      //
      11.0 * l / 210.0, l * l / 105.0, 13.0 * l / 420.0, -l * l / 140.0,  //
      9.0 / 70.0, 13.0 * l / 420.0, 13.0 / 35.0, -11.0 * l / 210.0,       //
      -13.0 * l / 420.0, -l * l / 140.0, -11.0 * l / 210.0, l * l / 105.0;
  Matrix m = Matrix::Zero();
  add_kronecker_identity(section_.mass_per_length * l * p, m);
  return m;
}

AncfBeam::Vector AncfBeam::gravity_force(const Vec3& gravity) const {
  if (section_.weightless) return Vector::Zero();
  const double l = length_;
  return spread(section_.mass_per_length * l * Eigen::Vector4d(0.5, l / 12.0, 0.5, -l / 12.0), gravity);
}

AncfBeam::Vector AncfBeam::gravity_force_length_derivative(const Vec3& gravity) const {
  if (section_.weightless) return Vector::Zero();
  const double l = length_;
  return spread(section_.mass_per_length * Eigen::Vector4d(0.5, l / 6.0, 0.5, -l / 6.0), gravity);
}

double AncfBeam::axial_force(const Vector& e, double xi) const {
  const Vec3 a = combine(e, hermite_derivatives(xi, length_).first);
  return section_.axial_stiffness * 0.5 * (a.dot(a) - 1.0) * a.norm();
}

AncfBeam::Vector AncfBeam::axial_force_gradient(const Vector& e, double xi) const {
  const HermiteDerivatives<double> d = hermite_derivatives(xi, length_);
  const Vec3 a = combine(e, d.first);
  const double norm = a.norm();
  const double strain = 0.5 * (a.dot(a) - 1.0);
  // N = EA·ε_G·‖a‖ ⇒ ∂N/∂a = EA·(‖a‖ + ε_G/‖a‖)·a, and ∂a/∂e_i = s'_i.
  return spread(as_vector(d.first), section_.axial_stiffness * (norm + strain / norm) * a);
}

double AncfBeam::axial_force_length_derivative(const Vector& e, double xi) const {
  const HermiteDerivatives<double> d = hermite_derivatives(xi, length_);
  const Vec3 a = combine(e, d.first);
  const double norm = a.norm();
  const double strain = 0.5 * (a.dot(a) - 1.0);
  // Only s'_1 and s'_3 depend on L0 (∝ 1/L0).
  const Vec3 da = -(d.first[0] * e.segment<3>(0) + d.first[2] * e.segment<3>(6)) / length_;
  return section_.axial_stiffness * (norm + strain / norm) * a.dot(da);
}

std::array<double, 4> AncfBeam::shape_values(double xi) const {
  const double x2 = xi * xi;
  const double x3 = x2 * xi;
  return {1.0 - 3.0 * x2 + 2.0 * x3, length_ * (xi - 2.0 * x2 + x3), 3.0 * x2 - 2.0 * x3,
          length_ * (x3 - x2)};
}

Vec3 AncfBeam::position(const Vector& e, double xi) const {
  const std::array<double, 4> s = shape_values(xi);
  Vec3 r = Vec3::Zero();
  for (int i = 0; i < 4; ++i) r += s[static_cast<std::size_t>(i)] * e.segment<3>(3 * i);
  return r;
}

AncfBeam::Vector AncfBeam::straight_configuration(const Vec3& start, const Vec3& direction, double length) {
  Vector e;
  e << start, direction, start + length * direction, direction;
  return e;
}

}  // namespace ancat::elements
