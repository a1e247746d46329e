#pragma once
/// \file
/// Error types of ancat's three-tier error policy (docs/architecture: programming errors are
/// asserts, bad input is ConfigError, expected numerical outcomes are status values).

#include <cassert>
#include <stdexcept>
#include <string>

/// Debug-only check for programming errors; compiled out in Release builds.
#define ANCAT_ASSERT(condition) assert(condition)

namespace ancat::core {

/// Bad input: a configuration value that is missing, of the wrong type or out of range.
/// `file` is the source ("--set" for command-line overrides), `line` is 1-based (0 if unknown),
/// `key` the dotted key path. what() gives the one-line message the CLI prints.
class ConfigError : public std::runtime_error {
 public:
  /// Builds the message "file:line: key: reason".
  ConfigError(std::string file, int line, std::string key, std::string reason);

  /// Source file of the offending value ("--set" for an override).
  const std::string& file() const { return file_; }
  /// 1-based line in `file`, 0 when unknown.
  int line() const { return line_; }
  /// Dotted key path, e.g. "wire.tension_N".
  const std::string& key() const { return key_; }
  /// Why the value was rejected.
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string reason_;
};

/// Failure to read or write a file (not a configuration error).
class IoError : public std::runtime_error {
 public:
  /// `message` on one line (control characters escaped).
  explicit IoError(const std::string& message);
};

/// A numerical failure that the caller chose to treat as fatal (CLI exit code 1); the message says
/// where (time, position or load step) and why.
class NumericalError : public std::runtime_error {
 public:
  /// `message` on one line (control characters escaped).
  explicit NumericalError(const std::string& message);
};

}  // namespace ancat::core
