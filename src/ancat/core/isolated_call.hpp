#pragma once
/// \file
/// Runs a piece of work in a child process (fork(2)) and hands its result back through a pipe, so
/// that a crash in a library the work calls cannot take the caller down (issue #15: libhdf5 1.10
/// dereferences NULL on some damaged files, found by fuzzing the HDF5 record reader). The child
/// gets the default action for SIGSEGV, SIGBUS, SIGFPE, SIGILL and SIGABRT, so such a crash simply
/// ends it; the caller learns how it ended. For work done once per input file (reading it), not
/// for hot loops: a fork costs about a millisecond. Call it while no other thread of the process
/// is running, like any fork without exec.

#include <functional>
#include <optional>
#include <string>

namespace ancat::core {

/// What became of the work.
struct IsolatedResult {
  std::optional<std::string> output;  ///< what the work returned, when it returned
  std::string error;                  ///< the message of an exception it threw (output empty)
  std::string failure;                ///< how the child ended abnormally ("killed by SIGSEGV", …); empty if not
};

/// Runs `work` in a child process and returns its output, its exception's message (a
/// std::exception thrown by it) or how the child died. Throws std::runtime_error when no child can
/// be started.
IsolatedResult run_isolated(const std::function<std::string()>& work);

}  // namespace ancat::core
