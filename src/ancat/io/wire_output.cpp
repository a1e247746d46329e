#include "ancat/io/wire_output.hpp"

#include "ancat/core/version.hpp"
#include "ancat/io/json_output.hpp"

namespace ancat::io {

nlohmann::json wire_summary(const ConfigDocument& document, const WireStaticCase& input,
                            const statics::WireAnalysis& a) {
  const model::WireSpec& spec = input.spec;
  nlohmann::json summary;
  summary["ancat_version"] = version_string;
  summary["command"] = "static";
  summary["input"] = document.source_name();
  summary["overrides"] = document.overrides();
  summary["settings"] = {{"span_length_m", spec.span_length_m},
                         {"tension_N", spec.tension_N},
                         {"mass_per_length_kg_per_m", spec.mass_per_length_kg_per_m},
                         {"axial_stiffness_N", spec.axial_stiffness_N},
                         {"bending_stiffness_Nm2", spec.bending_stiffness_Nm2},
                         {"element_count", spec.element_count},
                         {"gravity", spec.gravity},
                         {"point_load_N", spec.point_load_N},
                         {"point_load_position_m", spec.point_load_position_m},
                         {"linear_solver", std::string(linalg::to_string(input.newton.solver))}};
  const statics::StaticResult& state = a.state;
  summary["static"] = {{"converged", state.converged},      {"message", state.message},
                       {"iterations", state.iterations},    {"load_increments", state.load_increments},
                       {"residual_N", state.residual_norm}, {"linear_solver", state.linear_solver}};
  if (!state.converged) return summary;
  summary["results"] = {{"span_m", a.span_m},
                        {"midspan_sag_m", a.midspan_sag_m},
                        {"parabolic_sag_m", a.parabolic_sag_m},
                        {"max_axial_force_N", a.max_axial_force_N}};
  if (!a.frequencies_hz.empty()) summary["results"]["frequencies_hz"] = a.frequencies_hz;
  return summary;
}

void write_wire_geometry(const std::filesystem::path& path, const statics::WireAnalysis& a) {
  std::vector<std::vector<double>> rows;
  for (std::size_t node = 0; node < a.node_positions_m.size(); ++node)
    rows.push_back({static_cast<double>(node), a.node_positions_m[node][0], a.node_positions_m[node][1],
                    a.node_positions_m[node][2]});
  write_csv(path, {"node", "x_m", "y_m", "z_m"}, rows);
}

}  // namespace ancat::io
