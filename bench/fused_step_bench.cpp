// Would one sweep per step pay? (issue #14: "the step and the pieces of one sweep fused"; ADR 0006,
// ninth speed session: it does not.) A measurement, not the product's solver: the linear step of a
// Rayleigh-damped line (the 500 m two-wire benchmark line, about the seed case's moving DOFs) with
// Newmark's trapezoidal rule, worked in several ways (enum Way) with the same kernels of this file:
//   sequential: four loops a step — the residual pass (M·u + K·w, lower triangle by columns, the
//     predictor's blends computed on the fly), the forward and the backward substitution with the
//     envelope Cholesky factor L (A = L·Lᵀ), the state update; or the same with U (A = U·Uᵀ);
//   two sweeps: the forward substitution, then the backward one with the update, the next
//     predictor's blends and the next pass in the same descending loop;
//   fused: one loop a step. The steps alternate between A = L·Lᵀ and A = U·Uᵀ (U upper: the
//     envelope factor of the reversed matrix), so that a step's backward substitution runs in the
//     direction of the next step's forward one; at row i of a descending sweep the backward
//     substitution of step n gives x[i], the state of row i is updated, the next predictor's blends
//     of row i are formed, column i of the pass is added, and the forward substitution of step n + 1
//     advances at row i + B (B: how far the pass's columns reach), all in the same iteration; with or
//     without software prefetch, row by row or a block of rows at a time.
// Every way gives the sequential way's states to round-off (checked before timing). Per step the
// fused way streams the state and two right-hand sides once (≈ 10 vector streams instead of ≈ 16)
// and interleaves two independent substitution recurrences.

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "ancat/linalg/envelope_kernels.hpp"
#include "ancat/linalg/sparse_matrix.hpp"
#include "two_wire_line.hpp"

