// FolderLock (issue #15 item 3): a second lock on the same folder is refused and names the holder;
// the lock goes with its holder, also when the holder is killed (no stale lock).
#include "ancat/core/folder_lock.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace ancat::core {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path folder = std::filesystem::temp_directory_path() /
                                       ("ancat-lock-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

TEST(FolderLock, SecondLockIsRefusedAndNamesTheHolder) {
  const auto folder = scratch("second");
  {
    const FolderLock first(folder, "campaign.lock");
    ASSERT_TRUE(first.held());
    const FolderLock second(folder, "campaign.lock");  // another open file description: refused
    EXPECT_FALSE(second.held());
    EXPECT_EQ(second.holder(), std::to_string(::getpid()));
  }
  const FolderLock again(folder, "campaign.lock");  // released with its holder
  EXPECT_TRUE(again.held());
  std::filesystem::remove_all(folder);
}

TEST(FolderLock, AKilledHolderLeavesNoStaleLock) {
  const auto folder = scratch("killed");
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const FolderLock lock(folder, "campaign.lock");
    const char ok = lock.held() ? 'y' : 'n';
    [[maybe_unused]] const ssize_t w = ::write(ready[1], &ok, 1);
    ::pause();  // until killed
    ::_exit(0);
  }
  char ok = 0;
  ASSERT_EQ(::read(ready[0], &ok, 1), 1);
  ASSERT_EQ(ok, 'y');
  EXPECT_FALSE(FolderLock(folder, "campaign.lock").held());  // the child holds it
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(FolderLock(folder, "campaign.lock").held());  // the kernel dropped it with the child
  ::close(ready[0]);
  ::close(ready[1]);
  std::filesystem::remove_all(folder);
}

TEST(FolderLock, AnUnwritableFolderSaysWhy) {
  const FolderLock lock("/nonexistent-ancat-folder", "campaign.lock");
  EXPECT_FALSE(lock.held());
  EXPECT_NE(lock.holder().find("No such file"), std::string::npos) << lock.holder();
}

}  // namespace
}  // namespace ancat::core
