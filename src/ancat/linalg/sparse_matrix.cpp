#include "ancat/linalg/sparse_matrix.hpp"

#include <algorithm>
#include <cmath>

namespace ancat::linalg {

Bandwidth bandwidth_of(const SparseMatrix& matrix) {
  Bandwidth band;
  for (Index col = 0; col < matrix.outerSize(); ++col) {
    for (SparseMatrix::InnerIterator it(matrix, col); it; ++it) {
      const Index row = it.row();
      band.lower = std::max(band.lower, row - col);
      band.upper = std::max(band.upper, col - row);
    }
  }
  return band;
}

double relative_asymmetry(const SparseMatrix& matrix) {
  const SparseMatrix difference = matrix - SparseMatrix(matrix.transpose());
  double largest = 0.0;
  for (Index k = 0; k < matrix.nonZeros(); ++k) largest = std::max(largest, std::abs(matrix.valuePtr()[k]));
  double largest_difference = 0.0;
  for (Index k = 0; k < difference.nonZeros(); ++k)
    largest_difference = std::max(largest_difference, std::abs(difference.valuePtr()[k]));
  return largest > 0.0 ? largest_difference / largest : 0.0;
}

}  // namespace ancat::linalg
