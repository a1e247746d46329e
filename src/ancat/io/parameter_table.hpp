#pragma once
/// \file
/// One declaration per configuration key (deal.II's ParameterHandler idea): a section's table of
/// (key, type, default, range or choices, unit, doc) from which the reader's defaults and checks,
/// the unknown-key check, the commented template of `ancat config --print-defaults` and the key
/// reference (`ancat config --reference`, docs/use/configuration-keys.md) are all generated.
/// Errors read as before: `file:line: key: reason`, exit 2 (core::ConfigError).

#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "ancat/io/toml_config.hpp"

namespace ancat::io {

/// Value type of a key.
enum class ParameterType { number, integer, boolean, string, numbers, table_array };

/// One end of a range: its value, how it is written in messages, and whether it is excluded.
struct Bound {
  double value = 0.0;  ///< the bound
  std::string text;    ///< as written in messages and docs (e.g. "1e-6", "-1/3")
  bool open = false;   ///< true: the value itself is not allowed
};

/// A configuration key.
struct Parameter {
  std::string key;               ///< name within its section
  ParameterType type = ParameterType::number;  ///< value type
  std::string default_text;      ///< the default in TOML syntax; empty: computed (see doc)
  std::string unit;              ///< SI unit ("" for none)
  std::string doc;               ///< what it is, one or more sentences
  std::optional<Bound> min;      ///< lower bound (numbers, integers; every entry of an array)
  std::optional<Bound> max;      ///< upper bound
  std::vector<std::string> choices;  ///< allowed strings (empty: any)
  std::string rule;              ///< the message when out of range, if not the generated one
  std::string example;           ///< template value (a key without a default is commented out unless required)
  bool required = false;         ///< must be given (the template shows the example)
  bool commented = false;        ///< commented out in the template although it has a default (a preset sets it)
};

/// How a table appears in a file.
enum class TableForm {
  table,           ///< [name]
  array,           ///< [[name]], one entry per item
  optional_array,  ///< [[name]], absent by default (commented out in the template)
  optional_table,  ///< [name], absent by default (commented out in the template)
};

/// A closed bound [value (written `text`).
Bound closed_bound(double value, std::string text);
/// An open bound (value (written `text`).
Bound open_bound(double value, std::string text);
/// A key with a default (TOML text).
Parameter parameter(std::string key, ParameterType type, std::string default_text, std::string unit, std::string doc);
/// A key without a default, shown as `example` in the template (commented out unless required).
Parameter optional_parameter(std::string key, ParameterType type, std::string example, std::string unit,
                             std::string doc, bool required = false);
/// `p` with bounds, and a message of its own if `rule` is not empty.
Parameter bounded(Parameter p, std::optional<Bound> min, std::optional<Bound> max, std::string rule = {});
/// `p` restricted to `choices`.
Parameter with_choices(Parameter p, std::vector<std::string> choices);
/// `p` shown as `example` in the template although it has a default.
Parameter with_example(Parameter p, std::string example);
/// `p` commented out in the template (a preset such as run.band may set it).
Parameter commented_out(Parameter p);

/// The keys of one TOML section ("run", "damping", …; "run.pantograph" for an array of tables).
class ParameterTable {
 public:
  /// Section `name` (dotted; "" for the top level), described by `doc`, with its keys in template order.
  ParameterTable(std::string name, std::string doc, std::vector<Parameter> parameters,
                 TableForm form = TableForm::table);

  /// The section's dotted name.
  const std::string& name() const { return name_; }
  /// The keys.
  const std::vector<Parameter>& parameters() const { return parameters_; }
  /// The declaration of `key` (std::logic_error if undeclared: a programming error).
  const Parameter& at(std::string_view key) const;

  /// The number at `key` of `section` (the default when absent), range-checked.
  double number(const ConfigSection& section, std::string_view key) const;
  /// The integer at `key` (given as a whole number), range-checked.
  int integer(const ConfigSection& section, std::string_view key) const;
  /// The boolean at `key`.
  bool boolean(const ConfigSection& section, std::string_view key) const;
  /// The string at `key`, checked against the choices.
  std::string string(const ConfigSection& section, std::string_view key) const;
  /// The array of numbers at `key`, each entry range-checked.
  std::vector<double> numbers(const ConfigSection& section, std::string_view key) const;
  /// Default of a number key (std::logic_error if it has none).
  double default_number(std::string_view key) const;

  /// The keys as dotted paths from the root ("run.time_step_s"); arrays of tables as one key.
  std::set<std::string> dotted_keys() const;
  /// The keys relative to the section (for the entries of an array of tables).
  std::set<std::string> keys() const;
  /// The section as commented TOML: every key with its default (or commented out with an example).
  std::string toml_template() const;
  /// The section as a Markdown table: key, type, default, allowed values, unit, meaning.
  std::string markdown() const;
  /// "must be in [a, b] unit", "must be \"x\" or \"y\"", … for `key`.
  std::string requirement(std::string_view key) const;

 private:
  bool in_range(const Parameter& p, double value) const;

  std::string name_;
  std::string doc_;
  TableForm form_ = TableForm::table;
  std::vector<Parameter> parameters_;
};

}  // namespace ancat::io
