#include "ancat/core/interrupt.hpp"

#include <csignal>
#include <cstring>

namespace ancat::core {

namespace {

volatile std::sig_atomic_t requested = 0;
struct sigaction previous_int, previous_term;

extern "C" void on_signal(int signal) {
  if (requested != 0) {  // the second signal: the default action, at once
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  requested = signal;
}

}  // namespace

int interrupt_signal() { return static_cast<int>(requested); }

std::string signal_name(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  if (const char* abbreviation = sigabbrev_np(signal)) return std::string("SIG") + abbreviation;
  return "signal " + std::to_string(signal);
}

InterruptScope::InterruptScope() {
  requested = 0;
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // a write(2) in progress finishes: files are never cut by the signal
  sigaction(SIGINT, &action, &previous_int);
  sigaction(SIGTERM, &action, &previous_term);
}

InterruptScope::~InterruptScope() {
  sigaction(SIGINT, &previous_int, nullptr);
  sigaction(SIGTERM, &previous_term, nullptr);
  requested = 0;
}

}  // namespace ancat::core
