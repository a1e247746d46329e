#pragma once
/// \file
/// Mesh of a single tensioned wire (model::WireSpec): ANCF elements along x, pinned at x = 0, the
/// far end free along x and loaded by the tension.

#include "ancat/mesh/mesh.hpp"
#include "ancat/model/wire_spec.hpp"

namespace ancat::mesh {

/// Stretch λ = l/L0 of a straight wire whose Green-strain axial force EA·½(λ²−1)·λ equals
/// `tension` (N) for axial stiffness `axial_stiffness` (N).
double stretch_for_tension(double tension, double axial_stiffness);

/// Builds the wire mesh: nodes at x_i = i·L/n on the straight, tensioned wire (so the initial
/// state is in equilibrium without gravity), element L0 = L/(n·λ), ρA per unstrained length λ·ρA.
Mesh discretize_wire(const model::WireSpec& spec);

/// Index of the node nearest to x (m) in a mesh made by discretize_wire().
Index wire_node_nearest(const model::WireSpec& spec, double x);

}  // namespace ancat::mesh
