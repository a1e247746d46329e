#pragma once
/// \file
/// Sparse matrix type used by assembly and the solvers, and pattern helpers.

#include <Eigen/SparseCore>

#include "ancat/core/types.hpp"

namespace ancat::linalg {

/// Compressed-column sparse matrix (Eigen), the one global matrix format of ancat.
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// Half-bandwidths of a sparse pattern: lower = max(i − j), upper = max(j − i) over stored entries.
struct Bandwidth {
  Index lower = 0;  ///< subdiagonals
  Index upper = 0;  ///< superdiagonals
};

/// Half-bandwidths of the stored pattern of `matrix` (explicit zeros count as entries).
Bandwidth bandwidth_of(const SparseMatrix& matrix);

/// Largest |A − Aᵀ| entry divided by the largest |A| entry (0 for a symmetric matrix).
double relative_asymmetry(const SparseMatrix& matrix);

}  // namespace ancat::linalg
