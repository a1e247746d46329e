#pragma once
/// \file
/// From a catenary design to its initial configuration: mesh, DOF numbering, assembled system and
/// shape finding in one call (the first stage of every run).

#include "ancat/assembly/system.hpp"
#include "ancat/mesh/catenary_mesh.hpp"
#include "ancat/model/catenary_spec.hpp"
#include "ancat/statics/catenary_shape.hpp"
#include "ancat/statics/shape_finding.hpp"

namespace ancat::simulation {

/// A shape-found catenary: the system holds the found lengths, `shape.q` the configuration.
struct ShapedCatenary {
  mesh::CatenaryMesh catenary;          ///< mesh and bookkeeping (first-guess positions)
  assembly::System system;              ///< assembled model with the found parameters
  statics::ShapeResult shape;           ///< convergence and configuration
  statics::CatenaryShapeReport report;  ///< heights, tensions, droppers, spans
  double wall_time_s = 0.0;             ///< time of mesh + shape finding (s)
};

/// Meshes and shape-finds `spec` (validated). Check `shape.converged`.
ShapedCatenary shape_catenary(const model::CatenarySpec& spec, const statics::ShapeOptions& options);

}  // namespace ancat::simulation
