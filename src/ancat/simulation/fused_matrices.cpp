#include "ancat/simulation/fused_matrices.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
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

/// The (m, c, k) of stored entry idx, in double.
struct Entry {
  double m[3];
  double operator[](int i) const { return m[i]; }
};
inline Entry entry(const double* values, int idx) {
  const double* e = values + 3 * idx;
  return {{e[0], e[1], e[2]}};
}
inline Entry entry(const FusedMatrices::MixedEntry* values, int idx) {
  const FusedMatrices::MixedEntry& e = values[idx];
  return {{static_cast<double>(e.m), static_cast<double>(e.c), e.k}};
}

/// Two doubles, one lane pair of a panel (GCC/Clang vector extension: SSE2 on x86-64).
using Lanes = double __attribute__((vector_size(16)));
inline Lanes load_lanes(const double* p) {
  Lanes lanes;
  std::memcpy(&lanes, p, sizeof lanes);
  return lanes;
}

/// The rows of one panel for K vector sets: o[r][row] += the two lanes' sum of
/// Σ_pairs ((m·a + c·v) + k·d), the pairs added lane-wise in order. Every set is evaluated by the
/// same expression, so a set's result does not depend on K (batched runs are bitwise the runs alone).
template <int Pairs, bool Stiffness, int K>
inline void panel_rows(const double* __restrict e, const int* rows, int count, const Lanes (*pa)[2],
                       const Lanes (*pv)[2], const Lanes (*pd)[2], double* const* o) {
  constexpr int pair_stride = Stiffness ? 6 : 4;
  Lanes a[K][2], v[K][2], d[K][2];  // local copies: no store to o can touch them (kept in registers)
  for (int r = 0; r < K; ++r)
    for (int p = 0; p < 2; ++p) {
      a[r][p] = pa[r][p];
      v[r][p] = pv[r][p];
      d[r][p] = pd[r][p];
    }
  for (int row = 0; row < count; ++row, e += Pairs * pair_stride) {
    const auto i = static_cast<std::size_t>(rows[row]);
    for (int r = 0; r < K; ++r) {
      Lanes acc = load_lanes(e) * a[r][0] + load_lanes(e + 2) * v[r][0];
      if constexpr (Stiffness) acc = acc + load_lanes(e + 4) * d[r][0];
      if constexpr (Pairs == 2) {
        const double* f = e + pair_stride;
        Lanes t = load_lanes(f) * a[r][1] + load_lanes(f + 2) * v[r][1];
        if constexpr (Stiffness) t = t + load_lanes(f + 4) * d[r][1];
        acc = acc + t;
      }
      o[r][i] += acc[0] + acc[1];
    }
  }
}

/// panel_rows under mixed precision (with K): each lane pair's M and C widened from float, then
/// the same expression in the same order.
template <int Pairs, int K, class Pair>
inline void mixed_panel_rows(const Pair* __restrict e, const int* rows, int count, const Lanes (*pa)[2],
                             const Lanes (*pv)[2], const Lanes (*pd)[2], double* const* o) {
  const auto widened = [](const float* f) { return Lanes{static_cast<double>(f[0]), static_cast<double>(f[1])}; };
  Lanes a[K][2], v[K][2], d[K][2];
  for (int r = 0; r < K; ++r)
    for (int p = 0; p < 2; ++p) {
      a[r][p] = pa[r][p];
      v[r][p] = pv[r][p];
      d[r][p] = pd[r][p];
    }
  for (int row = 0; row < count; ++row, e += Pairs) {
    const auto i = static_cast<std::size_t>(rows[row]);
    const Lanes m0 = widened(e[0].m), c0 = widened(e[0].c), k0 = load_lanes(e[0].k);
    for (int r = 0; r < K; ++r) {
      Lanes acc = m0 * a[r][0] + c0 * v[r][0];
      acc = acc + k0 * d[r][0];
      if constexpr (Pairs == 2) {
        Lanes t = widened(e[1].m) * a[r][1] + widened(e[1].c) * v[r][1];
        t = t + load_lanes(e[1].k) * d[r][1];
        acc = acc + t;
      }
      o[r][i] += acc[0] + acc[1];
    }
  }
}

}  // namespace