namespace ancat_fused_step_bench {
namespace {

using namespace ancat;

constexpr double kStep = 1e-4;          // Δt (s)
constexpr double kNewmarkBeta = 0.25;   // trapezoidal rule
constexpr double kNewmarkGamma = 0.5;
constexpr double kRayleighAlpha = 0.0125;  // 1/s
constexpr double kRayleighBeta = 1e-4;     // s
constexpr int kRing = 2048;             // ring buffer of the blends (≥ block + B + 1)

/// Envelope Cholesky factor of an SPD matrix given by its lower-triangle entries: row i holds
/// columns first[i]..i contiguously (George & Liu 1981, ch. 4).
struct EnvelopeFactor {
  std::vector<Index> first, start;  // start[i]: storage index of row i's column first[i]
  std::vector<double> values, inverse_diagonal;
  const double* row(Index i) const { return values.data() + start[static_cast<std::size_t>(i)]; }
};

/// The lower-triangle entries (row ≥ column) of a matrix, by rows: (column, value) pairs.
using LowerRows = std::vector<std::vector<std::pair<Index, double>>>;

EnvelopeFactor factorize(const LowerRows& lower) {
  const auto n = static_cast<Index>(lower.size());
  EnvelopeFactor f;
  f.first.resize(static_cast<std::size_t>(n));
  f.start.resize(static_cast<std::size_t>(n));
  Index size = 0;
  for (Index i = 0; i < n; ++i) {
    Index first = i;
    for (const auto& [col, value] : lower[static_cast<std::size_t>(i)]) first = std::min(first, col);
    f.first[static_cast<std::size_t>(i)] = first;
    f.start[static_cast<std::size_t>(i)] = size;
    size += i - first + 1;
  }
  f.values.assign(static_cast<std::size_t>(size), 0.0);
  f.inverse_diagonal.resize(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i)
    for (const auto& [col, value] : lower[static_cast<std::size_t>(i)])
      f.values[static_cast<std::size_t>(f.start[static_cast<std::size_t>(i)] + col - f.first[static_cast<std::size_t>(i)])] += value;
  for (Index i = 0; i < n; ++i) {
    const Index fi = f.first[static_cast<std::size_t>(i)];
    double* li = f.values.data() + f.start[static_cast<std::size_t>(i)];
    for (Index j = fi; j < i; ++j) {
      const Index fj = f.first[static_cast<std::size_t>(j)];
      const double* lj = f.values.data() + f.start[static_cast<std::size_t>(j)];
      const Index k0 = std::max(fi, fj);
      double s = li[j - fi];
      for (Index k = k0; k < j; ++k) s -= li[k - fi] * lj[k - fj];
      li[j - fi] = s * f.inverse_diagonal[static_cast<std::size_t>(j)];
    }
    double d = li[i - fi];
    for (Index k = fi; k < i; ++k) d -= li[k - fi] * li[k - fi];
    if (!(d > 0.0)) throw std::runtime_error("fused_step_bench: matrix not positive definite");
    li[i - fi] = std::sqrt(d);
    f.inverse_diagonal[static_cast<std::size_t>(i)] = 1.0 / li[i - fi];
  }
  for (Index i = 0; i < n; ++i) f.start[static_cast<std::size_t>(i)] -= f.first[static_cast<std::size_t>(i)];  // row(i)[k] = L(i, k)
  return f;
}

inline void axpy(double* __restrict y, const double* __restrict a, double x, Index n) {
  for (Index k = 0; k < n; ++k) y[k] -= a[k] * x;
}

/// The line's matrices and the two factors.
struct Line {
  Index n = 0;
  Index reach = 0;  // B: the largest row − column of a stored entry of M or K
  // Lower triangle of M and K on one pattern, by columns (descending pass) and by rows (ascending).
  std::vector<Index> col_start, col_row, row_start, row_col;
  std::vector<double> col_mk, row_mk;  // (m, k) pairs
  std::vector<double> load;            // f (N)
  EnvelopeFactor lower;                // A = L·Lᵀ
  EnvelopeFactor reversed;             // of P·A·P; U(i, j) = R(n−1−i, n−1−j)
};

Line& fused_line() {
  static Line l = [] {
    mesh::Mesh mesh = bench::two_wire_line(500.0, 0.1);
    mesh::DofMap dofs = mesh::number_dofs_along_track(mesh);
    assembly::System system(std::move(mesh), std::move(dofs));
    const VectorX q = system.initial_coordinates();
    linalg::SparseMatrix mass, stiffness = system.pattern();
    system.mass_matrix(mass);
    system.combined_matrix(q, 1.0, 0.0, stiffness);
    Line r;
    r.n = system.dof_count();
    const Index n = r.n;
    const double c_m = 1.0 / (kNewmarkBeta * kStep * kStep), c_c = kNewmarkGamma / (kNewmarkBeta * kStep);
    // A = K + c_c·C + c_m·M with C = α·M + β·K
    const double a_k = 1.0 + c_c * kRayleighBeta, a_m = c_m + c_c * kRayleighAlpha;
    std::vector<std::vector<std::pair<Index, std::pair<double, double>>>> by_col(static_cast<std::size_t>(n));
    auto add = [&](const linalg::SparseMatrix& m, bool is_mass) {
      for (Index col = 0; col < m.outerSize(); ++col)
        for (linalg::SparseMatrix::InnerIterator it(m, col); it; ++it) {
          if (it.row() < col) continue;
          auto& entries = by_col[static_cast<std::size_t>(col)];
          auto found = std::find_if(entries.begin(), entries.end(), [&](const auto& e) { return e.first == it.row(); });
          if (found == entries.end()) {
            entries.push_back({it.row(), {0.0, 0.0}});
            found = entries.end() - 1;
          }
          (is_mass ? found->second.first : found->second.second) += it.value();
        }
    };
    add(mass, true);
    add(stiffness, false);
    LowerRows lower(static_cast<std::size_t>(n)), reversed(static_cast<std::size_t>(n));
    std::vector<std::vector<std::pair<Index, std::pair<double, double>>>> by_row(static_cast<std::size_t>(n));
    r.col_start.push_back(0);
    for (Index col = 0; col < n; ++col) {
      auto& entries = by_col[static_cast<std::size_t>(col)];
      std::sort(entries.begin(), entries.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
      for (const auto& [row, mk] : entries) {
        r.col_row.push_back(row);
        r.col_mk.push_back(mk.first);
        r.col_mk.push_back(mk.second);
        by_row[static_cast<std::size_t>(row)].push_back({col, mk});
        r.reach = std::max(r.reach, row - col);
        const double value = a_k * mk.second + a_m * mk.first;
        lower[static_cast<std::size_t>(row)].push_back({col, value});
        reversed[static_cast<std::size_t>(n - 1 - col)].push_back({n - 1 - row, value});
      }
      r.col_start.push_back(static_cast<Index>(r.col_row.size()));
    }
    r.row_start.push_back(0);
    for (Index row = 0; row < n; ++row) {
      for (const auto& [col, mk] : by_row[static_cast<std::size_t>(row)]) {  // ascending columns
        r.row_col.push_back(col);
        r.row_mk.push_back(mk.first);
        r.row_mk.push_back(mk.second);
      }
      r.row_start.push_back(static_cast<Index>(r.row_col.size()));
    }
    if (r.reach + 1 > kRing) throw std::runtime_error("fused_step_bench: ring too short");
    r.lower = factorize(lower);
    r.reversed = factorize(reversed);
    r.load.resize(static_cast<std::size_t>(n));
    for (Index i = 0; i < n; ++i) r.load[static_cast<std::size_t>(i)] = 1e-3 * std::sin(0.001 * static_cast<double>(i));
    return r;
  }();
  return l;
}

/// A vector in the run's pool.
struct Array {
  double* p = nullptr;
  double& operator[](std::size_t i) { return p[i]; }
  double* data() { return p; }
  void swap(Array& other) { std::swap(p, other.p); }
};

/// The vectors of a run in one pool, each `kSpread` doubles beyond the last one's end, so that no
/// two of them start at the same address modulo 4 kB (as separate page-aligned allocations would:
/// measured, it makes no difference here).
struct Run {
  explicit Run(Index n) {
    const Index stride = n + kSpread;
    pool.assign(static_cast<std::size_t>(8 * stride), 0.0);
    Array* arrays[8] = {&d, &v, &a, &d1, &v1, &a1, &y, &y2};
    for (int k = 0; k < 8; ++k) arrays[k]->p = pool.data() + k * stride;
  }
  static constexpr Index kSpread = 72;  // 576 bytes: eight different offsets modulo 4 kB
  std::vector<double> pool;
  Array d, v, a;     // state at t_n
  Array d1, v1, a1;  // state at t_n+1 (the buffers swap each step)
  Array y, y2;       // right-hand sides (solved in place)
  double u_ring[kRing] = {}, w_ring[kRing] = {};
  static constexpr double h = kStep, c_qa = kStep * kStep * (0.5 - kNewmarkBeta), c_va = kStep * (1.0 - kNewmarkGamma),
                          c_q = kNewmarkBeta * kStep * kStep, c_v = kNewmarkGamma * kStep;
  /// The predictor's blends of row i from the state (d, v, a): u = a + α·v₁, w = d₁ + β·v₁.
  static void blends(double d, double v, double a, double& u, double& w) {
    const double d1 = (d + h * v + c_qa * a) + c_q * a;
    const double v1 = (v + c_va * a) + c_v * a;
    u = a + kRayleighAlpha * v1;
    w = d1 + kRayleighBeta * v1;
  }
  /// The corrected state of row i from x (the correction) and the state at t_n.
  static void update(double x, double d, double v, double a, double& d1, double& v1, double& a1) {
    const double base = d + h * v + c_qa * a;
    d1 = (base + c_q * a) - x;
    a1 = (d1 - base) * (1.0 / c_q);
    v1 = (v + c_va * a) + c_v * a1;
  }
  /// Row i of the step: the state at t_n+1 from the correction x, then the next predictor's blends
  /// into the ring.
  void advance(Index i, double x) {
    const auto s = static_cast<std::size_t>(i);
    update(x, d[s], v[s], a[s], d1[s], v1[s], a1[s]);
    blends(d1[s], v1[s], a1[s], u_ring[i & (kRing - 1)], w_ring[i & (kRing - 1)]);
  }
  void swap() {
    d.swap(d1);
    v.swap(v1);
    a.swap(a1);
  }
};

/// Column i of the descending pass into r: column i's lower entries, the blends of rows ≥ i in the ring.
inline void pass_column(const Line& l, Run& run, Index i, double* r) {
  const double ui = run.u_ring[i & (kRing - 1)], wi = run.w_ring[i & (kRing - 1)];
  const Index b = l.col_start[static_cast<std::size_t>(i)], e = l.col_start[static_cast<std::size_t>(i) + 1];
  const double* mk = l.col_mk.data() + 2 * b;
  double acc = -l.load[static_cast<std::size_t>(i)] + mk[0] * ui + mk[1] * wi;  // the diagonal first
  for (Index k = b + 1; k < e; ++k) {
    const Index row = l.col_row[static_cast<std::size_t>(k)];
    const double m = mk[2 * (k - b)], s = mk[2 * (k - b) + 1];
    r[row] += m * ui + s * wi;
    acc += m * run.u_ring[row & (kRing - 1)] + s * run.w_ring[row & (kRing - 1)];
  }
  r[i] = acc;  // the first write of r[i] in a descending sweep
}

/// Row i of the ascending pass: row i's lower entries, the blends of columns ≤ i in the ring.
inline void pass_row(const Line& l, Run& run, Index i, double* r) {
  const double ui = run.u_ring[i & (kRing - 1)], wi = run.w_ring[i & (kRing - 1)];
  const Index b = l.row_start[static_cast<std::size_t>(i)], e = l.row_start[static_cast<std::size_t>(i) + 1];
  const double* mk = l.row_mk.data() + 2 * b;
  double acc = -l.load[static_cast<std::size_t>(i)];
  for (Index k = b; k + 1 < e; ++k) {
    const Index col = l.row_col[static_cast<std::size_t>(k)];
    const double m = mk[2 * (k - b)], s = mk[2 * (k - b) + 1];
    r[col] += m * ui + s * wi;
    acc += m * run.u_ring[col & (kRing - 1)] + s * run.w_ring[col & (kRing - 1)];
  }
  const Index last = e - 1;  // the diagonal
  acc += mk[2 * (last - b)] * ui + mk[2 * (last - b) + 1] * wi;
  r[i] = acc;
}

/// Forward substitution of row i with L (ascending): y[i] from y[first..i−1].
inline void forward_lower(const EnvelopeFactor& f, double* y, Index i) {
  const Index fi = f.first[static_cast<std::size_t>(i)];
  y[i] = (y[i] - linalg::detail::envelope_dot(f.row(i) + fi, y + fi, i - fi)) * f.inverse_diagonal[static_cast<std::size_t>(i)];
}
/// Backward substitution of row i with Lᵀ (descending, axpy form).
inline void backward_lower(const EnvelopeFactor& f, double* y, Index i) {
  const Index fi = f.first[static_cast<std::size_t>(i)];
  const double x = y[i] * f.inverse_diagonal[static_cast<std::size_t>(i)];
  y[i] = x;
  axpy(y + fi, f.row(i) + fi, x, i - fi);
}
/// U with U(i, j) = R(n−1−i, n−1−j), R the envelope factor of the reversed matrix: row i of U is
/// row n−1−i of R, stored reversed (U(i, i), U(i, i+1), ...) so that both substitutions read it forward.
struct UpperFactor {
  std::vector<Index> last, start;  // row i holds U(i, i..last[i]); start[i]: storage of U(i, i)
  std::vector<double> values, inverse_diagonal;
};
UpperFactor upper_of(const EnvelopeFactor& r) {
  const auto n = static_cast<Index>(r.first.size());
  UpperFactor u;
  u.last.resize(static_cast<std::size_t>(n));
  u.start.resize(static_cast<std::size_t>(n));
  u.inverse_diagonal.resize(static_cast<std::size_t>(n));
  for (Index i = 0; i < n; ++i) {
    const Index ri = n - 1 - i, fr = r.first[static_cast<std::size_t>(ri)];
    u.last[static_cast<std::size_t>(i)] = n - 1 - fr;
    u.start[static_cast<std::size_t>(i)] = static_cast<Index>(u.values.size());
    for (Index k = ri; k >= fr; --k) u.values.push_back(r.row(ri)[k]);  // U(i, i), U(i, i+1), ...
    u.inverse_diagonal[static_cast<std::size_t>(i)] = r.inverse_diagonal[static_cast<std::size_t>(ri)];
  }
  return u;
}
/// Forward substitution of row i with U (descending): y[i] from y[i+1..last].
inline void forward_upper(const UpperFactor& u, double* y, Index i) {
  const double* row = u.values.data() + u.start[static_cast<std::size_t>(i)];
  const Index count = u.last[static_cast<std::size_t>(i)] - i;
  y[i] = (y[i] - linalg::detail::envelope_dot(row + 1, y + i + 1, count)) * u.inverse_diagonal[static_cast<std::size_t>(i)];
}
/// Backward substitution of row i with Uᵀ (ascending, axpy form).
inline void backward_upper(const UpperFactor& u, double* y, Index i) {
  const double* row = u.values.data() + u.start[static_cast<std::size_t>(i)];
  const Index count = u.last[static_cast<std::size_t>(i)] - i;
  const double x = y[i] * u.inverse_diagonal[static_cast<std::size_t>(i)];
  y[i] = x;
  axpy(y + i + 1, row + 1, x, count);
}

UpperFactor& upper() {
  static UpperFactor u = upper_of(fused_line().reversed);
  return u;
}

/// The step's right-hand side into r from the state at t_n: the predictor's blends and the pass,
/// descending.
void descending_pass(const Line& l, Run& run, double* r) {
  for (Index i = l.n - 1; i >= 0; --i) {
    const auto s = static_cast<std::size_t>(i);
    Run::blends(run.d[s], run.v[s], run.a[s], run.u_ring[i & (kRing - 1)], run.w_ring[i & (kRing - 1)]);
    pass_column(l, run, i, r);
  }
}

/// One step, four loops: pass (descending), forward, backward, update; with L·Lᵀ, or with U·Uᵀ
/// when `u` is given (forward descending, backward ascending).
void sequential_step(const Line& l, const UpperFactor* u, Run& run) {
  const Index n = l.n;
  double* r = run.y.data();
  descending_pass(l, run, r);
  if (u) {
    for (Index i = n - 1; i >= 0; --i) forward_upper(*u, r, i);
    for (Index i = 0; i < n; ++i) backward_upper(*u, r, i);
  } else {
    for (Index i = 0; i < n; ++i) forward_lower(l.lower, r, i);
    for (Index i = n - 1; i >= 0; --i) backward_lower(l.lower, r, i);
  }
  for (Index i = 0; i < n; ++i) {
    const auto s = static_cast<std::size_t>(i);
    Run::update(r[i], run.d[s], run.v[s], run.a[s], run.d1[s], run.v1[s], run.a1[s]);
  }
  run.swap();
}

/// Two sweeps a step, one factor: the forward substitution (ascending), then descending the backward
/// substitution, the update, the next predictor's blends and the next step's pass, row by row.
void two_sweep_steps(const Line& l, Run& run, int steps) {
  const Index n = l.n;
  double* y = run.y.data();
  double* y2 = run.y2.data();
  descending_pass(l, run, y);
  for (int step = 0; step < steps; ++step) {
    const bool last = step + 1 == steps;  // no next step: its pass is not made
    for (Index i = 0; i < n; ++i) forward_lower(l.lower, y, i);
    for (Index i = n - 1; i >= 0; --i) {
      backward_lower(l.lower, y, i);
      run.advance(i, y[i]);
      if (!last) pass_column(l, run, i, y2);
    }
    run.swap();
    std::swap(y, y2);
  }
}

/// The first step's right-hand side into y (ascending: the pass by rows) and its forward
/// substitution with L, `lag` rows behind.
void first_right_hand_side(const Line& l, Run& run, double* y) {
  const Index n = l.n, lag = l.reach;
  for (Index i = 0; i < n; ++i) {
    const auto s = static_cast<std::size_t>(i);
    Run::blends(run.d[s], run.v[s], run.a[s], run.u_ring[i & (kRing - 1)], run.w_ring[i & (kRing - 1)]);
    pass_row(l, run, i, y);
    if (i - lag >= 0) forward_lower(l.lower, y, i - lag);
  }
  for (Index m = std::max<Index>(0, n - lag); m < n; ++m) forward_lower(l.lower, y, m);
}

/// The last step (forward-solved with U): backward with Uᵀ, ascending, and the update.
void last_update(const Line& l, const UpperFactor& u, Run& run, double* y) {
  for (Index i = 0; i < l.n; ++i) {
    const auto s = static_cast<std::size_t>(i);
    backward_upper(u, y, i);
    Run::update(y[i], run.d[s], run.v[s], run.a[s], run.d1[s], run.v1[s], run.a1[s]);
  }
  run.swap();
}

constexpr Index kAhead = 24;  // rows ahead that the fused sweep prefetches

/// Prefetches [p, p + bytes) line by line.
inline void prefetch(const void* p, std::size_t bytes) {
  const char* c = static_cast<const char*>(p);
  for (std::size_t k = 0; k < bytes; k += 64) __builtin_prefetch(c + k);
}

/// Prefetches what a fused sweep reads at row j: the backward substitution's factor row, the
/// forward substitution's (`lag` rows behind in the sweep's direction), the pass's column (a
/// descending sweep) or row, the state.
void prefetch_row(const Line& l, const UpperFactor& u, Run& run, Index j, bool descending) {
  const Index n = l.n, lag = l.reach;
  auto lower_row = [&](Index i) {
    const Index fi = l.lower.first[static_cast<std::size_t>(i)];
    prefetch(l.lower.row(i) + fi, static_cast<std::size_t>(i - fi + 1) * 8);
  };
  auto upper_row = [&](Index i) {
    const auto k = static_cast<std::size_t>(i);
    prefetch(u.values.data() + u.start[k], 8 * static_cast<std::size_t>(u.last[k] - i + 1));
  };
  const auto k = static_cast<std::size_t>(j);
  if (descending) {
    lower_row(j);
    if (j + lag < n) upper_row(j + lag);
    prefetch(l.col_mk.data() + 2 * l.col_start[k], 16 * static_cast<std::size_t>(l.col_start[k + 1] - l.col_start[k]));
  } else {
    upper_row(j);
    if (j >= lag) lower_row(j - lag);
    prefetch(l.row_mk.data() + 2 * l.row_start[k], 16 * static_cast<std::size_t>(l.row_start[k + 1] - l.row_start[k]));
  }
  for (double* x : {run.d.data(), run.v.data(), run.a.data()}) __builtin_prefetch(x + j);
  for (double* x : {run.d1.data(), run.v1.data(), run.a1.data()}) __builtin_prefetch(x + j, 1);
  __builtin_prefetch(l.load.data() + j);
}

/// Descending fused sweep: backward Lᵀ of the step in y, update, pass into y2, forward U of y2
/// `lag` rows behind; row by row (block 0) or a block of rows at a time, each piece a loop of its own.
void descending_sweep(const Line& l, const UpperFactor& u, Run& run, double* y, double* y2, Index block,
                      bool prefetching) {
  const Index n = l.n, lag = l.reach;
  if (block == 0) {
    for (Index i = n - 1; i >= 0; --i) {
      if (prefetching && i >= kAhead) prefetch_row(l, u, run, i - kAhead, true);
      backward_lower(l.lower, y, i);
      run.advance(i, y[i]);
      pass_column(l, run, i, y2);
      if (i + lag < n) forward_upper(u, y2, i + lag);
    }
    for (Index m = std::min(n - 1, lag - 1); m >= 0; --m) forward_upper(u, y2, m);
    return;
  }
  Index next_forward = n - 1;  // the highest row not yet forward-solved
  for (Index hi = n - 1; hi >= 0; hi -= block) {
    const Index lo = std::max<Index>(0, hi - block + 1);
    for (Index i = hi; i >= lo; --i) backward_lower(l.lower, y, i);
    for (Index i = hi; i >= lo; --i) run.advance(i, y[i]);
    for (Index i = hi; i >= lo; --i) pass_column(l, run, i, y2);
    const Index complete = lo == 0 ? 0 : lo + lag;  // rows ≥ complete have their whole residual
    for (; next_forward >= complete; --next_forward) forward_upper(u, y2, next_forward);
  }
}

/// Ascending fused sweep: backward Uᵀ, update, pass by rows, forward L `lag` rows behind.
void ascending_sweep(const Line& l, const UpperFactor& u, Run& run, double* y, double* y2, Index block,
                     bool prefetching) {
  const Index n = l.n, lag = l.reach;
  if (block == 0) {
    for (Index i = 0; i < n; ++i) {
      if (prefetching && i + kAhead < n) prefetch_row(l, u, run, i + kAhead, false);
      backward_upper(u, y, i);
      run.advance(i, y[i]);
      pass_row(l, run, i, y2);
      if (i - lag >= 0) forward_lower(l.lower, y2, i - lag);
    }
    for (Index m = std::max<Index>(0, n - lag); m < n; ++m) forward_lower(l.lower, y2, m);
    return;
  }
  Index next_forward = 0;  // the lowest row not yet forward-solved
  for (Index lo = 0; lo < n; lo += block) {
    const Index hi = std::min(n - 1, lo + block - 1);
    for (Index i = lo; i <= hi; ++i) backward_upper(u, y, i);
    for (Index i = lo; i <= hi; ++i) run.advance(i, y[i]);
    for (Index i = lo; i <= hi; ++i) pass_row(l, run, i, y2);
    const Index complete = hi == n - 1 ? n - 1 : hi - lag;  // rows ≤ complete have their whole residual
    for (; next_forward <= complete; ++next_forward) forward_lower(l.lower, y2, next_forward);
  }
}

/// Fused: `steps` steps (even), the first one's pass and forward substitution in a sweep of their
/// own, then alternating descending (backward Lᵀ; pass; forward U) and ascending (backward Uᵀ; pass;
/// forward L) sweeps; the last step's backward substitution and update in a sweep of their own.
void fused_steps(const Line& l, const UpperFactor& u, Run& run, int steps, Index block, bool prefetching) {
  if (steps % 2 != 0) throw std::invalid_argument("fused_step_bench: the fused steps come in pairs (L, U)");
  if (block + l.reach + 1 > kRing) throw std::invalid_argument("fused_step_bench: block too long for the ring");
  double* y = run.y.data();
  double* y2 = run.y2.data();
  first_right_hand_side(l, run, y);
  for (int step = 1; step < steps; ++step) {
    if (step % 2 == 1)  // the step in y was forward-solved with L
      descending_sweep(l, u, run, y, y2, block, prefetching);
    else
      ascending_sweep(l, u, run, y, y2, block, prefetching);
    run.swap();
    std::swap(y, y2);
  }
  last_update(l, u, run, y);
}

constexpr int kSteps = 20;

/// The ways of working kSteps steps (the benchmark's first argument; the second is the block
/// length of `blocked`).
enum class Way { sequential, sequential_upper, two_sweeps, fused, fused_prefetching, blocked };

void work(Way way, const Line& l, const UpperFactor& u, Run& run, Index block) {
  switch (way) {
    case Way::sequential:
      for (int s = 0; s < kSteps; ++s) sequential_step(l, nullptr, run);
      break;
    case Way::sequential_upper:
      for (int s = 0; s < kSteps; ++s) sequential_step(l, &u, run);
      break;
    case Way::two_sweeps: two_sweep_steps(l, run, kSteps); break;
    case Way::fused: fused_steps(l, u, run, kSteps, 0, false); break;
    case Way::fused_prefetching: fused_steps(l, u, run, kSteps, 0, true); break;
    case Way::blocked: fused_steps(l, u, run, kSteps, block, false); break;
  }
}

std::string label(Way way, Index block) {
  switch (way) {
    case Way::sequential: return "sequential: four loops a step (L)";
    case Way::sequential_upper: return "sequential: four loops a step (U)";
    case Way::two_sweeps: return "two sweeps a step: forward; backward + update + pass";
    case Way::fused: return "fused: one sweep a step, L and U alternating";
    case Way::fused_prefetching: return "fused, software prefetch 24 rows ahead";
    case Way::blocked: return "fused by blocks of " + std::to_string(block) + " rows";
  }
  return "";
}

/// Largest difference of the state (positions, velocities, accelerations) after kSteps steps between
/// `way` and the sequential way, each relative to its largest entry on the coupled rows (the
/// supports' fixed DOFs are uncoupled rows, computed alike by every way, whose displacement under the
/// load is far larger than the line's in 2 ms).
double largest_difference(Way way, Index block) {
  const Line& l = fused_line();
  Run reference(l.n), run(l.n);
  work(Way::sequential, l, upper(), reference, 0);
  work(way, l, upper(), run, block);
  std::vector<char> coupled(static_cast<std::size_t>(l.n), 0);
  for (Index col = 0; col < l.n; ++col)
    for (Index k = l.col_start[static_cast<std::size_t>(col)] + 1; k < l.col_start[static_cast<std::size_t>(col) + 1]; ++k)
      coupled[static_cast<std::size_t>(col)] = coupled[static_cast<std::size_t>(l.col_row[static_cast<std::size_t>(k)])] = 1;
  double worst = 0.0;
  for (auto member : {&Run::d, &Run::v, &Run::a}) {
    double diff = 0.0, scale = 0.0;
    for (Index i = 0; i < l.n; ++i) {
      const auto s = static_cast<std::size_t>(i);
      diff = std::max(diff, std::abs((reference.*member)[s] - (run.*member)[s]));
      if (coupled[s]) scale = std::max(scale, std::abs((reference.*member)[s]));
    }
    if (!(scale > 0.0)) return std::numeric_limits<double>::quiet_NaN();
    worst = std::max(worst, diff / scale);
  }
  return worst;
}

void BM_LineStepSequentialOrFused(benchmark::State& state) {
  const Line& l = fused_line();
  const UpperFactor& u = upper();
  const auto way = static_cast<Way>(state.range(0));
  const Index block = state.range(1);
  const double difference = largest_difference(way, block);
  if (!(difference < 1e-11)) {
    state.SkipWithError("the steps do not match the sequential ones");
    return;
  }
  Run run(l.n);
  for (auto _ : state) {
    work(way, l, u, run, block);
    benchmark::DoNotOptimize(run.d.data());
  }
  state.counters["ms_per_step"] = benchmark::Counter(
      static_cast<double>(kSteps) * 1e-3, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["dof"] = static_cast<double>(l.n);
  state.counters["reach"] = static_cast<double>(l.reach);
  state.counters["difference"] = difference;
  state.counters["envelope_L"] = static_cast<double>(l.lower.values.size());
  state.counters["envelope_U"] = static_cast<double>(u.values.size());
  state.SetLabel(label(way, block));
}
BENCHMARK(BM_LineStepSequentialOrFused)
    ->Args({static_cast<int>(Way::sequential), 0})
    ->Args({static_cast<int>(Way::sequential_upper), 0})
    ->Args({static_cast<int>(Way::two_sweeps), 0})
    ->Args({static_cast<int>(Way::fused), 0})
    ->Args({static_cast<int>(Way::fused_prefetching), 0})
    ->Args({static_cast<int>(Way::blocked), 64})
    ->Args({static_cast<int>(Way::blocked), 1024})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ancat_fused_step_bench
