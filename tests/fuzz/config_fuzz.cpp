// Fuzz harness: a catenary/run TOML file through the whole entry of `ancat run` — parse, catenary
// and run settings, damping, mesh and, for models under the size cap, shape finding (issue #15).

#include "ancat/io/catenary_config.hpp"
#include "ancat/io/run_config.hpp"
#include "ancat/io/toml_config.hpp"
#include "ancat/mesh/catenary_mesh.hpp"
#include "ancat/simulation/shaped_catenary.hpp"
#include "fuzz_support.hpp"

namespace {

constexpr std::size_t max_input_bytes = 64 * 1024;
constexpr double max_nodes = 600.0;  // shape finding of larger models takes more than a second

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ancat;
  if (size > max_input_bytes) return 0;
  return fuzz::guarded([&] {
    const io::ConfigDocument document = io::ConfigDocument::parse(
        fuzz::text_of(data, size), (fuzz::scratch_folder() / "input.toml").string());
    (void)document.values();
    const io::CatenaryCase input = io::read_catenary_case(document);
    const io::RunCase run = io::read_run_case(document, input.spec, 0.0);
    fuzz::require_finite(run.run.speed_kmh, "run.speed_kmh");
    fuzz::require_finite(run.run.time_step_s, "run.time_step_s");
    fuzz::require_finite(run.run.distance_m, "run.distance_m");
    const mesh::MeshSize bound = mesh::estimate_mesh_size(input.spec);
    if (bound.nodes > max_nodes) return;
    const mesh::CatenaryMesh mesh = mesh::discretize_catenary(input.spec);
    if (static_cast<double>(mesh.mesh.nodes.size()) > bound.nodes)
      fuzz::finding("estimate_mesh_size is no upper bound: " + std::to_string(mesh.mesh.nodes.size()) + " nodes > " +
                    std::to_string(bound.nodes));
    const simulation::ShapedCatenary shaped = simulation::shape_catenary(input.spec, input.shape);
    if (!shaped.shape.converged) return;
    for (Eigen::Index i = 0; i < shaped.shape.q.size(); ++i)
      fuzz::require_finite(shaped.shape.q[i], "the shape-found configuration");
  });
}
