// align_up.h — v rounded up to a multiple of a (a = 0: v itself), for buffer offsets and
// pitches on every backend.
#pragma once
#include <cstdint>

namespace bl {

constexpr uint64_t alignUp(uint64_t v, uint64_t a) {
  return a ? (v + a - 1) / a * a : v;
}

}  // namespace bl
