#include "ancat/campaign/campaign_progress.hpp"

#include <cmath>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "ancat/campaign/sample_store.hpp"

namespace ancat::campaign {
namespace {

class PartialSummaryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("ancat_partial_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
               std::to_string(::getpid()));
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  nlohmann::json read_partial() const {
    std::ifstream in(partial());
    return nlohmann::json::parse(in);
  }
  std::filesystem::path samples() const { return folder_ / "samples.jsonl"; }
  std::filesystem::path partial() const { return folder_ / "campaign.partial.json"; }

  std::filesystem::path folder_;
  const SummaryHeader header_{"line", 3, 7, {250.0, 280.0}};
  const damping::DampingSpec damping_{};
  const nlohmann::json identity_ = {{"settings", {{"band", "200Hz"}}}};
};

TEST_F(PartialSummaryTest, IsWrittenWhenAskedAndOtherwiseOnlyOnceTheIntervalHasPassed) {
  write_store(samples(), identity_, {});
  PartialSummary summary(samples(), partial(), header_, damping_, identity_, 3600.0);
  summary.write(false);  // constructed just now: the interval has not passed
  EXPECT_FALSE(std::filesystem::exists(partial()));
  summary.write(true);
  ASSERT_TRUE(std::filesystem::exists(partial()));
  const nlohmann::json written = read_partial();
  EXPECT_EQ(written["complete"], false);
  EXPECT_EQ(written["samples"], 3);
  EXPECT_EQ(written["seed"], 7);
  EXPECT_EQ(written["speeds"].size(), 2u);
  EXPECT_EQ(written["settings"]["band"], "200Hz");
  std::filesystem::remove(partial());
  summary.write(false);
  EXPECT_FALSE(std::filesystem::exists(partial()));
}

TEST_F(PartialSummaryTest, AStoreThatCannotBeReadLeavesNoReportAndThrowsNothing) {
  PartialSummary summary(samples(), partial(), header_, damping_, identity_);  // no samples.jsonl
  EXPECT_NO_THROW(summary.write(true));
  EXPECT_FALSE(std::filesystem::exists(partial()));
  std::ofstream(samples()) << "{\"campaign\": 1}\nnot json\n{\"speed_kmh\": 250}\n";  // damaged mid-file
  EXPECT_NO_THROW(summary.write(true));
  EXPECT_FALSE(std::filesystem::exists(partial()));
}

TEST(SummariseStore, IsTheSummaryOfTheStoredRuns) {
  // Three successful samples (maximum 300, 320, 310 N: given out of order), one failed, the
  // constant reference, and a run at a speed the campaign does not list: the summary takes the
  // successful samples only, pantograph by pantograph and cut-off by cut-off, against figures
  // worked out by hand.
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("ancat_summarise_store_" + std::to_string(::getpid()) + ".jsonl");
  const nlohmann::json identity = {{"settings", nlohmann::json::object()}};
  const SummaryHeader header{"line", 4, 1, {200.0}};
  const auto sample = [](int index, double max_leading, double max_trailing) {
    return nlohmann::json{
        {"speed_kmh", 200.0}, {"kind", "stochastic"}, {"index", index}, {"status", "ok"}, {"wall_time_s", 1.5},
        {"pantographs",
         {{{"stats",
            {{"20Hz", {{"max_N", max_leading}, {"std_N", 10.0 + index}}},
             {"200Hz", {{"max_N", max_leading + 50.0}}},
             {"en50367", {{"max_within_350N", true}}}}}},
          {{"stats", {{"20Hz", {{"max_N", max_trailing}}}}}}}}};
  };
  const nlohmann::json constant = {{"speed_kmh", 200.0}, {"kind", "constant"},   {"index", 0},
                                   {"status", "ok"},     {"wall_time_s", 2.0},   {"pantographs",
                                   {{{"stats", {{"20Hz", {{"max_N", 999.0}}}}}}}}};
  std::vector<nlohmann::json> runs{sample(2, 320.0, 200.0), constant, sample(0, 300.0, 100.0),
                                   {{"speed_kmh", 200.0}, {"kind", "stochastic"}, {"index", 3}, {"status", "failed"},
                                    {"message", "Newton failed at t = 1 s"}},
                                   sample(1, 310.0, 150.0)};
  nlohmann::json other = sample(4, 1000.0, 1000.0);
  other["speed_kmh"] = 250.0;
  runs.push_back(other);
  write_store(path, identity, runs);
  const nlohmann::json summary = summarise_store(path, header, damping::DampingSpec{}, identity);
  EXPECT_EQ(summary, summarise_campaign(runs, header, damping::DampingSpec{}, identity));
  std::filesystem::remove(path);

  ASSERT_EQ(summary["speeds"].size(), 1u);
  const nlohmann::json& entry = summary["speeds"]["200"];
  nlohmann::json expected_constant = constant;
  expected_constant.erase("wall_time_s");
  EXPECT_EQ(entry["constant"], expected_constant);
  EXPECT_TRUE(entry["mean_spatial"].is_null());
  const nlohmann::json& stochastic = entry["stochastic"];
  EXPECT_EQ(stochastic["samples_ok"], 3);
  EXPECT_EQ(stochastic["samples_failed"], 1);
  EXPECT_EQ(stochastic["failures"],
            nlohmann::json::parse(R"([{"index": 3, "message": "Newton failed at t = 1 s"}])"));
  const nlohmann::json& max20 = stochastic["pantographs"]["0"]["20Hz"]["max_N"];
  EXPECT_EQ(max20["count"], 3);
  EXPECT_DOUBLE_EQ(max20["mean"].get<double>(), 310.0);
  EXPECT_DOUBLE_EQ(max20["variance"].get<double>(), 100.0);  // ((−10)² + 0² + 10²)/(3 − 1)
  EXPECT_DOUBLE_EQ(max20["min"].get<double>(), 300.0);
  EXPECT_DOUBLE_EQ(max20["q1"].get<double>(), 305.0);  // type 7: 300 + 0.5·(310 − 300)
  EXPECT_DOUBLE_EQ(max20["median"].get<double>(), 310.0);
  EXPECT_DOUBLE_EQ(max20["q3"].get<double>(), 315.0);
  EXPECT_DOUBLE_EQ(max20["max"].get<double>(), 320.0);
  EXPECT_DOUBLE_EQ(max20["standard_error"].get<double>(), 10.0 / std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(stochastic["pantographs"]["0"]["200Hz"]["max_N"]["mean"].get<double>(), 360.0);
  EXPECT_DOUBLE_EQ(stochastic["pantographs"]["0"]["20Hz"]["std_N"]["mean"].get<double>(), 11.0);  // 10, 11, 12
  EXPECT_DOUBLE_EQ(stochastic["pantographs"]["1"]["20Hz"]["max_N"]["mean"].get<double>(), 150.0);
  EXPECT_DOUBLE_EQ(stochastic["pantographs"]["1"]["20Hz"]["max_N"]["variance"].get<double>(), 2500.0);
  EXPECT_FALSE(stochastic["pantographs"]["0"].contains("en50367"));
  EXPECT_FALSE(stochastic["pantographs"]["1"].contains("200Hz"));
}

}  // namespace
}  // namespace ancat::campaign
