#pragma once
/// \file
/// Rayleigh damping coefficients: the defaults every part of ancat uses and the damping ratio they
/// imply (one formula for the damping, identification and output code).

#include <numbers>

namespace ancat::damping {

/// Default mass-proportional coefficient α (1/s), EN 50318:2018 reference catenary.
inline constexpr double kDefaultAlpha_per_s = 0.0125;
/// Default stiffness-proportional coefficient β (s), EN 50318:2018 reference catenary.
inline constexpr double kDefaultBeta_s = 1e-4;

/// ζ(f) = α/(4πf) + πβf: the modal damping ratio of Rayleigh damping C = αM + βK at frequency f
/// (Hz), from ζ = α/(2ω) + βω/2 (Clough & Penzien, Dynamics of Structures, Eq. 12-38; seed Eq. 1).
inline double rayleigh_damping_ratio(double alpha_per_s, double beta_s, double frequency_hz) {
  return alpha_per_s / (4.0 * std::numbers::pi * frequency_hz) + std::numbers::pi * beta_s * frequency_hz;
}

}  // namespace ancat::damping
