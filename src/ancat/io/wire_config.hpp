#pragma once
/// \file
/// Reads the tensioned-wire static example (`ancat static`) from a configuration document.
/// Keys (all optional, SI units; defaults in model::WireSpec and statics options):
///   [wire]     span_length_m, tension_N, mass_per_length_kg_per_m, axial_stiffness_N,
///              bending_stiffness_Nm2
///   [mesh]     element_count
///   [load]     force_N (vertical, upward positive), position_m
///   [analysis] gravity (bool)
///   [modal]    mode_count
///   [solver]   linear_solver ("automatic", "banded_cholesky", "banded_lu", "sparse_ldlt",
///              "sparse_lu"), load_steps, relative_tolerance, max_iterations

#include "ancat/io/toml_config.hpp"
#include "ancat/model/wire_spec.hpp"
#include "ancat/statics/newton_solver.hpp"

namespace ancat::io {

/// Everything `ancat static` needs: the wire and the solver settings.
struct WireStaticCase {
  model::WireSpec spec;           ///< the structure
  statics::NewtonOptions newton;  ///< static solver settings
};

/// Reads and validates the case; throws core::ConfigError naming file, line and key.
WireStaticCase read_wire_static_case(const ConfigDocument& document);

/// The TOML text of the built-in example (examples/tensioned-wire.toml has the same content).
std::string_view default_wire_example();

}  // namespace ancat::io
