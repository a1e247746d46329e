// Fuzz harness: a campaign's samples.jsonl as `ancat mc --resume` reads it — the campaign record
// checked against a campaign's identity and against its own, the run lines read and checked, and
// campaign.json summarised from them (issue #15).

#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#include "ancat/campaign/campaign_summary.hpp"
#include "ancat/campaign/sample_store.hpp"
#include "fuzz_support.hpp"

namespace {

constexpr std::size_t max_input_bytes = 64 * 1024;

/// The identity of the campaign of tests/fuzz/corpus/samples/ (the first line of its seed).
const nlohmann::json& campaign_identity() {
  static const nlohmann::json identity = [] {
    std::ifstream file(std::string(ANCAT_SOURCE_DIR) + "/tests/fuzz/identity.json");
    return nlohmann::json::parse(std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()));
  }();
  return identity;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ancat;
  if (size > max_input_bytes) return 0;
  const std::filesystem::path path = fuzz::scratch_folder() / "samples.jsonl";
  fuzz::write_file(path, fuzz::text_of(data, size));
  fuzz::guarded([&] { campaign::check_campaign_record(path, campaign_identity()); });
  return fuzz::guarded([&] {
    // Against its own record (what any well-formed first line passes), then the runs.
    const std::string text(fuzz::text_of(data, size));
    const nlohmann::json first = nlohmann::json::parse(text.substr(0, text.find('\n')), nullptr, false);
    if (!first.is_discarded() && first.is_object() && first.contains("campaign"))
      campaign::check_campaign_record(path, first["campaign"]);
    const std::vector<campaign::StoredRun> runs = campaign::read_runs(path);
    campaign::SummaryHeader header{"fuzz", 2, 1, {}};
    for (const campaign::StoredRun& stored : runs) {
      const double speed = stored.run["speed_kmh"].get<double>();
      if (std::find(header.speeds_kmh.begin(), header.speeds_kmh.end(), speed) == header.speeds_kmh.end())
        header.speeds_kmh.push_back(speed);
    }
    const nlohmann::json summary =
        campaign::summarise_campaign(campaign::run_lines(runs), header, damping::DampingSpec{}, campaign_identity());
    (void)summary.dump();
  });
}
