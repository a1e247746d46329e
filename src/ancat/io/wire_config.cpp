#include "ancat/io/wire_config.hpp"

#include "ancat/io/wire_parameters.hpp"

#include <set>

namespace ancat::io {

namespace {

linalg::SolverKind solver_kind(const ConfigDocument& document, const char* key) {
  const std::string name =
      wire_static_parameters("solver").string(document.root().section("solver"), "linear_solver");
  for (linalg::SolverKind kind :
       {linalg::SolverKind::automatic, linalg::SolverKind::banded_cholesky, linalg::SolverKind::banded_lu,
        linalg::SolverKind::sparse_ldlt, linalg::SolverKind::sparse_lu})
    if (linalg::to_string(kind) == name) return kind;
  document.fail(
      key, "unknown solver '" + name + "' (automatic, banded_cholesky, banded_lu, sparse_ldlt, sparse_lu)");
}

}  // namespace

WireStaticCase read_wire_static_case(const ConfigDocument& document) {
  std::set<std::string> known;
  for (const ParameterTable* table : wire_static_tables()) known.merge(table->dotted_keys());
  document.reject_unknown_keys(known);
  const auto keys = [](const char* section) -> const ParameterTable& { return wire_static_parameters(section); };
  const ConfigSection wire = document.root().section("wire"), load = document.root().section("load");
  WireStaticCase c;
  model::WireSpec& s = c.spec;
  s.span_length_m = keys("wire").number(wire, "span_length_m");
  s.tension_N = keys("wire").number(wire, "tension_N");
  s.mass_per_length_kg_per_m = keys("wire").number(wire, "mass_per_length_kg_per_m");
  s.axial_stiffness_N = keys("wire").number(wire, "axial_stiffness_N");
  s.bending_stiffness_Nm2 = keys("wire").number(wire, "bending_stiffness_Nm2");
  s.element_count = keys("mesh").integer(document.root().section("mesh"), "element_count");
  s.point_load_N = keys("load").number(load, "force_N");
  s.point_load_position_m = load.number("position_m", 0.5 * s.span_length_m);
  s.gravity = keys("analysis").boolean(document.root().section("analysis"), "gravity");
  s.mode_count = keys("modal").integer(document.root().section("modal"), "mode_count");
  for (const model::SpecProblem& problem : model::validate(s)) document.fail(problem.key, problem.reason);

  statics::NewtonOptions& n = c.newton;
  n.solver = solver_kind(document, "solver.linear_solver");
  const ConfigSection solver = document.root().section("solver");
  n.load_steps = keys("solver").integer(solver, "load_steps");
  n.relative_tolerance = keys("solver").number(solver, "relative_tolerance");
  n.max_iterations = keys("solver").integer(solver, "max_iterations");
  return c;
}

std::string_view default_wire_example() {
  return R"(# A 50 m tensioned wire under its own weight: the built-in static example of ancat.
# Compared with the parabolic sag w·L²/(8T) and the pinned tensioned-beam frequencies.

[wire]
span_length_m = 50.0             # distance between the supports (m)
tension_N = 15000.0              # tensioning-device force (N)
mass_per_length_kg_per_m = 1.07  # ρA (kg/m)
axial_stiffness_N = 1.2e7        # EA (N)
bending_stiffness_Nm2 = 150.0    # EI (N·m²)

[mesh]
element_count = 100              # ANCF elements along the span (even)

[load]
force_N = 0.0                    # extra vertical point force, upward positive (N)
position_m = 25.0                # where it acts (m), snapped to the nearest node

[analysis]
gravity = true

[modal]
mode_count = 10                  # natural frequencies about the static state

[solver]
linear_solver = "automatic"      # automatic, banded_cholesky, banded_lu, sparse_ldlt, sparse_lu
load_steps = 1
relative_tolerance = 1e-9
max_iterations = 30
)";
}

}  // namespace ancat::io
