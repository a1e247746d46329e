#pragma once
/// \file
/// Lumped-mass pantograph models: a vertical chain of masses (index 0 = contact strip/head),
/// spring–damper k_i, c_i between mass i and i + 1, the last one to ground; the static uplift and
/// the aerodynamic force F_aero(v) = a0 + a1·v + a2·v² (v in km/h) act on the lowest mass.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace ancat::pantograph {

/// Parameters of a lumped-mass pantograph.
struct PantographSpec {
  std::string name;                          ///< model name
  std::vector<double> masses_kg;             ///< m_0 (head) … m_{n−1} (frame) (kg)
  std::vector<double> stiffness_N_per_m;     ///< k_i: mass i to i + 1; the last to ground (N/m)
  std::vector<double> damping_Ns_per_m;      ///< c_i, same layout (N·s/m)
  double static_force_N = 0.0;               ///< static uplift force (N)
  double aero_a0_N = 0.0;                    ///< F_aero constant term (N)
  double aero_a1_N_per_kmh = 0.0;            ///< F_aero linear term (N per km/h)
  double aero_a2_N_per_kmh2 = 0.0;           ///< F_aero quadratic term (N per (km/h)²)
  double contact_stiffness_N_per_m = 5.0e4;  ///< penalty stiffness k_s (seed Eqs. 10–11)

  /// Number of masses.
  int size() const { return static_cast<int>(masses_kg.size()); }
  /// Total uplift on the lowest mass at speed v (km/h): static + aerodynamic (N).
  double uplift_force(double speed_kmh) const;
  /// Mass matrix (kg), diagonal.
  Eigen::MatrixXd mass_matrix() const;
  /// Chain stiffness matrix (N/m).
  Eigen::MatrixXd stiffness_matrix() const;
  /// Chain damping matrix (N·s/m).
  Eigen::MatrixXd damping_matrix() const;
  /// Displacements from the unloaded reference under static contact force F (N), head first
  /// (the lowest mass stays at 0, each spring above it carries F).
  Eigen::VectorXd static_displacements(double force) const;
  /// Displacements from the unloaded reference in static equilibrium with the uplift U (N) on the
  /// lowest mass and the contact force F (N) on the head: the spring to ground carries U − F (the
  /// lowest mass at (U − F)/k_last), each spring above it F.
  Eigen::VectorXd static_displacements(double contact_force, double uplift_force) const;
};

/// Problems with a spec (empty: valid), each "key: reason".
std::vector<std::string> validate(const PantographSpec& spec);

/// EN 50318:2002 reference pantograph, 2 masses (reference-models §1.2: masses, springs, dampers S1,
/// static force 120 N G).
PantographSpec en50318_2002();

/// A published 3-mass set (DSA380, Wang2016, S1), used as the stand-in for the seed's WBL 85 whose
/// parameters are not available (reference-models §3): static force 70 N,
/// F_aero = 0.00095·v² + 0.0017·v − 0.2 N (v in km/h).
PantographSpec dsa380();

/// Preset by name ("en50318-2002", "dsa380"); empty name on failure.
PantographSpec preset(const std::string& name);

}  // namespace ancat::pantograph
