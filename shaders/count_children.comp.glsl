#version 460
#extension GL_GOOGLE_include_directive : require
// count_children — which of the 64 children of every level-l brick exist (CPU reference:
// bl::reference::countChildren, core/reference/count_children.cpp).
// One workgroup per brick (args BL_ARGS_PER_ITEM of bricks[l]), thread m tests child m.
// pc.level = levelConstants(l). Out: the mask in bricks[i].list.zw, its popcount in scan[i].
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

void main() {
  uint i = linearGroupIndex();
  if (i >= counters[BL_CTR_BRICKS + pc.level.sizes.x]) return;  // uniform per workgroup
  uint m = gl_LocalInvocationIndex;
  if (m < 2u) maskWords[m] = 0u;
  barrier();

  Brick b = bricks[i];
  vec3 p = brickCentre(childCoord(uvec3(b.coord.x, b.coord.y, b.coord.z), m), pc.level.sizes.z,
                       pc.level.sampleParams.x);
  // The field's interval over the child's bounding sphere (shaders/lib/cull.h).
  float sat = pc.level.radii.z;
  vec2 f = vec2(sat, sat);
  for (uint k = 0u; k < b.list.y; ++k)
    f = applyEditInterval(f, edits[srcLists[b.list.x + k]], p, pc.level.radii.x, sat);
  if (intervalMayContainSurface(f, pc.level.radii.w)) atomicOr(maskWords[m >> 5u], 1u << (m & 31u));
  barrier();

  if (m == 0u) {
    bricks[i].list.z = maskWords[0];
    bricks[i].list.w = maskWords[1];
    scan[i] = uint(bitCount(maskWords[0]) + bitCount(maskWords[1]));
  }
}
