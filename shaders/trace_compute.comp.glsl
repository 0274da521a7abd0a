#version 460
#extension GL_GOOGLE_include_directive : require
// trace_compute — the render step's trace pass without ray tracing (Vulkan 1.2 compute; C++
// counterpart: core/render/cpu_tracer.cpp). One thread per pixel. Candidate bricks come from the
// construction's own hierarchy instead of an acceleration structure: the cell table of
// lib/trace_cells.h (one cell per brick of the level above the leaves, built by trace_cells from
// the leaf bricks) is walked by a 3D DDA in cell order, an empty cell (28 voxels) skipped in one
// step as NanoVDB's HDDA skips an empty node; in an occupied cell the leaves in its mask that the
// ray crosses are sorted by entry key (entry t, then brick index: the ray-query path's order) in
// windows of BL_TRACE_WINDOW and marched in order with the same rayMarchBrick (lib/trace.h rules,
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

layout(std430, set = 0, binding = BL_TRACE_BINDING_CELLS) readonly buffer CellsBuffer { uint cells[]; };
layout(std430, set = 0, binding = BL_TRACE_BINDING_COARSE_BRICKS) readonly buffer CoarseBricksBuffer { Brick coarseBricks[]; };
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

// Traces o + t * dir for t in [tMin, tMax], with the CPU tracer's rules.
TraceHit traceRay(vec3 o, vec3 dir, float tMin, float tMax) {
  TraceParams params = defaultTraceParams(pc.voxelSize);
  const vec3 invDir = vec3(safeInverse(dir.x), safeInverse(dir.y), safeInverse(dir.z));
  RayMarch r = rayMarchBegin();
  const uvec3 gridLo = uvec3(cells[0], cells[1], cells[2]);
  const ivec3 dims = ivec3(cells[4], cells[5], cells[6]);
  // Cells are BL_TRACE_CELL_LEAVES leaf bricks (28 voxels) per side, in grid-relative units.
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

  // Leaf bricks are 7 voxels; a cell is BL_TRACE_CELL_LEAVES of them per side.
  const float leaf = float(BL_BRICK_CELLS) * pc.voxelSize;
  float tIn = span.x;  // where the ray enters the current cell
  float keyT[BL_TRACE_WINDOW];
  uint keyB[BL_TRACE_WINDOW];
  const int maxCells = dims.x + dims.y + dims.z;
  const float lodScale = lodFootprintScale(pc.tanHalfFovY, pc.height);
  const float coarseVoxel = BL_LOD_COARSE_VOXELS * pc.voxelSize;
  const TraceParams coarseParams = defaultTraceParams(coarseVoxel);
  const uint leafCount = traceLeafCount();
  for (int visited = 0; visited < maxCells && !r.done; ++visited) {
    uint base = BL_TRACE_CELL_HEADER_WORDS +
                cellIndex(uvec3(k), uvec3(dims)) * BL_TRACE_CELL_WORDS;
    uint maskLo = cells[base + 1u], maskHi = cells[base + 2u];
    const float tOut = min(min(min(tNext.x, tNext.y), tNext.z), tEnd);
    if ((maskLo | maskHi) != 0u) {
      // Only the leaves of the bounding box of the ray's segment in this cell can be crossed
      // (widened by 1/64 leaf against rounding: the exact box test below decides, so a larger
      // box only costs tests, a smaller one would lose bricks the ray-query path marches).
      const vec3 cellLo = vec3(gridLo + uvec3(k)) * size;
      vec3 u0 = (o + dir * tIn - cellLo) * (1.0f / leaf), u1 = (o + dir * tOut - cellLo) * (1.0f / leaf);
      const float margin = 1.0f / 64.0f;
      uvec3 boxLo = uvec3(clamp(ivec3(floor(min(u0, u1) - margin)), ivec3(0), ivec3(3)));
      uvec3 boxHi = uvec3(clamp(ivec3(floor(max(u0, u1) + margin)), ivec3(0), ivec3(3)));
      uvec2 inBox = cellBoxMask(boxLo, boxHi);
      const uint first = cells[base];
      const uvec3 cellLeaf = (gridLo + uvec3(k)) * BL_TRACE_CELL_LEAVES;
      if (pc.coarseBand > 0.0f && lodUseCoarse(lodTravelled, tIn, lodScale, coarseVoxel)) {
        // LOD: the cell's coarse brick, over the ray's span through the leaves it crosses here
        // (the surface lies in leaf bricks): from the first leaf entry to the last exit.
        float spanLo = kInf, spanHi = -kInf;
        uint restLo = maskLo & inBox.x, restHi = maskHi & inBox.y;
        while ((restLo | restHi) != 0u) {
          const uint slot = popSlot(restLo, restHi);
          vec3 blo = vec3((cellLeaf + childOffset(slot)) * BL_BRICK_CELLS) * pc.voxelSize;
          vec2 s = rayBoxClip(o, invDir, blo, blo + float(BL_BRICK_CELLS) * pc.voxelSize, tMin);
          s.y = min(s.y, tMax);
          if (s.x > s.y) continue;
          spanLo = min(spanLo, s.x);
          spanHi = max(spanHi, s.y);
        }
        if (spanLo <= spanHi)
          rayMarchBrick(r, leafCount + cells[base + 3u], o, dir, invDir, spanLo, spanHi,
                        coarseParams);
      } else {
        // This cell's leaves in entry order, BL_TRACE_WINDOW at a time.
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
            vec3 blo = vec3((cellLeaf + childOffset(slot)) * BL_BRICK_CELLS) * pc.voxelSize;
            vec2 s = rayBoxClip(o, invDir, blo, blo + float(BL_BRICK_CELLS) * pc.voxelSize, tMin);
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