FusedMatrices::FusedMatrices(const linalg::SparseMatrix& mass, const linalg::SparseMatrix& damping,
                             const linalg::SparseMatrix* stiffness, bool allow_symmetric, bool allow_rayleigh_form)
    : has_stiffness_(stiffness != nullptr), size_(mass.cols()) {
  if (damping.nonZeros() != mass.nonZeros() || (stiffness && stiffness->nonZeros() != mass.nonZeros()))
    throw std::logic_error("FusedMatrices: the matrices must share one pattern");
  const bool mass_and_stiffness_symmetric = is_symmetric(mass) && (!stiffness || is_symmetric(*stiffness));
  symmetric_ = allow_symmetric && mass_and_stiffness_symmetric && is_symmetric(damping);
  rayleigh_ = allow_symmetric && allow_rayleigh_form && stiffness && mass_and_stiffness_symmetric &&
              fit_rayleigh_form(mass, damping, *stiffness);
  lower_ = symmetric_ || rayleigh_;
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
      } else if (!lower_ || row > col) {
        inner_.push_back(row);
        if (rayleigh_) {
          values_.push_back(entry[0]);
          values_.push_back(entry[2]);
        } else if (lower_) {  // all entries: the column panels take the values (below)
          values_.insert(values_.end(), entry, entry + 3);
        }
      }
    }
    outer_[static_cast<std::size_t>(col) + 1] = static_cast<int>(inner_.size());
    if (outer[col + 1] > outer[col]) columns_.push_back(static_cast<int>(col));
  }
  for (std::size_t first = 0; first < columns_.size(); first += kBlockColumns) {
    const std::size_t last = std::min(first + kBlockColumns, columns_.size());
    int end = columns_[last - 1] + 1;
    if (lower_)  // the lower triangle's entries also read the vectors at their rows
      for (std::size_t n = first; n < last; ++n) {
        const auto col = static_cast<std::size_t>(columns_[n]);
        for (int idx = outer_[col]; idx < outer_[col + 1]; ++idx) end = std::max(end, inner_[static_cast<std::size_t>(idx)] + 1);
      }
    block_end_.push_back(end);
  }
  build_panels(&mass, &damping, stiffness);  // straight from the matrices: no second copy of the values
}

void FusedMatrices::use_panels(bool panels) {
  panels_off_ = !panels;
  if (panels)
    build_panels();
  else
    release_panels();
}

void FusedMatrices::release_panels() {
  if (!panels_.empty() && single_ && mixed_values_.empty()) {  // the rounded off-diagonal entries back
    mixed_values_.resize(inner_.size());
    for (const Panel& panel : panels_) {
      const int* rows = panel_rows_.data() + panel.row_begin;
      const int* rows_end = panel_rows_.data() + panel.row_end;
      for (int member = 0; member < panel.width; ++member) {
        const auto col = static_cast<std::size_t>(columns_[static_cast<std::size_t>(panel.slot + member)]);
        const int lane = member % 2;
        for (int idx = outer_[col]; idx < outer_[col + 1]; ++idx) {
          const auto position = static_cast<std::size_t>(std::lower_bound(rows, rows_end, inner_[static_cast<std::size_t>(idx)]) - rows);
          const MixedPair& e = panel_mixed_[panel.value_begin + position * static_cast<std::size_t>(panel.pairs) +
                                            static_cast<std::size_t>(member / 2)];
          mixed_values_[static_cast<std::size_t>(idx)] = {e.m[lane], e.c[lane], e.k[lane]};
        }
      }
    }
  }
  if (!panels_.empty() && !single_ && values_.empty()) {  // the (m, c, k) by columns back from the panels
    const std::size_t pair_stride = has_stiffness_ ? 6 : 4;
    values_.assign(3 * inner_.size(), 0.0);
    for (const Panel& panel : panels_) {
      const int* rows = panel_rows_.data() + panel.row_begin;
      const int* rows_end = panel_rows_.data() + panel.row_end;
      const std::size_t row_stride = static_cast<std::size_t>(panel.pairs) * pair_stride;
      for (int member = 0; member < panel.width; ++member) {
        const auto col = static_cast<std::size_t>(columns_[static_cast<std::size_t>(panel.slot + member)]);
        const std::size_t lane = static_cast<std::size_t>(member / 2) * pair_stride + static_cast<std::size_t>(member % 2);
        for (int idx = outer_[col]; idx < outer_[col + 1]; ++idx) {
          const auto position = static_cast<std::size_t>(std::lower_bound(rows, rows_end, inner_[static_cast<std::size_t>(idx)]) - rows);
          const double* e = panel_values_.data() + panel.value_begin + position * row_stride + lane;
          double* value = values_.data() + 3 * static_cast<std::size_t>(idx);
          value[0] = e[0];
          value[1] = e[2];
          value[2] = has_stiffness_ ? e[4] : 0.0;
        }
      }
    }
  }
  std::vector<Panel>().swap(panels_);
  std::vector<int>().swap(panel_rows_);
  std::vector<double>().swap(panel_values_);
  std::vector<MixedPair>().swap(panel_mixed_);
  std::vector<std::size_t>().swap(panel_block_);
  std::vector<int>().swap(panel_block_end_);
}

