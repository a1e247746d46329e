#pragma once
/// \file
/// Acceptance ranges of the EN 50318:2002 Annex A reference case (0–20 Hz figures of the central
/// spans), from ../shared/reference/reference-models.md §1.1 with their certainty tags.

#include <string>
#include <vector>

namespace ancat::postprocess {

/// One quantity of the validation table.
struct ReferenceRange {
  std::string quantity;  ///< key in validation.json, e.g. "mean_N"
  std::string label;     ///< printed name
  double low = 0.0;      ///< lower limit (inclusive)
  double high = 0.0;     ///< upper limit (inclusive)
  std::string tag;       ///< certainty: C2 (two sources) or S1 (single source)
};

/// Ranges at 250 or 300 km/h (empty for other speeds).
std::vector<ReferenceRange> en50318_2002_ranges(double speed_kmh);

}  // namespace ancat::postprocess
