// The block kernels for AVX2, without FMA and with contraction off (set in CMakeLists.txt), so
// that every operation rounds as in the baseline build: the results are bitwise the same.
#include <algorithm>
#include <cstring>
#include <vector>

#include "ancat/linalg/envelope_block.hpp"
#include "ancat/linalg/linear_solver.hpp"

namespace ancat::linalg::detail::avx2 {
#include "ancat/linalg/envelope_block_kernels.inc"
}  // namespace ancat::linalg::detail::avx2

namespace ancat::linalg::detail {
void avx2_block_solve(const EnvelopeFactor& factor, double* x, Index k) { avx2::solve_block(factor, x, k); }
void avx2_block_solve(const EnvelopeFactorSingle& factor, double* x, Index k) { avx2::solve_block(factor, x, k); }
}  // namespace ancat::linalg::detail
