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

class ConfigDocument;

/// A table of a configuration (the root, a [section] or one [[array]] entry) with typed getters.
/// Keys are relative to the table; errors report the full dotted path.
class ConfigSection {
 public:
  /// Floating-point value (integers accepted), or `fallback` when absent.
  double number(std::string_view key, double fallback) const;
  /// Integer value, or `fallback` when absent.
  int integer(std::string_view key, int fallback) const;
  /// Boolean value, or `fallback` when absent.
  bool boolean(std::string_view key, bool fallback) const;
  /// String value, or `fallback` when absent.
  std::string string(std::string_view key, std::string fallback) const;
  /// Array of numbers, or `fallback` when absent.
  std::vector<double> numbers(std::string_view key, std::vector<double> fallback) const;
  /// True when `key` is present.
  bool contains(std::string_view key) const;
  /// The sub-table at `key` (an empty section when absent; error if not a table).
  ConfigSection section(std::string_view key) const;
  /// The entries of the array of tables at `key` ([[key]]), empty when absent.
  std::vector<ConfigSection> sections(std::string_view key) const;
  /// Throws ConfigError for the first key of this table (file order, nested tables included,
  /// arrays of tables not entered) whose relative dotted path is not in `known`.
  void reject_unknown_keys(const std::set<std::string>& known) const;
  /// ConfigError for `key` with its source line (or "--set" for an override).
  [[noreturn]] void fail(std::string_view key, std::string reason) const;
  /// Full dotted path of `key`.
  std::string path(std::string_view key) const;

 private:
  friend class ConfigDocument;
  ConfigSection(const ConfigDocument* document, const toml::table* table, std::string prefix)
      : document_(document), table_(table), prefix_(std::move(prefix)) {}
  const toml::node* find(std::string_view key) const;

  const ConfigDocument* document_;
  const toml::table* table_;  // nullptr for an absent section
  std::string prefix_;        // "" or "a.b." or "span[2]."
};

/// A parsed configuration: the file's table with overrides applied.
class ConfigDocument {
 public:
  /// Parses `file` and applies `overrides` ("a.b.c=value", value in TOML syntax, or a bare
  /// string; "run.pantograph[1].start_m=…" enters the second [[run.pantograph]] entry, as values()
  /// lists it). Throws core::ConfigError on unreadable files, syntax errors and bad overrides.
  static ConfigDocument load(const std::filesystem::path& file,
                             const std::vector<std::string>& overrides = {});
  /// Parses TOML text named `source_name` (for tests and built-in examples).
  static ConfigDocument parse(std::string_view text, std::string source_name,
                              const std::vector<std::string>& overrides = {});

  ConfigDocument(const ConfigDocument&) = delete;
  ConfigDocument& operator=(const ConfigDocument&) = delete;
  ConfigDocument(ConfigDocument&&) = default;

  /// The root table.
  ConfigSection root() const { return ConfigSection(this, &table_, ""); }
  /// Shorthands for root().number(...) etc.
  double number(std::string_view key, double fallback) const { return root().number(key, fallback); }
  /// Integer at a dotted key.
  int integer(std::string_view key, int fallback) const { return root().integer(key, fallback); }
  /// Boolean at a dotted key.
  bool boolean(std::string_view key, bool fallback) const { return root().boolean(key, fallback); }
  /// String at a dotted key.
  std::string string(std::string_view key, std::string fallback) const {
    return root().string(key, fallback);
  }
  /// True when the dotted key is present.
  bool contains(std::string_view key) const { return root().contains(key); }
  /// Unknown-key check on the root.
  void reject_unknown_keys(const std::set<std::string>& known) const { root().reject_unknown_keys(known); }
  /// ConfigError for a dotted key.
  [[noreturn]] void fail(std::string_view key, std::string reason) const {
    root().fail(key, std::move(reason));
  }

  /// Name of the source file.
  const std::string& source_name() const { return source_; }
  /// The overrides as given.
  const std::vector<std::string>& overrides() const { return overrides_; }
  /// Every value of the document (file with the overrides applied) as (dotted key, value text),
  /// sorted by key; arrays of tables are entered as `key[i].name`. Numbers are written in their
  /// shortest round-trip form (1 and 1.0 read the same), strings quoted: two documents that
  /// configure the same thing give the same list whatever their layout and comments.
  std::vector<std::pair<std::string, std::string>> values() const;

 private:
  friend class ConfigSection;
  ConfigDocument() = default;
  void apply_override(const std::string& assignment);

  toml::table table_;
  std::string source_;
  std::vector<std::string> overrides_;
  std::set<std::string> overridden_keys_;
};

}  // namespace ancat::io