void FusedMatrices::build_panels(const linalg::SparseMatrix* mass, const linalg::SparseMatrix* damping,
                                 const linalg::SparseMatrix* stiffness) {
  release_panels();
  // Panels for all entries only: on the lower triangle (the Rayleigh form included) they measured
  // no faster than the pass by columns (ADR 0006). Under mixed precision, with K only (linearised).
  if (lower_ || columns_.empty() || (single_ && !has_stiffness_)) return;
  const int pair_stride = has_stiffness_ ? 6 : 4;
  const auto full_rows = [&](int col, std::vector<int>& out) {  // the diagonal and the stored rows
    out.assign(1, col);
    out.insert(out.end(), inner_.begin() + outer_[static_cast<std::size_t>(col)],
               inner_.begin() + outer_[static_cast<std::size_t>(col) + 1]);
    std::sort(out.begin(), out.end());
  };
  std::vector<int> position(static_cast<std::size_t>(size_), -1);
  std::vector<int> rows, next, merged;
  for (std::size_t slot = 0; slot < columns_.size();) {
    full_rows(columns_[slot], rows);
    std::size_t largest = rows.size();
    int width = 1;
    // Up to four consecutive columns whose rows together are at most 1.25 × the largest column's
    // (a node's DOFs; a dropper's few rows on a node's position columns ride along as zeros).
    for (; width < 4 && slot + static_cast<std::size_t>(width) < columns_.size(); ++width) {
      full_rows(columns_[slot + static_cast<std::size_t>(width)], next);
      merged.clear();
      std::set_union(rows.begin(), rows.end(), next.begin(), next.end(), std::back_inserter(merged));
      const std::size_t widest = std::max(largest, next.size());
      if (4 * merged.size() > 5 * widest) break;
      rows.swap(merged);
      largest = widest;
    }
    Panel panel;
    panel.slot = static_cast<int>(slot);
    panel.width = width;
    panel.pairs = (width + 1) / 2;
    panel.row_begin = static_cast<int>(panel_rows_.size());
    panel.row_end = panel.row_begin + static_cast<int>(rows.size());
    panel.value_begin = single_ ? panel_mixed_.size() : panel_values_.size();
    const std::size_t row_stride = static_cast<std::size_t>(panel.pairs * pair_stride);
    panel_rows_.insert(panel_rows_.end(), rows.begin(), rows.end());
    if (single_)
      panel_mixed_.resize(panel_mixed_.size() + rows.size() * static_cast<std::size_t>(panel.pairs), MixedPair{});
    else
      panel_values_.resize(panel_values_.size() + rows.size() * row_stride, 0.0);
    for (std::size_t r = 0; r < rows.size(); ++r) position[static_cast<std::size_t>(rows[r])] = static_cast<int>(r);
    for (int member = 0; member < width; ++member) {
      const int col = columns_[slot + static_cast<std::size_t>(member)];
      const std::size_t lane = static_cast<std::size_t>((member / 2) * pair_stride + member % 2);
      const auto put_rounded = [&](int row, float m, float c, double k) {  // one lane of a mixed pair
        MixedPair& e = panel_mixed_[panel.value_begin +
                                    static_cast<std::size_t>(position[static_cast<std::size_t>(row)]) *
                                        static_cast<std::size_t>(panel.pairs) +
                                    static_cast<std::size_t>(member / 2)];
        e.m[member % 2] = m;
        e.c[member % 2] = c;
        e.k[member % 2] = k;
      };
      if (single_) {  // the diagonal rounded here, the other entries as mixed_values_ holds them
        const double* diagonal = diagonal_.data() + 3 * static_cast<std::size_t>(col);
        put_rounded(col, static_cast<float>(diagonal[0]), static_cast<float>(diagonal[1]), diagonal[2]);
        for (int idx = outer_[static_cast<std::size_t>(col)]; idx < outer_[static_cast<std::size_t>(col) + 1]; ++idx) {
          const MixedEntry& e = mixed_values_[static_cast<std::size_t>(idx)];
          put_rounded(inner_[static_cast<std::size_t>(idx)], e.m, e.c, e.k);
        }
        continue;
      }
      const auto put = [&](int row, const double* mck) {  // lanes (m, m), (c, c)[, (k, k)]
        double* e = panel_values_.data() + panel.value_begin +
                    static_cast<std::size_t>(position[static_cast<std::size_t>(row)]) * row_stride + lane;
        e[0] = mck[0];
        e[2] = mck[1];
        if (has_stiffness_) e[4] = mck[2];
      };
      if (mass) {  // the matrices as given (diagonal included)
        for (int idx = mass->outerIndexPtr()[col]; idx < mass->outerIndexPtr()[col + 1]; ++idx) {
          const double mck[3] = {mass->valuePtr()[idx], damping->valuePtr()[idx],
                                 stiffness ? stiffness->valuePtr()[idx] : 0.0};
          put(mass->innerIndexPtr()[idx], mck);
        }
        continue;
      }
      put(col, diagonal_.data() + 3 * static_cast<std::size_t>(col));
      for (int idx = outer_[static_cast<std::size_t>(col)]; idx < outer_[static_cast<std::size_t>(col) + 1]; ++idx)
        put(inner_[static_cast<std::size_t>(idx)], values_.data() + 3 * static_cast<std::size_t>(idx));
    }
    for (const int row : rows) position[static_cast<std::size_t>(row)] = -1;
    panels_.push_back(panel);
    slot += static_cast<std::size_t>(width);
  }
  // Blocks of whole panels, about kBlockColumns columns each (the predicted pass's buffer), and
  // 1 + the last vector entry each reads (its last column).
  panel_block_.push_back(0);
  std::size_t columns = 0;
  int block_end = 0;
  for (std::size_t p = 0; p < panels_.size(); ++p) {
    const Panel& panel = panels_[p];
    columns += static_cast<std::size_t>(panel.width);
    block_end = std::max(block_end, columns_[static_cast<std::size_t>(panel.slot + panel.width - 1)] + 1);
    if (columns >= kBlockColumns || p + 1 == panels_.size()) {
      panel_block_.push_back(p + 1);
      panel_block_end_.push_back(block_end);
      columns = 0;
      block_end = 0;
    }
  }
  // The panels hold every value (release_panels restores them).
  if (single_)
    std::vector<MixedEntry>().swap(mixed_values_);
  else
    std::vector<double>().swap(values_);
}

