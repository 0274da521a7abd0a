// test_parallel.cpp — core/parallel.h's contract, in whichever implementation this build has
// (oneTBB with BL_HAVE_TBB, else std::threads): every index exactly once, in contiguous chunks,
// on at most the requested number of threads. Determinism of whole builds across thread counts:
// Construction.DeterministicAcrossThreadCounts (test_culling.cpp).
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "core/parallel.h"

namespace {

TEST(ParallelFor, EveryIndexExactlyOnce) {
  for (size_t count : {size_t(0), size_t(1), size_t(2), size_t(7), size_t(1000), size_t(100003)})
    for (unsigned threads : {0u, 1u, 2u, 3u, 8u, 1024u}) {
      std::vector<std::atomic<int>> seen(count);
      std::atomic<bool> badRange{false};
      bl::parallelFor(count, threads, [&](size_t begin, size_t end) {
        if (begin >= end || end > count) badRange = true;
        for (size_t i = begin; i < end; ++i) seen[i].fetch_add(1);
      });
      EXPECT_FALSE(badRange) << count << " items, " << threads << " threads";
      for (size_t i = 0; i < count; ++i)
        ASSERT_EQ(seen[i].load(), 1) << "index " << i << " of " << count << ", " << threads;
    }
}

// At most `threads` bodies run at once (which threads they are may change over the call: TBB's
// workers join and leave arenas). threads == 1 runs on the calling thread.
TEST(ParallelFor, AtMostTheRequestedThreads) {
  for (unsigned threads : {1u, 2u, 3u}) {
    std::atomic<unsigned> running{0}, most{0};
    std::atomic<bool> offCaller{false};
    const std::thread::id caller = std::this_thread::get_id();
    bl::parallelFor(2000, threads, [&](size_t begin, size_t end) {
      const unsigned now = running.fetch_add(1) + 1;
      for (unsigned m = most.load(); now > m && !most.compare_exchange_weak(m, now);) {
      }
      if (std::this_thread::get_id() != caller) offCaller = true;
      volatile double sink = 0;
      for (size_t i = begin; i < end; ++i)
        for (int k = 0; k < 2000; ++k) sink = sink + double(i * size_t(k));
      running.fetch_sub(1);
    });
    EXPECT_LE(most.load(), threads);
    if (threads == 1) {
      EXPECT_FALSE(offCaller);
    }
  }
}

TEST(ParallelFor, NestedCallsComplete) {
  std::atomic<size_t> total{0};
  bl::parallelFor(16, 2, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i)
      bl::parallelFor(100, 2, [&](size_t b, size_t e) { total += e - b; });
  });
  EXPECT_EQ(total.load(), 1600u);
}

}  // namespace
