#version 460
#extension GL_GOOGLE_include_directive : require
// trace_compute — the render step's trace pass without ray tracing (Vulkan 1.2 compute; C++
// counterpart: core/render/cpu_tracer.cpp). One thread per pixel. Candidate bricks come from the
// construction's own hierarchy instead of an acceleration structure: the cell table of
// lib/trace_cells.h (a dense top grid of superblocks of 4 x 4 x 4 blocks of 4 x 4 x 4 cells, a
// block page per occupied superblock, a page of cells per occupied block; a cell is a brick of
// the level above the leaves) is walked by a 3D DDA in cell order that crosses an empty
// superblock (top-grid word 0), or an empty block (block word 0), in one step, as NanoVDB's HDDA skips an empty node, and reads nothing in an empty cell beyond its
// mask; in an occupied cell the leaves in its mask that the ray crosses
// are sorted by entry key (entry t, then brick index: the ray-query path's order) in windows of
// BL_TRACE_WINDOW and marched in order with the same rayMarchBrick (lib/trace.h rules,
// trace_common.glsl) as the ray-query path, a PENDING refinement continuing into the next brick.
// LOD (pc.coarseBand > 0): where a ray enters an occupied cell with its pixel at least as wide
// as a coarse voxel (lib/trace.h lodUseCoarse), it marches the cell's own coarse brick (the level
// above the leaves, 8^3 samples 4 voxels apart; cell word 3, at atlas slot leaf bricks + j)
// instead of its leaves, over the span from the first entry to the last exit of the leaves it
// crosses there (the surface lies in leaf bricks: a cell's empty corners cost no steps); the
// pixel only grows farther on, so the rest of the ray stays coarse.
// Bindings, sampling and shading: trace_common.glsl.
#include "shared/bl_render.h"
#include "shared/bl_types.h"

layout(std430, set = 0, binding = BL_SLOT_SRC_CELLS) readonly buffer CellsBuffer { uint cells[]; };
layout(std430, set = 0, binding = BL_SLOT_COARSE_BRICKS) readonly buffer CoarseBricksBuffer { Brick coarseBricks[]; };
uint traceLeafCount() { return cells[3]; }  // TraceCellGrid.leafBricks
#define BL_TRACE_LOD 1

#include "trace_common.glsl"
#include "lib/hierarchy.h"
#include "lib/trace_cells.h"

// The lowest slot of a cell mask's rest (lo: slots 0-31, hi: 32-63; not both 0), taken out.
uint popSlot(inout uint restLo, inout uint restHi) {
  uint slot;
  if (restLo != 0u) {
    slot = uint(findLSB(restLo));
    restLo &= restLo - 1u;
  } else {
    slot = 32u + uint(findLSB(restHi));
    restHi &= restHi - 1u;
  }
  return slot;
}

// The ray's clip to the box of leaf coordinate c (the ray-query path's box: trace_common.glsl's
// brickLo, far corner plus 7 voxels).
vec2 leafBoxClip(uvec3 c, vec3 o, vec3 invDir, float tMin) {
  const vec3 lo = vec3(c * BL_BRICK_CELLS) * pc.voxelSize;
  return rayBoxClip(o, invDir, lo, lo + float(BL_BRICK_CELLS) * pc.voxelSize, tMin);
}

