#pragma once
/// \file
/// The local solve of the envelope solvers: x = A⁻¹·b for a b with few nonzeros, computed only
/// where x is significant. The inverse of a banded, mass-dominated matrix decays exponentially away
/// from the diagonal (Demko, Moss & Smith, Math. Comp. 43, 1984), so A⁻¹·e_j — the Woodbury
/// columns of the contact springs and slack droppers (ADR 0006) — is a few hundred significant
/// entries: the forward substitution starts at b's first nonzero and stops once the entries it
/// produces have stayed below drop·(their largest) for more rows than any row of the envelope
/// reaches back; the backward substitution starts there and stops alike below b's support. What
/// is left out is below drop of the largest entry, so the window agrees with the full solve to
/// that relative level (the full solve's far entries are no more accurate than that either).

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "ancat/linalg/envelope_block.hpp"
#include "ancat/linalg/envelope_kernels.hpp"
#include "ancat/linalg/linear_solver.hpp"

namespace ancat::linalg::detail {

/// x = A⁻¹·b with the envelope factor f (Cholesky: L by rows with inverse_diagonal; LU: unit L
/// by rows, U by columns), b given by its nonzeros; `widest` is the largest i − first[i]. False
/// (nothing solved) when an index of b lies outside the matrix.
template <class T>
bool envelope_local_solve(const EnvelopeFactorOf<T>& f, Index widest,
                          const std::vector<std::pair<Index, double>>& b, double drop, LocalSolution& out) {
  out.begin = 0;
  out.values.clear();
  for (const auto& entry : b)
    if (entry.first < 0 || entry.first >= f.n) return false;
  if (b.empty()) return true;
  thread_local std::vector<double> work;  // all zero between calls
  work.resize(static_cast<std::size_t>(f.n), 0.0);
  Index lo = f.n, hi = -1;
  for (const auto& [i, value] : b) {
    work[static_cast<std::size_t>(i)] += value;
    lo = std::min(lo, i);
    hi = std::max(hi, i);
  }
  const Index guard = 2 * widest + 8;  // quiet rows before the rest counts as zero
  double* x = work.data();
  // L·y = b from row lo on (the rows before are zero).
  double peak = 0.0;
  Index quiet = 0, end = lo;
  for (; end < f.n; ++end) {
    const Index i = end, fi = f.first[i];
    double y = envelope_row_residual(f.lower + f.start[i] + fi, x + fi, x[i], i - fi);
    if (f.inverse_diagonal) y *= f.inverse_diagonal[i];
    x[i] = y;
    peak = std::max(peak, std::abs(y));
    quiet = i > hi && std::abs(y) <= drop * peak ? quiet + 1 : 0;
    if (quiet >= guard) {
      ++end;
      break;
    }
  }
  // Lᵀ·x = y or U·x = y from row end − 1 down (the rows after are zero), as the full solve sums it.
  double carried = x[end - 1], peak_x = 0.0;
  Index begin = 0;
  quiet = 0;
  for (Index i = end - 1; i >= 0; --i) {
    const Index fi = f.first[i];
    const T* column = (f.upper ? f.upper : f.lower) + f.start[i];
    const double xi =
        f.inverse_diagonal ? carried * f.inverse_diagonal[i] : carried / static_cast<double>(column[i]);
    x[i] = xi;
    peak_x = std::max(peak_x, std::abs(xi));
    quiet = i < lo && std::abs(xi) <= drop * peak_x ? quiet + 1 : 0;
    if (quiet >= guard || i == 0) {
      begin = i;
      break;
    }
    for (Index k = fi; k < i - 1; ++k) x[k] -= static_cast<double>(column[k]) * xi;
    carried = fi < i ? x[i - 1] - static_cast<double>(column[i - 1]) * xi : x[i - 1];
  }
  out.begin = begin;
  out.values.assign(work.begin() + begin, work.begin() + end);
  // Back to zero: the window and the partial updates below it (at most `widest` rows).
  std::fill(work.begin() + std::max<Index>(0, begin - widest), work.begin() + end, 0.0);
  return true;
}

}  // namespace ancat::linalg::detail
