#include "catenary_output.hpp"

#include <sstream>

#include <fmt/format.h>

#include "ancat/core/atomic_file.hpp"
#include "ancat/core/version.hpp"

namespace ancat::app {

nlohmann::json shape_summary(const io::ConfigDocument& document, const io::CatenaryCase& input,
                             const simulation::ShapedCatenary& shaped) {
  const statics::ShapeResult& shape = shaped.shape;
  const statics::CatenaryShapeReport& report = shaped.report;
  nlohmann::json spans = nlohmann::json::array();
  for (const statics::SpanResult& s : report.spans)
    spans.push_back({{"span", s.span},
                     {"length_m", s.length_m},
                     {"max_height_error_m", s.max_height_error_m},
                     {"messenger_midspan_sag_m", s.messenger_midspan_sag_m},
                     {"min_dropper_length_m", s.min_dropper_length_m},
                     {"max_dropper_length_m", s.max_dropper_length_m}});
  return {
      {"ancat_version", version_string},
      {"command", "shape"},
      {"input", document.source_name()},
      {"overrides", document.overrides()},
      {"name", input.spec.name},
      {"converged", shape.converged},
      {"message", shape.message},
      {"iterations", shape.iterations},
      {"residual_N", shape.force_residual},
      {"residual_tolerance_N", shape.force_tolerance},
      {"residual_rel", shape.force_residual / input.shape.reference_force},
      {"max_height_error_m", report.max_height_error_m},
      {"max_messenger_height_error_m", report.max_messenger_height_error_m},
      {"max_tension_error_rel", report.max_tension_error_rel},
      {"max_x_error_m", report.max_x_error_m},
      {"contact_weight_N", report.contact_weight_N},
      {"contact_support_N", report.contact_support_N},
      {"contact_horizontal_tension_N", {report.horizontal_tension_min_N, report.horizontal_tension_max_N}},
      {"dof", shaped.system.dof_count()},
      {"unknowns", shape.unknowns.size()},
      {"wall_time_s", shaped.wall_time_s},
      {"spans", spans}};
}

void write_dropper_table(const std::filesystem::path& path, const statics::CatenaryShapeReport& report) {
  std::ostringstream out;
  out << "span,index,x_m,unstrained_length_m,installed_length_m,force_N\n";
  for (const statics::DropperResult& d : report.droppers)
    out << fmt::format("{},{},{:.6f},{:.7f},{:.7f},{:.4f}\n", d.span, d.index, d.x_m, d.unstrained_length_m,
                       d.installed_length_m, d.force_N);
  core::write_file_atomically(path, out.str());
}

void write_geometry(const std::filesystem::path& path, const simulation::ShapedCatenary& shaped) {
  std::ostringstream out;
  out << "wire,node,x_m,y_m,z_m\n";
  const mesh::DofMap& dofs = shaped.system.dofs();
  const VectorX& q = shaped.shape.q;
  auto write = [&](const char* wire, const std::vector<Index>& nodes, std::size_t& counter) {
    for (Index node : nodes)
      out << fmt::format("{},{},{:.6f},{:.7f},{:.7f}\n", wire, counter++, q(dofs.dof(node, 0)),
                         q(dofs.dof(node, 1)), q(dofs.dof(node, 2)));
  };
  std::size_t contact = 0, messenger = 0, stitch = 0;
  write("contact", shaped.catenary.contact_nodes, contact);
  write("messenger", shaped.catenary.messenger_nodes, messenger);
  for (const mesh::StitchInMesh& s : shaped.catenary.stitches) write("stitch", s.nodes, stitch);
  core::write_file_atomically(path, out.str());
}

void print_shape_report(const io::CatenaryCase& input, const simulation::ShapedCatenary& shaped) {
  const statics::CatenaryShapeReport& r = shaped.report;
  fmt::print("shape finding: {} ({} DOF, {} unknowns, {:.2f} s)\n", shaped.shape.message,
             shaped.system.dof_count(), shaped.shape.unknowns.size(), shaped.wall_time_s);
  fmt::print("  equilibrium residual   {:.2e} N ({:.1e} of the tension)\n", shaped.shape.force_residual,
             shaped.shape.force_residual / input.shape.reference_force);
  fmt::print("  worst height error     {:.2e} m (contact wire at droppers and registrations)\n",
             r.max_height_error_m);
  fmt::print("  worst tension error    {:.2e} (tensioning devices, stitch wires)\n", r.max_tension_error_rel);
  fmt::print("  contact-wire weight    {:.1f} N carried by droppers + steady arms {:.1f} N\n",
             r.contact_weight_N, r.contact_support_N);
  fmt::print("  span  length_m  messenger_sag_m  dropper_length_m (min..max)\n");
  for (const statics::SpanResult& s : r.spans)
    fmt::print("  {:4d}  {:8.2f}  {:15.4f}  {:.4f} .. {:.4f}\n", s.span, s.length_m,
               s.messenger_midspan_sag_m, s.min_dropper_length_m, s.max_dropper_length_m);
}

}  // namespace ancat::app
