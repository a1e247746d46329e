#include "ancat/io/identify_config.hpp"

#include "ancat/io/identify_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>

#include <fmt/format.h>
#include <hdf5.h>

#include "ancat/core/error.hpp"
#include "ancat/core/isolated_call.hpp"
#include "ancat/io/csv_fields.hpp"
#include "ancat/simulation/memory_estimate.hpp"

namespace ancat::io {

namespace {

/// A point or passage name is written into CSV files (ADR 0007's dialect: no quoting, fields
/// trimmed) and into figure file names: refused if it would break either.
void check_written_name(const ConfigSection& entry, std::string_view key, const std::string& name) {
  if (name.empty()) entry.fail(key, "must not be empty");
  for (const char c : name)
    if (c == ',' || c == '"' || c == '/' || c == '\\' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      entry.fail(key, "must not contain a comma, a quote, / or \\ or a control character (it is written into "
                      "CSV files and figure names)");
  if (name.front() == ' ' || name.back() == ' ')
    entry.fail(key, "'" + name + "' must not begin or end with a blank (CSV fields are trimmed when read back)");
}

std::optional<std::pair<double, double>> window_of(const ConfigSection& section) {
  if (!section.contains("window_s")) return std::nullopt;
  const std::vector<double> w = section.numbers("window_s", {});
  if (w.size() != 2 || !(w[1] > w[0])) section.fail("window_s", "must be [t0, t1] with t1 > t0 (s)");
  return std::pair{w[0], w[1]};
}

/// Checks uniform sampling and fills start and rate.
void set_timing(identification::UpliftRecord& record, const std::vector<double>& time, const std::string& source,
                const std::vector<int>& lines, const std::string& column) {
  if (time.size() < 4)
    throw core::ConfigError(source, lines.empty() ? 0 : lines.back(), column, "fewer than 4 samples");
  const double dt = (time.back() - time.front()) / static_cast<double>(time.size() - 1);
  if (!(dt > 0.0))
    throw core::ConfigError(source, lines.empty() ? 0 : lines[1], column, "time must increase");
  for (std::size_t k = 1; k < time.size(); ++k)
    if (!(std::abs(time[k] - time[k - 1] - dt) <= 1e-6 * dt + 1e-9 * std::abs(time[k])))
      throw core::ConfigError(source, lines.empty() ? 0 : lines[k], column,
                              fmt::format("not uniformly sampled (step {:.9g} s, mean {:.9g} s): resample "
                                          "the record to a uniform time step first",
                                          time[k] - time[k - 1], dt));
  record.start_s = time.front();
  record.sample_rate_hz = 1.0 / dt;
}

identification::UpliftRecord read_csv_record(const std::filesystem::path& path, const std::string& time_column,
                             const std::vector<std::string>& columns) {
  std::ifstream file(path);
  if (!file) throw core::IoError("cannot read record '" + path.string() + "'");
  const std::string source = path.string();
  std::string line;
  int number = 0;
  std::vector<std::string> header;
  std::vector<int> index;  // position of time, then of each column
  std::vector<std::vector<double>> values(columns.size() + 1);
  std::vector<int> lines;
  while (std::getline(file, line)) {
    ++number;
    if (number == 1) strip_byte_order_mark(line);
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const std::vector<std::string> fields = split_csv_line(line);
    if (header.empty()) {
      header = fields;
      std::vector<std::string> wanted{time_column};
      wanted.insert(wanted.end(), columns.begin(), columns.end());
      for (const std::string& name : wanted) {
        const auto found = std::find(header.begin(), header.end(), name);
        if (found == header.end())
          throw core::ConfigError(source, number, name, "no such column in the header");
        index.push_back(static_cast<int>(found - header.begin()));
      }
      continue;
    }
    if (fields.size() != header.size())
      throw core::ConfigError(
          source, number, "row",
          "expected " + std::to_string(header.size()) + " fields, got " + std::to_string(fields.size()));
    for (std::size_t c = 0; c < index.size(); ++c) {
      const std::string& text = fields[static_cast<std::size_t>(index[c])];
      const double v = csv_number(text, source, number, header[static_cast<std::size_t>(index[c])]);
      values[c].push_back(v);
    }
    lines.push_back(number);
  }
  if (header.empty()) throw core::ConfigError(source, number, "header", "empty record");
  identification::UpliftRecord record;
  set_timing(record, values[0], source, lines, time_column);
  for (std::size_t c = 0; c < columns.size(); ++c) record.channels[columns[c]] = std::move(values[c + 1]);
  return record;
}

/// The most samples a dataset of a file of `file_bytes` can honestly hold: 8-byte values, stored
/// compressed at most 1024:1 (deflate's limit is about 1032:1), and never over 2^30. A damaged or
/// crafted header that claims more is refused before anything is allocated (found by fuzzing,
/// issue #15).
std::uint64_t sample_limit(std::uintmax_t file_bytes) {
  return std::min<std::uint64_t>(std::uint64_t{1} << 30, 128u * static_cast<std::uint64_t>(file_bytes) + 1024u);
}

std::vector<double> read_hdf5_dataset(hid_t file, const std::string& name, const std::string& source,
                                      std::uintmax_t file_bytes) {
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0)
    throw core::ConfigError(source, 0, name, "no such dataset in the file");
  const hid_t set = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  if (set < 0) throw core::ConfigError(source, 0, name, "cannot open the dataset");
  // Numbers of at most 8 bytes each (a damaged type of, say, 1 MB per value would make H5Dread
  // calloc a conversion buffer of that size per sample: a hang found by fuzzing).
  const hid_t type = H5Dget_type(set);
  const H5T_class_t type_class = type < 0 ? H5T_NO_CLASS : H5Tget_class(type);
  const std::size_t type_size = type < 0 ? 0 : H5Tget_size(type);
  if (type >= 0) H5Tclose(type);
  if (!((type_class == H5T_FLOAT || type_class == H5T_INTEGER) && type_size >= 1 && type_size <= 8)) {
    H5Dclose(set);
    throw core::ConfigError(source, 0, name, "must hold numbers (float or integer) of at most 8 bytes each");
  }
  const hid_t space = H5Dget_space(set);
  const int rank = space < 0 ? -1 : H5Sget_simple_extent_ndims(space);
  hsize_t size[2] = {0, 0};
  if (rank == 1 && H5Sget_simple_extent_dims(space, size, nullptr) < 0) size[0] = ~hsize_t{0};
  std::vector<double> values;
  herr_t status = -1;
  const bool plausible = rank == 1 && size[0] <= sample_limit(file_bytes);
  if (plausible) {
    values.resize(size[0]);
    status = H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  }
  if (space >= 0) H5Sclose(space);
  H5Dclose(set);
  if (rank != 1) throw core::ConfigError(source, 0, name, "must be a 1-D dataset");
  if (!plausible)
    throw core::ConfigError(source, 0, name,
                            "claims " + std::to_string(size[0]) + " samples, more than a file of " +
                                std::to_string(file_bytes) + " bytes can hold: the file is damaged");
  if (status < 0) throw core::ConfigError(source, 0, name, "cannot be read as double");
  for (double v : values)
    if (!std::isfinite(v)) throw core::ConfigError(source, 0, name, "holds a non-finite value");
  return values;
}

/// The datasets `names` of an HDF5 file, read with libhdf5 in this process.
std::vector<std::vector<double>> read_hdf5_datasets(const std::filesystem::path& path,
                                                    const std::vector<std::string>& names) {
  std::error_code error;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by us
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw core::IoError("cannot open HDF5 record '" + path.string() + "'");
  const std::uintmax_t file_bytes = std::filesystem::file_size(path, error);
  std::vector<std::vector<double>> out;
  try {
    for (const std::string& name : names) out.push_back(read_hdf5_dataset(file, name, path.string(), error ? 0 : file_bytes));
  } catch (...) {
    H5Fclose(file);
    throw;
  }
  H5Fclose(file);
  return out;
}

// The datasets travel from the reading child process as: a tag byte ('D' data, 'C' ConfigError,
// 'I' IoError), then for data each dataset's sample count (uint64) and its doubles; for an error
// its fields separated by '\0'.
std::string encode_datasets(const std::vector<std::vector<double>>& sets) {
  std::string out(1, 'D');
  for (const std::vector<double>& set : sets) {
    const std::uint64_t n = set.size();
    out.append(reinterpret_cast<const char*>(&n), sizeof n);
    out.append(reinterpret_cast<const char*>(set.data()), n * sizeof(double));
  }
  return out;
}

std::vector<std::vector<double>> decode_datasets(const std::string& bytes, std::size_t count, const std::string& source) {
  std::vector<std::vector<double>> out;
  std::size_t at = 1;
  for (std::size_t k = 0; k < count; ++k) {
    std::uint64_t n = 0;
    if (bytes.size() < at + sizeof n) throw core::IoError("reading HDF5 record '" + source + "': short reply");
    std::memcpy(&n, bytes.data() + at, sizeof n);
    at += sizeof n;
    if ((bytes.size() - at) / sizeof(double) < n) throw core::IoError("reading HDF5 record '" + source + "': short reply");
    std::vector<double> set(n);
    std::memcpy(set.data(), bytes.data() + at, n * sizeof(double));
    at += n * sizeof(double);
    out.push_back(std::move(set));
  }
  return out;
}

std::vector<std::string> split_fields(const std::string& text) {
  std::vector<std::string> fields(1);
  for (char c : text) {
    if (c == '\0') fields.emplace_back();
    else fields.back() += c;
  }
  return fields;
}

/// The datasets `names` of an HDF5 file, read in a child process (core::run_isolated): libhdf5
/// 1.10 can dereference NULL on a damaged file (fuzz finding, issue #15), which then ends only the
/// child and comes back as a one-line error naming the file.
std::vector<std::vector<double>> read_hdf5_datasets_isolated(const std::filesystem::path& path,
                                                             const std::vector<std::string>& names) {
  const core::IsolatedResult result = core::run_isolated([&]() -> std::string {
    try {
      return encode_datasets(read_hdf5_datasets(path, names));
    } catch (const core::ConfigError& e) {
      return std::string("C") + e.file() + '\0' + std::to_string(e.line()) + '\0' + e.key() + '\0' + e.reason();
    } catch (const core::IoError& e) {
      return std::string("I") + e.what();
    }
  });
  if (!result.failure.empty())
    throw core::IoError("cannot read HDF5 record '" + path.string() + "': the HDF5 library failed on it (" +
                        result.failure + "): the file is damaged");
  if (!result.output) throw core::IoError("reading HDF5 record '" + path.string() + "': " + result.error);
  const std::string& bytes = *result.output;
  if (!bytes.empty() && bytes[0] == 'C') {
    const std::vector<std::string> f = split_fields(bytes.substr(1));
    if (f.size() == 4) throw core::ConfigError(f[0], std::atoi(f[1].c_str()), f[2], f[3]);
  }
  if (!bytes.empty() && bytes[0] == 'I') throw core::IoError(bytes.substr(1));
  if (bytes.empty() || bytes[0] != 'D') throw core::IoError("reading HDF5 record '" + path.string() + "': bad reply");
  return decode_datasets(bytes, names.size(), path.string());
}

identification::UpliftRecord read_hdf5_record(const std::filesystem::path& path, const std::string& time_column,
                              const std::vector<std::string>& columns) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) throw core::IoError("cannot read record '" + path.string() + "'");
  std::vector<std::string> names{time_column};
  names.insert(names.end(), columns.begin(), columns.end());
  std::vector<std::vector<double>> sets = read_hdf5_datasets_isolated(path, names);
  identification::UpliftRecord record;
  set_timing(record, sets[0], path.string(), {}, time_column);
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (sets[c + 1].size() != sets[0].size())
      throw core::ConfigError(path.string(), 0, columns[c],
                              "has " + std::to_string(sets[c + 1].size()) + " samples, the time " +
                                  std::to_string(sets[0].size()));
    record.channels[columns[c]] = std::move(sets[c + 1]);
  }
  return record;
}

}  // namespace

