// Fuzz harness: `ancat identify`'s input — the identify TOML and a CSV record, given as one input:
// the TOML, a line "%%records%%", then the CSV (written as records.csv beside the TOML) — through
// read_identify_spec and the record reader of every passage and channel (issue #15).

#include "ancat/io/identify_config.hpp"
#include "ancat/io/toml_config.hpp"
#include "fuzz_support.hpp"

namespace {

constexpr std::size_t max_input_bytes = 64 * 1024;
constexpr std::string_view separator = "\n%%records%%\n";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ancat;
  if (size > max_input_bytes) return 0;
  const std::string_view input = fuzz::text_of(data, size);
  const std::size_t cut = input.find(separator);
  const std::string_view toml = input.substr(0, cut);
  const std::string_view csv = cut == std::string_view::npos ? std::string_view() : input.substr(cut + separator.size());
  return fuzz::guarded([&] {
    fuzz::write_file(fuzz::scratch_folder() / "records.csv", csv);
    const io::ConfigDocument document =
        io::ConfigDocument::parse(toml, (fuzz::scratch_folder() / "identify.toml").string());
    const identification::IdentifySpec spec = io::read_identify_spec(document);
    std::vector<std::string> columns;
    for (const identification::IdentifyChannel& channel : spec.channels) columns.push_back(channel.column);
    for (const identification::IdentifyPassage& passage : spec.passages) {
      // Only the scratch folder's files: a fuzzed absolute path must not read the machine's files.
      if (passage.file.parent_path() != fuzz::scratch_folder()) continue;
      const identification::UpliftRecord record = io::read_uplift_record(passage.file, spec.time_column, columns);
      fuzz::require_finite(record.start_s, "record start");
      fuzz::require_finite(record.sample_rate_hz, "record sample rate");
      if (!(record.sample_rate_hz > 0.0)) fuzz::finding("sample rate not > 0");
      for (const auto& [name, values] : record.channels)
        for (double v : values) fuzz::require_finite(v, "record column " + name);
    }
  });
}
