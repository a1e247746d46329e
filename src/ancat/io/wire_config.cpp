#include "ancat/io/wire_config.hpp"

#include <set>

namespace ancat::io {

namespace {

linalg::SolverKind solver_kind(const ConfigDocument& document, const char* key) {
  const std::string name = document.string(key, "automatic");
  for (linalg::SolverKind kind :
       {linalg::SolverKind::automatic, linalg::SolverKind::banded_cholesky, linalg::SolverKind::banded_lu,
        linalg::SolverKind::sparse_ldlt, linalg::SolverKind::sparse_lu})
    if (linalg::to_string(kind) == name) return kind;
  document.fail(
      key, "unknown solver '" + name + "' (automatic, banded_cholesky, banded_lu, sparse_ldlt, sparse_lu)");
}

}  // namespace

WireStaticCase read_wire_static_case(const ConfigDocument& document) {
  document.reject_unknown_keys({"wire.span_length_m", "wire.tension_N", "wire.mass_per_length_kg_per_m",
                                "wire.axial_stiffness_N", "wire.bending_stiffness_Nm2", "mesh.element_count",
                                "load.force_N", "load.position_m", "analysis.gravity", "modal.mode_count",
                                "solver.linear_solver", "solver.load_steps", "solver.relative_tolerance",
                                "solver.max_iterations"});
  WireStaticCase c;
  model::WireSpec& s = c.spec;
  s.span_length_m = document.number("wire.span_length_m", s.span_length_m);
  s.tension_N = document.number("wire.tension_N", s.tension_N);
  s.mass_per_length_kg_per_m = document.number("wire.mass_per_length_kg_per_m", s.mass_per_length_kg_per_m);
  s.axial_stiffness_N = document.number("wire.axial_stiffness_N", s.axial_stiffness_N);
  s.bending_stiffness_Nm2 = document.number("wire.bending_stiffness_Nm2", s.bending_stiffness_Nm2);
  s.element_count = document.integer("mesh.element_count", s.element_count);
  s.point_load_N = document.number("load.force_N", s.point_load_N);
  s.point_load_position_m = document.number("load.position_m", 0.5 * s.span_length_m);
  s.gravity = document.boolean("analysis.gravity", s.gravity);
  s.mode_count = document.integer("modal.mode_count", s.mode_count);
  for (const model::SpecProblem& problem : model::validate(s)) document.fail(problem.key, problem.reason);

  statics::NewtonOptions& n = c.newton;
  n.solver = solver_kind(document, "solver.linear_solver");
  n.load_steps = document.integer("solver.load_steps", n.load_steps);
  if (n.load_steps < 1 || n.load_steps > 10000) document.fail("solver.load_steps", "must be in [1, 10000]");
  n.relative_tolerance = document.number("solver.relative_tolerance", n.relative_tolerance);
  if (!(n.relative_tolerance > 0.0 && n.relative_tolerance < 1e-2))
    document.fail("solver.relative_tolerance", "must be in (0, 0.01)");
  n.max_iterations = document.integer("solver.max_iterations", n.max_iterations);
  if (n.max_iterations < 1 || n.max_iterations > 1000)
    document.fail("solver.max_iterations", "must be in [1, 1000]");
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
