#pragma once
/// \file
/// The ancat command line as a function, shared by the executable and the Python package: the
/// same parsing, the same commands, the same messages.

#include <string>
#include <vector>

namespace ancat::app {

/// Runs `ancat <args...>` (args[0] is the program name). With rethrow = false, errors are printed
/// as one line "ancat: ..." on stderr and mapped to the exit code (0 success, 1 numerical failure,
/// 2 bad input or usage), as by the executable. With rethrow = true, core::ConfigError, IoError
/// and NumericalError propagate unchanged and usage errors are thrown as std::invalid_argument.
int run_cli(const std::vector<std::string>& args, bool rethrow);

}  // namespace ancat::app