template <int K>
void FusedMatrices::multiply_add_panels(std::size_t first, std::size_t last, const double* const* pa,
                                        const double* const* pv, const double* const* pd, Index offset,
                                        double* const* o) const {
  Lanes a[K][2], v[K][2], d[K][2];
  for (std::size_t p = first; p < last; ++p) {
    const Panel& panel = panels_[p];
    for (int r = 0; r < K; ++r) {
      double sa[4], sv[4], sd[4];  // the panel's columns' entries; 0 in the lanes past its width
      for (int lane = 0; lane < 4; ++lane) {
        const bool inside = lane < panel.width;
        const Index j = inside ? columns_[static_cast<std::size_t>(panel.slot + lane)] - offset : 0;
        sa[lane] = inside ? pa[r][j] : 0.0;
        sv[lane] = inside ? pv[r][j] : 0.0;
        sd[lane] = inside && pd[r] ? pd[r][j] : 0.0;
      }
      for (int pair = 0; pair < 2; ++pair) {
        a[r][pair] = Lanes{sa[2 * pair], sa[2 * pair + 1]};
        v[r][pair] = Lanes{sv[2 * pair], sv[2 * pair + 1]};
        d[r][pair] = Lanes{sd[2 * pair], sd[2 * pair + 1]};
      }
    }
    const int* rows = panel_rows_.data() + panel.row_begin;
    const int count = panel.row_end - panel.row_begin;
    if (single_) {  // with K (build_panels)
      const MixedPair* pairs = panel_mixed_.data() + panel.value_begin;
      if (panel.pairs == 2)
        mixed_panel_rows<2, K>(pairs, rows, count, a, v, d, o);
      else
        mixed_panel_rows<1, K>(pairs, rows, count, a, v, d, o);
      continue;
    }
    const double* e = panel_values_.data() + panel.value_begin;
    if (has_stiffness_) {
      if (panel.pairs == 2)
        panel_rows<2, true, K>(e, rows, count, a, v, d, o);
      else
        panel_rows<1, true, K>(e, rows, count, a, v, d, o);
    } else {
      if (panel.pairs == 2)
        panel_rows<2, false, K>(e, rows, count, a, v, d, o);
      else
        panel_rows<1, false, K>(e, rows, count, a, v, d, o);
    }
  }
}

