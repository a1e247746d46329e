// Figures of merit: assembly time and factorisation/solve time of the Newmark iteration matrix
// A = K + M/(β·Δt²) (β = 1/4, Δt = 1e-4 s) of a 1 km two-wire line with 0.1 m elements
// (≈ 120k DOF), one core; banded (LAPACK) against general sparse (Eigen) factorisations.

#include <algorithm>
#include <atomic>
#include <memory>
#include <thread>

#include <sched.h>

#include <benchmark/benchmark.h>

#include "ancat/linalg/banded_solvers.hpp"
#include "ancat/linalg/linear_solver.hpp"
#include "ancat/simulation/fused_matrices.hpp"
#include "two_wire_line.hpp"

namespace {

using namespace ancat;

assembly::System make_line_system() {
  mesh::Mesh mesh = bench::two_wire_line(1000.0, 0.1);
  mesh::DofMap dofs = mesh::number_dofs_along_track(mesh);
  return assembly::System(std::move(mesh), std::move(dofs));
}

struct LineFixture {
  LineFixture() : system(make_line_system()) {
    q = system.initial_coordinates();
    system.combined_matrix(q, 1.0, 1.0 / (0.25 * 1e-4 * 1e-4), matrix);
  }
  assembly::System system;
  VectorX q;
  linalg::SparseMatrix matrix;
};

LineFixture& line() {
  static LineFixture fixture;
  return fixture;
}

void BM_LineAssembleIterationMatrix(benchmark::State& state) {
  LineFixture& f = line();
  linalg::SparseMatrix matrix = f.system.pattern();
  for (auto _ : state) {
    f.system.combined_matrix(f.q, 1.0, 4e8, matrix);
    benchmark::DoNotOptimize(matrix.valuePtr());
  }
  state.counters["dof"] = static_cast<double>(f.system.dof_count());
  state.counters["nnz"] = static_cast<double>(matrix.nonZeros());
  state.counters["half_bandwidth"] = static_cast<double>(linalg::bandwidth_of(matrix).lower);
}
BENCHMARK(BM_LineAssembleIterationMatrix)->Unit(benchmark::kMillisecond);

void BM_LineResidual(benchmark::State& state) {
  LineFixture& f = line();
  VectorX residual;
  for (auto _ : state) {
    f.system.residual(f.q, 1.0, residual);
    benchmark::DoNotOptimize(residual.data());
  }
}
BENCHMARK(BM_LineResidual)->Unit(benchmark::kMillisecond);

// The linearised step residual's pass M·a + C·v + K·d: three Eigen products (arg 0), fused over
// all entries (1), fused over the lower triangle (2).
void BM_LineStepResidualPass(benchmark::State& state) {
  LineFixture& f = line();
  linalg::SparseMatrix mass, stiffness = f.system.pattern();
  f.system.mass_matrix(mass);
  f.system.combined_matrix(f.q, 1.0, 0.0, stiffness);
  const linalg::SparseMatrix damping = 0.0125 * mass + 1e-4 * stiffness;
  const Index n = f.system.dof_count();
  const VectorX a = VectorX::LinSpaced(n, -1.0, 1.0), v = VectorX::LinSpaced(n, 2.0, 0.5),
                d = VectorX::LinSpaced(n, 0.1, -0.3);
  VectorX out = VectorX::Zero(n);
  // 1: all entries, column panels; 2: lower triangle, the Rayleigh form (C = αM + βK here); 3: lower,
  // plain (M, C, K); 4: all entries, by columns (the kernel before the column panels).
  const bool lower = state.range(0) == 2 || state.range(0) == 3;
  simulation::FusedMatrices fused(mass, damping, &stiffness, lower, state.range(0) == 2);
  if (state.range(0) == 4) fused.use_panels(false);
  for (auto _ : state) {
    if (state.range(0) == 0) {
      out.noalias() = mass * a;
      out.noalias() += damping * v;
      out.noalias() += stiffness * d;
    } else {
      out.setZero();
      fused.multiply_add(a, v, d, out);
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.SetLabel(state.range(0) == 0        ? "three products"
                 : fused.rayleigh_form() ? "fused, lower, Rayleigh form"
                 : fused.symmetric()     ? "fused, lower"
                 : fused.panels()        ? "fused, all, column panels"
                                         : "fused, all, by columns");
}
BENCHMARK(BM_LineStepResidualPass)->Arg(0)->Arg(4)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);

linalg::MatrixSymmetry symmetry_of(linalg::SolverKind kind) {
  return (kind == linalg::SolverKind::banded_cholesky || kind == linalg::SolverKind::skyline_cholesky ||
          kind == linalg::SolverKind::sparse_ldlt)
             ? linalg::MatrixSymmetry::symmetric_positive_definite
             : linalg::MatrixSymmetry::general;
}

void BM_LineFactorize(benchmark::State& state) {
  const auto kind = static_cast<linalg::SolverKind>(state.range(0));
  LineFixture& f = line();
  auto solver = linalg::make_linear_solver(kind, symmetry_of(kind));
  solver->analyze(f.matrix);
  for (auto _ : state) {
    if (solver->factorize(f.matrix) != linalg::SolverStatus::success)
      state.SkipWithError("factorisation failed");
  }
  state.SetLabel(solver->name());
}
BENCHMARK(BM_LineFactorize)
    ->Arg(static_cast<int>(linalg::SolverKind::banded_cholesky))
    ->Arg(static_cast<int>(linalg::SolverKind::skyline_cholesky))
    ->Arg(static_cast<int>(linalg::SolverKind::banded_lu))
    ->Arg(static_cast<int>(linalg::SolverKind::sparse_ldlt))
    ->Arg(static_cast<int>(linalg::SolverKind::sparse_lu))
    ->Unit(benchmark::kMillisecond);

void BM_LineSolve(benchmark::State& state) {
  const auto kind = static_cast<linalg::SolverKind>(state.range(0));
  LineFixture& f = line();
  auto solver = linalg::make_linear_solver(kind, symmetry_of(kind));
  solver->analyze(f.matrix);
  solver->factorize(f.matrix);
  const VectorX rhs = VectorX::Ones(f.system.dof_count());
  VectorX x;
  for (auto _ : state) {
    solver->solve(rhs, x);
    benchmark::DoNotOptimize(x.data());
  }
  state.SetLabel(solver->name());
}
BENCHMARK(BM_LineSolve)
    ->Arg(static_cast<int>(linalg::SolverKind::banded_cholesky))
    ->Arg(static_cast<int>(linalg::SolverKind::skyline_cholesky))
    ->Arg(static_cast<int>(linalg::SolverKind::banded_lu))
    ->Arg(static_cast<int>(linalg::SolverKind::sparse_ldlt))
    ->Arg(static_cast<int>(linalg::SolverKind::sparse_lu))
    ->Unit(benchmark::kMillisecond);

// Batched runs (issue #14): k right-hand sides solved one by one (arg 1 = 0) or in one block pass
// (arg 1 = 1) over the envelope factor; the time is per right-hand side, so the two rows of one k
// compare directly (old figure: one by one; new figure: block).
void BM_LineSolveBlock(benchmark::State& state) {
  const auto kind = static_cast<linalg::SolverKind>(state.range(0));
  const bool block = state.range(1) == 1;
  const Index k = state.range(2);
  LineFixture& f = line();
  auto solver = linalg::make_linear_solver(kind, symmetry_of(kind));
  solver->analyze(f.matrix);
  solver->factorize(f.matrix);
  const Index n = f.system.dof_count();
  std::vector<VectorX> rhs(static_cast<std::size_t>(k), VectorX::Ones(n)), x(static_cast<std::size_t>(k));
  std::vector<double> interleaved(static_cast<std::size_t>(n * k), 1.0);
  for (auto _ : state) {
    // Both ways start from the same right-hand sides each time (the block solve works in place: its
    // own output again would decay as A⁻ⁱ·1 towards subnormal numbers); both pay for the refill.
    if (block) {
      std::fill(interleaved.begin(), interleaved.end(), 1.0);
      solver->solve_block(interleaved.data(), n, k);
      benchmark::DoNotOptimize(interleaved.data());
    } else {
      for (Index r = 0; r < k; ++r) {
        rhs[static_cast<std::size_t>(r)].setOnes();
        solver->solve(rhs[static_cast<std::size_t>(r)], x[static_cast<std::size_t>(r)]);
      }
      benchmark::DoNotOptimize(x.data());
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * k);
  state.counters["ms_per_rhs"] = benchmark::Counter(
      static_cast<double>(k) * static_cast<double>(state.iterations()) * 1e-3,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel(solver->name() + (block ? " block" : " one by one"));
}
BENCHMARK(BM_LineSolveBlock)
    ->ArgsProduct({{static_cast<int>(linalg::SolverKind::skyline_cholesky), static_cast<int>(linalg::SolverKind::skyline_lu)},
                   {0, 1},
                   {1, 2, 4, 5, 8}})
    ->Unit(benchmark::kMillisecond);

void BM_LineAnalyze(benchmark::State& state) {
  const auto kind = static_cast<linalg::SolverKind>(state.range(0));
  LineFixture& f = line();
  for (auto _ : state) {
    auto solver = linalg::make_linear_solver(kind, symmetry_of(kind));
    solver->analyze(f.matrix);
  }
}
BENCHMARK(BM_LineAnalyze)
    ->Arg(static_cast<int>(linalg::SolverKind::banded_cholesky))
    ->Arg(static_cast<int>(linalg::SolverKind::skyline_cholesky))
    ->Arg(static_cast<int>(linalg::SolverKind::sparse_ldlt))
    ->Arg(static_cast<int>(linalg::SolverKind::sparse_lu))
    ->Unit(benchmark::kMillisecond);

}  // namespace

// What a two-thread single run could gain on this machine at best (issue #14): the line split into
// two independent halves (a 500 m line each, about the seed case's 62 000 moving DOFs in all), each
// with its envelope Cholesky factor and Rayleigh-form residual pass, worked one after the other on
// one thread (arg 0 = 1) or concurrently on two (arg 0 = 2; a spinning worker, released and joined
// once per iteration like a step's barrier). arg 1: 0 the solve, 1 the pass, 2 both (a step's two
// big sweeps). A partitioned solve (two halves and a separator) adds its separator's work to this.
namespace {

struct HalfLine {
  HalfLine() : system([] {
    mesh::Mesh mesh = bench::two_wire_line(500.0, 0.1);
    mesh::DofMap dofs = mesh::number_dofs_along_track(mesh);
    return assembly::System(std::move(mesh), std::move(dofs));
  }()) {
    const VectorX q = system.initial_coordinates();
    linalg::SparseMatrix matrix;
    system.combined_matrix(q, 1.0, 1.0 / (0.25 * 1e-4 * 1e-4), matrix);
    solver = linalg::make_linear_solver(linalg::SolverKind::skyline_cholesky,
                                        linalg::MatrixSymmetry::symmetric_positive_definite);
    solver->analyze(matrix);
    solver->factorize(matrix);
    linalg::SparseMatrix mass, stiffness = system.pattern();
    system.mass_matrix(mass);
    system.combined_matrix(q, 1.0, 0.0, stiffness);
    fused = std::make_unique<simulation::FusedMatrices>(mass, 0.0125 * mass + 1e-4 * stiffness, &stiffness, true, true);
    const Index n = system.dof_count();
    rhs = VectorX::Ones(n);
    a = VectorX::LinSpaced(n, -1.0, 1.0);
    v = VectorX::LinSpaced(n, 2.0, 0.5);
    d = VectorX::LinSpaced(n, 0.1, -0.3);
    out = VectorX::Zero(n);
  }
  void work(int what) {
    if (what != 1) solver->solve(rhs, x);
    if (what != 0) {
      out.setZero();
      fused->multiply_add(a, v, d, out);
    }
  }
  assembly::System system;
  std::unique_ptr<linalg::LinearSolver> solver;
  std::unique_ptr<simulation::FusedMatrices> fused;
  VectorX rhs, x, a, v, d, out;
};

void BM_LineHalvesOnTwoThreads(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const int what = static_cast<int>(state.range(1));
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  if (threads == 2 && (::sched_getaffinity(0, sizeof allowed, &allowed) != 0 || CPU_COUNT(&allowed) < 2)) {
    // Two spinning threads on one core measure the scheduler (make bench pins the process to one).
    state.SkipWithError("needs two CPUs: run ancat_bench --benchmark_filter=HalvesOnTwo under taskset -c 0,1");
    return;
  }
  static HalfLine halves[2];
  std::atomic<long> released{0}, finished{0};
  std::atomic<bool> stop{false};
  std::thread worker;
  if (threads == 2)
    worker = std::thread([&] {
      for (long seen = 0;;) {
        long now;
        while ((now = released.load(std::memory_order_acquire)) == seen && !stop.load(std::memory_order_relaxed)) {
        }
        if (stop.load()) return;
        seen = now;
        halves[1].work(what);
        finished.store(seen, std::memory_order_release);
      }
    });
  long iteration = 0;
  for (auto _ : state) {
    if (threads == 2) {
      released.store(++iteration, std::memory_order_release);
      halves[0].work(what);
      while (finished.load(std::memory_order_acquire) != iteration) {
      }
    } else {
      halves[0].work(what);
      halves[1].work(what);
    }
    benchmark::DoNotOptimize(halves[0].x.data());
    benchmark::DoNotOptimize(halves[1].out.data());
  }
  if (worker.joinable()) {
    stop.store(true);
    worker.join();
  }
  state.SetLabel(std::string(what == 0 ? "solve" : what == 1 ? "pass" : "solve + pass") + ", " +
                 std::to_string(threads) + " thread(s), " + std::to_string(2 * halves[0].system.dof_count()) + " DOF");
}
BENCHMARK(BM_LineHalvesOnTwoThreads)->ArgsProduct({{1, 2}, {0, 1, 2}})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
