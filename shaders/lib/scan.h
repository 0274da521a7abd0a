// scan.h — integer helpers of the prefix-sum passes and of write_args (shared C++/GLSL).
#ifndef BL_SCAN_H
#define BL_SCAN_H
#include "../shared/bl_passes.h"

BL_BEGIN

// a + b, clamped at 0xffffffff. Saturating addition of non-negative numbers is associative,
// so a blocked scan still equals the sequential one, and a pool total too large for 32 bits
// reads as 0xffffffff (always over any capacity) instead of wrapping to a small number.
BL_FN uint saturatingAdd(uint a, uint b) {
  uint s = a + b;
  return s < a ? 0xffffffffu : s;
}

// ceil(n / 2^s) for any s (shifts of 32 or more are undefined in both languages).
BL_FN uint ceilShift(uint n, uint s) {
  if (n == 0u) return 0u;
  if (s >= 32u) return 1u;
  return ((n - 1u) >> s) + 1u;
}

// Items of scan level k when level 0 holds n: one per BL_SCAN_BLOCK^k items.
BL_FN uint scanLevelItems(uint n, uint k) { return ceilShift(n, k * BL_SCAN_LOG2_BLOCK); }

// Workgroups of the BL_ARGS_* entry `entry` covering n items.
BL_FN uint argsGroups(uint n, uint entry) {
  if (entry == BL_ARGS_PER_ITEM) return n;
  if (entry == BL_ARGS_PER_THREAD) return ceilShift(n, BL_WG_LINEAR_LOG2);
  if (entry < BL_ARGS_SCAN + BL_SCAN_MAX_LEVELS)
    return ceilShift(n, (entry - BL_ARGS_SCAN + 1u) * BL_SCAN_LOG2_BLOCK);
  return 0u;
}

// Items of range r of a pass split into ranges of `length` items (core/passes/dispatch_split.h)
// when n items are counted: [r * length, (r + 1) * length) clipped to [0, n). The planner keeps
// r * length below 2^32 (r < ceil(capacity / length)).
BL_FN uint rangeItems(uint n, uint r, uint length) {
  uint base = r * length;
  return n > base ? min(n - base, length) : 0u;
}

BL_END
#endif  // BL_SCAN_H
