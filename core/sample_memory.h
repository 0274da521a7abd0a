// sample_memory.h — where BrickAtlas::samples live. A GPU readback fills hundreds of MB of
// freshly allocated memory, and the first touch of every page (a page fault, the kernel zeroing
// it) can cost more than the copy. Large blocks are therefore 2 MiB aligned and, on Linux,
// marked MADV_HUGEPAGE: with transparent huge pages in "madvise" mode (Debian's and Ubuntu's
// default) one fault then backs 2 MiB instead of 4 KiB.
#pragma once
#include <cstddef>

namespace bl {

constexpr size_t kLargeSampleBlock = size_t(8) << 20;  // bytes; smaller blocks: operator new

void* allocateSampleMemory(size_t bytes);
void freeSampleMemory(void* p, size_t bytes);  // the same `bytes` as allocated

}  // namespace bl