// Marches the ray through the occupied cell whose table words start at `base` and whose first
// leaf coordinate is cellLeaf (its leaves in entry order, or with LOD its coarse brick), entered
// at tIn and left at tOut; cellLo is the cell's corner, grid-relative.
void traceCell(inout RayMarch r, uint base, uvec3 cellLeaf, vec3 cellLo, vec3 o, vec3 dir,
               vec3 invDir, float tMin, float tMax, float tIn, float tOut) {
  const uint maskLo = cells[base + 1u], maskHi = cells[base + 2u];
  // Only the leaves of the bounding box of the ray's segment in this cell can be crossed
  // (widened by 1/64 leaf against rounding: the exact box test below decides, so a larger
  // box only costs tests, a smaller one would lose bricks the ray-query path marches).
  const float leaf = float(BL_BRICK_CELLS) * pc.voxelSize;
  vec3 u0 = (o + dir * tIn - cellLo) * (1.0f / leaf), u1 = (o + dir * tOut - cellLo) * (1.0f / leaf);
  const float margin = 1.0f / 64.0f;
  uvec3 boxLo = uvec3(clamp(ivec3(floor(min(u0, u1) - margin)), ivec3(0), ivec3(3)));
  uvec3 boxHi = uvec3(clamp(ivec3(floor(max(u0, u1) + margin)), ivec3(0), ivec3(3)));
  uvec2 inBox = cellBoxMask(boxLo, boxHi);
  const uint first = cells[base];
  const float lodScale = lodFootprintScale(pc.tanHalfFovY, pc.height);
  const float coarseVoxel = BL_LOD_COARSE_VOXELS * pc.voxelSize;
  if (pc.coarseBand > 0.0f && lodUseCoarse(lodTravelled, tIn, lodScale, coarseVoxel)) {
    // LOD: the cell's coarse brick, over the ray's span through the leaves it crosses here
    // (the surface lies in leaf bricks): from the first leaf entry to the last exit.
    float spanLo = kInf, spanHi = -kInf;
    uint restLo = maskLo & inBox.x, restHi = maskHi & inBox.y;
    while ((restLo | restHi) != 0u) {
      const uint slot = popSlot(restLo, restHi);
      vec2 s = leafBoxClip(cellLeaf + childOffset(slot), o, invDir, tMin);
      s.y = min(s.y, tMax);
      if (s.x > s.y) continue;
      spanLo = min(spanLo, s.x);
      spanHi = max(spanHi, s.y);
    }
    if (spanLo <= spanHi)
      rayMarchBrick(r, traceLeafCount() + cells[base + 3u], o, dir, invDir, spanLo, spanHi,
                    defaultTraceParams(coarseVoxel));
    return;
  }
  // This cell's leaves in entry order, BL_TRACE_WINDOW at a time.
  const TraceParams params = defaultTraceParams(pc.voxelSize);
  float keyT[BL_TRACE_WINDOW];
  uint keyB[BL_TRACE_WINDOW];
  float lastT = -kInf;
  uint lastB = 0u;
  bool more = true;
  while (more && !r.done) {
    more = false;
    uint count = 0u;
    // The leaves of the cell in slot order are first, first + 1, ...: a slot's brick is
    // first + the leaves below it.
    uint restLo = maskLo & inBox.x, restHi = maskHi & inBox.y;
    while ((restLo | restHi) != 0u) {
      const uint slot = popSlot(restLo, restHi);
      uint b = first + cellLeavesBelow(maskLo, maskHi, slot);
      vec2 s = leafBoxClip(cellLeaf + childOffset(slot), o, invDir, tMin);
      if (s.x > min(s.y, tMax) || !keyLess(lastT, lastB, s.x, b)) continue;
      if (windowOffer(keyT, keyB, count, s.x, b) != BL_WINDOW_INSERTED) more = true;
    }
    for (uint i = 0u; i < count && !r.done; ++i) {
      lastT = keyT[i];
      lastB = keyB[i];
      rayMarchBrick(r, keyB[i], o, dir, invDir, tMin, tMax, params);
    }
  }
}

