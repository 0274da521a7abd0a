// trace_cells.h — the compute trace path's cell table (shared C++/GLSL): how a leaf brick is
// found from its coordinate without an acceleration structure.
//
// The leaf bricks come in global Morton order of their coordinates (docs/DESIGN.md, "Order"), so
// the leaves of one brick of the level above — a cell of 4 x 4 x 4 leaf positions — are one run
// of consecutive brick indices, ordered by their child slot (the Morton index of coord & 3,
// hierarchy.h's childOffset). A cell therefore needs only the index of its first leaf and a
// 64-bit mask of the slots present: leaf = first + (mask bits below its slot). The table is a
// dense grid of such cells over the leaves' box (TraceCellGrid, bl_render.h), built on the GPU
// by trace_cells.comp.glsl (one thread per leaf: OR its slot bit into the mask; the first leaf
// of a run writes `first`), walked by trace_compute.comp.glsl with a DDA over cells that skips
// an empty cell (28 voxels) in one step.
//
// Layout of the uint array: words 0..7 the TraceCellGrid (lo, leafBricks, dims, cellCount), then
// 4 words per cell:
// first leaf, mask bits 0-31, mask bits 32-63, and the index of the cell's own brick in the level
// above the leaves (its leaves' parent, Brick.coord.w): with LOD its coarse brick, at atlas slot
// leaf bricks + that index (core/passes/pass_list.h). A cell whose mask is 0 holds no leaf (its
// other words are never read).
#ifndef BL_TRACE_CELLS_H
#define BL_TRACE_CELLS_H
#include "../shared/bl_lang.h"

#define BL_TRACE_CELL_HEADER_WORDS 8u
#define BL_TRACE_CELL_WORDS 4u
#define BL_TRACE_CELL_LEAVES 4u  // leaf bricks per cell side (a brick of the level above)

BL_BEGIN

// The child slot (0..63) of leaf coordinate c in its cell: Morton(c & 3) as in childOffset().
BL_FN uint cellChildSlot(uvec3 c) {
  uint x = c.x & 3u, y = c.y & 3u, z = c.z & 3u;
  return (x & 1u) | ((y & 1u) << 1u) | ((z & 1u) << 2u) | ((x & 2u) << 2u) | ((y & 2u) << 3u) |
         ((z & 2u) << 4u);
}

// Index of cell k (0 <= k < dims per axis).
BL_FN uint cellIndex(uvec3 k, uvec3 dims) {
  return k.x + dims.x * (k.y + dims.y * k.z);
}

// The cell of leaf coordinate c, relative to the grid's first cell lo.
BL_FN uvec3 leafCell(uvec3 c, uvec3 lo) {
  return uvec3(c.x / BL_TRACE_CELL_LEAVES - lo.x, c.y / BL_TRACE_CELL_LEAVES - lo.y,
               c.z / BL_TRACE_CELL_LEAVES - lo.z);
}

// Leaves of a cell before slot `slot`: the offset of that slot's leaf from the cell's first.
BL_FN uint cellLeavesBelow(uint maskLo, uint maskHi, uint slot) {
  if (slot < 32u) return uint(bitCount(maskLo & ((1u << slot) - 1u)));
  return uint(bitCount(maskLo)) + uint(bitCount(maskHi & ((1u << (slot - 32u)) - 1u)));
}

BL_FN bool cellHasSlot(uint maskLo, uint maskHi, uint slot) {
  return slot < 32u ? ((maskLo >> slot) & 1u) != 0u : ((maskHi >> (slot - 32u)) & 1u) != 0u;
}

// The slots (as mask words lo = slots 0-31, hi = 32-63) whose child offset lies in the box
// [a, b] (inclusive, per axis, 0..3): a ray segment's leaves in a cell are among those of its
// bounding box, so only they need a box test. Slot bits: x0 1, y0 2, z0 4, x1 8, y1 16, z1 32.
BL_FN uint cellAxisMask(uint v, uint bit0Ones, uint bit0Zeros, uint bit1Ones, uint bit1Zeros) {
  return ((v & 1u) != 0u ? bit0Ones : bit0Zeros) & ((v & 2u) != 0u ? bit1Ones : bit1Zeros);
}

BL_FN uvec2 cellBoxMask(uvec3 a, uvec3 b) {
  uint mx = 0u, my = 0u, mzLo = 0u, mzHi = 0u;
  for (uint v = a.x; v <= b.x; ++v)
    mx |= cellAxisMask(v, 0xAAAAAAAAu, 0x55555555u, 0xFF00FF00u, 0x00FF00FFu);
  for (uint v = a.y; v <= b.y; ++v)
    my |= cellAxisMask(v, 0xCCCCCCCCu, 0x33333333u, 0xFFFF0000u, 0x0000FFFFu);
  for (uint v = a.z; v <= b.z; ++v) {
    // z1 (slot bit 5) picks the word: z = 0, 1 in lo, 2, 3 in hi.
    uint m = (v & 1u) != 0u ? 0xF0F0F0F0u : 0x0F0F0F0Fu;
    if ((v & 2u) != 0u)
      mzHi |= m;
    else
      mzLo |= m;
  }
  return uvec2(mx & my & mzLo, mx & my & mzHi);
}

BL_END
#endif  // BL_TRACE_CELLS_H
