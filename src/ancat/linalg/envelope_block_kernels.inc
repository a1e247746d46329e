// The block kernels of envelope_block.hpp, included by envelope_block_baseline.cpp and
// envelope_block_avx2.cpp inside a namespace of their own (each is compiled for its instruction set).
// Four (or two) columns are one vector of GCC's vector extension: lane-wise IEEE operations, so
// every lane is rounded exactly as the scalar code rounds it.

// The vectors never cross a call boundary of another translation unit: no ABI concern.
#pragma GCC diagnostic ignored "-Wpsabi"
typedef double Lanes4 __attribute__((vector_size(32)));  // four right-hand sides
typedef double Lanes2 __attribute__((vector_size(16)));  // two right-hand sides

template <class L>
inline L load(const double* p) {
  L v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

template <class L>
inline void store(double* p, L v) {
  std::memcpy(p, &v, sizeof v);
}

/// out[r] = Σ_j a[j]·x[j·k + r] for r < W·V (W lanes of L), each r in envelope_dot's order (four
/// partial sums).
template <class L, int V, class T>
inline void dot_lanes(const T* __restrict a, const double* __restrict x, Index n, Index k, L* out) {
  constexpr int W = sizeof(L) / sizeof(double);
  L s0[V] = {}, s1[V] = {}, s2[V] = {}, s3[V] = {};
  Index j = 0;
  for (; j + 4 <= n; j += 4) {
    const double* x0 = x + j * k;
    for (int v = 0; v < V; ++v) {
      s0[v] += static_cast<double>(a[j]) * load<L>(x0 + W * v);
      s1[v] += static_cast<double>(a[j + 1]) * load<L>(x0 + k + W * v);
      s2[v] += static_cast<double>(a[j + 2]) * load<L>(x0 + 2 * k + W * v);
      s3[v] += static_cast<double>(a[j + 3]) * load<L>(x0 + 3 * k + W * v);
    }
  }
  for (; j < n; ++j)
    for (int v = 0; v < V; ++v) s0[v] += static_cast<double>(a[j]) * load<L>(x + j * k + W * v);
  for (int v = 0; v < V; ++v) out[v] = (s0[v] + s1[v]) + (s2[v] + s3[v]);
}

/// Columns [0, W·V) of the block at x (stride k), W the lanes of L.
template <class L, int V, class T>
void solve_lanes(const EnvelopeFactorOf<T>& f, double* __restrict x, Index k) {
  constexpr int W = sizeof(L) / sizeof(double);
  L dot[V];
  for (Index i = 0; i < f.n; ++i) {  // L·y = b (row by row; the last two terms last, as envelope_row_residual)
    const Index fi = f.first[i];
    const Index n = i - fi;
    const T* __restrict row = f.lower + f.start[i] + fi;
    double* xi = x + i * k;
    for (int v = 0; v < V; ++v) {
      L y = load<L>(xi + W * v);
      if (n == 1) y = y - static_cast<double>(row[0]) * load<L>(x + fi * k + W * v);
      store(xi + W * v, y);
    }
    if (n >= 2) {
      dot_lanes<L, V>(row, x + fi * k, n - 2, k, dot);
      for (int v = 0; v < V; ++v)
        store(xi + W * v, ((load<L>(xi + W * v) - dot[v]) - static_cast<double>(row[n - 2]) * load<L>(xi - 2 * k + W * v)) -
                              static_cast<double>(row[n - 1]) * load<L>(xi - k + W * v));
    }
    if (f.inverse_diagonal)
      for (int v = 0; v < V; ++v) store(xi + W * v, load<L>(xi + W * v) * f.inverse_diagonal[i]);
  }
  if (f.n == 0) return;
  // Lᵀ·x = y or U·x = y (column by column); the update of row i − 1 stays in registers for the
  // next column (the same operations in the same order, as in the single solves).
  L carried[V];
  for (int v = 0; v < V; ++v) carried[v] = load<L>(x + (f.n - 1) * k + W * v);
  for (Index i = f.n - 1; i >= 0; --i) {
    const Index fi = f.first[i];
    const T* __restrict column = (f.upper ? f.upper : f.lower) + f.start[i];
    L xi[V];
    for (int v = 0; v < V; ++v) {
      xi[v] = f.inverse_diagonal ? carried[v] * f.inverse_diagonal[i] : carried[v] / static_cast<double>(column[i]);
      store(x + i * k + W * v, xi[v]);
    }
    if (i == 0) break;
    for (Index j = fi; j < i - 1; ++j)
      for (int v = 0; v < V; ++v) {
        double* xj = x + j * k + W * v;
        store(xj, load<L>(xj) - static_cast<double>(column[j]) * xi[v]);
      }
    for (int v = 0; v < V; ++v) {
      const L below = load<L>(x + (i - 1) * k + W * v);
      carried[v] = fi < i ? below - static_cast<double>(column[i - 1]) * xi[v] : below;
    }
  }
}

/// All k columns, k a block_solve_width: chunks of eight, four and two.
template <class T>
inline void solve_chunks(const EnvelopeFactorOf<T>& f, double* x, Index k) {
  Index first = 0;
  for (; first + 8 <= k; first += 8) solve_lanes<Lanes4, 2>(f, x + first, k);
  for (; first + 4 <= k; first += 4) solve_lanes<Lanes4, 1>(f, x + first, k);
  for (; first + 2 <= k; first += 2) solve_lanes<Lanes2, 1>(f, x + first, k);
}

/// All k columns; other widths are padded with zero columns to block_solve_width(k) (a zero column
/// solves to zero and costs only arithmetic; the factor is read as often).
template <class T>
inline void solve_block(const EnvelopeFactorOf<T>& f, double* x, Index k) {
  const Index padded_k = block_solve_width(k);
  if (padded_k == k) return solve_chunks(f, x, k);
  thread_local std::vector<double> padded;
  padded.assign(static_cast<std::size_t>(f.n * padded_k), 0.0);
  for (Index i = 0; i < f.n; ++i)
    for (Index r = 0; r < k; ++r) padded[static_cast<std::size_t>(i * padded_k + r)] = x[i * k + r];
  solve_chunks(f, padded.data(), padded_k);
  for (Index i = 0; i < f.n; ++i)
    for (Index r = 0; r < k; ++r) x[i * k + r] = padded[static_cast<std::size_t>(i * padded_k + r)];
}
