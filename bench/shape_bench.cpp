// Figure of merit: wall time of shape finding (mesh, assembly, Newton on the augmented system)
// of the example lines, one core. Acceptance (issue #3): Gardermoen (1.012 km) under 5 s.

#include <string>

#include <benchmark/benchmark.h>

#include "ancat/io/catenary_config.hpp"
#include "ancat/simulation/shaped_catenary.hpp"

namespace {

void BM_ShapeFinding(benchmark::State& state, const std::string& file) {
  const ancat::io::CatenaryCase input = ancat::io::read_catenary_case(
      ancat::io::ConfigDocument::load(std::string(ANCAT_SOURCE_DIR) + "/examples/" + file));
  for (auto _ : state) {
    const ancat::simulation::ShapedCatenary shaped =
        ancat::simulation::shape_catenary(input.spec, input.shape);
    if (!shaped.shape.converged) state.SkipWithError(shaped.shape.message.c_str());
    state.counters["dof"] = static_cast<double>(shaped.system.dof_count());
    state.counters["unknowns"] = static_cast<double>(shaped.shape.unknowns.size());
    state.counters["iterations"] = shaped.shape.iterations;
  }
}
BENCHMARK_CAPTURE(BM_ShapeFinding, en50318_2002, std::string("en50318-2002.toml"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ShapeFinding, gardermoen_s25, std::string("gardermoen-s25.toml"))
    ->Unit(benchmark::kMillisecond);

}  // namespace
