#include "ancat/io/toml_config.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "ancat/core/error.hpp"

namespace ancat::io {

namespace {

std::vector<std::string> split_key(std::string_view key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t dot = key.find('.', start);
    const std::size_t end = dot == std::string_view::npos ? key.size() : dot;
    parts.emplace_back(key.substr(start, end - start));
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  return parts;
}

/// `name[i]` as (name, i); nullopt for a plain key part.
std::optional<std::pair<std::string, std::size_t>> array_entry(const std::string& part) {
  const std::size_t open = part.find('[');
  if (open == std::string::npos || open == 0 || part.back() != ']' || open + 2 >= part.size()) return std::nullopt;
  const std::string digits = part.substr(open + 1, part.size() - open - 2);
  if (digits.size() > 6 || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  return std::make_pair(part.substr(0, open), static_cast<std::size_t>(std::stoul(digits)));
}

std::string trim(std::string_view text) {
  const auto begin = text.find_first_not_of(" \t");
  if (begin == std::string_view::npos) return {};
  const auto end = text.find_last_not_of(" \t");
  return std::string(text.substr(begin, end - begin + 1));
}

void collect_leaf_keys(const toml::table& table, const std::string& prefix,
                       std::vector<std::pair<std::string, const toml::node*>>& out) {
  for (const auto& [name, node] : table) {
    const std::string key = prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
    if (const toml::table* child = node.as_table())
      collect_leaf_keys(*child, key, out);
    else
      out.emplace_back(key, &node);
  }
}

/// A value in a layout-independent text form (see ConfigDocument::values).
std::string value_text(const toml::node& node) {
  if (const auto* value = node.as_integer()) return std::to_string(value->get());
  if (const auto* value = node.as_floating_point()) return fmt::format("{}", value->get());
  if (const auto* value = node.as_boolean()) return value->get() ? "true" : "false";
  if (const auto* value = node.as_string()) return fmt::format("\"{}\"", value->get());
  if (const auto* array = node.as_array()) {
    std::string text = "[";
    for (std::size_t i = 0; i < array->size(); ++i)
      text += (i ? ", " : "") + value_text((*array)[i]);
    return text + "]";
  }
  std::ostringstream other;  // dates and times
  node.visit([&other](const auto& value) {
    if constexpr (toml::is_date<decltype(value)> || toml::is_time<decltype(value)> ||
                  toml::is_date_time<decltype(value)>)
      other << value;
  });
  return other.str();
}

/// Leaves of `node` under `key`, tables and arrays of tables entered.
void collect_values(const toml::node& node, const std::string& key,
                    std::vector<std::pair<std::string, std::string>>& out) {
  if (const toml::table* table = node.as_table()) {
    for (const auto& [name, child] : *table)
      collect_values(child, key.empty() ? std::string(name.str()) : key + "." + std::string(name.str()), out);
    return;
  }
  if (const toml::array* array = node.as_array(); array && !array->empty() && array->is_array_of_tables()) {
    for (std::size_t i = 0; i < array->size(); ++i)
      collect_values((*array)[i], key + "[" + std::to_string(i) + "]", out);
    return;
  }
  out.emplace_back(key, value_text(node));
}

}  // namespace

std::vector<std::pair<std::string, std::string>> ConfigDocument::values() const {
  std::vector<std::pair<std::string, std::string>> out;
  collect_values(table_, "", out);
  std::sort(out.begin(), out.end());
  return out;
}

const toml::node* ConfigSection::find(std::string_view key) const {
  if (!table_) return nullptr;
  return table_->at_path(key).node();
}

std::string ConfigSection::path(std::string_view key) const {
  return prefix_ + std::string(key);
}

bool ConfigSection::contains(std::string_view key) const {
  return find(key) != nullptr;
}

void ConfigSection::fail(std::string_view key, std::string reason) const {
  const std::string full = path(key);
  if (document_->overridden_keys_.count(full)) throw core::ConfigError("--set", 0, full, std::move(reason));
  const toml::node* node = find(key);
  int line = node ? static_cast<int>(node->source().begin.line) : 0;
  if (line == 0 && table_) line = static_cast<int>(table_->source().begin.line);
  throw core::ConfigError(document_->source_, line, full, std::move(reason));
}

double ConfigSection::number(std::string_view key, double fallback) const {
  const toml::node* node = find(key);
  if (!node) return fallback;
  if (const auto* value = node->as_floating_point()) {
    if (!std::isfinite(value->get())) fail(key, "must be a finite number");
    return value->get();
  }
  if (const auto* value = node->as_integer()) return static_cast<double>(value->get());
  fail(key, "expected a number");
}

int ConfigSection::integer(std::string_view key, int fallback) const {
  const toml::node* node = find(key);
  if (!node) return fallback;
  const auto* value = node->as_integer();
  if (!value) fail(key, "expected an integer");
  if (value->get() < std::numeric_limits<int>::min() || value->get() > std::numeric_limits<int>::max())
    fail(key, "integer out of range");
  return static_cast<int>(value->get());
}

bool ConfigSection::boolean(std::string_view key, bool fallback) const {
  const toml::node* node = find(key);
  if (!node) return fallback;
  const auto* value = node->as_boolean();
  if (!value) fail(key, "expected true or false");
  return value->get();
}

std::string ConfigSection::string(std::string_view key, std::string fallback) const {
  const toml::node* node = find(key);
  if (!node) return fallback;
  const auto* value = node->as_string();
  if (!value) fail(key, "expected a string");
  return value->get();
}

std::vector<double> ConfigSection::numbers(std::string_view key, std::vector<double> fallback) const {
  const toml::node* node = find(key);
  if (!node) return fallback;
  const auto* array = node->as_array();
  if (!array) fail(key, "expected an array of numbers");
  std::vector<double> values;
  for (const toml::node& element : *array) {
    if (const auto* f = element.as_floating_point())
      values.push_back(f->get());
    else if (const auto* i = element.as_integer())
      values.push_back(static_cast<double>(i->get()));
    else
      fail(key, "expected an array of numbers");
    if (!std::isfinite(values.back())) fail(key, "must contain finite numbers");
  }
  return values;
}

ConfigSection ConfigSection::section(std::string_view key) const {
  const toml::node* node = find(key);
  const std::string prefix = path(key) + ".";
  if (!node) return ConfigSection(document_, nullptr, prefix);
  const toml::table* table = node->as_table();
  if (!table) fail(key, "expected a table");
  return ConfigSection(document_, table, prefix);
}

std::vector<ConfigSection> ConfigSection::sections(std::string_view key) const {
  std::vector<ConfigSection> out;
  const toml::node* node = find(key);
  if (!node) return out;
  const toml::array* array = node->as_array();
  if (!array) fail(key, "expected an array of tables ([[" + path(key) + "]])");
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::table* table = (*array)[i].as_table();
    if (!table) fail(key, "expected an array of tables ([[" + path(key) + "]])");
    out.push_back(ConfigSection(document_, table, path(key) + "[" + std::to_string(i) + "]."));
  }
  return out;
}

namespace {

/// Levenshtein distance (insertions, deletions, substitutions).
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// " (did you mean K?)" for the known key K nearest to `key` — a misspelling, or the same name in
/// another section — or "" when none is close.
std::string suggestion(const std::string& key, const std::set<std::string>& known) {
  std::string best;
  std::size_t best_distance = std::string::npos;
  for (const std::string& candidate : known)
    if (const std::size_t d = edit_distance(key, candidate); d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  if (!best.empty() && best_distance <= std::max<std::size_t>(2, key.size() / 5))
    return " (did you mean " + best + "?)";
  const std::string name = key.substr(key.rfind('.') + 1);
  for (const std::string& candidate : known)
    if (candidate.substr(candidate.rfind('.') + 1) == name) return " (did you mean " + candidate + "?)";
  return "";
}

}  // namespace

void ConfigSection::reject_unknown_keys(const std::set<std::string>& known) const {
  if (!table_) return;
  std::vector<std::pair<std::string, const toml::node*>> leaves;
  collect_leaf_keys(*table_, "", leaves);
  std::stable_sort(leaves.begin(), leaves.end(), [](const auto& a, const auto& b) {
    return a.second->source().begin.line < b.second->source().begin.line;
  });
  for (const auto& [key, node] : leaves)
    if (!known.count(key)) fail(key, "unknown key" + suggestion(key, known));
}

ConfigDocument ConfigDocument::load(const std::filesystem::path& file,
                                    const std::vector<std::string>& overrides) {
  std::ifstream in(file, std::ios::binary);
  if (!in || std::filesystem::is_directory(file))
    throw core::ConfigError(file.string(), 0, "", "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), file.string(), overrides);
}

ConfigDocument ConfigDocument::parse(std::string_view text, std::string source_name,
                                     const std::vector<std::string>& overrides) {
  ConfigDocument document;
  document.source_ = std::move(source_name);
  try {
    document.table_ = toml::parse(text, document.source_);
  } catch (const toml::parse_error& error) {
    throw core::ConfigError(document.source_, static_cast<int>(error.source().begin.line), "",
                            std::string(error.description()));
  }
  for (const std::string& assignment : overrides) document.apply_override(assignment);
  document.overrides_ = overrides;
  return document;
}

void ConfigDocument::apply_override(const std::string& assignment) {
  const std::size_t equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0)
    throw core::ConfigError("--set", 0, assignment, "expected key=value");
  const std::string key = trim(std::string_view(assignment).substr(0, equals));
  const std::string value_text = trim(std::string_view(assignment).substr(equals + 1));
  const std::vector<std::string> parts = split_key(key);
  for (const std::string& part : parts)
    if (part.empty()) throw core::ConfigError("--set", 0, key, "empty component in key path");

  toml::table parsed;
  try {
    parsed = toml::parse("value = " + value_text);
  } catch (const toml::parse_error&) {
    parsed.insert_or_assign("value", value_text);  // a bare word is a string
  }
  toml::table* table = &table_;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (const std::optional<std::pair<std::string, std::size_t>> entry = array_entry(parts[i])) {
      // name[i]: the i-th table of an array of tables ([[name]]), as values() lists it
      toml::node* child = table->get(entry->first);
      toml::array* array = child ? child->as_array() : nullptr;
      if (!array)
        throw core::ConfigError("--set", 0, key, "'" + entry->first + "' is not an array of tables ([[...]])");
      if (entry->second >= array->size())
        throw core::ConfigError("--set", 0, key,
                                fmt::format("'{}' has {} entr{}: no index {}", entry->first, array->size(),
                                            array->size() == 1 ? "y" : "ies", entry->second));
      table = (*array)[entry->second].as_table();
      if (!table) throw core::ConfigError("--set", 0, key, "'" + parts[i] + "' is a value, not a table");
      continue;
    }
    if (parts[i].find_first_of("[]") != std::string::npos)
      throw core::ConfigError("--set", 0, key, "'" + parts[i] + "': expected name[index], index a whole number");
    toml::node* child = table->get(parts[i]);
    if (!child) {
      table->insert_or_assign(parts[i], toml::table{});
      child = table->get(parts[i]);
    }
    table = child->as_table();
    if (!table) throw core::ConfigError("--set", 0, key, "'" + parts[i] + "' is a value, not a table");
  }
  table->insert_or_assign(parts.back(), *parsed.get("value"));
  overridden_keys_.insert(key);
}

}  // namespace ancat::io
