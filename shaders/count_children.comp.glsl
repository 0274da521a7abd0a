#version 460
#extension GL_GOOGLE_include_directive : require
// count_children — which of the 64 children of every level-l brick exist (CPU reference:
// bl::reference::countChildren, core/reference/count_children.cpp).
// One workgroup per brick (args BL_ARGS_PER_ITEM of bricks[l]), thread m tests child m; the
// brick's list is staged in shared memory 64 edits at a time.
// A ranged pass (pass_common.glsl). Constants: ChildrenConstants (bl_passes.h). Out: the mask in bricks[i].list.zw, its popcount in scan[i].
#define BL_CONSTANTS ChildrenConstants
#define BL_USE_EDITS
#define BL_USE_SRC_LISTS
#define BL_USE_COUNTERS
#define BL_USE_BRICKS
#define BL_USE_SCAN
#include "pass_common.glsl"
#include "lib/cull.h"
#include "lib/hierarchy.h"

layout(local_size_x = BL_WG_CHILDREN) in;

shared uint maskWords[2];
shared Edit chunkEdits[BL_WG_CHILDREN];  // the parent's list, 64 edits at a time

void main() {
  uint i = rangedGroupIndex();
  if (i >= counters[BL_CTR_BRICKS + pc.level.index]) return;  // uniform per workgroup
  uint m = gl_LocalInvocationIndex;
  if (m < 2u) maskWords[m] = 0u;
  barrier();

  Brick b = bricks[i];
  vec3 p = brickCentre(childCoord(uvec3(b.coord.x, b.coord.y, b.coord.z), m), pc.level.childCells,
                       pc.level.halfVoxel);
  // The field's interval over the child's bounding sphere (shaders/lib/cull.h).
  // Every thread walks the same list: it is staged in shared memory a chunk at a time (one
  // load per edit per workgroup, none in the walk's dependent chain).
  float sat = pc.level.saturation;
  vec2 f = vec2(sat, sat);
  for (uint base = 0u; base < b.list.y; base += BL_WG_CHILDREN) {
    uint n = min(BL_WG_CHILDREN, b.list.y - base);
    barrier();  // the previous chunk is no longer read
    if (m < n) chunkEdits[m] = edits[srcLists[b.list.x + base + m]];
    barrier();
    for (uint k = 0u; k < n; ++k) f = applyEditInterval(f, chunkEdits[k], p, pc.level.childRadius, sat);
  }
  if (intervalMayContainSurface(f, pc.level.eps)) atomicOr(maskWords[m >> 5u], 1u << (m & 31u));
  barrier();

  if (m == 0u) {
    bricks[i].list.z = maskWords[0];
    bricks[i].list.w = maskWords[1];
    scan[i] = uint(bitCount(maskWords[0]) + bitCount(maskWords[1]));
  }
}
