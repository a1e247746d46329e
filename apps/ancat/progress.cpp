#include "progress.hpp"

#include <cmath>
#include <cstdio>

#include <unistd.h>

#include <fmt/format.h>

namespace ancat::app {

std::string clock_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  return s >= 3600 ? fmt::format("{}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60)
                   : fmt::format("{}:{:02d}", s / 60, s % 60);
}

Progress::Progress(std::string what)
    : what_(std::move(what)),
      terminal_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_line_(start_) {}

void Progress::update(double fraction) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double left = fraction > 1e-9 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  const int percent = static_cast<int>(std::lround(100.0 * fraction));
  if (terminal_) {
    if (percent == last_percent_) return;
    last_percent_ = percent;
    const int filled = static_cast<int>(fraction * 30.0);
    std::fprintf(stderr, "\r[%s%s] %3d %%  elapsed %s  left about %s ",
                 std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(30 - filled), '.').c_str(), percent,
                 clock_text(elapsed).c_str(), fraction > 1e-9 ? clock_text(left).c_str() : "?");
    std::fflush(stderr);
    return;
  }
  const bool tenth = fraction - last_fraction_ >= 0.1 - 1e-12;
  const bool half_minute = std::chrono::duration<double>(now - last_line_).count() >= 30.0;
  if (!tenth && !half_minute) return;
  last_fraction_ = fraction;
  last_line_ = now;
  fmt::print("{}: {:3d} % after {}, about {} left\n", what_, percent, clock_text(elapsed),
             fraction > 1e-9 ? clock_text(left) : "?");
  std::fflush(stdout);
}

void Progress::finish() {
  if (terminal_) std::fprintf(stderr, "\r%75s\r", "");
}

void flush_output() { std::fflush(stdout); }

}  // namespace ancat::app
