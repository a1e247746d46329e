#include "ancat/pantograph/pantograph.hpp"

#include <cmath>
#include <cstdio>

namespace ancat::pantograph {

double PantographSpec::uplift_force(double speed_kmh) const {
  return static_force_N + aero_a0_N + aero_a1_N_per_kmh * speed_kmh +
         aero_a2_N_per_kmh2 * speed_kmh * speed_kmh;
}

Eigen::MatrixXd PantographSpec::mass_matrix() const {
  return Eigen::Map<const Eigen::VectorXd>(masses_kg.data(), size()).asDiagonal();
}

namespace {
Eigen::MatrixXd chain(const std::vector<double>& values) {
  const auto n = static_cast<Eigen::Index>(values.size());
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double v = values[static_cast<std::size_t>(i)];
    k(i, i) += v;
    if (i + 1 < n) {
      k(i + 1, i + 1) += v;
      k(i, i + 1) -= v;
      k(i + 1, i) -= v;
    }
  }
  return k;
}
}  // namespace

Eigen::MatrixXd PantographSpec::stiffness_matrix() const {
  return chain(stiffness_N_per_m);
}
Eigen::MatrixXd PantographSpec::damping_matrix() const {
  return chain(damping_Ns_per_m);
}

Eigen::VectorXd PantographSpec::static_displacements(double force) const {
  Eigen::VectorXd u = Eigen::VectorXd::Zero(size());
  for (int j = size() - 2; j >= 0; --j)
    u(j) = u(j + 1) - force / stiffness_N_per_m[static_cast<std::size_t>(j)];
  return u;
}

Eigen::VectorXd PantographSpec::static_displacements(double contact_force, double uplift_force) const {
  const Eigen::VectorXd chain = static_displacements(contact_force);
  return chain.array() + (uplift_force - contact_force) / stiffness_N_per_m.back();
}

std::vector<std::string> validate(const PantographSpec& spec) {
  std::vector<std::string> problems;
  const std::size_t n = spec.masses_kg.size();
  if (n < 1 || n > 5) problems.push_back("masses_kg: give 1 to 5 masses");
  if (spec.stiffness_N_per_m.size() != n) problems.push_back("stiffness_N_per_m: one value per mass");
  if (spec.damping_Ns_per_m.size() != n) problems.push_back("damping_Ns_per_m: one value per mass");
  for (double m : spec.masses_kg)
    if (!(m > 0.0 && std::isfinite(m))) problems.push_back("masses_kg: must be > 0");
  for (std::size_t i = 0; i < spec.stiffness_N_per_m.size(); ++i)
    if (!(spec.stiffness_N_per_m[i] > 0.0 && std::isfinite(spec.stiffness_N_per_m[i])))
      problems.push_back("stiffness_N_per_m: must be > 0");
  for (double c : spec.damping_Ns_per_m)
    if (!(c >= 0.0 && std::isfinite(c))) problems.push_back("damping_Ns_per_m: must be >= 0");
  if (!(spec.contact_stiffness_N_per_m > 0.0)) problems.push_back("contact_stiffness_N_per_m: must be > 0");
  // A pantograph presses the wire up: a force of 0 or below leaves it out of contact from the start
  // (no separation is ever recorded, so the run would report no contact loss).
  if (!(spec.static_force_N > 0.0 && std::isfinite(spec.static_force_N)))
    problems.push_back("static_force_N: must be > 0 (the pantograph presses the wire up)");
  // The penalty contact must be stiff against the wire's motion: the static penetration
  // F/k_s is millimetres for EN 50318's 50 000 N/m; decimetres mean the contact ignores the wire.
  else if (spec.contact_stiffness_N_per_m > 0.0 && spec.static_force_N / spec.contact_stiffness_N_per_m > 0.1) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "contact_stiffness_N_per_m: the static penetration static_force_N / k_s = %.3g m must be below "
                  "0.1 m (EN 50318: 50000 N/m)",
                  spec.static_force_N / spec.contact_stiffness_N_per_m);
    problems.emplace_back(text);
  }
  return problems;
}

PantographSpec en50318_2002() {
  PantographSpec p;
  p.name = "en50318-2002";
  p.masses_kg = {7.2, 15.0};
  p.stiffness_N_per_m = {4200.0, 50.0};
  p.damping_Ns_per_m = {10.0, 90.0};
  p.static_force_N = 120.0;
  return p;
}

PantographSpec dsa380() {
  PantographSpec p;
  p.name = "dsa380";
  p.masses_kg = {7.12, 6.0, 5.8};
  p.stiffness_N_per_m = {9430.0, 14100.0, 0.1};
  p.damping_Ns_per_m = {0.0, 0.0, 70.0};
  p.static_force_N = 70.0;
  p.aero_a0_N = -0.2;
  p.aero_a1_N_per_kmh = 0.0017;
  p.aero_a2_N_per_kmh2 = 0.00095;
  return p;
}

PantographSpec preset(const std::string& name) {
  if (name == "en50318-2002") return en50318_2002();
  if (name == "dsa380") return dsa380();
  return {};
}

}  // namespace ancat::pantograph