bool FusedMatrices::fit_rayleigh_form(const linalg::SparseMatrix& mass, const linalg::SparseMatrix& damping,
                                      const linalg::SparseMatrix& stiffness) {
  const Index n = mass.cols();
  const int* outer = mass.outerIndexPtr();
  const int* inner = mass.innerIndexPtr();
  for (Index col = 0; col <= n; ++col)
    if (stiffness.outerIndexPtr()[col] != outer[col] || damping.outerIndexPtr()[col] != outer[col]) return false;
  for (Index k = 0; k < mass.nonZeros(); ++k)
    if (stiffness.innerIndexPtr()[k] != inner[k] || damping.innerIndexPtr()[k] != inner[k]) return false;
  const double* m = mass.valuePtr();
  const double* c = damping.valuePtr();
  const double* k = stiffness.valuePtr();
  const auto count = static_cast<std::size_t>(mass.nonZeros());
  // α, β: the medians of the least-squares fits of each column of C by the columns of M and K (scaled
  // to unit size) — a few columns that do not fit (the droppers') move neither.
  std::vector<double> alphas, betas;
  for (Index col = 0; col < n; ++col) {
    double sx = 0.0, sy = 0.0, sz = 0.0;
    for (int idx = outer[col]; idx < outer[col + 1]; ++idx) {
      sx = std::max(sx, std::abs(m[idx]));
      sy = std::max(sy, std::abs(k[idx]));
      sz = std::max(sz, std::abs(c[idx]));
    }
    if (sx == 0.0 || sy == 0.0 || sz == 0.0) continue;
    double gxx = 0.0, gxy = 0.0, gyy = 0.0, bx = 0.0, by = 0.0;
    for (int idx = outer[col]; idx < outer[col + 1]; ++idx) {
      const double x = m[idx] / sx, y = k[idx] / sy, z = c[idx] / sz;
      gxx += x * x;
      gxy += x * y;
      gyy += y * y;
      bx += x * z;
      by += y * z;
    }
    const double det = gxx * gyy - gxy * gxy;
    if (!(det > 1e-9 * gxx * gyy)) continue;  // M and K (nearly) proportional here: α, β not separable
    alphas.push_back((bx * gyy - by * gxy) / det * sz / sx);
    betas.push_back((gxx * by - gxy * bx) / det * sz / sy);
  }
  if (alphas.empty()) return false;
  const auto median = [](std::vector<double>& x) {
    const auto mid = x.begin() + static_cast<std::ptrdiff_t>(x.size() / 2);
    std::nth_element(x.begin(), mid, x.end());
    return *mid;
  };
  alpha_ = median(alphas);
  beta_ = median(betas);
  // E: the entries that α·M + β·K misses by more than 1e-12 of the largest |C| of their row.
  std::vector<double> row_scale(static_cast<std::size_t>(n), 0.0);
  for (std::size_t i = 0; i < count; ++i)
    row_scale[static_cast<std::size_t>(inner[i])] = std::max(row_scale[static_cast<std::size_t>(inner[i])], std::abs(c[i]));
  for (Index col = 0; col < n; ++col) {
    for (int idx = outer[col]; idx < outer[col + 1]; ++idx) {
      const auto r = static_cast<std::size_t>(inner[idx]);
      const double miss = c[idx] - (alpha_ * m[idx] + beta_ * k[idx]);
      if (std::abs(miss) > 1e-12 * row_scale[r]) {
        extra_column_.push_back(static_cast<int>(col));
        extra_row_.push_back(inner[idx]);
        extra_values_.push_back(miss);
      }
    }
  }
  extra_column_.push_back(static_cast<int>(n));  // a sentinel: no column reaches it
  // Worth it only when nearly every entry fits (spatial damping, say, keeps the plain pass).
  if (extra_values_.size() * 20 > count) {
    alpha_ = beta_ = 0.0;
    std::vector<int>().swap(extra_column_);
    std::vector<int>().swap(extra_row_);
    std::vector<double>().swap(extra_values_);
    return false;
  }
  return true;
}

void FusedMatrices::use_single_precision(bool single) {
  if (single && rayleigh_)
    throw std::logic_error("FusedMatrices: mixed precision needs the plain form (allow_rayleigh_form = false)");
  if (single == single_) return;
  if (!single)
    throw std::logic_error("FusedMatrices: the double values of M and C were released when they were rounded");
  release_panels();  // values_ by columns, for the rounding
  mixed_values_.resize(values_.size() / 3);
  for (std::size_t i = 0; i < mixed_values_.size(); ++i)
    mixed_values_[i] = {static_cast<float>(values_[3 * i]), static_cast<float>(values_[3 * i + 1]), values_[3 * i + 2]};
  std::vector<double>().swap(values_);
  single_ = true;
  if (!panels_off_) build_panels();  // M and C rounded in the panels (the diagonal too), K in double
}

void FusedMatrices::multiply_add(const VectorX& a, const VectorX& v, const VectorX& d, VectorX& out) const {
  if (rayleigh_) {  // a block of columns at a time: u and w of the block's range in a small buffer
    thread_local std::vector<double> buffer;
    for (std::size_t block = 0; block < block_end_.size(); ++block) {
      const std::size_t first = block * kBlockColumns;
      const std::size_t last = std::min(first + kBlockColumns, columns_.size());
      const Index lo = columns_[first], width = block_end_[block] - lo;
      buffer.resize(2 * static_cast<std::size_t>(width));
      double* u = buffer.data();
      double* w = u + width;
      rayleigh_vectors(a.data() + lo, v.data() + lo, d.data() + lo, width, u, w);
      multiply_add_rayleigh(first, last, u, w, v.data() + lo, lo, out.data());
    }
  } else if (!panels_.empty()) {
    const double *pa = a.data(), *pv = v.data(), *pd = has_stiffness_ ? d.data() : nullptr;
    double* po = out.data();
    multiply_add_panels<1>(0, panels_.size(), &pa, &pv, &pd, 0, &po);
  } else if (!mixed_values_.empty())
    multiply_add_with(mixed_values_.data(), a, v, d, out);
  else
    multiply_add_with(values_.data(), a, v, d, out);
}

template <class T>
void FusedMatrices::multiply_add_with(const T* val, const VectorX& a, const VectorX& v, const VectorX& d,
                                      VectorX& out) const {
  multiply_add_columns(val, 0, columns_.size(), a.data(), v.data(), has_stiffness_ ? d.data() : nullptr, 0,
                       out.data());
}

