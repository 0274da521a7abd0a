#version 460
#extension GL_GOOGLE_include_directive : require
// trace_cells — the compute trace path's cell table from the leaf bricks (lib/trace_cells.h;
// CPU counterpart: core/render/cell_table.h). One thread per leaf brick: it ORs its child slot
// into its cell's mask, and the first leaf of its cell's run (the leaves are in Morton order)
// writes the cell's first-leaf index and its parent's index (the coarse brick, with LOD). The table was zero-filled before (vkCmdFillBuffer); thread
// 0 writes the grid header. OR is order-independent, so the table is the same on every run.
#include "shared/bl_render.h"
#include "shared/bl_types.h"
#include "lib/trace_cells.h"

layout(local_size_x = BL_TRACE_CELLS_WG) in;

layout(push_constant) uniform TraceCellGridBlock { TraceCellGrid grid; };
layout(std430, set = 0, binding = BL_TRACE_BINDING_BRICKS) readonly buffer BricksBuffer { Brick bricks[]; };
layout(std430, set = 0, binding = BL_TRACE_BINDING_CELLS) buffer CellsBuffer { uint cells[]; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i == 0u) {
    for (uint k = 0u; k < 3u; ++k) {
      cells[k] = grid.lo[k];
      cells[4u + k] = grid.dims[k];
    }
    cells[3] = grid.leafBricks;
    cells[7] = grid.cellCount;
  }
  if (i >= grid.leafBricks) return;
  uvec3 c = bricks[i].coord.xyz;
  uint base = BL_TRACE_CELL_HEADER_WORDS +
              cellIndex(leafCell(c, grid.lo), grid.dims) * BL_TRACE_CELL_WORDS;
  uint slot = cellChildSlot(c);
  if (slot < 32u)
    atomicOr(cells[base + 1u], 1u << slot);
  else
    atomicOr(cells[base + 2u], 1u << (slot - 32u));
  bool first = i == 0u;
  if (!first) {
    uvec3 p = bricks[i - 1u].coord.xyz;
    first = any(notEqual(leafCell(p, grid.lo), leafCell(c, grid.lo)));
  }
  if (first) {
    cells[base] = i;
    cells[base + 3u] = bricks[i].coord.w;  // the parent: the cell's brick one level up
  }
}
