#pragma once
/// \file
/// The tensioned-wire case of `ancat static` (issue #2): one wire pinned at both ends under its
/// own weight and an optional point load; its static equilibrium, mid-span sag against the
/// parabolic cable formula w·L²/(8T) (Irvine, Cable Structures, §2.2) and its lowest natural
/// frequencies against the pinned tensioned Euler–Bernoulli beam without sag.

#include <array>
#include <vector>

#include "ancat/model/wire_spec.hpp"
#include "ancat/statics/modal_analysis.hpp"
#include "ancat/statics/newton_solver.hpp"

namespace ancat::statics {

/// f_n (Hz) of a pinned tensioned Euler–Bernoulli beam without sag:
/// f_n = n/(2L)·√(T/ρA)·√(1 + (nπ/L)²·EI/T) (Blevins, Formulas for Natural Frequency, Table 8-1).
double tensioned_beam_frequency(const model::WireSpec& spec, int n);

/// What the analysis found.
struct WireAnalysis {
  StaticResult state;                     ///< the static solve (q on all DOFs)
  Index dof = 0;                          ///< DOF of the model
  double span_m = 0.0;                    ///< distance between the end nodes in the solved state (m)
  double midspan_sag_m = 0.0;             ///< sag of the middle node (m)
  double parabolic_sag_m = 0.0;           ///< w·L²/(8T) (m)
  double max_axial_force_N = 0.0;         ///< largest axial force at an element end (N)
  std::vector<double> frequencies_hz;     ///< spec.mode_count lowest frequencies (Hz)
  std::vector<double> beam_frequencies_hz;  ///< the beam formula for mode pair n = k/2 + 1 (Hz)
  std::vector<std::array<double, 3>> node_positions_m;  ///< x, y, z of every node (m)
};

/// Solves the wire; when the static solve fails only `state` and `dof` are set. Throws
/// core::NumericalError when the modal analysis fails.
WireAnalysis analyse_tensioned_wire(const model::WireSpec& spec, const NewtonOptions& newton);

}  // namespace ancat::statics