template <class T>
void FusedMatrices::multiply_add_columns(const T* val, std::size_t first, std::size_t last, const double* pa,
                                         const double* pv, const double* pd, Index offset, double* o) const {
  // pa[i − offset] etc.: the vectors, or a buffer holding their entries from `offset` on.
  const double* dg = diagonal_.data();
  const int* row = inner_.data();
  for (std::size_t c = first; c < last; ++c) {
    const int col = columns_[c];
    const Index j = col - offset;
    const double aj = pa[j], vj = pv[j], dj = pd ? pd[j] : 0.0;
    double sum = dg[3 * col] * aj + dg[3 * col + 1] * vj + dg[3 * col + 2] * dj;
    const int end = outer_[static_cast<std::size_t>(col) + 1];
    if (lower_) {
      for (int idx = outer_[static_cast<std::size_t>(col)]; idx < end; ++idx) {
        const int i = row[idx];
        const Index k = i - offset;
        const Entry e = entry(val, idx);
        o[i] += e[0] * aj + e[1] * vj + e[2] * dj;
        sum += e[0] * pa[k] + e[1] * pv[k] + (pd ? e[2] * pd[k] : 0.0);
      }
    } else {
      for (int idx = outer_[static_cast<std::size_t>(col)]; idx < end; ++idx) {
        const Entry e = entry(val, idx);
        o[row[idx]] += e[0] * aj + e[1] * vj + e[2] * dj;
      }
    }
    o[col] += sum;
  }
}

void FusedMatrices::rayleigh_vectors(const double* __restrict a, const double* __restrict v,
                                     const double* __restrict d, Index count, double* __restrict u,
                                     double* __restrict w) const {
  const double alpha = alpha_, beta = beta_;
  for (Index i = 0; i < count; ++i) u[i] = a[i] + alpha * v[i];
  for (Index i = 0; i < count; ++i) w[i] = d[i] + beta * v[i];
}

void FusedMatrices::multiply_add_rayleigh(std::size_t first, std::size_t last, const double* pu, const double* pw,
                                          const double* pv, Index offset, double* o) const {
  // u = a + α·v, w = d + β·v; entry (i, j), i > j, adds m·u_j + k·w_j to row i and m·u_i + k·w_i to row j.
  const double* dg = diagonal_.data();
  const int* row = inner_.data();
  const double* val = values_.data();
  // E's entries by column, from the first column of this range on (a sentinel ends the list).
  std::size_t e = static_cast<std::size_t>(
      std::lower_bound(extra_column_.begin(), extra_column_.end() - 1, columns_[first]) - extra_column_.begin());
  for (std::size_t c = first; c < last; ++c) {
    const int col = columns_[c];
    const Index j = col - offset;
    const double uj = pu[j], wj = pw[j];
    double sum = dg[3 * col] * uj + dg[3 * col + 2] * wj;
    const int end = outer_[static_cast<std::size_t>(col) + 1];
    for (int idx = outer_[static_cast<std::size_t>(col)]; idx < end; ++idx) {
      const int i = row[idx];
      const Index k = i - offset;
      const double m = val[2 * idx], s = val[2 * idx + 1];
      o[i] += m * uj + s * wj;
      sum += m * pu[k] + s * pw[k];
    }
    for (; extra_column_[e] == col; ++e) o[extra_row_[e]] += extra_values_[e] * pv[j];
    o[col] += sum;
  }
}

