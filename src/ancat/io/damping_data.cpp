#include "ancat/io/damping_data.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "ancat/core/error.hpp"

namespace ancat::io {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream stream(line);
  while (std::getline(stream, field, ',')) {
    const auto first = field.find_first_not_of(" \t\r");
    const auto last = field.find_last_not_of(" \t\r");
    fields.push_back(first == std::string::npos ? "" : field.substr(first, last - first + 1));
  }
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

double number(const std::string& text, const std::string& source, int line, const std::string& column) {
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || !std::isfinite(value))
    throw core::ConfigError(source, line, column, "expected a number, got '" + text + "'");
  return value;
}

}  // namespace

damping::DampingMeasurements parse_damping_measurements(const std::string& text, const std::string& source) {
  static const std::vector<std::string> header{"wire", "point", "eta", "passage", "alpha_per_s", "beta_s"};
  damping::DampingMeasurements result;
  result.source = source;
  std::istringstream stream(text);
  std::string line;
  int number_of_line = 0;
  std::map<std::pair<int, std::string>, std::size_t> index;  // (wire, point) → position
  bool header_seen = false;
  while (std::getline(stream, line)) {
    ++number_of_line;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const std::vector<std::string> fields = split(line);
    if (!header_seen) {
      if (fields != header)
        throw core::ConfigError(source, number_of_line, "header",
                                "expected 'wire,point,eta,passage,alpha_per_s,beta_s'");
      header_seen = true;
      continue;
    }
    if (fields.size() != header.size())
      throw core::ConfigError(source, number_of_line, "row",
                              "expected 6 fields, got " + std::to_string(fields.size()));
    damping::Wire wire;
    if (fields[0] == "contact")
      wire = damping::Wire::contact;
    else if (fields[0] == "messenger")
      wire = damping::Wire::messenger;
    else if (fields[0] == "stitch")
      wire = damping::Wire::stitch;
    else
      throw core::ConfigError(source, number_of_line, "wire",
                              "must be contact, messenger or stitch, got '" + fields[0] + "'");
    if (fields[1].empty()) throw core::ConfigError(source, number_of_line, "point", "must not be empty");
    const double eta = number(fields[2], source, number_of_line, "eta");
    if (!(eta >= 0.0 && eta <= 1.0))
      throw core::ConfigError(source, number_of_line, "eta", "must be in [0, 1]");
    number(fields[3], source, number_of_line, "passage");
    const double alpha = number(fields[4], source, number_of_line, "alpha_per_s");
    const double beta = number(fields[5], source, number_of_line, "beta_s");
    if (alpha < 0.0) throw core::ConfigError(source, number_of_line, "alpha_per_s", "must be >= 0");
    if (beta < 0.0) throw core::ConfigError(source, number_of_line, "beta_s", "must be >= 0");
    const auto key = std::make_pair(static_cast<int>(wire), fields[1]);
    auto found = index.find(key);
    if (found == index.end()) {
      found = index.emplace(key, result.points.size()).first;
      result.points.push_back({wire, fields[1], eta, {}, {}});
    } else if (result.points[found->second].eta != eta) {
      throw core::ConfigError(source, number_of_line, "eta",
                              "point " + fields[1] + " was at eta = " +
                                  std::to_string(result.points[found->second].eta) + " before");
    }
    result.points[found->second].alpha.push_back(alpha);
    result.points[found->second].beta.push_back(beta);
  }
  if (!header_seen || result.points.empty())
    throw core::ConfigError(source, number_of_line, "rows", "no measurement rows");
  return result;
}

damping::DampingMeasurements read_damping_measurements(const std::filesystem::path& path) {
  std::ifstream file(path);
  if (!file) throw core::IoError("cannot read damping measurements '" + path.string() + "'");
  std::ostringstream text;
  text << file.rdbuf();
  return parse_damping_measurements(text.str(), path.string());
}

}  // namespace ancat::io
