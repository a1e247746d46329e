#include "ancat/campaign/sample_statistics.hpp"

#include <atomic>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "ancat/core/task_pool.hpp"

namespace ancat::campaign {
namespace {

TEST(Summary, KnownValues) {
  const Summary s = summarize({4.0, 1.0, 3.0, 2.0, 5.0});
  EXPECT_EQ(s.count, 5);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.variance, 2.5);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(2.5));
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.q1, 2.0);
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  EXPECT_DOUBLE_EQ(s.q3, 4.0);
  EXPECT_DOUBLE_EQ(s.max, 5.0);
  EXPECT_DOUBLE_EQ(s.spread_high, 3.0 + 3.0 * std::sqrt(2.5));
  EXPECT_DOUBLE_EQ(s.standard_error, std::sqrt(2.5) / std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(summarize({1.0, 2.0}).q1, 1.25);  // type-7 interpolation
  EXPECT_EQ(summarize({}).count, 0);
}

TEST(TaskPool, RunsEveryTaskOnceOnAnyThreadCount) {
  for (int threads : {1, 2, 5}) {
    std::vector<std::atomic<int>> calls(37);
    core::run_tasks(calls.size(), threads, [&](std::size_t i) { ++calls[i]; });
    for (const auto& c : calls) EXPECT_EQ(c.load(), 1) << threads;
  }
}

}  // namespace
}  // namespace ancat::campaign
