#pragma once
/// \file
/// A single tensioned wire between two supports: the built-in static example of ancat and a
/// verification case (sag ρgL²/(8T), taut-string frequencies). The wire is pinned at x = 0 and
/// held laterally and vertically at x = L, where a tensioning device pulls with the design
/// tension, so the horizontal tension is exact whatever the sag.

#include <string>
#include <vector>

namespace ancat::model {

/// Plain description of a tensioned wire; SI units.
struct WireSpec {
  double span_length_m = 50.0;             ///< distance between the supports (m)
  double tension_N = 15000.0;              ///< tensioning-device force (N)
  double mass_per_length_kg_per_m = 1.07;  ///< ρA of the tensioned wire (kg/m)
  double axial_stiffness_N = 1.2e7;        ///< EA (N)
  double bending_stiffness_Nm2 = 150.0;    ///< EI (N·m²)
  int element_count = 100;                 ///< ANCF elements along the span (even, ≥ 2)
  bool gravity = true;                     ///< apply standard gravity
  double point_load_N = 0.0;               ///< extra vertical force, upward positive (N)
  double point_load_position_m = 25.0;     ///< where it acts, snapped to the nearest node (m)
  int mode_count = 10;                     ///< natural frequencies to compute
};

/// One problem found by validate(): the key (as in the input file) and why it is wrong.
struct SpecProblem {
  std::string key;     ///< e.g. "wire.tension_N"
  std::string reason;  ///< e.g. "must be > 0"
};

/// Checks ranges and consistency; an empty list means valid.
std::vector<SpecProblem> validate(const WireSpec& spec);

}  // namespace ancat::model
