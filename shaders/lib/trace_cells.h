// trace_cells.h — the compute trace path's cell table (shared C++/GLSL): how a leaf brick is
// found from its coordinate without an acceleration structure.
//
// The leaf bricks come in global Morton order of their coordinates (docs/DESIGN.md, "Order"), so
// the leaves of one brick of the level above — a cell of 4 x 4 x 4 leaf positions — are one run
// of consecutive brick indices, ordered by their child slot (the Morton index of coord & 3,
// hierarchy.h's childOffset). A cell therefore needs only the index of its first leaf and a
// 64-bit mask of the slots present: leaf = first + (mask bits below its slot).
//
// Three levels over the leaves, as NanoVDB's tree has upper levels over its leaf nodes: blocks of
// 4 x 4 x 4 cells (16 leaf bricks, 112 voxels per side), superblocks of 4 x 4 x 4 blocks (64 leaf
// bricks, 448 voxels per side), and a dense top grid of superblocks over the leaves' box
// (TraceCellGrid, bl_render.h). A superblock that holds a leaf has a block page of 64 block
// words; a block that holds a leaf has a page of 64 cells. An empty superblock costs one word,
// an empty block in an occupied superblock one word of its block page; the walk
// (trace_compute.comp.glsl) reads nothing else there, and crosses an empty superblock, or an
// empty block, in one step.
//
// Layout of the uint array:
//   words 0..7    the TraceCellGrid (lo, leafBricks, dims, blockPages);
//   superCount    the top grid, one word per superblock (traceSuperDims, x fastest): 0 if all its
//                 blocks are empty, else its block page + 1;
//   block pages   64 words each, one per block of the superblock (superBlockSlot: x fastest):
//                 0 empty, else the block's cell page + 1;
//   then pages    BL_TRACE_PAGE_WORDS each, 4 words per cell slot (the cell's slot in its block,
//                 as cellChildSlot one level up): first leaf, mask bits 0-31, mask bits 32-63, the
//                 index of the cell's own brick in the level above the leaves (its leaves'
//                 parent, Brick.coord.w): with LOD its coarse brick, at atlas slot leaf bricks
//                 + that index (core/passes/pass_list.h). A cell whose mask is 0 holds no leaf.
// The header, the top grid and the block pages come from the CPU (render_step.cpp: block pages
// and pages are numbered in leaf order, so the table is the same on every run);
// trace_cells.comp.glsl fills the pages, one thread per leaf, into zeros.
#ifndef BL_TRACE_CELLS_H
#define BL_TRACE_CELLS_H
#include "../shared/bl_lang.h"

#define BL_TRACE_CELL_HEADER_WORDS 8u
#define BL_TRACE_CELL_WORDS 4u
#define BL_TRACE_CELL_LEAVES 4u   // leaf bricks per cell side (a brick of the level above)
#define BL_TRACE_BLOCK_CELLS 4u   // cells per block side (a brick two levels above the leaves)
#define BL_TRACE_BLOCK_LEAVES 16u // leaf bricks per block side
#define BL_TRACE_SUPER_BLOCKS 4u  // blocks per superblock side
#define BL_TRACE_PAGE_WORDS (64u * BL_TRACE_CELL_WORDS)  // 256: 1 KiB a page
#define BL_TRACE_BLOCK_PAGE_WORDS 64u  // a superblock's blocks: 256 B a block page

BL_BEGIN

// The child slot (0..63) of leaf coordinate c in its cell: Morton(c & 3) as in childOffset().
BL_FN uint cellChildSlot(uvec3 c) {
  uint x = c.x & 3u, y = c.y & 3u, z = c.z & 3u;
  return (x & 1u) | ((y & 1u) << 1u) | ((z & 1u) << 2u) | ((x & 2u) << 2u) | ((y & 2u) << 3u) |
         ((z & 2u) << 4u);
}

// Index of k in a dense grid of `dims` (x fastest, 0 <= k < dims per axis): a superblock's
// top-grid word.
BL_FN uint blockIndex(uvec3 k, uvec3 dims) {
  return k.x + dims.x * (k.y + dims.y * k.z);
}

// The block of leaf coordinate c, relative to the grid's first block lo.
BL_FN uvec3 leafBlock(uvec3 c, uvec3 lo) {
  return uvec3(c.x / BL_TRACE_BLOCK_LEAVES - lo.x, c.y / BL_TRACE_BLOCK_LEAVES - lo.y,
               c.z / BL_TRACE_BLOCK_LEAVES - lo.z);
}

// The slot (0..63) of leaf coordinate c's cell in its block.
BL_FN uint blockCellSlot(uvec3 c) {
  return cellChildSlot(uvec3(c.x / BL_TRACE_CELL_LEAVES, c.y / BL_TRACE_CELL_LEAVES,
                             c.z / BL_TRACE_CELL_LEAVES));
}

// Superblocks per axis over `dims` blocks (the last ones may reach past the blocks' box).
BL_FN uvec3 traceSuperDims(uvec3 dims) {
  return (dims + (BL_TRACE_SUPER_BLOCKS - 1u)) / BL_TRACE_SUPER_BLOCKS;
}

// The slot (0..63) of block k in its superblock's block page (x fastest).
BL_FN uint superBlockSlot(uvec3 k) {
  return (k.x & 3u) + BL_TRACE_SUPER_BLOCKS * ((k.y & 3u) + BL_TRACE_SUPER_BLOCKS * (k.z & 3u));
}

// The first word of the top grid, of the block pages, and of the pages, of a table over `dims`
// blocks with `blockPages` block pages.
BL_FN uint superWordsBase() {
  return BL_TRACE_CELL_HEADER_WORDS;
}
BL_FN uint blockPagesBase(uvec3 dims) {
  uvec3 s = traceSuperDims(dims);
  return superWordsBase() + s.x * s.y * s.z;
}
BL_FN uint pagesBase(uint blockPages, uvec3 dims) {
  return blockPagesBase(dims) + blockPages * BL_TRACE_BLOCK_PAGE_WORDS;
}

// The word of block k (relative to the grid's first block) in the block page its superblock's
// top-grid word `superWord` (not 0) names.
BL_FN uint blockWordIndex(uint superWord, uvec3 k, uvec3 dims) {
  return blockPagesBase(dims) + (superWord - 1u) * BL_TRACE_BLOCK_PAGE_WORDS + superBlockSlot(k);
}

// The first word of page p (pages0: pagesBase).
BL_FN uint pageBase(uint page, uint pages0) {
  return pages0 + page * BL_TRACE_PAGE_WORDS;
}

// The first word of the cell at `slot` of the page at `page0` (pageBase).
BL_FN uint pageCellBase(uint page0, uint slot) {
  return page0 + slot * BL_TRACE_CELL_WORDS;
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
