#include "ancat/campaign/campaign_identity.hpp"

#include <fstream>

#include <unistd.h>
#include <sstream>

#include <gtest/gtest.h>

#include <fmt/format.h>

#include "ancat/campaign/campaign_summary.hpp"
#include "ancat/core/sha256.hpp"
#include "ancat/io/catenary_config.hpp"

namespace ancat::campaign {
namespace {

using io::CatenaryCase;
using io::ConfigDocument;
using io::read_catenary_case;
using io::read_run_case;
using io::RunCase;

class CampaignIdentityTest : public ::testing::Test {
 protected:
  nlohmann::json identity_of(const std::string& text, const std::vector<std::string>& overrides,
                             std::uint64_t seed = 1) {
    // One file per test and process: ctest runs the tests of this fixture in parallel.
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() /
        ("ancat_identity_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
         std::to_string(::getpid()) + ".toml");
    std::ofstream(path) << text;
    const ConfigDocument document = ConfigDocument::load(path, overrides);
    const CatenaryCase input = read_catenary_case(document);
    const RunCase run = read_run_case(document, input.spec);
    nlohmann::json identity = campaign_identity(document, path, run, input.spec, seed);
    std::filesystem::remove(path);
    return identity;
  }
  static std::string example() {
    std::ifstream file(std::string(ANCAT_SOURCE_DIR) + "/examples/en50318-2002.toml");
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
  }
  const std::string line_ = example();
  const std::vector<std::string> short_{"layout.span_count=3", "run.distance_m=4"};
  std::vector<std::string> short_and(const std::string& assignment) const {
    std::vector<std::string> overrides = short_;
    overrides.push_back(assignment);
    return overrides;
  }
};

TEST_F(CampaignIdentityTest, TheSameCallIsTheSameCampaign) {
  const nlohmann::json a = identity_of(line_, short_and("mesh.element_length_m=1.0"));
  EXPECT_EQ(a["input_sha256"], core::sha256_hex(line_));
  EXPECT_EQ(a["settings"]["element_length_m"], 1.0);
  EXPECT_FALSE(a["settings"].contains("speed_kmh"));  // the campaign's speeds vary
  // Through JSON text and back, as it is stored in samples.jsonl.
  EXPECT_EQ(campaign_difference(nlohmann::json::parse(a.dump()), a), std::nullopt);
  // run.speed_kmh is a value like any other (the default of --speeds): changing it is refused.
  EXPECT_EQ(campaign_difference(a, identity_of(line_, {"layout.span_count=3", "run.distance_m=4",
                                                         "mesh.element_length_m=1.0", "run.speed_kmh=250"})),
            "run.speed_kmh is 250 here but 300 in the campaign");
}

TEST_F(CampaignIdentityTest, EveryDifferenceIsNamed) {
  const nlohmann::json a = identity_of(line_, short_);
  EXPECT_EQ(campaign_difference(a, identity_of(line_, short_, 2)), "the seed is 2 here but 1 in the campaign");
  EXPECT_EQ(campaign_difference(a, identity_of(line_, {"layout.span_count=3", "run.distance_m=3"})),
            "run.distance_m is 3 here but 4 in the campaign");
  EXPECT_EQ(campaign_difference(a, identity_of(line_, short_and("run.planar=true"))),
            "run.planar is true here but not set in the campaign");
  // The same settings written otherwise: the file differs, nothing else.
  const std::optional<std::string> file = campaign_difference(a, identity_of(line_ + "# note\n", short_));
  ASSERT_TRUE(file.has_value());
  EXPECT_EQ(file->rfind("the input file differs from the campaign's (SHA-256 ", 0), 0u) << *file;
  // The same values through an override instead of the file.
  const nlohmann::json b = identity_of(line_, {"layout.span_count=3", "run.distance_m=4.0"});
  EXPECT_EQ(campaign_difference(a, b), "the --set overrides are [\"layout.span_count=3\",\"run.distance_m=4.0\"] "
                                       "here but [\"layout.span_count=3\",\"run.distance_m=4\"] in the campaign");
  // A default that another ancat resolves otherwise.
  nlohmann::json older = a;
  older["settings"]["newton_tolerance_m"] = 1e-8;
  EXPECT_EQ(campaign_difference(older, a),
            "the resolved setting newton_tolerance_m is 1e-07 here but 1e-08 in the campaign");
  nlohmann::json other_format = a;
  other_format["format"] = 99;
  EXPECT_TRUE(campaign_difference(other_format, a).has_value());
}

// The damping measurements are compared by content: a campaign whose files moved (another checkout,
// another machine) resumes, one whose measurements changed is refused.
TEST_F(CampaignIdentityTest, TheDampingMeasurementsAreComparedByContentWhereverTheyLie) {
  const std::filesystem::path root = std::filesystem::temp_directory_path() /
                                     ("ancat_identity_measurements_" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);  // a folder left by an earlier process of the same id
  std::filesystem::create_directories(root / "here");
  std::filesystem::create_directories(root / "there");
  const std::filesystem::path example = std::string(ANCAT_SOURCE_DIR) + "/examples/damping-measurements-example.csv";
  std::filesystem::copy_file(example, root / "here/m.csv");
  std::filesystem::copy_file(example, root / "there/m.csv");
  std::ofstream(root / "there/changed.csv") << std::ifstream(example).rdbuf() << "\n";
  const auto with = [&](const std::filesystem::path& file) {
    return identity_of(line_, short_and("damping.measurements=" + file.string()));
  };
  const nlohmann::json a = with(root / "here/m.csv");
  EXPECT_EQ(campaign_difference(a, with(root / "there/m.csv")), std::nullopt);
  EXPECT_EQ(campaign_difference(
                a, identity_of(line_, short_and(" damping.measurements = " + (root / "there/m.csv").string()))),
            std::nullopt);  // the override written with spaces, as the reader allows
  const std::optional<std::string> changed = campaign_difference(a, with(root / "there/changed.csv"));
  ASSERT_TRUE(changed.has_value());
  EXPECT_EQ(changed->rfind("the damping measurements differ (SHA-256 ", 0), 0u) << *changed;
  // Only the measurements' path is exempt: another override beside it is still a difference.
  std::vector<std::string> more = short_and("damping.measurements=" + (root / "there/m.csv").string());
  more.push_back("run.planar=true");
  EXPECT_EQ(campaign_difference(a, identity_of(line_, more)), "run.planar is true here but not set in the campaign");
  std::filesystem::remove_all(root);
}

// mesh.contact_fine_range_m belongs to the campaign (a resume with another range is refused), and
// campaign.json's band_adequacy judges it against the analysis section as summary.json's does.
TEST_F(CampaignIdentityTest, AContactFineRangeIsPartOfTheCampaignAndOfItsAdequacy) {
  const std::vector<std::string> fine{"layout.span_count=3", "run.distance_m=4", "mesh.contact_element_length_m=0.1",
                                      "mesh.element_length_m=0.25", "run.time_step_s=1e-4", "analysis.spans=[2, 2]"};
  const nlohmann::json whole = identity_of(line_, fine);
  EXPECT_FALSE(whole["settings"].contains("contact_fine_range_m"));
  const double length = identity_of(line_, short_and("mesh.contact_fine_range_m=[0.0, 10.0]"))["settings"]["line_length_m"];
  const auto ranged = [&](double x1) {
    std::vector<std::string> overrides = fine;
    overrides.push_back(fmt::format("mesh.contact_fine_range_m=[0.0, {}]", x1));
    return identity_of(line_, overrides);
  };
  const nlohmann::json covering = ranged(length), short_of_the_end = ranged(length - 5.0);
  EXPECT_EQ(covering["settings"]["contact_fine_range_m"], nlohmann::json::array({0.0, length}));
  // The settings themselves differ (not only the overrides that gave them).
  for (const auto& [a, b] : {std::pair{covering, short_of_the_end}, std::pair{whole, covering}}) {
    nlohmann::json same_values = b;
    same_values["values"] = a["values"];
    same_values["overrides"] = a["overrides"];
    const std::optional<std::string> difference = campaign_difference(a, same_values);
    ASSERT_TRUE(difference.has_value());
    EXPECT_NE(difference->find("contact_fine_range_m"), std::string::npos) << *difference;
  }
  const auto adequacy = [](const nlohmann::json& identity) {
    return summarise_campaign({}, SummaryHeader{"line", 0, 1, {}}, damping::DampingSpec{}, identity)["band_adequacy"];
  };
  EXPECT_EQ(adequacy(whole)["200Hz"]["adequate"], true);
  EXPECT_EQ(adequacy(covering)["200Hz"]["adequate"], true);
  const nlohmann::json short_one = adequacy(short_of_the_end)["200Hz"];
  EXPECT_EQ(short_one["adequate"], false);
  EXPECT_NE(short_one["reason"].get<std::string>().find("does not reach"), std::string::npos) << short_one;
  EXPECT_EQ(adequacy(short_of_the_end)["20Hz"]["adequate"], true);  // 0.25 m is enough at 20 Hz
  // Without the line's length or the analysis section a range counts only for what it surely covers.
  const nlohmann::json from_the_margin = [&] {  // the last span (120-180 m) with its 60 m: [60, 180]
    std::vector<std::string> overrides = fine;
    overrides.push_back(fmt::format("mesh.contact_fine_range_m=[60.0, {}]", length));
    return identity_of(line_, overrides);
  }();
  EXPECT_EQ(adequacy(from_the_margin)["200Hz"]["adequate"], true);
  for (const char* missing : {"line_length_m", "analysis_range_m"}) {
    nlohmann::json incomplete = from_the_margin;
    incomplete["settings"].erase(missing);
    EXPECT_EQ(adequacy(incomplete)["200Hz"]["adequate"], false) << missing;
  }
}

}  // namespace
}  // namespace ancat::campaign
