// `ancat damping FILE [--out DIR] [--set key=value]...`: the damping a run would simulate — the
// α(η), β(η) profiles, the per-element node values and the damping ratio ζ(f) implied at each
// measurement point (issue #6 item 4).

#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "ancat/core/atomic_file.hpp"
#include "ancat/core/version.hpp"
#include "ancat/damping/spatial_damping.hpp"
#include "ancat/io/catenary_config.hpp"
#include "ancat/io/json_output.hpp"
#include "ancat/io/run_config.hpp"
#include "ancat/mesh/catenary_mesh.hpp"
#include "command.hpp"

namespace ancat::app {

namespace {

/// ζ(f) = α/(4πf) + πβf (Rayleigh damping ratio at frequency f).
double damping_ratio(double alpha, double beta, double f) {
  return alpha / (4.0 * std::numbers::pi * f) + std::numbers::pi * beta * f;
}

int run_damping_command(const CommonOptions& options) {
  const io::ConfigDocument document = io::ConfigDocument::load(options.file, options.overrides);
  const io::CatenaryCase input = io::read_catenary_case(document);
  const io::DampingSpec spec = io::read_damping_spec(document, input.spec);
  const std::filesystem::path out = results_folder(options, "damping");
  std::vector<double> supports;
  for (std::size_t i = 0; i <= input.spec.spans.size(); ++i) supports.push_back(input.spec.support_x(i));
  damping::DampingProfile profile;
  profile.contact = profile.messenger = profile.stitch =
      damping::WireProfile::constant(spec.alpha_per_s, spec.beta_s);
  if (spec.model != "constant") {
    const auto model =
        std::dynamic_pointer_cast<const damping::SpatialDamping>(io::spatial_damping_model(spec, input.spec));
    profile = model->profile();
  }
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
  io::write_csv(out / "damping_profile.csv", header, rows);

  const mesh::CatenaryMesh catenary = mesh::discretize_catenary(input.spec);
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
  core::write_file_atomically(out / "damping_elements.csv", elements.str());

  // ζ(f) of each measurement point's mean α, β (or of the constant values).
  std::vector<std::string> ratio_header{"f_Hz"};
  std::vector<std::pair<double, double>> coefficients;
  if (spec.model != "constant") {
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
    core::write_file_atomically(out / "damping_points.csv", points.str());
  } else {
    ratio_header.push_back("constant");
    coefficients.emplace_back(spec.alpha_per_s, spec.beta_s);
  }
  std::vector<std::vector<double>> ratios;
  for (int i = 1; i <= 400; ++i) {
    const double f = 0.5 * i;
    std::vector<double> row{f};
    for (const auto& [alpha, beta] : coefficients) row.push_back(damping_ratio(alpha, beta, f));
    ratios.push_back(row);
  }
  io::write_csv(out / "damping_ratio.csv", ratio_header, ratios);

  fmt::print("ancat {} damping: {}, model {}{}\n", version_string, input.spec.name, spec.model,
             spec.model != "constant" ? fmt::format(" ({} points from {})", spec.measurements.points.size(),
                                                    spec.measurements.source)
                                      : "");
  fmt::print("  wire        alpha_min  alpha_max   beta_min   beta_max   (over eta in [0, 1])\n");
  for (damping::Wire wire : wires) {
    double a_min = 1e300, a_max = 0.0, b_min = 1e300, b_max = 0.0;
    for (int i = 0; i <= 200; ++i) {
      const assembly::NodeDamping d = profile.of(wire).at(i / 200.0);
      a_min = std::min(a_min, d.alpha);
      a_max = std::max(a_max, d.alpha);
      b_min = std::min(b_min, d.beta);
      b_max = std::max(b_max, d.beta);
    }
    fmt::print("  {:10s} {:10.5f} {:10.5f} {:10.3e} {:10.3e}\n", damping::to_string(wire), a_min, a_max,
               b_min, b_max);
  }
  fmt::print("results in {}/ (damping_profile.csv, damping_elements.csv, damping_ratio.csv{})\n",
             out.string(), spec.model != "constant" ? ", damping_points.csv" : "");
  return 0;
}

}  // namespace

Command add_damping_command(CLI::App& app) {
  auto options = std::make_shared<CommonOptions>();
  CLI::App* command = app.add_subcommand(
      "damping",
      "The damping a run simulates: alpha/beta profiles along the span (smoothing splines of the "
      "[damping] measurements), element node values and the damping ratio of each point");
  add_common_options(*command, *options, true);
  return {command, [options] { return run_damping_command(*options); }};
}

}  // namespace ancat::app
