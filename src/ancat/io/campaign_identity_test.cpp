#include "ancat/io/campaign_identity.hpp"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "ancat/core/error.hpp"
#include "ancat/core/sha256.hpp"
#include "ancat/io/catenary_config.hpp"

namespace ancat::io {
namespace {

// FIPS 180-4 test vectors (NIST's "SHA256ShortMsg" examples).
TEST(Sha256, MatchesTheFipsTestVectors) {
  EXPECT_EQ(core::sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(core::sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(core::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, OfAFileIsThatOfItsBytes) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "ancat_sha256_test.bin";
  std::string bytes(200000, 'a');  // more than one read buffer
  bytes[123456] = '\0';
  std::ofstream(path, std::ios::binary) << bytes;
  EXPECT_EQ(core::sha256_hex_of_file(path), core::sha256_hex(bytes));
  std::filesystem::remove(path);
  EXPECT_THROW(core::sha256_hex_of_file(path), core::IoError);
}

TEST(ConfigDocument, ValuesAreIndependentOfLayoutCommentsAndNumberForm) {
  const ConfigDocument a = ConfigDocument::parse(
      "# a line\n[run]\nspeed_kmh = 250\ntime_step_s = 5e-4\n[[run.pantograph]]\nmodel = \"dsa380\"\n", "a.toml");
  const ConfigDocument b = ConfigDocument::parse(
      "run.time_step_s = 0.0005\nrun.pantograph = [{model = 'dsa380'}]\n", "b.toml", {"run.speed_kmh=250.0"});
  EXPECT_EQ(a.values(), b.values());
  const std::vector<std::pair<std::string, std::string>> expected{
      {"run.pantograph[0].model", "\"dsa380\""}, {"run.speed_kmh", "250"}, {"run.time_step_s", "0.0005"}};
  EXPECT_EQ(a.values(), expected);
  const ConfigDocument c = ConfigDocument::parse("[run]\nspeed_kmh = 250.5\n", "c.toml");
  EXPECT_EQ(c.values().front().second, "250.5");
}

class CampaignIdentityTest : public ::testing::Test {
 protected:
  nlohmann::json identity_of(const std::string& text, const std::vector<std::string>& overrides,
                             std::uint64_t seed = 1) {
    const std::filesystem::path path = std::filesystem::temp_directory_path() / "ancat_identity_test.toml";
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

}  // namespace
}  // namespace ancat::io
