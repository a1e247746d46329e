#pragma once
/// \file
/// Progress of long work for the console: on a terminal (stderr) a bar with the elapsed time and an
/// estimate of the time left, redrawn in place; otherwise (a log file, a pipe, a batch system) one
/// flushed line on stdout at least every 10 % or every 30 s, so that a run's log shows it is alive.

#include <chrono>
#include <string>

namespace ancat::app {

/// Reports the fraction done of one piece of work.
class Progress {
 public:
  /// For work called `what` in the log lines ("run", "batch").
  explicit Progress(std::string what);
  /// The fraction done, in [0, 1]; cheap to call often.
  void update(double fraction);
  /// Clears the bar (terminal) before the results are printed.
  void finish();

 private:
  std::string what_;
  bool terminal_;
  std::chrono::steady_clock::time_point start_, last_line_;
  double last_fraction_ = 0.0;
  int last_percent_ = -1;
};

/// A duration as a clock reads it: "m:ss", or "h:mm:ss" from an hour on (a campaign's days as hours).
std::string clock_text(double seconds);

/// Flushes stdout (a header printed before long work must reach a log file at once).
void flush_output();

}  // namespace ancat::app
