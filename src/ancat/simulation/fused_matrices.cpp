#include "ancat/simulation/fused_matrices.hpp"

#include <stdexcept>

namespace ancat::simulation {

namespace {
bool is_symmetric(const linalg::SparseMatrix& matrix) {
  const linalg::SparseMatrix transposed = matrix.transpose();
  const linalg::SparseMatrix difference = matrix - transposed;
  if (difference.nonZeros() == 0) return true;
  const double scale = matrix.coeffs().cwiseAbs().maxCoeff();
  return difference.coeffs().cwiseAbs().maxCoeff() <= 1e-12 * scale;
}
}  // namespace

FusedMatrices::FusedMatrices(const linalg::SparseMatrix& mass, const linalg::SparseMatrix& damping,
                             const linalg::SparseMatrix* stiffness, bool allow_symmetric)
    : has_stiffness_(stiffness != nullptr), size_(mass.cols()) {
  if (damping.nonZeros() != mass.nonZeros() || (stiffness && stiffness->nonZeros() != mass.nonZeros()))
    throw std::logic_error("FusedMatrices: the matrices must share one pattern");
  symmetric_ = allow_symmetric && is_symmetric(mass) && is_symmetric(damping) &&
               (!stiffness || is_symmetric(*stiffness));
  const int* outer = mass.outerIndexPtr();
  const int* inner = mass.innerIndexPtr();
  const double* m = mass.valuePtr();
  const double* c = damping.valuePtr();
  const double* k = stiffness ? stiffness->valuePtr() : nullptr;
  diagonal_.assign(3 * static_cast<std::size_t>(size_), 0.0);
  outer_.assign(static_cast<std::size_t>(size_) + 1, 0);
  for (Index col = 0; col < size_; ++col) {
    for (int idx = outer[col]; idx < outer[col + 1]; ++idx) {
      const int row = inner[idx];
      const double entry[3] = {m[idx], c[idx], k ? k[idx] : 0.0};
      if (row == col) {
        for (int i = 0; i < 3; ++i)
          diagonal_[3 * static_cast<std::size_t>(col) + static_cast<std::size_t>(i)] = entry[i];
      } else if (!symmetric_ || row > col) {
        inner_.push_back(row);
        values_.insert(values_.end(), entry, entry + 3);
      }
    }
    outer_[static_cast<std::size_t>(col) + 1] = static_cast<int>(inner_.size());
  }
}

void FusedMatrices::multiply_add(const VectorX& a, const VectorX& v, const VectorX& d, VectorX& out) const {
  const double* pa = a.data();
  const double* pv = v.data();
  const double* pd = has_stiffness_ ? d.data() : nullptr;
  double* o = out.data();
  const double* dg = diagonal_.data();
  const double* val = values_.data();
  const int* row = inner_.data();
  for (Index col = 0; col < size_; ++col) {
    const double aj = pa[col], vj = pv[col], dj = pd ? pd[col] : 0.0;
    double sum = dg[3 * col] * aj + dg[3 * col + 1] * vj + dg[3 * col + 2] * dj;
    const int end = outer_[static_cast<std::size_t>(col) + 1];
    if (symmetric_) {
      for (int idx = outer_[static_cast<std::size_t>(col)]; idx < end; ++idx) {
        const int i = row[idx];
        const double* e = val + 3 * idx;
        o[i] += e[0] * aj + e[1] * vj + e[2] * dj;
        sum += e[0] * pa[i] + e[1] * pv[i] + (pd ? e[2] * pd[i] : 0.0);
      }
    } else {
      for (int idx = outer_[static_cast<std::size_t>(col)]; idx < end; ++idx) {
        const double* e = val + 3 * idx;
        o[row[idx]] += e[0] * aj + e[1] * vj + e[2] * dj;
      }
    }
    o[col] += sum;
  }
}

}  // namespace ancat::simulation
