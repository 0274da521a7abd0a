#version 460
#extension GL_GOOGLE_include_directive : require
// trace_cells — the pages of the compute trace path's cell table from the leaf bricks
// (lib/trace_cells.h; CPU counterpart: core/render/cell_table.h). The header, the top grid
// (superblock -> block page + 1) and the block pages (block -> page + 1) were uploaded and the
// pages zero-filled before. One thread per leaf brick:
// it ORs its slot into its cell's mask, and the first leaf of its cell's run (the leaves are in
// Morton order) writes the cell's first-leaf index and its parent's index (the coarse brick,
// with LOD). OR is order-independent, so the
// table is the same on every run.
#include "shared/bl_render.h"
#include "shared/bl_types.h"
#include "lib/trace_cells.h"

layout(local_size_x = BL_TRACE_CELLS_WG) in;

layout(push_constant) uniform TraceCellGridBlock { TraceCellGrid grid; };
layout(std430, set = 0, binding = BL_SLOT_SRC_BRICKS) readonly buffer BricksBuffer { Brick bricks[]; };
layout(std430, set = 0, binding = BL_SLOT_CELLS) buffer CellsBuffer { uint cells[]; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= grid.leafBricks) return;
  uvec3 c = bricks[i].coord.xyz;
  // A leaf outside the planned top grid, or in a block without a page, would mean the CPU's leaf
  // list and the GPU's differ: write nothing rather than out of bounds.
  uvec3 kb = leafBlock(c, grid.lo);
  if (any(greaterThanEqual(kb, grid.dims))) return;
  uint superWord = cells[superWordsBase() + blockIndex(kb / BL_TRACE_SUPER_BLOCKS,
                                                   traceSuperDims(grid.dims))];
  if (superWord == 0u) return;
  uint entry = cells[blockWordIndex(superWord, kb, grid.dims)];
  if (entry == 0u) return;
  uint page = entry - 1u;
  uint p0 = pageBase(page, pagesBase(grid.blockPages, grid.dims));
  uint base = pageCellBase(p0, blockCellSlot(c));
  uint slot = cellChildSlot(c);
  atomicOr(cells[base + (slot < 32u ? 1u : 2u)], 1u << (slot & 31u));
  bool first = i == 0u;
  if (!first)
    first = any(notEqual(bricks[i - 1u].coord.xyz / BL_TRACE_CELL_LEAVES, c / BL_TRACE_CELL_LEAVES));
  if (first) {
    cells[base] = i;
    cells[base + 3u] = bricks[i].coord.w;  // the parent: the cell's brick one level up
  }
}
