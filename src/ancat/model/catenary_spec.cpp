#include "ancat/model/catenary_spec.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace ancat::model {

double MeshSpec::contact_fine_length(double line_length_m) const {
  if (!contact_fine_range_m) return line_length_m;
  const auto [x0, x1] = *contact_fine_range_m;
  return std::max(0.0, std::min(x1, line_length_m) - std::max(x0, 0.0));
}

bool MeshSpec::in_contact_fine_range(double x_m) const {
  return !contact_fine_range_m || ((*contact_fine_range_m)[0] <= x_m && x_m <= (*contact_fine_range_m)[1]);
}

double CatenarySpec::support_x(std::size_t i) const {
  double x = 0.0;
  for (std::size_t s = 0; s < i && s < spans.size(); ++s) x += spans[s].length_m;
  return x;
}

double CatenarySpec::presag_at_dropper(std::size_t span, std::size_t dropper) const {
  const SpanSpec& s = spans[span];
  if (!s.presag_at_droppers_m.empty()) return s.presag_at_droppers_m[dropper];
  const double xi = s.dropper_positions_m[dropper] / s.length_m;
  return 4.0 * s.presag_m * xi * (1.0 - xi);
}

double CatenarySpec::design_contact_height(std::size_t span, double x_in_span) const {
  const SpanSpec& s = spans[span];
  const double xi = x_in_span / s.length_m;
  const double h0 = supports[span].contact_wire_height_m;
  const double h1 = supports[span + 1].contact_wire_height_m;
  return h0 + (h1 - h0) * xi - 4.0 * s.presag_m * xi * (1.0 - xi);
}

