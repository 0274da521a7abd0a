// sample_memory.cpp — see sample_memory.h.
#include "sample_memory.h"

#include <cstdlib>
#include <new>

#ifdef __linux__
#include <sys/mman.h>
#endif
#ifdef _WIN32
#include <malloc.h>  // _aligned_malloc
#endif

namespace bl {

namespace {
constexpr size_t kHugePage = size_t(2) << 20;
size_t roundUp(size_t bytes) {
  return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}
}  // namespace

void* allocateSampleMemory(size_t bytes) {
  if (bytes < kLargeSampleBlock) return ::operator new(bytes);
#ifdef _WIN32
  void* p = _aligned_malloc(roundUp(bytes), kHugePage);
#else
  void* p = std::aligned_alloc(kHugePage, roundUp(bytes));
#endif
  if (!p) throw std::bad_alloc();
#ifdef __linux__
  madvise(p, roundUp(bytes), MADV_HUGEPAGE);  // advice only: ignored where THP is off
#endif
  return p;
}

void freeSampleMemory(void* p, size_t bytes) {
  if (bytes < kLargeSampleBlock) {
    ::operator delete(p);
    return;
  }
#ifdef _WIN32
  _aligned_free(p);
#else
  std::free(p);
#endif
}

}  // namespace bl
