#version 460
#extension GL_GOOGLE_include_directive : require
// build_children — writes the children of every level-l brick at its scanned offset, in
// parent order then Morton index m (CPU reference: bl::reference::buildChildren,
// core/reference/build_children.cpp). One workgroup per parent (args BL_ARGS_PER_ITEM of
// bricks[l]), thread m writes child m. Constants: ChildrenConstants (bl_passes.h).
// Variant build_children_no_cull (-DBL_NO_CULL=1): every child's list is the whole identity
// list (0, edit count): with --no-cull every brick evaluates every edit.
#define BL_CONSTANTS ChildrenConstants
#define BL_USE_SRC_BRICKS
#define BL_USE_COUNTERS
#define BL_USE_BRICKS
#define BL_USE_SCAN
#include "pass_common.glsl"
#include "lib/hierarchy.h"

layout(local_size_x = BL_WG_CHILDREN) in;

void main() {
  uint i = linearGroupIndex();
  if (i >= counters[BL_CTR_BRICKS + pc.level.index]) return;
  uint m = gl_LocalInvocationIndex;
  Brick p = srcBricks[i];
  uint word = m < 32u ? p.list.z : p.list.w;
  uint bit = 1u << (m & 31u);
  if ((word & bit) == 0u) return;
  // Rank of child m among the existing children: set bits below m.
  uint below = m < 32u ? uint(bitCount(p.list.z & (bit - 1u)))
                       : uint(bitCount(p.list.z)) + uint(bitCount(p.list.w & (bit - 1u)));
  uint out_ = scan[i] + below;
  if (out_ >= pc.brickCapacity) return;
  uvec3 c = childCoord(uvec3(p.coord.x, p.coord.y, p.coord.z), m);
#if BL_NO_CULL
  uint listCount = pc.level.editCount;
#else
  uint listCount = 0u;
#endif
  bricks[out_] = Brick(uvec4(c.x, c.y, c.z, i), uvec4(0u, listCount, 0u, 0u));
}
