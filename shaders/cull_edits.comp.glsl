#version 460
#extension GL_GOOGLE_include_directive : require
// cull_edits — the edit list of every level-(l+1) brick: its parent's list walked forward at
// the brick's centre with the running value, keeping the edits that can change its values
// (exact Lipschitz pruning, shaders/lib/cull.h; CPU reference: bl::reference::cullEditsCount /
// cullEditsWrite, core/reference/cull_edits.cpp).
// Two variants, one thread per child brick (args BL_ARGS_PER_THREAD of bricks[l+1]):
//   cull_edits_count (-DBL_CULL_WRITE=0): kept count -> bricks[j].list.y and scan[j]; for a
//     parent list of at most 64 edits the kept positions as a mask -> bricks[j].list.zw,
//     else the position of the last restart in the parent's list -> bricks[j].list.z;
//   cull_edits_write (-DBL_CULL_WRITE=1): after the scan, scan[j] is the offset; copies the
//     masked edits, or walks again from that restart, writing the kept edits in edit order at
//     lists[offset ..]; bricks[j].list.x = offset, and clears bricks[j].list.zw.
// Leaf variants cull_edits_count_leaf / cull_edits_write_leaf (-DBL_CULL_LEAF=1): a leaf's
// list must be exact only at its 8^3 samples, so the test runs on the 8 octants of samples
// (4^3 each, radius radii.x of levelConstants(leaf)) and an edit is dropped (restarts) only if
// it is dropped (restarts) in all 8.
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

#if BL_CULL_LEAF
#define BL_CULL_REGIONS 8u
#else
#define BL_CULL_REGIONS 1u
#endif

void main() {
  uint j = linearThreadIndex(BL_WG_LINEAR);
  if (j >= counters[BL_CTR_BRICKS + pc.level.sizes.x]) return;
  Brick child = bricks[j];
  Brick parent = srcBricks[child.coord.w];
#if BL_CULL_WRITE
  uint offset = scan[j];
  if (parent.list.y <= 64u) {  // the count variant left the kept positions as a mask
    uint k = 0u;
    for (uint w = 0u; w < 2u; ++w) {
      uint bits = w == 0u ? child.list.z : child.list.w;
      while (bits != 0u) {
        uint i = 32u * w + uint(findLSB(bits));
        bits &= bits - 1u;
        uint at = offset + k;
        if (at < pc.params.x) lists[at] = srcLists[parent.list.x + i];
        ++k;
      }
    }
    bricks[j].list = uvec4(offset, child.list.y, 0u, 0u);
    return;
  }
#endif
  uvec3 c = uvec3(child.coord.x, child.coord.y, child.coord.z);
  vec3 centres[BL_CULL_REGIONS];
  float g[BL_CULL_REGIONS];  // the running value at each region's centre
  for (uint o = 0u; o < BL_CULL_REGIONS; ++o) {
#if BL_CULL_LEAF
    centres[o] = leafOctantCentre(c, o, pc.level.sampleParams.x);
#else
    centres[o] = brickCentre(c, pc.level.sizes.y, pc.level.sampleParams.x);
#endif
    g[o] = pc.level.radii.z;
  }
#if BL_CULL_LEAF
  float rho = pc.level.radii.x;
#else
  float rho = pc.level.radii.y;
#endif
  float sat = pc.level.radii.z;
  float m = pc.level.sampleParams.w;
#if BL_CULL_WRITE
  uint start = child.list.z;  // the last restart (0: none), found by the count variant
#else
  uint start = 0u;
  uvec2 mask = uvec2(0u, 0u);  // kept positions (parent lists of at most 64 edits)
#endif
  uint kept = 0u, restart = start;
  for (uint i = start; i < parent.list.y; ++i) {
    uint index = srcLists[parent.list.x + i];
    Edit e = edits[index];
    uint op = e.kind.y;
    float r = e.transform.z;
    bool test = i != start || start == 0u;
    bool allDrop = test, allRestart = test;
    for (uint o = 0u; o < BL_CULL_REGIONS; ++o) {
      float dc = editDistance(e, centres[o]);
      vec2 f = i == 0u ? unknownBounds(sat) : runningBounds(g[o], rho, sat, m);
      uint act = pruneEdit(op, r, dc, rho, f, sat, m);
      allDrop = allDrop && act == BL_PRUNE_DROP;
      allRestart = allRestart && act == BL_PRUNE_RESTART;
      g[o] = combineEdit(g[o], dc, op, r, e.transform.w, sat);
    }
    if (allRestart) {
      kept = 0u;
      restart = i;
#if !BL_CULL_WRITE
      mask = uvec2(0u, 0u);
#endif
    }
    if (!allDrop) {
#if BL_CULL_WRITE
      uint at = offset + kept;
      if (at < pc.params.x) lists[at] = index;
#else
      if (i < 32u) mask.x |= 1u << i;
      else if (i < 64u) mask.y |= 1u << (i - 32u);
#endif
      ++kept;
    }
  }
#if BL_CULL_WRITE
  bricks[j].list.x = offset;
  bricks[j].list.z = 0u;
#else
  bricks[j].list.y = kept;
  if (parent.list.y <= 64u) {
    bricks[j].list.z = mask.x;
    bricks[j].list.w = mask.y;
  } else {
    bricks[j].list.z = restart;
  }
  scan[j] = kept;
#endif
}