void FusedMatrices::multiply_add_predicted(const PredictedBlends& b, VectorX& out) const {
  thread_local std::vector<double> buffer;  // a block's blends (and predicted positions): a few kB, in L1
  const double wf = 1.0 - b.alpha_f;
  const std::size_t blocks = panels_.empty() ? block_end_.size() : panel_block_.size() - 1;
  const bool predicts = b.q1 == nullptr;
  const dynamics::Predictor& pr = b.predictor;
  Index written = 0;  // q1_out is written below this entry (the blocks' ranges overlap and may leave gaps)
  const auto write_predicted = [&](Index from, Index to) {
    for (Index i = from; i < to; ++i) b.q1_out[i] = pr.q_base(b.q0[i], b.v0[i], b.a0[i]) + pr.c_q * b.a0[i];
  };
  for (std::size_t block = 0; block < blocks; ++block) {
    std::size_t first = block * kBlockColumns;
    std::size_t last = std::min(first + kBlockColumns, columns_.size());
    Index end = panels_.empty() ? block_end_[block] : 0;
    if (!panels_.empty()) {  // whole panels; the pass by columns reads the vectors at its columns only
      const Panel& tail = panels_[panel_block_[block + 1] - 1];
      first = static_cast<std::size_t>(panels_[panel_block_[block]].slot);
      last = static_cast<std::size_t>(tail.slot + tail.width);
      end = panel_block_end_[block];
    }
    const Index lo = columns_[first], width = end - lo;
    buffer.resize((predicts ? 4 : 3) * static_cast<std::size_t>(width));
    double* __restrict a = buffer.data();
    double* __restrict v = a + width;
    double* __restrict d = v + width;
    // Each entry as the vector expressions of step_residual; plain loops, so that they vectorise.
    const double* __restrict a0 = b.a0 + lo;
    const double* __restrict v0 = b.v0 + lo;
    const double* __restrict q0 = b.q0 + lo;
    const double* q1 = predicts ? d + width : b.q1 + lo;
    if (predicts) {  // the predictor's positions of the block, as the integrator computes them
      double* __restrict p = d + width;
      for (Index k = 0; k < width; ++k) p[k] = pr.q_base(q0[k], v0[k], a0[k]) + pr.c_q * a0[k];
      const Index from = std::max(written, lo);
      write_predicted(written, std::min(from, lo));  // a gap before this block's range
      if (from < lo + width) {
        std::copy(p + (from - lo), p + width, b.q1_out + from);
        written = lo + width;
      }
    }
    const double* __restrict qs = b.q_static + lo;
    const double af = b.alpha_f, am = b.alpha_m;
    const dynamics::Predictor predictor = b.predictor;
    if (rayleigh_) {  // u = a + α·v and w = d + β·v of the blends, in place of a and d (as rayleigh_vectors)
      const double alpha = alpha_, beta = beta_;
      for (Index k = 0; k < width; ++k) {
        const double vk = predictor.blended_v(v0[k], a0[k], af);
        v[k] = vk;
        a[k] = dynamics::Predictor::blended_a(a0[k], am) + alpha * vk;
        d[k] = (af * q0[k] + wf * q1[k] - qs[k]) + beta * vk;
      }
      multiply_add_rayleigh(first, last, a, d, v, lo, out.data());
      continue;
    }
    if (am != 0.0)
      for (Index k = 0; k < width; ++k) a[k] = dynamics::Predictor::blended_a(a0[k], am);
    else
      std::copy(a0, a0 + width, a);
    for (Index k = 0; k < width; ++k) v[k] = predictor.blended_v(v0[k], a0[k], af);
    for (Index k = 0; k < width; ++k) d[k] = af * q0[k] + wf * q1[k] - qs[k];
    if (!panels_.empty()) {
      const double *pa = a, *pv = v, *pd = has_stiffness_ ? d : nullptr;
      double* po = out.data();
      multiply_add_panels<1>(panel_block_[block], panel_block_[block + 1], &pa, &pv, &pd, lo, &po);
    } else if (!mixed_values_.empty())
      multiply_add_columns(mixed_values_.data(), first, last, a, v, has_stiffness_ ? d : nullptr, lo, out.data());
    else
      multiply_add_columns(values_.data(), first, last, a, v, has_stiffness_ ? d : nullptr, lo, out.data());
  }
  if (predicts) write_predicted(written, b.q1_count < 0 ? size_ : b.q1_count);  // past the last block's range
}

