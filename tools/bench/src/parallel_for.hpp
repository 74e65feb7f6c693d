#pragma once
// Runs work(i) for i in [0, count) on `jobs` threads: the bench's runs are independent.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace driftless::bench {

template <typename Work>
void parallel_for(std::size_t count, int jobs, Work&& work) {
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i = next++; i < count; i = next++) work(i);
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, jobs); ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
}

}  // namespace driftless::bench
