// parallel.h — a deterministic parallel for: each index is processed exactly once and writes
// only its own outputs, so results do not depend on the thread count.
#pragma once
#include <cstddef>
#include <functional>

namespace bl {

// Runs body(begin, end) over [0, count) split into contiguous chunks on `threads` threads
// (0: hardware concurrency).
void parallelFor(size_t count, unsigned threads, const std::function<void(size_t, size_t)>& body);

}  // namespace bl
