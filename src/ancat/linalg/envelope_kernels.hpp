#pragma once
/// \file
/// Inner loop shared by the envelope (skyline) factorisations.

#include "ancat/core/types.hpp"

namespace ancat::linalg::detail {

/// Σ a[k]·b[k] over k < n with four partial sums, so that the loop vectorises without
/// reassociation flags (the order of the sums is fixed: results do not depend on the build).
inline double envelope_dot(const double* a, const double* b, Index n) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  Index k = 0;
  for (; k + 4 <= n; k += 4) {
    s0 += a[k] * b[k];
    s1 += a[k + 1] * b[k + 1];
    s2 += a[k + 2] * b[k + 2];
    s3 += a[k + 3] * b[k + 3];
  }
  for (; k < n; ++k) s0 += a[k] * b[k];
  return (s0 + s1) + (s2 + s3);
}

}  // namespace ancat::linalg::detail
