#pragma once
/// \file
/// Block solves with an envelope factor: k right-hand sides held row-major (x[i·k + r]) in one pass
/// over the factor per kBlockWidth columns, each column summed in exactly the order of the single
/// solves (envelope_dot's four partial sums), so the results are bitwise theirs. The kernels are
/// built twice — for the x86-64 baseline and for AVX2 without FMA (contraction off, so every
/// product and sum is rounded as in the baseline) — and the AVX2 one is chosen at run time where
/// the processor has it: the block kernel is compute bound, the single solve memory bound.

#include <vector>

#include "ancat/core/types.hpp"

namespace ancat::linalg::detail {

/// An envelope factor as the block kernels read it (no ownership); T is the storage precision of
/// L and U (double, or float for mixed-precision solves: products and sums stay in double).
template <class T>
struct EnvelopeFactorOf {
  Index n = 0;                         ///< order
  const Index* first = nullptr;        ///< first column of row i
  const Index* start = nullptr;        ///< storage offset of row i minus first[i]
  const T* lower = nullptr;            ///< L by rows (Cholesky: with the diagonal; LU: unit diagonal)
  const T* upper = nullptr;            ///< U by columns (LU), null for Cholesky
  const double* inverse_diagonal = nullptr;  ///< 1 / L(i, i) (Cholesky), null for LU
};
/// A double-precision envelope factor.
using EnvelopeFactor = EnvelopeFactorOf<double>;
/// A single-precision envelope factor (mixed precision).
using EnvelopeFactorSingle = EnvelopeFactorOf<float>;

/// x ← A⁻¹·x for k interleaved columns with the Cholesky factor L·Lᵀ.
void cholesky_block_solve(const EnvelopeFactor& factor, double* x, Index k);
/// x ← A⁻¹·x for k interleaved columns with the LU factor (unit lower L, upper U).
void lu_block_solve(const EnvelopeFactor& factor, double* x, Index k);
/// The same with a single-precision factor (Cholesky or LU, as `factor.upper` says).
void envelope_block_solve(const EnvelopeFactorSingle& factor, double* x, Index k);

/// The instruction set the block kernels use here ("avx2" or "baseline").
const char* block_kernel_isa();

}  // namespace ancat::linalg::detail
