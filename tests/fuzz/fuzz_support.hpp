#pragma once
/// \file
/// What every fuzz harness of ancat shares (issue #15 item 1). A harness feeds arbitrary bytes to
/// one reader and holds it to the product's rule for bad input: the answer is one of ancat's own
/// errors (core::ConfigError, core::IoError, core::NumericalError) with a one-line message, or a
/// result whose numbers are finite. Anything else — another exception type, a message over several
/// lines, a NaN in what was read, a crash or sanitizer report — aborts, so libFuzzer keeps the input
/// as a finding (tests/fuzz/regressions/ replays them in `make test`).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>

#include "ancat/core/error.hpp"

namespace ancat::fuzz {

/// The input as text.
inline std::string_view text_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// A scratch folder of this process (created on first use, emptied by nobody: files are
/// overwritten input by input).
const std::filesystem::path& scratch_folder();

/// Writes `text` to `path` (binary, replacing it).
void write_file(const std::filesystem::path& path, std::string_view text);

/// Aborts with `what` (a finding).
[[noreturn]] void finding(const std::string& what);

/// Aborts when `value` is NaN or infinite: a reader must never hand one on.
void require_finite(double value, const std::string& what);

/// Runs `body`: ancat's own errors with one-line messages are the expected answer to bad input;
/// every other exception, or a message with a line break, is a finding.
template <class Body>
int guarded(Body&& body) {
  try {
    body();
  } catch (const core::ConfigError& error) {
    if (std::string_view(error.what()).find('\n') != std::string_view::npos)
      finding(std::string("ConfigError over several lines: ") + error.what());
  } catch (const core::IoError& error) {
    if (std::string_view(error.what()).find('\n') != std::string_view::npos)
      finding(std::string("IoError over several lines: ") + error.what());
  } catch (const core::NumericalError&) {
    // an expected numerical outcome (e.g. shape finding that does not converge), reported as such
  } catch (const std::exception& error) {
    finding(std::string("unexpected exception (the CLI would say 'internal error'): ") + error.what());
  }
  return 0;
}

}  // namespace ancat::fuzz
