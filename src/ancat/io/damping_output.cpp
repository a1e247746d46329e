#include "ancat/io/damping_output.hpp"

#include <sstream>

#include "ancat/core/atomic_file.hpp"
#include "ancat/damping/spatial_damping.hpp"
#include "ancat/io/json_output.hpp"
#include "ancat/mesh/catenary_mesh.hpp"

namespace ancat::io {

std::vector<std::pair<std::string, std::string>> damping_tables(const damping::DampingSpec& spec,
                                                                const model::CatenarySpec& catenary_spec,
                                                                const damping::DampingProfile& profile) {
  std::vector<std::pair<std::string, std::string>> tables;
  const bool measured = spec.kind != damping::DampingKind::constant;
  std::vector<double> supports;
  for (std::size_t i = 0; i <= catenary_spec.spans.size(); ++i) supports.push_back(catenary_spec.support_x(i));
  const damping::SpatialDamping spatial(profile, supports);
  const std::vector<damping::Wire> wires{damping::Wire::contact, damping::Wire::messenger,
                                         damping::Wire::stitch};

  std::vector<std::string> header{"eta"};
  for (damping::Wire wire : wires) {
    header.push_back("alpha_" + damping::to_string(wire));
    header.push_back("beta_" + damping::to_string(wire));
  }
  std::vector<std::vector<double>> rows;
  for (int i = 0; i <= 200; ++i) {
    const double eta = i / 200.0;
    std::vector<double> row{eta};
    for (damping::Wire wire : wires) {
      const assembly::NodeDamping d = profile.of(wire).at(eta);
      row.push_back(d.alpha);
      row.push_back(d.beta);
    }
    rows.push_back(row);
  }
  tables.emplace_back("damping_profile.csv", csv_text(header, rows));

  const mesh::CatenaryMesh catenary = mesh::discretize_catenary(catenary_spec);
  std::ostringstream elements;
  elements.precision(10);
  elements << "element,wire,x_a_m,x_b_m,alpha_a_per_s,beta_a_s,alpha_b_per_s,beta_b_s\n";
  for (std::size_t k = 0; k < catenary.mesh.beams.size(); ++k) {
    const auto& nodes = catenary.mesh.beams[k].nodes;
    const assembly::NodeDamping a = spatial.node_damping(catenary.mesh, nodes[0]);
    const assembly::NodeDamping b = spatial.node_damping(catenary.mesh, nodes[1]);
    elements << k << ',' << damping::to_string(damping::wire_of_node(catenary.mesh, nodes[0])) << ','
             << catenary.mesh.nodes[static_cast<std::size_t>(nodes[0])].position.x() << ','
             << catenary.mesh.nodes[static_cast<std::size_t>(nodes[1])].position.x() << ',' << a.alpha << ','
             << a.beta << ',' << b.alpha << ',' << b.beta << '\n';
  }
  tables.emplace_back("damping_elements.csv", elements.str());

  // ζ(f) of each measurement point's mean α, β (or of the constant values).
  std::vector<std::string> ratio_header{"f_Hz"};
  std::vector<std::pair<double, double>> coefficients;
  if (measured) {
    for (const damping::MeasurementPoint& p : spec.measurements.points) {
      ratio_header.push_back(damping::to_string(p.wire) + "_" + p.name);
      coefficients.emplace_back(p.alpha_moments().mean, p.beta_moments().mean);
    }
    // The points behind the profiles: moments, passages and the spline weights used.
    const auto weights = damping::spline_weights(spec.measurements, spec.spline_weights);
    std::ostringstream points;
    points.precision(10);
    points << "wire,point,eta,passages,alpha_mean_per_s,alpha_std_per_s,beta_mean_s,beta_std_s,"
              "alpha_weight,beta_weight\n";
    for (std::size_t i = 0; i < spec.measurements.points.size(); ++i) {
      const damping::MeasurementPoint& p = spec.measurements.points[i];
      const damping::MeanDeviation a = p.alpha_moments(), b = p.beta_moments();
      points << damping::to_string(p.wire) << ',' << p.name << ',' << p.eta << ',' << p.alpha.size() << ','
             << a.mean << ',' << a.deviation << ',' << b.mean << ',' << b.deviation << ',' << weights[i].first
             << ',' << weights[i].second << '\n';
    }
    tables.emplace_back("damping_points.csv", points.str());
  } else {
    ratio_header.push_back("constant");
    coefficients.emplace_back(spec.alpha_per_s, spec.beta_s);
  }
  std::vector<std::vector<double>> ratios;
  for (int i = 1; i <= 400; ++i) {
    const double f = 0.5 * i;
    std::vector<double> row{f};
    for (const auto& [alpha, beta] : coefficients) row.push_back(damping::rayleigh_damping_ratio(alpha, beta, f));
    ratios.push_back(row);
  }
  tables.emplace_back("damping_ratio.csv", csv_text(ratio_header, ratios));
  return tables;
}

void write_damping_tables(const std::filesystem::path& out, const damping::DampingSpec& spec,
                          const model::CatenarySpec& catenary_spec, const damping::DampingProfile& profile) {
  for (const auto& [name, text] : damping_tables(spec, catenary_spec, profile))
    core::write_file_atomically(out / name, text);
}

}  // namespace ancat::io
