#include "parallel.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace bl {

void parallelFor(size_t count, unsigned threads, const std::function<void(size_t, size_t)>& body) {
  if (count == 0) return;
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  size_t chunks = std::min<size_t>(count, size_t(threads) * 8);
  if (threads == 1 || chunks == 1) {
    body(0, count);
    return;
  }
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t c; (c = next.fetch_add(1)) < chunks;) body(count * c / chunks, count * (c + 1) / chunks);
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < std::min<size_t>(threads, chunks); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
}

}  // namespace bl
