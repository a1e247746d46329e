#pragma once
/// \file
/// Shape finding of a tension section: the design conditions of a catenary (methods.md §1.9) and
/// the figures that show they hold.
///
/// Unknowns and conditions, one to one:
///  - every contact/messenger/stitch element's L0 ↔ the design x of its far node, so every node
///    keeps its design position along the track (clamps at their design x);
///  - one extra stitch-wire condition per stitch: the axial force at its centre equals its tension
///    (with the stitch's L0 that makes n unknowns for n − 1 interior nodes plus the tension);
///  - every dropper's L0 ↔ contact-wire design height at the dropper (height − pre-sag);
///  - every steady-arm spring's zero-force height ↔ contact-wire height at the registration point;
///  - every spring messenger support's zero-force height ↔ messenger height at the support
///    (a fixed support holds the height directly).
/// The tensions are the tensioning-device forces at the last support (exact by construction).

#include <vector>

#include "ancat/mesh/catenary_mesh.hpp"
#include "ancat/model/catenary_spec.hpp"
#include "ancat/statics/shape_finding.hpp"

namespace ancat::statics {

/// The design conditions of a catenary mesh.
ShapeProblem catenary_shape_problem(const mesh::CatenaryMesh& catenary, const model::CatenarySpec& spec);

/// A dropper after shape finding.
struct DropperResult {
  std::size_t span = 0;              ///< span index
  std::size_t index = 0;             ///< dropper index in the span
  double x_m = 0.0;                  ///< global x (m)
  double unstrained_length_m = 0.0;  ///< L0, the length to cut (m)
  double installed_length_m = 0.0;   ///< distance between the clamps under load (m)
  double force_N = 0.0;              ///< axial force (N)
};

/// Per-span figures.
struct SpanResult {
  std::size_t span = 0;                  ///< index
  double length_m = 0.0;                 ///< span length (m)
  double max_height_error_m = 0.0;       ///< worst contact-wire height error at its droppers (m)
  double messenger_midspan_sag_m = 0.0;  ///< messenger sag below the chord at mid-span (m)
  double min_dropper_length_m = 0.0;     ///< shortest installed dropper (m)
  double max_dropper_length_m = 0.0;     ///< longest installed dropper (m)
};

/// Everything `ancat shape` reports.
struct CatenaryShapeReport {
  double max_height_error_m = 0.0;            ///< droppers and registration points (m)
  double max_messenger_height_error_m = 0.0;  ///< at the supports (m)
  double max_tension_error_rel = 0.0;         ///< device forces and stitch tensions vs design (–)
  double max_x_error_m = 0.0;                 ///< node x vs design x (m)
  double contact_weight_N = 0.0;              ///< contact wire, its clamps, steady arms, lower dropper halves
  double contact_support_N = 0.0;         ///< Σ dropper forces on the contact wire + steady-arm reactions
  double horizontal_tension_min_N = 0.0;  ///< range of the contact wire's horizontal force component
  double horizontal_tension_max_N = 0.0;  ///< (it varies with the droppers' inclination)
  std::vector<DropperResult> droppers;    ///< all droppers
  std::vector<SpanResult> spans;          ///< all spans
};

/// Evaluates the report at configuration q (the system holding the found parameters).
CatenaryShapeReport report_catenary_shape(const assembly::System& system, const mesh::CatenaryMesh& catenary,
                                          const model::CatenarySpec& spec, const VectorX& q);

}  // namespace ancat::statics
