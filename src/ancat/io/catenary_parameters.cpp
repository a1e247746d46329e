#include "ancat/io/catenary_parameters.hpp"

#include <map>
#include <stdexcept>

namespace ancat::io {

namespace {

using T = ParameterType;

std::vector<Parameter> span_keys(bool with_index) {
  std::vector<Parameter> keys;
  if (with_index) keys.push_back(optional_parameter("index", T::integer, "3", "", "span index (0-based)", true));
  keys.push_back(optional_parameter("dropper_positions_m", T::numbers, "[5.0, 15.0, 25.0]", "m", "droppers of this span"));
  keys.push_back(optional_parameter("dropper_positions_normalised", T::numbers, "[0.1, 0.5, 0.9]", "",
                          "or as fractions of the span's length"));
  keys.push_back(optional_parameter("presag_m", T::number, "0.03", "m", "contact-wire pre-sag at mid-span"));
  keys.push_back(optional_parameter("presag_at_droppers_m", T::numbers, "[0.0, 0.03, 0.0]", "m",
                          "pre-sag per dropper, overrides presag_m"));
  return keys;
}

std::vector<Parameter> support_keys(bool with_index) {
  std::vector<Parameter> keys;
  if (with_index)
    keys.push_back(optional_parameter("index", T::integer, "0", "", "support index (0-based); stagger_m here is taken as "
                                                           "given (no alternation)",
                            true));
  const auto entry = [with_index](std::string name, T type, std::string value, std::string unit, std::string doc) {
    return with_index ? optional_parameter(std::move(name), type, std::move(value), std::move(unit), std::move(doc))
                      : parameter(std::move(name), type, std::move(value), std::move(unit), std::move(doc));
  };
  keys.push_back(entry("contact_wire_height_m", T::number, "5.3", "m", "registration-point height"));
  keys.push_back(entry("system_height_m", T::number, "1.2", "m", "messenger above contact wire at the support"));
  keys.push_back(entry("stagger_m", T::number, with_index ? "0.0" : "0.2", "m",
                       "lateral offset of the contact wire; sign alternates from support to support"));
  keys.push_back(entry("steady_arm_stiffness_N_per_m", T::number, "300.0", "N/m",
                       "vertical stiffness of the steady arm at the registration point"));
  keys.push_back(entry("steady_arm_mass_kg", T::number, "1.0", "kg", "steady-arm mass lumped at the registration "
                                                                     "point"));
  Parameter kind = entry("messenger_support", T::string, "\"fixed\"", "", "\"fixed\" or \"spring\"");
  kind.choices = {"fixed", "spring"};
  keys.push_back(kind);
  keys.push_back(entry("messenger_support_stiffness_N_per_m", T::number, "50000.0", "N/m",
                       "vertical stiffness of a \"spring\" support"));
  return keys;
}

struct WireExample {
  std::string tension, mass, axial, bending;
};

ParameterTable make_wire_table(const std::string& wire, const std::string& doc, const WireExample& e) {
  return ParameterTable(
      "wires." + wire, doc,
      {optional_parameter("tension_N", T::number, e.tension, "N", "tensioning-device force", true),
       optional_parameter("mass_per_length_kg_per_m", T::number, e.mass, "kg/m", "rho·A", true),
       optional_parameter("axial_stiffness_N", T::number, e.axial, "N", "E·A", true),
       with_example(parameter("bending_stiffness_Nm2", T::number, "0.0", "N·m²", "E·I"), e.bending)});
}

}  // namespace

const ParameterTable& catenary_root_parameters() {
  static const ParameterTable table(
      "", "",
      {parameter("name", T::string, "\"unnamed catenary\"", "", "free text"),
       parameter("gravity", T::boolean, "true", "", "apply standard gravity (9.80665 m/s²)"),
       with_choices(parameter("contact_wire_weight", T::string, "\"along_wire\"", "",
                              "diagnostic: \"at_attachments\" applies the contact wire's weight at the droppers and "
                              "steady arms (lever rule), so it runs straight between them: the same dropper forces "
                              "without its own sag between droppers (docs/validation.md §1); its mass is unchanged"),
                    {"along_wire", "at_attachments"}),
       parameter("span", T::table_array, "", "", "per-span overrides, [[span]]"),
       parameter("support", T::table_array, "", "", "per-support overrides, [[support]]")});
  return table;
}

const ParameterTable& layout_parameters() {
  static const ParameterTable table(
      "layout", "the spans of the tension section",
      {bounded(optional_parameter("span_count", T::integer, "10", "",
                        "(or spans_m) number of spans of equal length (ignored when spans_m is given)", true),
               closed_bound(1.0, "1"), closed_bound(1000.0, "1000"), "must be in [1, 1000]"),
       optional_parameter("span_length_m", T::number, "60.0", "m", "with span_count: length of each span", true),
       optional_parameter("spans_m", T::numbers, "[60.0, 55.0]", "m",
                "individual span lengths, overrides span_count/span_length_m"),
       optional_parameter("dropper_positions_m", T::numbers, "[5.0, 10.5, 17.0, 23.5, 30.0, 36.5, 43.0, 49.5, 55.0]", "m",
                "(or dropper_positions_normalised) droppers of every span, from its first support, ascending", true),
       optional_parameter("dropper_positions_normalised", T::numbers, "[0.1, 0.5, 0.9]", "",
                "alternatively fractions of each span's own length, in (0, 1)"),
       parameter("presag_m", T::number, "0.0", "m", "contact-wire pre-sag at mid-span, parabolic between the supports")});
  return table;
}

const ParameterTable& span_parameters() {
  static const ParameterTable table("span", "per-span overrides (0-based index); any of the keys below",
                                    span_keys(true), TableForm::optional_array);
  return table;
}

const ParameterTable& supports_parameters() {
  static const ParameterTable table("supports", "every support (mast) unless overridden below", support_keys(false));
  return table;
}

const ParameterTable& support_parameters() {
  static const ParameterTable table("support", "per-support overrides (0-based index), keys as in [supports]",
                                    support_keys(true), TableForm::optional_array);
  return table;
}

const ParameterTable& stitch_parameters() {
  static const ParameterTable table(
      "stitch", "stitch wires at every intermediate support (omit for none)",
      {optional_parameter("length_m", T::number, "18.0", "m", "centred on the support", true),
       optional_parameter("dropper_offsets_m", T::numbers, "[-6.7, 6.7]", "m",
                "droppers hanging from it, relative to the support; each must coincide with a dropper of the "
                "adjacent span")},
      TableForm::optional_table);
  return table;
}

const ParameterTable& wire_parameters(const std::string& wire) {
  static const std::map<std::string, ParameterTable> tables{
      {"contact", make_wire_table("contact", "REQUIRED: the contact wire", {"20000.0", "1.35", "1.5e7", "195.0"})},
      {"messenger",
       make_wire_table("messenger", "REQUIRED: the messenger wire", {"16000.0", "1.07", "1.164e7", "131.7"})},
      {"stitch", make_wire_table("stitch", "REQUIRED with [stitch]: the stitch wire", {"2800.0", "0.31", "3.5e6", "5.0"})}};
  const auto found = tables.find(wire);
  if (found == tables.end()) throw std::logic_error("wire_parameters: no wire " + wire);
  return found->second;
}

const ParameterTable& dropper_parameters() {
  static const ParameterTable table(
      "droppers", "every dropper",
      {parameter("stiffness_N_per_m", T::number, "1.0e5", "N/m",
           "k = EA/L of each dropper (EA = k × design length); or axial_stiffness_N"),
       optional_parameter("axial_stiffness_N", T::number, "2.0e5", "N", "EA of every dropper, instead of stiffness_N_per_m"),
       parameter("mass_per_length_kg_per_m", T::number, "0.117", "kg/m", "rho·A"),
       parameter("contact_clamp_mass_kg", T::number, "0.165", "kg", "clamp on the contact wire"),
       parameter("messenger_clamp_mass_kg", T::number, "0.195", "kg", "clamp on the messenger/stitch wire"),
       parameter("slack_stiffness_ratio", T::number, "0.0", "",
           "compressive stiffness / EA (0: slack droppers carry nothing)")});
  return table;
}

const ParameterTable& mesh_parameters() {
  static const ParameterTable table(
      "mesh", "the finite-element mesh",
      {commented_out(parameter("element_length_m", T::number, "0.25", "m",
                               "target element length on messenger and stitch wires; default 0.25, or run.band's")),
       commented_out(parameter("contact_element_length_m", T::number, "0.25", "m",
                               "target element length on the contact wire (in contact_fine_range_m, if given); "
                               "default 0.25, or run.band's")),
       bounded(optional_parameter("contact_fine_range_m", T::numbers, "[250.0, 790.0]", "m",
                                  "[x0, x1] from the first support: the contact wire takes contact_element_length_m "
                                  "only there and element_length_m elsewhere (default: the whole line); cover the "
                                  "analysis section with 60 m on either side (docs/validation.md §3.1)"),
               closed_bound(0.0, "0"), std::nullopt),
       parameter("contact_fine_around_analysis", T::boolean, "false", "",
                 "true: contact_fine_range_m is the analysis section ([analysis] spans or range_m) with 60 m on "
                 "either side, as far as the line reaches")});
  return table;
}

const ParameterTable& shape_parameters() {
  static const ParameterTable table(
      "shape", "shape finding",
      {bounded(parameter("force_tolerance", T::number, "1e-9", "", "equilibrium residual / largest tension"),
               open_bound(0.0, "0"), open_bound(1e-3, "1e-3")),
       bounded(parameter("max_iterations", T::integer, "40", "", "Newton iterations"), closed_bound(1.0, "1"),
               closed_bound(500.0, "500"), "must be in [1, 500]")});
  return table;
}

std::vector<const ParameterTable*> catenary_tables() {
  return {&catenary_root_parameters(), &layout_parameters(),         &span_parameters(),
          &supports_parameters(),      &support_parameters(),        &stitch_parameters(),
          &wire_parameters("contact"), &wire_parameters("messenger"), &wire_parameters("stitch"),
          &dropper_parameters(),       &mesh_parameters(),           &shape_parameters()};
}

std::set<std::string> catenary_dotted_keys() {
  std::set<std::string> keys;
  for (const ParameterTable* table : catenary_tables())
    if (table != &span_parameters() && table != &support_parameters()) keys.merge(table->dotted_keys());
  return keys;
}

}  // namespace ancat::io