/// multiply_add for K vector sets at once, each set summed in multiply_add's order.
template <int K>
struct FusedPassKernel {
  static void run(const FusedMatrices& m, const VectorX* const* a, const VectorX* const* v, const VectorX* const* d,
                  VectorX* const* out) {
    if (m.rayleigh_)
      run_rayleigh(m, a, v, d, out);
    else if (!m.panels_.empty()) {
      const Pointers p(m, a, v, d, out);
      m.multiply_add_panels<K>(0, m.panels_.size(), p.a, p.v, p.d, 0, p.out);
    } else if (!m.mixed_values_.empty())
      run_with(m, m.mixed_values_.data(), a, v, d, out);
    else
      run_with(m, m.values_.data(), a, v, d, out);
  }
  /// The sets' data pointers (d null without K).
  struct Pointers {
    const double* a[K];
    const double* v[K];
    const double* d[K];
    double* out[K];
    Pointers(const FusedMatrices& m, const VectorX* const* pa, const VectorX* const* pv, const VectorX* const* pd,
             VectorX* const* po) {
      for (int r = 0; r < K; ++r) {
        a[r] = pa[r]->data();
        v[r] = pv[r]->data();
        d[r] = m.has_stiffness_ ? pd[r]->data() : nullptr;
        out[r] = po[r]->data();
      }
    }
  };
  template <class T>
  static void run_with(const FusedMatrices& m, const T* val, const VectorX* const* a, const VectorX* const* v, const VectorX* const* d,
                  VectorX* const* out) {
    const Pointers p(m, a, v, d, out);
    const double* const* pa = p.a;
    const double* const* pv = p.v;
    const double* const* pd = p.d;
    double* const* o = p.out;
    const double* dg = m.diagonal_.data();
    const int* row = m.inner_.data();
    for (const int col : m.columns_) {
      double aj[K], vj[K], dj[K], sum[K];
      for (int r = 0; r < K; ++r) {
        aj[r] = pa[r][col];
        vj[r] = pv[r][col];
        dj[r] = pd[r] ? pd[r][col] : 0.0;
        sum[r] = dg[3 * col] * aj[r] + dg[3 * col + 1] * vj[r] + dg[3 * col + 2] * dj[r];
      }
      const int begin = m.outer_[static_cast<std::size_t>(col)];
      const int end = m.outer_[static_cast<std::size_t>(col) + 1];
      if (m.lower_) {
        for (int idx = begin; idx < end; ++idx) {
          const int i = row[idx];
          const Entry e = entry(val, idx);
          for (int r = 0; r < K; ++r) {
            o[r][i] += e[0] * aj[r] + e[1] * vj[r] + e[2] * dj[r];
            sum[r] += e[0] * pa[r][i] + e[1] * pv[r][i] + (pd[r] ? e[2] * pd[r][i] : 0.0);
          }
        }
      } else {
        for (int idx = begin; idx < end; ++idx) {
          const Entry e = entry(val, idx);
          for (int r = 0; r < K; ++r) o[r][row[idx]] += e[0] * aj[r] + e[1] * vj[r] + e[2] * dj[r];
        }
      }
      for (int r = 0; r < K; ++r) o[r][col] += sum[r];
    }
  }
  /// The Rayleigh form, each set as multiply_add_rayleigh sums it.
  static void run_rayleigh(const FusedMatrices& m, const VectorX* const* a, const VectorX* const* v,
                           const VectorX* const* d, VectorX* const* out) {
    thread_local std::vector<double> buffer;  // a block's u and w of every set (L1/L2)
    const double* pv[K];
    double* o[K];
    for (int r = 0; r < K; ++r) {
      pv[r] = v[r]->data();
      o[r] = out[r]->data();
    }
    const double* dg = m.diagonal_.data();
    const int* row = m.inner_.data();
    const double* val = m.values_.data();
    std::size_t e = 0;
    for (std::size_t block = 0; block < m.block_end_.size(); ++block) {
      const std::size_t first = block * FusedMatrices::kBlockColumns;
      const std::size_t last = std::min(first + FusedMatrices::kBlockColumns, m.columns_.size());
      const Index lo = m.columns_[first], width = m.block_end_[block] - lo;
      const auto w_size = static_cast<std::size_t>(width);
      buffer.resize(2 * K * w_size);
      const double* pu[K];
      const double* pw[K];
      for (int r = 0; r < K; ++r) {  // u = a + α·v, w = d + β·v over [lo, lo + width), as rayleigh_vectors
        double* u = buffer.data() + 2 * static_cast<std::size_t>(r) * w_size;
        m.rayleigh_vectors(a[r]->data() + lo, v[r]->data() + lo, d[r]->data() + lo, width, u, u + w_size);
        pu[r] = u;
        pw[r] = u + w_size;
      }
      for (std::size_t c = first; c < last; ++c) {
        const int col = m.columns_[c];
        const Index j = col - lo;
        double uj[K], wj[K], sum[K];
        for (int r = 0; r < K; ++r) {
          uj[r] = pu[r][j];
          wj[r] = pw[r][j];
          sum[r] = dg[3 * col] * uj[r] + dg[3 * col + 2] * wj[r];
        }
        const int begin = m.outer_[static_cast<std::size_t>(col)];
        const int end = m.outer_[static_cast<std::size_t>(col) + 1];
        for (int idx = begin; idx < end; ++idx) {
          const int i = row[idx];
          const Index k = i - lo;
          const double mm = val[2 * idx], s = val[2 * idx + 1];
          for (int r = 0; r < K; ++r) {
            o[r][i] += mm * uj[r] + s * wj[r];
            sum[r] += mm * pu[r][k] + s * pw[r][k];
          }
        }
        for (; m.extra_column_[e] < col; ++e) {}  // E of columns without stored entries (none in practice)
        for (; m.extra_column_[e] == col; ++e)
          for (int r = 0; r < K; ++r) o[r][m.extra_row_[e]] += m.extra_values_[e] * pv[r][col];
        for (int r = 0; r < K; ++r) o[r][col] += sum[r];
      }
    }
  }
};

void FusedMatrices::multiply_add_many(const std::vector<const VectorX*>& a, const std::vector<const VectorX*>& v,
                                      const std::vector<const VectorX*>& d, const std::vector<VectorX*>& out) const {
  const std::size_t count = a.size();
  for (std::size_t first = 0; first < count;) {
    const std::size_t width = std::min<std::size_t>(4, count - first);
    const auto* pa = a.data() + first;
    const auto* pv = v.data() + first;
    const auto* pd = d.data() + first;
    auto* po = out.data() + first;
    switch (width) {
      case 1: FusedPassKernel<1>::run(*this, pa, pv, pd, po); break;
      case 2: FusedPassKernel<2>::run(*this, pa, pv, pd, po); break;
      case 3: FusedPassKernel<3>::run(*this, pa, pv, pd, po); break;
      default: FusedPassKernel<4>::run(*this, pa, pv, pd, po); break;
    }
    first += width;
  }
}

}  // namespace ancat::simulation
