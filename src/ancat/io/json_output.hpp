#pragma once
/// \file
/// Result writers: JSON summaries and CSV tables, written atomically.

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ancat::io {

/// Writes `value` as indented JSON to `path` (atomic; creates folders).
void write_json(const std::filesystem::path& path, const nlohmann::json& value);

/// The text of a CSV file with a header row and numeric rows (10 significant digits).
std::string csv_text(const std::vector<std::string>& header, const std::vector<std::vector<double>>& rows);

/// Writes a CSV file with a header row and numeric rows (atomic; 10 significant digits).
void write_csv(const std::filesystem::path& path, const std::vector<std::string>& header,
               const std::vector<std::vector<double>>& rows);

}  // namespace ancat::io
