#include "ancat/io/wire_parameters.hpp"

#include <stdexcept>

namespace ancat::io {

namespace {

using T = ParameterType;

const std::vector<ParameterTable>& tables() {
  static const std::vector<ParameterTable> all{
      ParameterTable("wire", "the tensioned wire",
                     {parameter("span_length_m", T::number, "50.0", "m", "distance between the supports"),
                      parameter("tension_N", T::number, "15000.0", "N", "tensioning-device force"),
                      parameter("mass_per_length_kg_per_m", T::number, "1.07", "kg/m", "rho·A"),
                      parameter("axial_stiffness_N", T::number, "1.2e7", "N", "E·A"),
                      parameter("bending_stiffness_Nm2", T::number, "150.0", "N·m²", "E·I")}),
      ParameterTable("mesh", "the mesh",
                     {parameter("element_count", T::integer, "100", "", "ANCF elements along the span (even, >= 2)")}),
      ParameterTable("load", "an extra point force",
                     {parameter("force_N", T::number, "0.0", "N", "vertical point force, upward positive"),
                      optional_parameter("position_m", T::number, "25.0", "m",
                                         "where it acts, snapped to the nearest node; default: mid-span")}),
      ParameterTable("analysis", "loads", {parameter("gravity", T::boolean, "true", "", "apply standard gravity")}),
      ParameterTable("modal", "natural frequencies about the static state",
                     {parameter("mode_count", T::integer, "10", "", "number of frequencies")}),
      ParameterTable(
          "solver", "the Newton solver",
          {parameter("linear_solver", T::string, "\"automatic\"", "",
                     "automatic, banded_cholesky, banded_lu, sparse_ldlt or sparse_lu"),
           bounded(parameter("load_steps", T::integer, "1", "", "initial number of equal load increments"),
                   closed_bound(1.0, "1"), closed_bound(10000.0, "10000"), "must be in [1, 10000]"),
           bounded(parameter("relative_tolerance", T::number, "1e-9", "", "residual / largest load ending Newton"),
                   open_bound(0.0, "0"), open_bound(1e-2, "0.01")),
           bounded(parameter("max_iterations", T::integer, "30", "", "Newton iterations per load increment"),
                   closed_bound(1.0, "1"), closed_bound(1000.0, "1000"), "must be in [1, 1000]")})};
  return all;
}

}  // namespace

std::vector<const ParameterTable*> wire_static_tables() {
  std::vector<const ParameterTable*> out;
  for (const ParameterTable& table : tables()) out.push_back(&table);
  return out;
}

const ParameterTable& wire_static_parameters(const std::string& section) {
  for (const ParameterTable& table : tables())
    if (table.name() == section) return table;
  throw std::logic_error("wire_static_parameters: no section " + section);
}

std::string wire_static_reference() {
  std::string out;
  for (const ParameterTable& table : tables()) out += table.markdown();
  return out;
}

}  // namespace ancat::io
