// parallel.h — a deterministic parallel for: each index is processed exactly once and writes
// only its own outputs, so results do not depend on the thread count.
#pragma once
#include <cstddef>
#include <functional>

namespace bl {

// Runs body(begin, end) over [0, count) split into contiguous chunks on at most `threads`
// threads (0: all the hardware's; 1: body(0, count) on the calling thread). Which chunks and on
// which thread is unspecified: body must only write outputs of its own indices.
//
// Two implementations, chosen by CMake (core/CMakeLists.txt): oneTBB's parallel_for (in a
// task_arena of `threads` slots when threads != 0) where TBB is found (BL_HAVE_TBB; Linux,
// MSVC with vcpkg's tbb), else std::threads started per call (the MinGW cross build: Debian has
// no MinGW TBB). oneTBB never runs more threads than the hardware has, whatever `threads` says.
void parallelFor(size_t count, unsigned threads, const std::function<void(size_t, size_t)>& body);

}  // namespace bl
