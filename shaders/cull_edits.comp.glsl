#version 460
#extension GL_GOOGLE_include_directive : require
// cull_edits — the edit list of every level-(l+1) brick: its parent's list walked backwards,
// keeping the edits that can change its values (shaders/lib/cull.h; CPU reference:
// bl::reference::cullEditsCount / cullEditsWrite, core/reference/cull_edits.cpp).
// Two variants, one thread per child brick (args BL_ARGS_PER_THREAD of bricks[l+1]):
//   cull_edits_count (-DBL_CULL_WRITE=0): kept count -> bricks[j].list.y and scan[j];
//   cull_edits_write (-DBL_CULL_WRITE=1): after the scan, scan[j] is the offset; writes the
//     kept edits in edit order at lists[offset ..] and bricks[j].list.x = offset.
// pc.level = levelConstants(l + 1). params: x = capacity of the list pool (write variant).
#define BL_USE_EDITS
#define BL_USE_SRC_BRICKS
#define BL_USE_SRC_LISTS
#define BL_USE_COUNTERS
#define BL_USE_BRICKS
#define BL_USE_SCAN
#if BL_CULL_WRITE
#define BL_USE_LISTS
#endif
#include "pass_common.glsl"
#include "lib/cull.h"
#include "lib/hierarchy.h"

layout(local_size_x = BL_WG_LINEAR) in;

void main() {
  uint j = linearThreadIndex(BL_WG_LINEAR);
  if (j >= counters[BL_CTR_BRICKS + pc.level.sizes.x]) return;
  Brick child = bricks[j];
  Brick parent = srcBricks[child.coord.w];
  vec3 centre = brickCentre(uvec3(child.coord.x, child.coord.y, child.coord.z), pc.level.sizes.y,
                            pc.level.sampleParams.x);
  float radius = pc.level.radii.y;
  float sat = pc.level.radii.z;
  float eps = pc.level.radii.w;
#if BL_CULL_WRITE
  uint offset = scan[j];
  uint total = child.list.y;
#endif
  uint kept = 0u;
  for (uint i = parent.list.y; i-- > 0u;) {
    uint index = srcLists[parent.list.x + i];
    Edit e = edits[index];
    float dc = editDistance(e, centre);
    uint op = e.kind.y;
    float r = e.transform.z;
    if (editIsNoOp(op, r, dc, radius, sat, eps)) continue;
#if BL_CULL_WRITE
    // Kept edits arrive last first; the count pass told how many, so write from the end.
    uint at = offset + (total - 1u - kept);
    if (at < pc.params.x) lists[at] = index;
#endif
    ++kept;
    if (editResets(op, r, dc, radius, sat, eps)) break;  // nothing before it matters here
  }
#if BL_CULL_WRITE
  bricks[j].list.x = offset;
#else
  bricks[j].list.y = kept;
  scan[j] = kept;
#endif
}
