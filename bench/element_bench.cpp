// Figure of merit: element evaluations per second (items_per_second), one core.

#include <benchmark/benchmark.h>

#include "ancat/elements/ancf_beam.hpp"
#include "ancat/elements/axial_bar.hpp"

namespace {

using ancat::Vec3;
using ancat::elements::AncfBeam;

AncfBeam::Vector bench_state() {
  AncfBeam::Vector e = AncfBeam::straight_configuration(Vec3(0, 0, 5.3), Vec3(1.0007, 0, 0), 0.1);
  e(2) += 1e-3;
  e(11) -= 2e-3;
  return e;
}

void BM_AncfBeamInternalForce(benchmark::State& state) {
  const AncfBeam beam({1.5e7, 195.0, 1.35}, 0.1);
  AncfBeam::Vector e = bench_state();
  for (auto _ : state) {
    benchmark::DoNotOptimize(beam.internal_force(e));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AncfBeamInternalForce);

void BM_AncfBeamForceAndTangent(benchmark::State& state) {
  const AncfBeam beam({1.5e7, 195.0, 1.35}, 0.1);
  AncfBeam::Vector e = bench_state();
  AncfBeam::Vector force;
  AncfBeam::Matrix stiffness;
  for (auto _ : state) {
    beam.internal_force_and_tangent(e, force, stiffness);
    benchmark::DoNotOptimize(stiffness.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AncfBeamForceAndTangent);

void BM_AncfBeamLengthDerivative(benchmark::State& state) {
  const AncfBeam beam({1.5e7, 195.0, 1.35}, 0.1);
  AncfBeam::Vector e = bench_state();
  for (auto _ : state) benchmark::DoNotOptimize(beam.internal_force_length_derivative(e));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AncfBeamLengthDerivative);

void BM_TensionOnlyCableForceAndTangent(benchmark::State& state) {
  const ancat::elements::TensionOnlyCable cable({1.3e5, 0.11}, 1.2);
  ancat::elements::AxialBar::Vector e;
  e << 0, 0, 5.3, 0.01, 0, 6.5012;
  for (auto _ : state) {
    benchmark::DoNotOptimize(cable.internal_force(e));
    benchmark::DoNotOptimize(cable.tangent(e));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TensionOnlyCableForceAndTangent);

}  // namespace
