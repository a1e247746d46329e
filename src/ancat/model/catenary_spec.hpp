#pragma once
/// \file
/// Design description of one tension section of an overhead contact line, as an OCL engineer
/// gives it: spans, system height, dropper positions, pre-sag, stagger, tensions, stitch wires,
/// wire and fitting properties. Plain data; unstrained lengths are found by shape finding
/// (seed paper Eqs. 7–8; methods.md §1.9). SI units, x along the track from the first support.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "ancat/model/wire_spec.hpp"

namespace ancat::model {

/// Section and tension of a wire (contact, messenger or stitch).
struct WireProperties {
  double tension_N = 0.0;                 ///< design tension at the tensioning device (N)
  double mass_per_length_kg_per_m = 0.0;  ///< ρA (kg/m)
  double axial_stiffness_N = 0.0;         ///< EA (N)
  double bending_stiffness_Nm2 = 0.0;     ///< EI (N·m²)
};

/// Dropper wire and its clamps.
struct DropperProperties {
  double axial_stiffness_N = 0.0;         ///< EA (N); used when stiffness_N_per_m is 0
  double stiffness_N_per_m = 0.0;         ///< k = EA/L; EA = k·(design length) when > 0
  double mass_per_length_kg_per_m = 0.0;  ///< ρA (kg/m)
  double contact_clamp_mass_kg = 0.0;     ///< clamp on the contact wire (kg)
  double messenger_clamp_mass_kg = 0.0;   ///< clamp/claw on the messenger or stitch wire (kg)
  double slack_stiffness_ratio = 0.0;     ///< compressive stiffness / EA (0: truly slack)
};

/// How the messenger wire is held at a support.
enum class MessengerSupport {
  fixed,   ///< vertically rigid
  spring,  ///< vertical spring of stiffness messenger_support_stiffness_N_per_m
};

/// One support (mast): heights, stagger, steady arm, messenger support, stitch wire.
struct SupportSpec {
  double contact_wire_height_m = 5.3;  ///< registration-point height (m)
  double system_height_m = 1.2;        ///< messenger height above the contact wire at the support (m)
  double stagger_m = 0.0;              ///< lateral offset of the contact wire (m)
  double steady_arm_stiffness_N_per_m = 300.0;  ///< vertical stiffness at the registration point
  double steady_arm_mass_kg = 1.0;              ///< steady-arm mass lumped at the registration point (kg)
  MessengerSupport messenger_support = MessengerSupport::fixed;  ///< support type
  double messenger_support_stiffness_N_per_m = 5.0e4;            ///< if spring (N/m)
  double stitch_length_m = 0.0;  ///< stitch wire length centred on the support; 0: none
  /// Positions of droppers hanging from the stitch wire, relative to the support (m); each must
  /// coincide with a dropper of the adjacent span.
  std::vector<double> stitch_dropper_offsets_m;
};

/// One span: length, droppers, pre-sag.
struct SpanSpec {
  double length_m = 60.0;                    ///< distance between its supports (m)
  std::vector<double> dropper_positions_m;   ///< from the span's first support (m), ascending
  double presag_m = 0.0;                     ///< mid-span pre-sag, parabolic between the supports (m)
  std::vector<double> presag_at_droppers_m;  ///< per-dropper pre-sag (m); overrides presag_m
};

/// Mesh density.
struct MeshSpec {
  double element_length_m = 0.25;          ///< target length on messenger and stitch wires (m)
  double contact_element_length_m = 0.25;  ///< target length on the contact wire (m), in the fine range
  /// Where the contact wire takes contact_element_length_m, [x0, x1] (m along the line, from the
  /// first support); outside it the contact wire takes element_length_m. None: the whole line.
  /// The fine mesh matters near the analysed pantograph (contact loss and minimum; docs/
  /// validation.md §3.1, ADR 0006 "fewer unknowns"), so a range covering the analysis section with
  /// a margin saves unknowns elsewhere (cf. the local refinement of Song et al. 2019).
  std::optional<std::array<double, 2>> contact_fine_range_m;

  /// Length of the contact wire in the fine range (m) of a line of `line_length_m`.
  double contact_fine_length(double line_length_m) const;
  /// Whether x (m) lies in the fine range (always, without one).
  bool in_contact_fine_range(double x_m) const;
};

/// A tension section with its design.
struct CatenarySpec {
  std::string name;                   ///< free text
  std::vector<SpanSpec> spans;        ///< N spans
  std::vector<SupportSpec> supports;  ///< N + 1 supports
  WireProperties contact;             ///< contact wire
  WireProperties messenger;           ///< messenger wire
  WireProperties stitch;              ///< stitch wire (used where a support has one)
  DropperProperties droppers;         ///< all droppers
  MeshSpec mesh;                      ///< discretisation
  bool gravity = true;                ///< apply standard gravity
  /// Diagnostic (issue #16, docs/validation.md §1): the contact wire's weight applied at its
  /// attachment points (droppers, steady arms) by the lever rule instead of along it, so the wire
  /// runs straight between them — the same dropper forces and messenger, without the contact wire's
  /// own sag between droppers (wL²/8T, 2–3.5 mm in EN 50318:2002); its mass is unchanged.
  bool contact_weight_at_attachments = false;

  /// x of support i (m).
  double support_x(std::size_t i) const;
  /// Total length (m).
  double length() const { return support_x(spans.size()); }
  /// Design contact-wire height (m) at x within span s: linear between the registration heights
  /// minus the pre-sag there.
  double design_contact_height(std::size_t span, double x_in_span) const;
  /// Pre-sag (m, positive down) at dropper d of span s.
  double presag_at_dropper(std::size_t span, std::size_t dropper) const;
};

/// Most elements a wire of a tension section may have (issue #15 item 4): about 670 times the
/// 15 000 of a 1.5 km section at 0.1 m; more is a mistyped element length, stopped by validate().
inline constexpr double max_wire_elements = 1.0e7;

/// Checks ranges and consistency (keys as in the TOML file, see io/catenary_config.hpp).
std::vector<SpecProblem> validate(const CatenarySpec& spec);

}  // namespace ancat::model
