// dispatch_split.cpp — the per-item cost of the list-walking passes (see dispatch_split.h).
#include "dispatch_split.h"

#include <algorithm>

namespace bl::passes {

uint64_t workPerItem(ShaderId shader, uint32_t editCount) {
  const uint64_t n = std::max<uint32_t>(editCount, 1);
  switch (shader) {
    case ShaderId::EvaluateBricks8:
    case ShaderId::EvaluateBricks16:
    case ShaderId::EvaluateBricks8ColumnShared:
    case ShaderId::EvaluateBricks16ColumnShared:
    case ShaderId::EvaluateBricks8HalfShared:
    case ShaderId::EvaluateBricks16HalfShared:
    case ShaderId::EvaluateBricks8SampleShared:
    case ShaderId::EvaluateBricks16SampleShared:
      return BL_BRICK_SAMPLE_COUNT * n;
    case ShaderId::CountChildren:
      return BL_CHILDREN * n;
    case ShaderId::CullEditsCountLeaf:
    case ShaderId::CullEditsWriteLeaf:
      return 8 * n;
    case ShaderId::CullEditsCount:
    case ShaderId::CullEditsWrite:
    case ShaderId::CullEditsCountWide:
    case ShaderId::CullEditsWriteWide:
      return n;
    default:
      return 0;
  }
}

uint32_t rangeLength(ShaderId shader, uint32_t editCount, uint64_t maxItems, uint64_t maxWork,
                     uint32_t itemAlign) {
  const uint64_t perItem = workPerItem(shader, editCount);
  const uint64_t whole = std::min<uint64_t>(std::max<uint64_t>(maxItems, 1), UINT32_MAX);
  if (perItem == 0 || whole * perItem <= maxWork) return uint32_t(whole);
  uint64_t length = std::max<uint64_t>(maxWork / perItem / itemAlign, 1) * itemAlign;
  // At most kMaxRanges ranges: longer ones beyond that (dispatch_split.h).
  const uint64_t fewest = (whole + kMaxRanges - 1) / kMaxRanges;
  if (length < fewest) length = (fewest + itemAlign - 1) / itemAlign * itemAlign;
  // A range of more than BL_DISPATCH_WIDTH workgroups is dispatched as a grid BL_DISPATCH_WIDTH
  // wide (write_args), which covers whole rows of it: groups past the range's end would run
  // the next range's first items again, concurrently with that range (ranges after the first
  // have no barrier, and cull_edits_write is not idempotent: it clears what it reads). Such a
  // range is therefore a whole number of rows; only the last range may end inside one, where
  // the passes' bound (the item count) stops the overshoot.
  const uint64_t row = uint64_t(BL_DISPATCH_WIDTH) * itemAlign;
  if (length > row && length < whole) {
    const uint64_t down = length / row * row;
    length = (whole + down - 1) / down <= kMaxRanges ? down : (length + row - 1) / row * row;
  }
  return uint32_t(std::min(length, whole));
}

}  // namespace bl::passes
