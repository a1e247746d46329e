#include "ancat/simulation/shaped_catenary.hpp"

#include <chrono>

namespace ancat::simulation {

namespace {
assembly::System make_system(const mesh::CatenaryMesh& catenary) {
  return assembly::System(catenary.mesh, mesh::number_dofs_along_track(catenary.mesh));
}
}  // namespace

ShapedCatenary shape_catenary(const model::CatenarySpec& spec, const statics::ShapeOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  mesh::CatenaryMesh catenary = mesh::discretize_catenary(spec);
  assembly::System system = make_system(catenary);
  const statics::ShapeProblem problem = statics::catenary_shape_problem(catenary, spec);
  statics::ShapeResult shape = statics::find_shape(system, problem, system.initial_coordinates(), options);
  statics::CatenaryShapeReport report = statics::report_catenary_shape(system, catenary, spec, shape.q);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {std::move(catenary), std::move(system), std::move(shape), std::move(report), wall};
}

}  // namespace ancat::simulation
