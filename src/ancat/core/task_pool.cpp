#include "ancat/core/task_pool.hpp"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace ancat::core {

void run_tasks(std::size_t count, int threads, const std::function<void(std::size_t)>& task) {
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i = next++; i < count; i = next++) task(i);
  };
  const int extra = std::max(0, std::min(threads, static_cast<int>(count)) - 1);
  std::vector<std::thread> pool;
  for (int t = 0; t < extra; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& thread : pool) thread.join();
}

}  // namespace ancat::core
