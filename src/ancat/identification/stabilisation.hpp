#pragma once
/// \file
/// Stabilisation diagram and automatic selection of physical modes (methods.md §4.1 step 8).
/// A pole of order n is compared with the closest pole (in frequency) of the previous order
/// n − step: it is stable in frequency if |Δf|/f ≤ frequency_tolerance, in damping too if
/// |Δζ|/ζ ≤ damping_tolerance, and fully stable if also MAC ≥ min_mac (the MAC is skipped for one
/// channel, where it is always 1). Poles outside [min, max] frequency or with ζ outside
/// (0, max_damping] are spurious. The defaults are the stricter common choice (1 %, 5 %, 0.98;
/// Rainieri & Fabbrocino 2014 §4.6; koma's defaults are 5 %, 10 %, 0.9).
/// Selection: the fully stable poles, sorted by frequency, are grouped where consecutive poles lie
/// within frequency_tolerance of the group's running median; a group with poles from at least
/// min_stable_fraction of the orders is a physical mode, with the median f and ζ of its poles (one
/// per order: the closest to the median) and the spread of ζ as its scatter.

#include <string>
#include <vector>

#include "ancat/identification/subspace.hpp"

namespace ancat::identification {

/// Criteria of the diagram and the selection.
struct StabilityCriteria {
  double frequency_tolerance = 0.01;  ///< |Δf|/f
  double damping_tolerance = 0.05;    ///< |Δζ|/ζ
  double min_mac = 0.98;              ///< MAC with the previous order's pole (l > 1 only)
  double min_frequency_hz = 0.5;      ///< band of interest (Hz)
  double max_frequency_hz = 20.0;     ///< band of interest (Hz)
  double max_damping = 0.1;           ///< ζ above this is not a catenary mode (measured ζ ≲ 5 %)
  double min_stable_fraction = 0.3;   ///< share of the orders a mode must be stable in
};

/// Class of a pole in the diagram.
enum class PoleStatus {
  spurious,           ///< outside the band or ζ ∉ (0, max_damping]
  unstable,           ///< no match in the previous order
  frequency,          ///< stable in frequency
  frequency_damping,  ///< stable in frequency and damping
  stable              ///< stable in frequency, damping and mode shape
};

/// "spurious", "new", "f", "f+zeta", "stable".
std::string to_string(PoleStatus status);

/// The status of every pole of `result` (same order as result.poles).
std::vector<PoleStatus> classify_poles(const SubspaceResult& result, const StabilityCriteria& criteria);

/// A selected physical mode.
struct IdentifiedMode {
  double frequency_hz = 0.0;      ///< median f of the group's poles (Hz)
  double damping_ratio = 0.0;     ///< median ζ
  double damping_spread = 0.0;    ///< standard deviation of ζ over the group's poles
  double frequency_spread = 0.0;  ///< standard deviation of f (Hz)
  int stable_orders = 0;          ///< orders in which the mode is fully stable
  int representative_order = 0;   ///< order of the pole closest to the medians
  Eigen::VectorXcd shape;         ///< mode shape of that pole
};

/// The physical modes, ascending in frequency.
std::vector<IdentifiedMode> select_modes(const SubspaceResult& result, const std::vector<PoleStatus>& status,
                                         const StabilityCriteria& criteria);

}  // namespace ancat::identification
