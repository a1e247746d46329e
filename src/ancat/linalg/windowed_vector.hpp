#pragma once
/// \file
/// A vector kept only on the index window that holds its significant entries. Columns of the
/// inverse of a banded, mass-dominated iteration matrix decay exponentially away from their
/// diagonal (Demko, Moss & Smith, Math. Comp. 43, 1984), so A⁻¹·e_j trimmed at 1e-15 of its
/// largest entry costs a few hundred entries instead of the whole DOF vector.

#include "ancat/core/types.hpp"

namespace ancat::linalg {

/// Entries on [begin, begin + values.size()); zero elsewhere.
struct WindowedVector {
  Index begin = 0;  ///< first stored index
  VectorX values;   ///< stored entries

  /// Entry i (zero outside the window).
  double at(Index i) const {
    const Index k = i - begin;
    return k >= 0 && k < values.size() ? values(k) : 0.0;
  }
  /// x += w·this.
  void add_scaled_to(double w, VectorX& x) const { x.segment(begin, values.size()) += w * values; }
  /// The window of `full` outside which every entry is below relative_tolerance·max|full|.
  static WindowedVector trimmed(const VectorX& full, double relative_tolerance = 1e-15);
};

}  // namespace ancat::linalg