std::vector<SpecProblem> validate(const CatenarySpec& spec) {
  std::vector<SpecProblem> problems;
  auto check = [&](bool ok, std::string key, std::string reason) {
    if (!ok) problems.push_back({std::move(key), std::move(reason)});
  };
  auto positive = [&](double v, const std::string& key) {
    check(std::isfinite(v) && v > 0.0, key, "must be > 0");
  };
  auto non_negative = [&](double v, const std::string& key) {
    check(std::isfinite(v) && v >= 0.0, key, "must be >= 0");
  };
  check(!spec.spans.empty(), "spans", "at least one span is required");
  check(spec.supports.size() == spec.spans.size() + 1, "supports",
        "there must be one support more than spans");
  auto wire = [&](const WireProperties& w, const std::string& name) {
    positive(w.tension_N, "wires." + name + ".tension_N");
    positive(w.mass_per_length_kg_per_m, "wires." + name + ".mass_per_length_kg_per_m");
    positive(w.axial_stiffness_N, "wires." + name + ".axial_stiffness_N");
    non_negative(w.bending_stiffness_Nm2, "wires." + name + ".bending_stiffness_Nm2");
    if (w.tension_N > 0.0 && w.axial_stiffness_N > 0.0)
      check(w.tension_N < 0.05 * w.axial_stiffness_N, "wires." + name + ".tension_N",
            "must be below 5 % of axial_stiffness_N (small strain)");
  };
  wire(spec.contact, "contact");
  wire(spec.messenger, "messenger");
  bool any_stitch = false;
  for (const SupportSpec& s : spec.supports) any_stitch = any_stitch || s.stitch_length_m > 0.0;
  if (any_stitch) wire(spec.stitch, "stitch");
  const DropperProperties& d = spec.droppers;
  check(d.axial_stiffness_N > 0.0 || d.stiffness_N_per_m > 0.0, "droppers.axial_stiffness_N",
        "give axial_stiffness_N or stiffness_N_per_m (> 0)");
  non_negative(d.mass_per_length_kg_per_m, "droppers.mass_per_length_kg_per_m");
  non_negative(d.contact_clamp_mass_kg, "droppers.contact_clamp_mass_kg");
  non_negative(d.messenger_clamp_mass_kg, "droppers.messenger_clamp_mass_kg");
  check(d.slack_stiffness_ratio >= 0.0 && d.slack_stiffness_ratio < 1.0, "droppers.slack_stiffness_ratio",
        "must be in [0, 1)");
  positive(spec.mesh.element_length_m, "mesh.element_length_m");
  positive(spec.mesh.contact_element_length_m, "mesh.contact_element_length_m");
  if (spec.mesh.contact_fine_range_m && problems.empty()) {
    const auto [x0, x1] = *spec.mesh.contact_fine_range_m;
    const double length = spec.length();
    constexpr double slack = 1e-6;  // m: the summed span lengths' rounding
    check(std::isfinite(x0) && std::isfinite(x1) && x0 >= 0.0 && x0 < x1 && x1 <= length + slack,
          "mesh.contact_fine_range_m", fmt::format("must be [x0, x1] with 0 <= x0 < x1 <= {:g} m (the line)", length));
    check(!(x1 - x0 < spec.mesh.contact_element_length_m), "mesh.contact_fine_range_m",
          fmt::format("is shorter than one contact-wire element ({:g} m)", spec.mesh.contact_element_length_m));
  }
  if (!problems.empty() || spec.supports.size() != spec.spans.size() + 1) return problems;

  for (std::size_t i = 0; i < spec.spans.size(); ++i) {
    const SpanSpec& s = spec.spans[i];
    const std::string key = "spans[" + std::to_string(i) + "]";
    positive(s.length_m, key + ".length_m");
    const double contact_element = spec.mesh.in_contact_fine_range(spec.support_x(i) + 0.5 * s.length_m)
                                       ? spec.mesh.contact_element_length_m
                                       : spec.mesh.element_length_m;
    check(s.length_m >= 4.0 * contact_element, key + ".length_m", "is shorter than four contact-wire elements");
    check(!s.dropper_positions_m.empty(), key + ".dropper_positions_m", "a span needs at least one dropper");
    double previous = 0.0;
    for (double x : s.dropper_positions_m) {
      check(std::isfinite(x) && x > previous + 1e-3 && x < s.length_m - 1e-3, key + ".dropper_positions_m",
            "dropper at " + std::to_string(x) + " m is outside its span (0, " + std::to_string(s.length_m) +
                ") m or not ascending");
      previous = x;
    }
    check(std::isfinite(s.presag_m) && std::abs(s.presag_m) < 0.1 * s.length_m, key + ".presag_m",
          "must be finite and small against the span");
    check(s.presag_at_droppers_m.empty() || s.presag_at_droppers_m.size() == s.dropper_positions_m.size(),
          key + ".presag_at_droppers_m", "needs one value per dropper");
  }
  for (std::size_t i = 0; i < spec.supports.size(); ++i) {
    const SupportSpec& s = spec.supports[i];
    const std::string key = "supports[" + std::to_string(i) + "]";
    positive(s.contact_wire_height_m, key + ".contact_wire_height_m");
    positive(s.system_height_m, key + ".system_height_m");
    check(std::isfinite(s.stagger_m) && std::abs(s.stagger_m) < 1.0, key + ".stagger_m",
          "must be within ±1 m");
    positive(s.steady_arm_stiffness_N_per_m, key + ".steady_arm_stiffness_N_per_m");
    non_negative(s.steady_arm_mass_kg, key + ".steady_arm_mass_kg");
    if (s.messenger_support == MessengerSupport::spring)
      positive(s.messenger_support_stiffness_N_per_m, key + ".messenger_support_stiffness_N_per_m");
    non_negative(s.stitch_length_m, key + ".stitch_length_m");
    if (s.stitch_length_m > 0.0) {
      check(i > 0 && i + 1 < spec.supports.size(), key + ".stitch_length_m",
            "stitch wires are supported at intermediate supports only");
      const double half = 0.5 * s.stitch_length_m;
      if (i > 0 && i + 1 < spec.supports.size())
        check(half < spec.spans[i - 1].length_m && half < spec.spans[i].length_m, key + ".stitch_length_m",
              "longer than twice the adjacent spans");
      for (double offset : s.stitch_dropper_offsets_m) {
        check(std::isfinite(offset) && std::abs(offset) < half - 1e-3 && std::abs(offset) > 1e-3,
              key + ".stitch_dropper_offsets_m",
              "stitch dropper at " + std::to_string(offset) + " m lies outside the stitch wire");
        if (i == 0 || i + 1 >= spec.supports.size()) continue;
        const SpanSpec& span = offset < 0.0 ? spec.spans[i - 1] : spec.spans[i];
        const double local = offset < 0.0 ? span.length_m + offset : offset;
        bool found = false;
        for (double x : span.dropper_positions_m) found = found || std::abs(x - local) < 1e-3;
        check(found, key + ".stitch_dropper_offsets_m",
              "no dropper of the adjacent span at offset " + std::to_string(offset) + " m from the support");
      }
    } else {
      check(s.stitch_dropper_offsets_m.empty(), key + ".stitch_dropper_offsets_m",
            "given without a stitch wire");
    }
  }
  // A sanity bound on the mesh (issue #15 item 4): a tension section of 1.5 km at 0.1 m has
  // 15 000 contact-wire elements; a limit far above any real line stops a mistyped element length
  // before the mesh is built (the memory estimate of simulation/ then sizes what is left).
  const double length = spec.length();
  const auto mesh_bound = [&](double element, double wire_length, const std::string& key, const char* wire_name) {
    const double elements = wire_length / element;
    check(elements <= max_wire_elements, key,
          fmt::format("gives about {:.3g} {} elements over the section ({:g} m of wire), more than {:g}: check the "
                      "unit (m)",
                      elements, wire_name, wire_length, max_wire_elements));
  };
  mesh_bound(spec.mesh.contact_element_length_m, spec.mesh.contact_fine_length(length), "mesh.contact_element_length_m",
             "contact-wire");
  mesh_bound(spec.mesh.element_length_m, length, "mesh.element_length_m", "messenger-wire");
  return problems;
}

}  // namespace ancat::model
