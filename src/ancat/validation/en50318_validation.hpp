#pragma once
/// \file
/// Validation against EN 50318:2002 (reference-models §1): the standard's reference catenary and
/// pantograph, built in from examples/en50318-2002.toml, run at 250 and 300 km/h, and the 0–20 Hz
/// contact-force figures and steady-arm uplift of the analysis section (the 5th and 6th of its 10
/// spans) compared with the standard's acceptance ranges.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "ancat/core/types.hpp"

namespace ancat::validation {

/// The EN 50318:2002 reference case as TOML (examples/en50318-2002.toml).
std::string_view en50318_2002_case();

/// Central spans of the reference case, 0-based (the 5th and 6th of 10, reference-models §1.3).
inline constexpr std::size_t kFirstSpan = 4, kLastSpan = 5;

/// One quantity against its range.
struct QuantityCheck {
  std::string quantity;  ///< key of the statistics ("mean_N", "std_N", …, "uplift_max_mm")
  std::string label;     ///< what the standard calls it
  std::string tag;       ///< certainty tag of the range (reference-models.md)
  double low = 0.0;      ///< lower end of the range
  double high = 0.0;     ///< upper end
  double value = 0.0;    ///< ancat's value
  bool pass = false;     ///< value within [low, high] (1e-9 slack)
  /// The value at each start point of the spread (SpeedValidation::spread_start_m; the first is
  /// the nominal run's); empty without a spread. Never enters `pass`.
  std::vector<double> spread;
};

/// The result at one speed.
struct SpeedValidation {
  double speed_kmh = 0.0;           ///< train speed
  std::vector<QuantityCheck> rows;  ///< the quantities of the standard
  nlohmann::json statistics_20Hz;   ///< every 0–20 Hz figure of the section and the uplift (mm)
  double wall_time_s = 0.0;         ///< run time (s)
  Index dof = 0;                    ///< catenary DOF
  std::string formulation;          ///< "nonlinear" or "linearised"
  double time_step_s = 0.0;         ///< nominal step (s)
  std::vector<double> spread_start_m;  ///< start points of the spread (m), the nominal first; empty: none
};

/// The start-point spread (issue #16): besides the nominal run, the case is run with the train
/// started j·L/count further on (j = 1 … count − 1, L the span the nominal start point lies in), so
/// the run-up before the analysis section and the phase of the start within a span vary; each run
/// ends where the nominal one does. The spread shows how far the figures move with the start point
/// alone; the verdict stays the nominal run's.
struct SpreadOptions {
  int count = 0;    ///< start points including the nominal one (0 or 1: no spread)
  int threads = 1;  ///< runs at once (the results do not depend on it)
};

/// Lowest and highest value of the spread of `row` (its value when there is no spread).
std::pair<double, double> spread_range(const QuantityCheck& row);

/// Runs the case with `overrides` (`--set` of the built-in file) at 250 and 300 km/h; `on_speed`
/// (may be empty) is called as each speed is done. Unless run.distance_m is set, each run ends
/// when the pantograph has left the section by one span. Throws core::NumericalError if a run fails.
/// `progress` (may be empty) gets the fraction of the whole validation done.
/// With `spread.count` > 1 the spread runs follow the nominal ones (on_speed has been called for
/// every speed by then); `progress` is called from one thread at a time.
std::vector<SpeedValidation> validate_en50318_2002(const std::vector<std::string>& overrides,
                                                   const std::function<void(const SpeedValidation&)>& on_speed = {},
                                                   const std::function<void(double)>& progress = {},
                                                   const SpreadOptions& spread = {});

/// validation.json of `speeds`.
nlohmann::json validation_report(const std::vector<SpeedValidation>& speeds, const std::string& case_name,
                                 const std::vector<std::string>& overrides);

/// True when every quantity at every speed is in range.
bool all_pass(const std::vector<SpeedValidation>& speeds);

/// A documented deviation of the case at its nominal settings: which quantity at which speed
/// leaves its range, and why (docs/validation.md §1).
struct KnownDeviation {
  double speed_kmh = 0.0;    ///< train speed (km/h)
  std::string quantity;      ///< QuantityCheck::quantity
  std::string explanation;   ///< one line: the size of the deviation and its documented cause
};

/// The known deviations of the nominal case (no overrides), docs/validation.md §1.
const std::vector<KnownDeviation>& known_deviations();

/// The explanation of a failing `row` at `speed_kmh` when it is a known deviation — only without
/// overrides: with changed settings every failure is the user's to explain — else empty.
std::string known_deviation(double speed_kmh, const QuantityCheck& row, const std::vector<std::string>& overrides);

}  // namespace ancat::validation
