#include "ancat/linalg/windowed_vector.hpp"

#include <cmath>

namespace ancat::linalg {

WindowedVector WindowedVector::trimmed(const VectorX& full, double relative_tolerance) {
  WindowedVector out;
  if (full.size() == 0) return out;
  const double threshold = relative_tolerance * full.cwiseAbs().maxCoeff();
  Index first = 0, last = full.size() - 1;
  while (first < last && std::abs(full(first)) <= threshold) ++first;
  while (last > first && std::abs(full(last)) <= threshold) --last;
  out.begin = first;
  out.values = full.segment(first, last - first + 1);
  return out;
}

}  // namespace ancat::linalg