identification::IdentifySpec read_identify_spec(const ConfigDocument& document) {
  const ConfigSection section = document.root().section("identify");
  const ParameterTable& keys = identify_parameters();
  document.root().reject_unknown_keys(keys.dotted_keys());
  identification::IdentifySpec spec;
  spec.method_name = keys.string(section, "method");
  if (spec.method_name == "era")
    spec.subspace.method = identification::SubspaceMethod::free_decay;
  else if (spec.method_name == "cov-ssi")
    spec.subspace.method = identification::SubspaceMethod::covariance;
  else
    spec.subspace.method = identification::SubspaceMethod::covariance_decay;
  spec.time_column = keys.string(section, "time_column");

  auto& pre = spec.preprocess;
  pre.window_s = window_of(section);
  pre.threshold = keys.number(section, "threshold");
  pre.guard_s = keys.number(section, "guard_s");
  pre.target_rate_hz = keys.number(section, "rate_Hz");
  if (section.contains("cutoff_Hz")) {
    pre.cutoff_hz = section.number("cutoff_Hz", 0.0);
    if (!(*pre.cutoff_hz > 0.0 && *pre.cutoff_hz < 0.5 * pre.target_rate_hz))
      section.fail("cutoff_Hz", "must lie in (0, rate_Hz / 2)");
  }
  pre.filter_order = keys.integer(section, "filter_order");

  const std::vector<double> band = keys.numbers(section, "frequency_range_Hz");
  if (band.size() != 2 || !(band[0] > 0.0 && band[1] > band[0]))
    section.fail("frequency_range_Hz", "must be [f_min, f_max] with 0 < f_min < f_max (Hz)");
  if (!(band[1] < 0.5 * pre.target_rate_hz))
    section.fail("frequency_range_Hz",
                 "f_max must lie below half of rate_Hz (" + std::to_string(pre.target_rate_hz) + ")");
  auto& sub = spec.subspace;
  sub.min_frequency_hz = band[0];
  sub.min_order = keys.integer(section, "min_order");
  sub.max_order = keys.integer(section, "max_order");
  sub.order_step = keys.integer(section, "order_step");
  sub.block_rows = keys.integer(section, "block_rows");
  sub.memory_limit_bytes = simulation::default_memory_limit_bytes();  // ancat identify --max-memory
  if (sub.max_order < sub.min_order) section.fail("max_order", "must be >= min_order");

  auto& c = spec.criteria;
  c.min_frequency_hz = band[0];
  c.max_frequency_hz = band[1];
  c.frequency_tolerance = keys.number(section, "frequency_tolerance");
  c.damping_tolerance = keys.number(section, "damping_tolerance");
  c.min_mac = keys.number(section, "min_mac");
  c.max_damping = keys.number(section, "max_damping");
  c.min_stable_fraction = keys.number(section, "min_stable_fraction");
  spec.weight_by_scatter = keys.string(section, "rayleigh_weights") == "scatter";
  spec.joint = keys.boolean(section, "joint");

  const std::vector<ConfigSection> channels = section.sections("channel");
  if (channels.empty()) section.fail("channel", "at least one [[identify.channel]] is required");
  for (const ConfigSection& entry : channels) {
    const ParameterTable& channel_keys = identify_channel_parameters();
    entry.reject_unknown_keys(channel_keys.keys());
    identification::IdentifyChannel channel;
    channel.column = entry.string("column", "");
    if (channel.column.empty()) entry.fail("column", "required (the column name in the records)");
    channel.point = entry.string("point", channel.column);
    check_written_name(entry, entry.contains("point") ? "point" : "column", channel.point);
    const std::string wire = channel_keys.string(entry, "wire");
    channel.wire = wire == "contact" ? damping::Wire::contact
                   : wire == "messenger" ? damping::Wire::messenger
                                         : damping::Wire::stitch;
    if (!entry.contains("eta")) entry.fail("eta", "required (normalised position in the span, [0, 1])");
    channel.eta = channel_keys.number(entry, "eta");
    for (const identification::IdentifyChannel& other : spec.channels)
      if (other.point == channel.point && other.wire == channel.wire)
        entry.fail("point", "point " + channel.point + " of this wire is given twice");
    spec.channels.push_back(channel);
  }
  const std::vector<ConfigSection> passages = section.sections("passage");
  if (passages.empty()) section.fail("passage", "at least one [[identify.passage]] is required");
  const std::filesystem::path base = std::filesystem::path(document.source_name()).parent_path();
  for (std::size_t k = 0; k < passages.size(); ++k) {
    const ConfigSection& entry = passages[k];
    entry.reject_unknown_keys(identify_passage_parameters().keys());
    identification::IdentifyPassage passage;
    const std::string file = entry.string("file", "");
    if (file.empty()) entry.fail("file", "required (a CSV or HDF5 record)");
    passage.file = std::filesystem::path(file).is_relative() ? base / file : std::filesystem::path(file);
    std::error_code error;  // a name too long for the file system: not found (a fuzz finding, issue #15)
    if (!std::filesystem::is_regular_file(passage.file, error))
      entry.fail("file", "'" + passage.file.string() + "' not found (or not a regular file)");
    passage.name = entry.string("name", std::to_string(k + 1));
    check_written_name(entry, "name", passage.name);
    passage.window_s = window_of(entry);
    spec.passages.push_back(passage);
  }
  return spec;
}

identification::UpliftRecord read_uplift_record(const std::filesystem::path& path, const std::string& time_column,
                                const std::vector<std::string>& columns) {
  const std::string extension = path.extension().string();
  if (extension == ".h5" || extension == ".hdf5") return read_hdf5_record(path, time_column, columns);
  return read_csv_record(path, time_column, columns);
}

}  // namespace ancat::io