// Traces o + t * dir for t in [tMin, tMax], with the CPU tracer's rules.
TraceHit traceRay(vec3 o, vec3 dir, float tMin, float tMax) {
  const vec3 invDir = vec3(safeInverse(dir.x), safeInverse(dir.y), safeInverse(dir.z));
  RayMarch r = rayMarchBegin();
  const uvec3 blockLo = uvec3(cells[0], cells[1], cells[2]);
  const uvec3 blockDims = uvec3(cells[4], cells[5], cells[6]);
  const uint blockPages = cells[7];
  const uvec3 superDims = traceSuperDims(blockDims);
  const uint supers0 = superWordsBase(), pages0 = pagesBase(blockPages, blockDims);
  // The DDA runs over cells (BL_TRACE_CELL_LEAVES leaf bricks, 28 voxels, per side), in
  // grid-relative units, over the top grid's box.
  const uvec3 gridLo = blockLo * BL_TRACE_BLOCK_CELLS;
  const ivec3 dims = ivec3(blockDims * BL_TRACE_BLOCK_CELLS);
  const float size = float(BL_TRACE_CELL_LEAVES * BL_BRICK_CELLS) * pc.voxelSize;
  const vec3 lo = vec3(gridLo) * size;
  vec2 span = rayBoxClip(o, invDir, lo, lo + vec3(dims) * size, tMin);
  const float tEnd = min(span.y, tMax);
  if (span.x > tEnd) return rayMarchEnd(r);

  // DDA set-up at the grid entry (Amanatides & Woo, as core/render/grid_walk.h, in float).
  vec3 entry = (o + dir * span.x - lo) * (1.0f / size);
  ivec3 k = clamp(ivec3(floor(entry)), ivec3(0), dims - 1);
  ivec3 stepDir = ivec3(dir.x < 0.0f ? -1 : 1, dir.y < 0.0f ? -1 : 1, dir.z < 0.0f ? -1 : 1);
  vec3 next = vec3(k + max(stepDir, ivec3(0))) * size + lo;
  vec3 tNext = max((next - o) * invDir, vec3(span.x));
  vec3 tDelta = abs(invDir) * size;

  float tIn = span.x;  // where the ray enters the current cell
  const int maxCells = dims.x + dims.y + dims.z;
  // The block of the cell k, its superblock's top-grid word and its own block word.
  uvec3 block = uvec3(0xffffffffu);
  uint superWord = 0u, page = 0u;
  for (int visited = 0; visited < maxCells && !r.done; ++visited) {
    const float tOut = min(min(min(tNext.x, tNext.y), tNext.z), tEnd);
    // The block's words, read once per block the walk enters.
    const uvec3 kb = uvec3(k) / BL_TRACE_BLOCK_CELLS;
    if (any(notEqual(kb, block))) {
      block = kb;
      superWord = cells[supers0 + blockIndex(kb / BL_TRACE_SUPER_BLOCKS, superDims)];
      page = superWord == 0u ? 0u : cells[blockWordIndex(superWord, kb, blockDims)];
    }
    if (page == 0u) {
      // An empty block, or an empty superblock around it: one step to where the ray leaves it
      // (as NanoVDB's HDDA skips an empty node). Along each axis, the cell faces left in it
      // before its own exit face; the ray leaves through the first exit face; every axis then
      // advances by the faces it crossed before that (at most those left).
      const int side = superWord == 0u ? int(BL_TRACE_BLOCK_CELLS * BL_TRACE_SUPER_BLOCKS)
                                   : int(BL_TRACE_BLOCK_CELLS);
      const ivec3 ahead = ivec3(greaterThan(stepDir, ivec3(0)));
      const ivec3 left = ahead * (side - 1) + (1 - 2 * ahead) * (k & (side - 1));
      const vec3 tLeave = tNext + vec3(left) * tDelta;
      const int e = tLeave.x < tLeave.y ? (tLeave.x < tLeave.z ? 0 : 2)
                                        : (tLeave.y < tLeave.z ? 1 : 2);
      const float tx = tLeave[e];
      if (tx >= tEnd) break;
      for (int b = 0; b < 3; ++b) {
        const int crossed =
            b == e ? left[b] + 1
                   : (tx > tNext[b] ? min(int(ceil((tx - tNext[b]) / tDelta[b])), left[b]) : 0);
        k[b] += stepDir[b] * crossed;
        tNext[b] += float(crossed) * tDelta[b];
      }
      if (any(lessThan(k, ivec3(0))) || any(greaterThanEqual(k, dims))) break;
      tIn = tx;
      continue;
    }
    const uint base = pageCellBase(pageBase(page - 1u, pages0), cellChildSlot(uvec3(k)));
    if ((cells[base + 1u] | cells[base + 2u]) != 0u) {
      const uvec3 cell = gridLo + uvec3(k);
      traceCell(r, base, cell * BL_TRACE_CELL_LEAVES, vec3(cell) * size, o, dir, invDir, tMin,
                tMax, tIn, tOut);
    }
    // The next cell along the ray.
    int a = tNext.x < tNext.y ? (tNext.x < tNext.z ? 0 : 2) : (tNext.y < tNext.z ? 1 : 2);
    if (tNext[a] >= tEnd) break;
    k[a] += stepDir[a];
    if (k[a] < 0 || k[a] >= dims[a]) break;
    tIn = tNext[a];
    tNext[a] += tDelta[a];
  }
  return rayMarchEnd(r);
}

#include "trace_pixel.glsl"
