#pragma once
/// \file
/// Benchmark model: a straight two-wire line (contact and messenger wire) of given length with
/// droppers every `dropper_spacing_m` and elastic messenger supports every 60 m; both wires
/// pre-tensioned. Numbered along the track. Not a catenary design (see the mesh module for that).

#include "ancat/assembly/system.hpp"

namespace ancat::bench {

/// Builds the line; 6 DOF per node, (length/element_length + 1) nodes per wire.
mesh::Mesh two_wire_line(double length_m, double element_length_m, double dropper_spacing_m = 6.0);

}  // namespace ancat::bench
