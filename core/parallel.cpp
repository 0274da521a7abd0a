#include "parallel.h"

#include <algorithm>
#include <climits>

#if BL_HAVE_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <map>
#include <memory>
#include <mutex>
#else
#include <atomic>
#include <thread>
#include <vector>
#endif

namespace bl {

#if BL_HAVE_TBB

namespace {
// One arena per thread count, kept for the process: a fresh arena per call would make TBB's
// workers migrate into it on every pass (the CPU reference calls parallelFor per dispatch).
tbb::task_arena& arenaFor(unsigned threads) {
  static std::mutex mutex;
  static std::map<unsigned, std::unique_ptr<tbb::task_arena>> arenas;
  std::lock_guard<std::mutex> lock(mutex);
  std::unique_ptr<tbb::task_arena>& arena = arenas[threads];
  if (!arena) arena = std::make_unique<tbb::task_arena>(int(std::min<unsigned>(threads, INT_MAX)));
  return *arena;
}
}  // namespace

void parallelFor(size_t count, unsigned threads, const std::function<void(size_t, size_t)>& body) {
  if (count == 0) return;
  if (threads == 1 || count == 1) {
    body(0, count);
    return;
  }
  // auto_partitioner: ranges split on demand (work stealing), so uneven items balance; each
  // index lies in exactly one range.
  auto run = [&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, count),
                      [&](const tbb::blocked_range<size_t>& r) { body(r.begin(), r.end()); });
  };
  if (threads == 0) {
    run();  // the default arena: one slot per hardware thread
    return;
  }
  arenaFor(threads).execute(run);
}

#else  // std::thread fallback (no TBB)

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

#endif

}  // namespace bl
