// The block kernels for the x86-64 baseline (or any other target).
#include <algorithm>
#include <cstring>
#include <vector>

#include "ancat/linalg/envelope_block.hpp"
#include "ancat/linalg/linear_solver.hpp"

namespace ancat::linalg::detail::baseline {
#include "ancat/linalg/envelope_block_kernels.inc"
}  // namespace ancat::linalg::detail::baseline

namespace ancat::linalg::detail {
void baseline_block_solve(const EnvelopeFactor& factor, double* x, Index k) { baseline::solve_block(factor, x, k); }
void baseline_block_solve(const EnvelopeFactorSingle& factor, double* x, Index k) { baseline::solve_block(factor, x, k); }
}  // namespace ancat::linalg::detail
