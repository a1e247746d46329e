#include "ancat/core/isolated_call.hpp"

#include <csignal>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace ancat::core {
namespace {

TEST(IsolatedCall, ReturnsTheOutputTheErrorOrHowTheChildDied) {
  std::string big(300000, 'x');  // more than a pipe holds at once
  big[12345] = '\0';
  const IsolatedResult output = run_isolated([&] { return big; });
  ASSERT_TRUE(output.output.has_value());
  EXPECT_EQ(*output.output, big);
  EXPECT_TRUE(output.failure.empty());

  const IsolatedResult thrown = run_isolated([]() -> std::string { throw std::runtime_error("no such dataset"); });
  EXPECT_FALSE(thrown.output.has_value());
  EXPECT_EQ(thrown.error, "no such dataset");
  EXPECT_TRUE(thrown.failure.empty());

  // A crash in the work (a library dereferencing NULL) ends the child only. Under AddressSanitizer
  // its own handler may report the signal and exit instead: the child still ends, abnormally.
  const IsolatedResult crashed = run_isolated([]() -> std::string {
    std::raise(SIGSEGV);
    return "unreachable";
  });
  EXPECT_FALSE(crashed.output.has_value());
  const IsolatedResult aborted = run_isolated([]() -> std::string { std::abort(); });
  EXPECT_FALSE(aborted.output.has_value());
#if defined(__SANITIZE_ADDRESS__)
  EXPECT_FALSE(crashed.failure.empty());
  EXPECT_FALSE(aborted.failure.empty());
#else
  EXPECT_EQ(crashed.failure, "killed by SIGSEGV");
  EXPECT_EQ(aborted.failure, "killed by SIGABRT");
#endif
}

}  // namespace
}  // namespace ancat::core
