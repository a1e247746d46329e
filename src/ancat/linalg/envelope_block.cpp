#include "ancat/linalg/envelope_block.hpp"

namespace ancat::linalg::detail {

void baseline_block_solve(const EnvelopeFactor& factor, double* x, Index k);
void baseline_block_solve(const EnvelopeFactorSingle& factor, double* x, Index k);
#if ANCAT_HAVE_AVX2_KERNELS
void avx2_block_solve(const EnvelopeFactor& factor, double* x, Index k);
void avx2_block_solve(const EnvelopeFactorSingle& factor, double* x, Index k);
#endif

namespace {
bool use_avx2() {
#if ANCAT_HAVE_AVX2_KERNELS
  static const bool supported = __builtin_cpu_supports("avx2");
  return supported;
#else
  return false;
#endif
}

template <class T>
void block_solve(const EnvelopeFactorOf<T>& factor, double* x, Index k) {
#if ANCAT_HAVE_AVX2_KERNELS
  if (use_avx2()) return avx2_block_solve(factor, x, k);
#endif
  baseline_block_solve(factor, x, k);
}
}  // namespace

void cholesky_block_solve(const EnvelopeFactor& factor, double* x, Index k) { block_solve(factor, x, k); }

void lu_block_solve(const EnvelopeFactor& factor, double* x, Index k) { block_solve(factor, x, k); }

void envelope_block_solve(const EnvelopeFactorSingle& factor, double* x, Index k) { block_solve(factor, x, k); }

const char* block_kernel_isa() { return use_avx2() ? "avx2" : "baseline"; }

}  // namespace ancat::linalg::detail
