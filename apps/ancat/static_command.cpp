#include "command.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "ancat/core/error.hpp"
#include "ancat/core/version.hpp"
#include "ancat/io/json_output.hpp"
#include "ancat/io/wire_config.hpp"
#include "ancat/mesh/wire_mesh.hpp"
#include "ancat/statics/modal_analysis.hpp"
#include "ancat/statics/newton_solver.hpp"

namespace ancat::app {

namespace {

/// f_n of a pinned tensioned Euler–Bernoulli beam without sag (Hz).
double tensioned_beam_frequency(const model::WireSpec& s, int n) {
  const double k = n * std::numbers::pi / s.span_length_m;
  return n / (2.0 * s.span_length_m) * std::sqrt(s.tension_N / s.mass_per_length_kg_per_m) *
         std::sqrt(1.0 + k * k * s.bending_stiffness_Nm2 / s.tension_N);
}

}  // namespace

int run_static_command(const CommonOptions& options);

Command add_static_command(CLI::App& app) {
  auto options = std::make_shared<CommonOptions>();
  CLI::App* command = app.add_subcommand(
      "static",
      "Static equilibrium and natural frequencies of a tensioned wire (the built-in example "
      "when FILE is omitted); writes summary.json and geometry.csv");
  add_common_options(*command, *options, false);
  return {command, [options] { return run_static_command(*options); }};
}

int run_static_command(const CommonOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const io::ConfigDocument document =
      options.file.empty() ? io::ConfigDocument::parse(io::default_wire_example(),
                                                       "<built-in tensioned-wire>", options.overrides)
                           : io::ConfigDocument::load(options.file, options.overrides);
  const io::WireStaticCase input = io::read_wire_static_case(document);
  const model::WireSpec& spec = input.spec;
  const std::filesystem::path out = results_folder(options, "tensioned-wire");

  mesh::Mesh mesh = mesh::discretize_wire(spec);
  mesh::DofMap dofs = mesh::number_dofs_along_track(mesh);
  const assembly::System system(std::move(mesh), std::move(dofs));
  const statics::StaticResult state =
      statics::solve_static(system, system.initial_coordinates(), input.newton);

  fmt::print("ancat {} static: tensioned wire {} m, {} N, {} elements, {} DOF\n", version_string,
             spec.span_length_m, spec.tension_N, spec.element_count, system.dof_count());
  fmt::print("static solve: {} (residual {:.2e} N, tolerance {:.2e} N, solver {})\n", state.message,
             state.residual_norm, state.tolerance, state.linear_solver);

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
  summary["static"] = {{"converged", state.converged},      {"message", state.message},
                       {"iterations", state.iterations},    {"load_increments", state.load_increments},
                       {"residual_N", state.residual_norm}, {"linear_solver", state.linear_solver}};
  if (!state.converged) {
    summary["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    io::write_json(out / "summary.json", summary);
    throw core::NumericalError(state.message);
  }

  const mesh::DofMap& map = system.dofs();
  const Index last = spec.element_count;
  const Index middle = last / 2;
  const double span = state.q(map.dof(last, 0)) - state.q(map.dof(0, 0));
  const double sag = -state.q(map.dof(middle, 2));
  const double parabola = (spec.gravity ? spec.mass_per_length_kg_per_m * standard_gravity : 0.0) * span *
                          span / (8.0 * spec.tension_N);
  double max_tension = 0.0;
  for (Index k = 0; k < static_cast<Index>(system.mesh().beams.size()); ++k) {
    const auto& beam = system.mesh().beams[static_cast<std::size_t>(k)].element;
    const auto e = system.beam_coordinates(k, state.q);
    max_tension = std::max({max_tension, beam.axial_force(e, 0.0), beam.axial_force(e, 1.0)});
  }
  fmt::print("mid-span sag        {:.6f} m   parabola w·L²/(8T) {:.6f} m\n", sag, parabola);
  fmt::print("largest wire force  {:.1f} N (design tension {:.1f} N)\n", max_tension, spec.tension_N);
  summary["results"] = {{"span_m", span},
                        {"midspan_sag_m", sag},
                        {"parabolic_sag_m", parabola},
                        {"max_axial_force_N", max_tension}};

  if (spec.mode_count > 0) {
    statics::ModalOptions modal_options;
    modal_options.mode_count = spec.mode_count;
    const statics::ModalResult modal = statics::modal_analysis(system, state.q, modal_options);
    if (!modal.converged) throw core::NumericalError(modal.message);
    fmt::print(
        "natural frequencies about the static state (reference: pinned tensioned beam without sag;\n"
        "lateral modes follow it, vertical symmetric modes differ by the sag effect)\n");
    fmt::print("  mode  ancat (Hz)  beam formula, n = mode pair (Hz)\n");
    nlohmann::json frequencies = nlohmann::json::array();
    for (Index k = 0; k < modal.frequencies_hz.size(); ++k) {
      const int n = static_cast<int>(k / 2) + 1;
      fmt::print("  {:4d}  {:10.4f}  {:10.4f}\n", k + 1, modal.frequencies_hz(k),
                 tensioned_beam_frequency(spec, n));
      frequencies.push_back(modal.frequencies_hz(k));
    }
    summary["results"]["frequencies_hz"] = frequencies;
  }

  std::vector<std::vector<double>> rows;
  for (Index node = 0; node <= last; ++node)
    rows.push_back({static_cast<double>(node), state.q(map.dof(node, 0)), state.q(map.dof(node, 1)),
                    state.q(map.dof(node, 2))});
  io::write_csv(out / "geometry.csv", {"node", "x_m", "y_m", "z_m"}, rows);
  summary["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  io::write_json(out / "summary.json", summary);
  fmt::print("results in {}/ (summary.json, geometry.csv), {:.3f} s\n", out.string(),
             summary["wall_time_s"].get<double>());
  return 0;
}

}  // namespace ancat::app
