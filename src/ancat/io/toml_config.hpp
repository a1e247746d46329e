#pragma once
/// \file
/// A TOML configuration file with command-line overrides (`--set key=value`, dotted key paths)
/// and typed access whose errors name file, line and key (core::ConfigError).

#include <filesystem>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace ancat::io {

/// A parsed configuration: the file's table with overrides applied.
class ConfigDocument {
 public:
  /// Parses `file` and applies `overrides` ("a.b.c=value", value in TOML syntax, or a bare
  /// string). Throws core::ConfigError on unreadable files, syntax errors and bad overrides.
  static ConfigDocument load(const std::filesystem::path& file,
                             const std::vector<std::string>& overrides = {});
  /// Parses TOML text named `source_name` (for tests and built-in examples).
  static ConfigDocument parse(std::string_view text, std::string source_name,
                              const std::vector<std::string>& overrides = {});

  /// Floating-point value at `key` (integers accepted), or `fallback` when absent.
  double number(std::string_view key, double fallback) const;
  /// Integer value at `key`, or `fallback` when absent.
  int integer(std::string_view key, int fallback) const;
  /// Boolean value at `key`, or `fallback` when absent.
  bool boolean(std::string_view key, bool fallback) const;
  /// String value at `key`, or `fallback` when absent.
  std::string string(std::string_view key, std::string fallback) const;
  /// True when `key` is present.
  bool contains(std::string_view key) const;

  /// Throws ConfigError for the first key (in file order) that is not in `known`.
  void reject_unknown_keys(const std::set<std::string>& known) const;
  /// ConfigError for `key` with the key's source line (or "--set" for an override).
  [[noreturn]] void fail(std::string_view key, std::string reason) const;

  /// Name of the source file.
  const std::string& source_name() const { return source_; }
  /// The overrides as given.
  const std::vector<std::string>& overrides() const { return overrides_; }

 private:
  const toml::node* find(std::string_view key) const;
  void apply_override(const std::string& assignment);

  toml::table table_;
  std::string source_;
  std::vector<std::string> overrides_;
  std::set<std::string> overridden_keys_;
};

}  // namespace ancat::io
