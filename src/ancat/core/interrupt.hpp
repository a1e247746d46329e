#pragma once
/// \file
/// Clean interrupts (issue #15 item 2): while an InterruptScope lives, SIGINT and SIGTERM do not
/// kill the process; they set a flag that the long loops poll (the time stepping of every run,
/// the task pool of a campaign), which stop at the next step, keep what they have and return. The
/// caller writes what was done and exits 128 + signal (130, 143). A second signal while the first
/// is being handled kills the process as usual (Ctrl-C twice always works).

#include <stdexcept>
#include <string>

namespace ancat::core {

/// The signal asked to stop (SIGINT, SIGTERM), 0 when none. Async-signal-safe to read; cheap
/// enough to poll at every step.
int interrupt_signal();

/// True when a stop was asked for.
inline bool interrupt_requested() { return interrupt_signal() != 0; }

/// "SIGINT", "SIGTERM" or "signal N".
std::string signal_name(int signal);

/// Installs the flag-setting handlers of SIGINT and SIGTERM for its lifetime (not nested: one per
/// command), restoring the previous ones and clearing the flag on destruction.
class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
};

/// A command stopped by a signal after writing what it had: the CLI prints what() and exits
/// 128 + signal().
class Interrupted : public std::runtime_error {
 public:
  /// `signal` that stopped it, `what` the one-line account (what is on disk, how to go on).
  Interrupted(int signal, const std::string& what) : std::runtime_error(what), signal_(signal) {}
  /// The signal number.
  int signal() const { return signal_; }

 private:
  int signal_;
};

}  // namespace ancat::core
