#include "ancat/io/catenary_config.hpp"

#include "ancat/io/band_preset.hpp"
#include "ancat/io/catenary_parameters.hpp"
#include "ancat/io/run_config.hpp"
#include "ancat/io/configuration_keys.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

namespace ancat::io {

namespace {

using model::CatenarySpec;

double required_number(const ConfigSection& section, std::string_view key) {
  if (!section.contains(key)) section.fail(key, "required key is missing");
  return section.number(key, 0.0);
}

model::WireProperties read_wire(const ConfigSection& section, const ParameterTable& keys) {
  model::WireProperties w;
  w.tension_N = required_number(section, "tension_N");
  w.mass_per_length_kg_per_m = required_number(section, "mass_per_length_kg_per_m");
  w.axial_stiffness_N = required_number(section, "axial_stiffness_N");
  w.bending_stiffness_Nm2 = keys.number(section, "bending_stiffness_Nm2");
  section.reject_unknown_keys(keys.keys());
  return w;
}

/// Dropper positions of a span from a section holding _m or _normalised lists.
bool read_droppers(const ConfigSection& section, double length, std::vector<double>& out) {
  if (section.contains("dropper_positions_m") && section.contains("dropper_positions_normalised"))
    section.fail("dropper_positions_normalised",
                 "give dropper_positions_m or dropper_positions_normalised, not both");
  if (section.contains("dropper_positions_m")) {
    out = section.numbers("dropper_positions_m", {});
    return true;
  }
  if (section.contains("dropper_positions_normalised")) {
    out = section.numbers("dropper_positions_normalised", {});
    for (double& x : out) {
      if (!(x > 0.0 && x < 1.0)) section.fail("dropper_positions_normalised", "values must lie in (0, 1)");
      x *= length;
    }
    return true;
  }
  return false;
}

void read_support(const ConfigSection& section, model::SupportSpec& s) {
  s.contact_wire_height_m = section.number("contact_wire_height_m", s.contact_wire_height_m);
  s.system_height_m = section.number("system_height_m", s.system_height_m);
  s.stagger_m = section.number("stagger_m", s.stagger_m);
  s.steady_arm_stiffness_N_per_m =
      section.number("steady_arm_stiffness_N_per_m", s.steady_arm_stiffness_N_per_m);
  s.steady_arm_mass_kg = section.number("steady_arm_mass_kg", s.steady_arm_mass_kg);
  const std::string kind = section.string(
      "messenger_support", s.messenger_support == model::MessengerSupport::fixed ? "fixed" : "spring");
  if (kind == "fixed")
    s.messenger_support = model::MessengerSupport::fixed;
  else if (kind == "spring")
    s.messenger_support = model::MessengerSupport::spring;
  else
    section.fail("messenger_support", supports_parameters().requirement("messenger_support"));
  s.messenger_support_stiffness_N_per_m =
      section.number("messenger_support_stiffness_N_per_m", s.messenger_support_stiffness_N_per_m);
}

/// Index of a [[span]]/[[support]] entry, checked against the count.
std::size_t entry_index(const ConfigSection& entry, std::size_t count, const char* what) {
  if (!entry.contains("index")) entry.fail("index", "required key is missing");
  const int index = entry.integer("index", 0);
  if (index < 0 || static_cast<std::size_t>(index) >= count)
    entry.fail("index", std::string("no ") + what + " " + std::to_string(index) + " (there are " +
                            std::to_string(count) + ")");
  return static_cast<std::size_t>(index);
}

/// Maps a model::validate key ("spans[3].presag_m") to the file section and key it came from.
[[noreturn]] void fail_at_source(const ConfigDocument& document,
                                 const std::map<std::size_t, ConfigSection>& spans,
                                 const std::map<std::size_t, ConfigSection>& supports, const std::string& key,
                                 const std::string& reason) {
  auto split = [&](const std::string& prefix, std::size_t& index, std::string& rest) {
    if (key.rfind(prefix + "[", 0) != 0) return false;
    const std::size_t close = key.find(']');
    index = std::stoul(key.substr(prefix.size() + 1, close - prefix.size() - 1));
    rest = key.substr(close + 2);
    return true;
  };
  std::size_t index = 0;
  std::string rest;
  if (split("spans", index, rest)) {
    const auto it = spans.find(index);
    if (it != spans.end() && it->second.contains(rest))
      it->second.fail(rest, reason + " (span " + std::to_string(index) + ")");
    if (rest == "length_m" && document.contains("layout.spans_m"))
      document.fail("layout.spans_m", reason + " (span " + std::to_string(index) + ")");
    if (rest == "length_m") document.fail("layout.span_length_m", reason);
    if (rest == "dropper_positions_m" && document.contains("layout.dropper_positions_normalised"))
      rest = "dropper_positions_normalised";
    document.fail("layout." + rest, reason + " (span " + std::to_string(index) + ")");
  }
  if (split("supports", index, rest)) {
    if (rest == "stitch_length_m") document.fail("stitch.length_m", reason);
    if (rest == "stitch_dropper_offsets_m") document.fail("stitch.dropper_offsets_m", reason);
    const auto it = supports.find(index);
    if (it != supports.end() && it->second.contains(rest))
      it->second.fail(rest, reason + " (support " + std::to_string(index) + ")");
    document.fail("supports." + rest, reason + " (support " + std::to_string(index) + ")");
  }
  if (key == "spans" || key == "supports") document.fail("layout.span_count", reason);
  document.fail(key, reason);
}

}  // namespace

CatenaryCase read_catenary_case(const ConfigDocument& document) {
  const ConfigSection root = document.root();
  root.reject_unknown_keys(configuration_dotted_keys());
  CatenaryCase result;
  CatenarySpec& spec = result.spec;
  spec.name = catenary_root_parameters().string(root, "name");
  spec.gravity = catenary_root_parameters().boolean(root, "gravity");
  spec.contact_weight_at_attachments = catenary_root_parameters().string(root, "contact_wire_weight") == "at_attachments";

  // Spans.
  const ConfigSection layout = root.section("layout");
  std::vector<double> lengths;
  if (layout.contains("spans_m")) {
    lengths = layout.numbers("spans_m", {});
    if (lengths.empty()) layout.fail("spans_m", "needs at least one span");
  } else {
    if (!layout.contains("span_count"))
      layout.fail("span_count", "required key is missing (or give spans_m)");
    const int count = layout.integer("span_count", 0);
    if (count < 1 || count > 1000) layout.fail("span_count", layout_parameters().requirement("span_count"));
    lengths.assign(static_cast<std::size_t>(count), required_number(layout, "span_length_m"));
  }
  const double presag = layout_parameters().number(layout, "presag_m");
  for (double length : lengths) {
    model::SpanSpec span;
    span.length_m = length;
    span.presag_m = presag;
    spec.spans.push_back(span);
  }
  std::map<std::size_t, ConfigSection> span_entries;
  for (const ConfigSection& entry : root.sections("span")) {
    entry.reject_unknown_keys(span_parameters().keys());
    const std::size_t index = entry_index(entry, spec.spans.size(), "span");
    if (span_entries.count(index)) entry.fail("index", "span " + std::to_string(index) + " is given twice");
    span_entries.emplace(index, entry);
  }
  for (std::size_t i = 0; i < spec.spans.size(); ++i) {
    model::SpanSpec& span = spec.spans[i];
    const auto it = span_entries.find(i);
    const bool own =
        it != span_entries.end() && read_droppers(it->second, span.length_m, span.dropper_positions_m);
    if (!own && !read_droppers(layout, span.length_m, span.dropper_positions_m))
      layout.fail("dropper_positions_m", "required key is missing (or dropper_positions_normalised)");
    if (it != span_entries.end()) {
      span.presag_m = it->second.number("presag_m", span.presag_m);
      span.presag_at_droppers_m = it->second.numbers("presag_at_droppers_m", {});
    }
  }

  // Supports: defaults with alternating stagger, then per-support entries taken as given.
  const ConfigSection defaults = root.section("supports");
  const ParameterTable& support_keys = supports_parameters();
  model::SupportSpec base;
  base.contact_wire_height_m = support_keys.default_number("contact_wire_height_m");
  base.system_height_m = support_keys.default_number("system_height_m");
  base.stagger_m = support_keys.default_number("stagger_m");
  base.steady_arm_stiffness_N_per_m = support_keys.default_number("steady_arm_stiffness_N_per_m");
  base.steady_arm_mass_kg = support_keys.default_number("steady_arm_mass_kg");
  base.messenger_support_stiffness_N_per_m = support_keys.default_number("messenger_support_stiffness_N_per_m");
  read_support(defaults, base);
  for (std::size_t i = 0; i <= spec.spans.size(); ++i) {
    model::SupportSpec s = base;
    s.stagger_m = (i % 2 == 0 ? 1.0 : -1.0) * base.stagger_m;
    spec.supports.push_back(s);
  }
  std::map<std::size_t, ConfigSection> support_entries;
  for (const ConfigSection& entry : root.sections("support")) {
    entry.reject_unknown_keys(support_parameters().keys());
    const std::size_t index = entry_index(entry, spec.supports.size(), "support");
    if (support_entries.count(index))
      entry.fail("index", "support " + std::to_string(index) + " is given twice");
    support_entries.emplace(index, entry);
    read_support(entry, spec.supports[index]);
  }

  // Stitch wires at every intermediate support.
  const ConfigSection stitch = root.section("stitch");
  if (root.contains("stitch")) {
    const double length = required_number(stitch, "length_m");
    const std::vector<double> offsets = stitch.numbers("dropper_offsets_m", {});
    for (std::size_t i = 1; i + 1 < spec.supports.size(); ++i) {
      spec.supports[i].stitch_length_m = length;
      spec.supports[i].stitch_dropper_offsets_m = offsets;
    }
    spec.stitch = read_wire(root.section("wires").section("stitch"), wire_parameters("stitch"));
  }

  const ConfigSection wires = root.section("wires");
  spec.contact = read_wire(wires.section("contact"), wire_parameters("contact"));
  spec.messenger = read_wire(wires.section("messenger"), wire_parameters("messenger"));

  const ConfigSection droppers = root.section("droppers");
  model::DropperProperties& d = spec.droppers;
  if (droppers.contains("stiffness_N_per_m") && droppers.contains("axial_stiffness_N"))
    droppers.fail("axial_stiffness_N", "give stiffness_N_per_m or axial_stiffness_N, not both");
  const ParameterTable& dropper_keys = dropper_parameters();
  d.axial_stiffness_N = droppers.number("axial_stiffness_N", 0.0);
  d.stiffness_N_per_m = droppers.number(
      "stiffness_N_per_m", droppers.contains("axial_stiffness_N") ? 0.0 : dropper_keys.default_number("stiffness_N_per_m"));
  d.mass_per_length_kg_per_m = dropper_keys.number(droppers, "mass_per_length_kg_per_m");
  d.contact_clamp_mass_kg = dropper_keys.number(droppers, "contact_clamp_mass_kg");
  d.messenger_clamp_mass_kg = dropper_keys.number(droppers, "messenger_clamp_mass_kg");
  d.slack_stiffness_ratio = dropper_keys.number(droppers, "slack_stiffness_ratio");

  const ConfigSection mesh = root.section("mesh");
  const std::optional<BandPreset> band = band_preset(document);  // run.band, unless the keys are given
  spec.mesh.element_length_m = band && !mesh.contains("element_length_m")
                                   ? band->element_length_m
                                   : mesh_parameters().number(mesh, "element_length_m");
  spec.mesh.contact_element_length_m = band && !mesh.contains("contact_element_length_m")
                                           ? band->contact_element_length_m
                                           : mesh_parameters().number(mesh, "contact_element_length_m");
  if (mesh.contains("contact_fine_range_m")) {
    const std::vector<double> range = mesh_parameters().numbers(mesh, "contact_fine_range_m");
    if (range.size() != 2) mesh.fail("contact_fine_range_m", "must be [x0, x1] (m from the first support)");
    spec.mesh.contact_fine_range_m = std::array<double, 2>{range[0], range[1]};
  }
  if (mesh_parameters().boolean(mesh, "contact_fine_around_analysis")) {
    if (spec.mesh.contact_fine_range_m)
      mesh.fail("contact_fine_around_analysis", "give contact_fine_range_m or contact_fine_around_analysis, not both");
    const auto [start, end] = read_analysis_section(document, spec);
    spec.mesh.contact_fine_range_m = std::array<double, 2>{std::max(0.0, start - contact_fine_margin_m),
                                                           std::min(spec.length(), end + contact_fine_margin_m)};
  }

  const ConfigSection shape = root.section("shape");
  result.shape.force_tolerance = shape_parameters().number(shape, "force_tolerance");
  result.shape.max_iterations = shape_parameters().integer(shape, "max_iterations");
  result.shape.reference_force = std::max(spec.contact.tension_N, spec.messenger.tension_N);

  for (const model::SpecProblem& problem : model::validate(spec))
    fail_at_source(document, span_entries, support_entries, problem.key, problem.reason);
  return result;
}

}  // namespace ancat::io
