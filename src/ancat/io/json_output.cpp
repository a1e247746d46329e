#include "ancat/io/json_output.hpp"

#include <sstream>

#include "ancat/core/atomic_file.hpp"

namespace ancat::io {

void write_json(const std::filesystem::path& path, const nlohmann::json& value) {
  core::write_file_atomically(path, value.dump(2) + "\n");
}

std::string csv_text(const std::vector<std::string>& header, const std::vector<std::vector<double>>& rows) {
  std::ostringstream out;
  out.precision(10);
  for (std::size_t i = 0; i < header.size(); ++i) out << (i ? "," : "") << header[i];
  out << '\n';
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) out << (i ? "," : "") << row[i];
    out << '\n';
  }
  return out.str();
}

void write_csv(const std::filesystem::path& path, const std::vector<std::string>& header,
               const std::vector<std::vector<double>>& rows) {
  core::write_file_atomically(path, csv_text(header, rows));
}

}  // namespace ancat::io
