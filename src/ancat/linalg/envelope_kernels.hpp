#pragma once
/// \file
/// Inner loop shared by the envelope (skyline) factorisations.

#include <algorithm>
#include <vector>

#include "ancat/core/types.hpp"
#include "ancat/linalg/sparse_matrix.hpp"

namespace ancat::linalg::detail {

/// Σ a[k]·b[k] over k < n with four partial sums, so that the loop vectorises without
/// reassociation flags (the order of the sums is fixed: results do not depend on the build).
/// `a` may be a single-precision factor: each entry is widened, the sums are in double.
template <class A>
inline double envelope_dot(const A* a, const double* b, Index n) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  Index k = 0;
  for (; k + 4 <= n; k += 4) {
    s0 += static_cast<double>(a[k]) * b[k];
    s1 += static_cast<double>(a[k + 1]) * b[k + 1];
    s2 += static_cast<double>(a[k + 2]) * b[k + 2];
    s3 += static_cast<double>(a[k + 3]) * b[k + 3];
  }
  for (; k < n; ++k) s0 += static_cast<double>(a[k]) * b[k];
  return (s0 + s1) + (s2 + s3);
}

/// b − Σ_{k<n} a[k]·x[k] for one row of a forward substitution: the last two products (those of
/// the unknowns solved just before this row) are subtracted after the rest of the sum
/// (envelope_dot over the first n − 2), so the recurrence from row to row is a product and a
/// difference instead of the whole reduction tree (issue #14: the substitution was bound by that
/// latency). The block kernels (envelope_block_kernels.inc) sum in exactly this order.
template <class A>
inline double envelope_row_residual(const A* a, const double* x, double b, Index n) {
  if (n < 2) return n == 1 ? b - static_cast<double>(a[0]) * x[0] : b;
  return ((b - envelope_dot(a, x, n - 2)) - static_cast<double>(a[n - 2]) * x[n - 2]) -
         static_cast<double>(a[n - 1]) * x[n - 1];
}

/// Rounds a double-precision factor to single-precision storage (mixed-precision solves).
inline void round_to_single(const std::vector<double>& from, std::vector<float>& to) {
  to.resize(from.size());
  for (std::size_t i = 0; i < from.size(); ++i) to[i] = static_cast<float>(from[i]);
}

/// First column of each row of the envelope of the symmetrised pattern (row i and column i start
/// at the same index).
inline std::vector<Index> envelope_first(const SparseMatrix& matrix) {
  std::vector<Index> first(static_cast<std::size_t>(matrix.rows()));
  for (Index i = 0; i < matrix.rows(); ++i) first[static_cast<std::size_t>(i)] = i;
  const int* outer = matrix.outerIndexPtr();
  const int* inner = matrix.innerIndexPtr();
  for (Index col = 0; col < matrix.cols(); ++col)
    for (int k = outer[col]; k < outer[col + 1]; ++k) {
      const Index row = inner[k];
      const auto high = static_cast<std::size_t>(std::max(row, col));
      first[high] = std::min(first[high], std::min(row, col));
    }
  return first;
}

/// The largest i − first[i]: how far back any row of the envelope reaches.
inline Index envelope_widest(const std::vector<Index>& first) {
  Index widest = 0;
  for (std::size_t i = 0; i < first.size(); ++i) widest = std::max(widest, static_cast<Index>(i) - first[i]);
  return widest;
}

/// Offsets start[i] = (storage index of row i's first entry) − first[i]; returns the storage size.
inline Index envelope_offsets(const std::vector<Index>& first, std::vector<Index>& start) {
  start.resize(first.size());
  Index offset = 0;
  for (std::size_t i = 0; i < first.size(); ++i) {
    start[i] = offset - first[i];
    offset += static_cast<Index>(i) - first[i] + 1;
  }
  return offset;
}

}  // namespace ancat::linalg::detail
