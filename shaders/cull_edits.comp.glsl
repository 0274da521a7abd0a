#version 460
#extension GL_GOOGLE_include_directive : require
// cull_edits — the edit list of every level-(l+1) brick: its parent's list walked forward at
// the brick's centre with the running value, keeping the edits that can change its values
// (exact Lipschitz pruning, shaders/lib/cull.h; CPU reference: bl::reference::cullEditsCount /
// cullEditsWrite, core/reference/cull_edits.cpp).
// Two variants, one thread per child brick (args BL_ARGS_PER_THREAD of bricks[l+1]):
//   cull_edits_count (-DBL_CULL_WRITE=0): kept count -> bricks[j].list.y and scan[j], the
//     position of the last restart in the parent's list -> bricks[j].list.z;
//   cull_edits_write (-DBL_CULL_WRITE=1): after the scan, scan[j] is the offset; walks again
//     from that restart, writes the kept edits in edit order at lists[offset ..],
//     bricks[j].list.x = offset, and clears bricks[j].list.z.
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
  float rho = pc.level.radii.y;
  float sat = pc.level.radii.z;
  float m = pc.level.sampleParams.w;
#if BL_CULL_WRITE
  uint offset = scan[j];
  uint start = child.list.z;  // the last restart (0: none), found by the count variant
#else
  uint start = 0u;
#endif
  float g = sat;  // the running value at the centre
  uint kept = 0u, restart = start;
  for (uint i = start; i < parent.list.y; ++i) {
    uint index = srcLists[parent.list.x + i];
    Edit e = edits[index];
    float dc = editDistance(e, centre);
    uint op = e.kind.y;
    float r = e.transform.z;
    uint act = BL_PRUNE_KEEP;
    if (i != start || start == 0u) {
      vec2 f = i == 0u ? unknownBounds(sat) : runningBounds(g, rho, sat, m);
      act = pruneEdit(op, r, dc, rho, f, sat, m);
    }
    if (act == BL_PRUNE_RESTART) {
      kept = 0u;
      restart = i;
    }
    if (act != BL_PRUNE_DROP) {
#if BL_CULL_WRITE
      uint at = offset + kept;
      if (at < pc.params.x) lists[at] = index;
#endif
      ++kept;
    }
    g = combineEdit(g, dc, op, r, e.transform.w, sat);
  }
#if BL_CULL_WRITE
  bricks[j].list.x = offset;
  bricks[j].list.z = 0u;
#else
  bricks[j].list.y = kept;
  bricks[j].list.z = restart;
  scan[j] = kept;
#endif
}
