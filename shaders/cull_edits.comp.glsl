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
// (4^3 each, radius childRadius of levelConstants(leaf)) and an edit is dropped (restarts) only if
// it is dropped (restarts) in all 8.
// Wide variants cull_edits_count_wide / cull_edits_write_wide (-DBL_CULL_WIDE=1), for the top
// levels, where few bricks walk long lists (1024 edits at level 1) and one thread per child
// would be a long chain of dependent loads: one workgroup per child (args BL_ARGS_PER_ITEM of
// bricks[l+1]); its 64 threads evaluate 64 edits of the parent's list at once into shared
// memory, then thread 0 walks them in order. Same decisions, same results as the others.
// A ranged pass (pass_common.glsl). Constants: CullEditsConstants (bl_passes.h).
#define BL_CONSTANTS CullEditsConstants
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

// The walk's bookkeeping, shared by the variants. kept: entries kept since the last restart;
// restart: its position in the parent's list; mask: the kept positions < 64 (count variant).
struct Walk {
  uint kept;
  uint restart;
  uvec2 mask;
};

// Records the decision on entry i (edit `index`) of the parent's list; the write variant writes
// a kept edit at offset + its rank (offset: the brick's scanned list offset).
void record(inout Walk w, bool drop, bool restart, uint i, uint index, uint offset) {
  if (restart) {
    w.kept = 0u;
    w.restart = i;
    w.mask = uvec2(0u, 0u);
  }
  if (drop) return;
#if BL_CULL_WRITE
  if (offset + w.kept < pc.listCapacity) lists[offset + w.kept] = index;
#else
  if (i < 32u) w.mask.x |= 1u << i;
  else if (i < 64u) w.mask.y |= 1u << (i - 32u);
#endif
  ++w.kept;
}

// Writes brick j's results: the count, and the mask (parent lists of at most 64 edits) or the
// restart for the write variant; or, for the write variant, the offset, clearing list.zw.
void finish(uint j, Walk w, uint parentCount, uint offset) {
#if BL_CULL_WRITE
  bricks[j].list = uvec4(offset, bricks[j].list.y, 0u, 0u);
#else
  bricks[j].list.y = w.kept;
  if (parentCount <= BL_CULL_MASKED_LIST) {
    bricks[j].list.z = w.mask.x;
    bricks[j].list.w = w.mask.y;
  } else {
    bricks[j].list.z = w.restart;
  }
  scan[j] = w.kept;
#endif
}

#if !BL_CULL_WIDE
void main() {
  uint j = rangedThreadIndex(BL_WG_LINEAR);
  if (j >= counters[BL_CTR_BRICKS + pc.level.index]) return;
  Brick child = bricks[j];
  Brick parent = srcBricks[child.coord.w];
#if BL_CULL_WRITE
  uint offset = scan[j];
  if (parent.list.y <= BL_CULL_MASKED_LIST) {  // the count variant left the kept positions
    uint k = 0u;
    for (uint w = 0u; w < 2u; ++w) {
      uint bits = w == 0u ? child.list.z : child.list.w;
      while (bits != 0u) {
        uint i = 32u * w + uint(findLSB(bits));
        bits &= bits - 1u;
        uint at = offset + k;
        if (at < pc.listCapacity) lists[at] = srcLists[parent.list.x + i];
        ++k;
      }
    }
    finish(j, Walk(0u, 0u, uvec2(0u, 0u)), parent.list.y, offset);
    return;
  }
#endif
  uvec3 c = uvec3(child.coord.x, child.coord.y, child.coord.z);
  vec3 centres[BL_CULL_REGIONS];
  float g[BL_CULL_REGIONS];  // the running value at each region's centre
  for (uint o = 0u; o < BL_CULL_REGIONS; ++o) {
#if BL_CULL_LEAF
    centres[o] = leafOctantCentre(c, o, pc.level.halfVoxel);
#else
    centres[o] = brickCentre(c, pc.level.brickCells, pc.level.halfVoxel);
#endif
    g[o] = pc.level.saturation;
  }
#if BL_CULL_LEAF
  float rho = pc.level.childRadius;
#else
  float rho = pc.level.cullRadius;
#endif
  float sat = pc.level.saturation;
  float m = pc.level.pruneMargin;
#if BL_CULL_WRITE
  uint start = child.list.z;  // the last restart (0: none), found by the count variant
#else
  uint start = 0u, offset = 0u;
#endif
  Walk w = Walk(0u, start, uvec2(0u, 0u));
  for (uint i = start; i < parent.list.y; ++i) {
    uint index = srcLists[parent.list.x + i];
    Edit e = edits[index];
    uint op = e.kind.y;
    float r = e.transform.z;
    bool allDrop = true, allRestart = true;
    for (uint o = 0u; o < BL_CULL_REGIONS; ++o) {
      float dc = editDistance(e, centres[o]);
      uint act = pruneEntry(i, start, op, r, dc, g[o], rho, sat, m);
      allDrop = allDrop && act == BL_PRUNE_DROP;
      allRestart = allRestart && act == BL_PRUNE_RESTART;
      g[o] = combineEdit(g[o], dc, op, r, e.transform.w, sat);
    }
    record(w, allDrop, allRestart, i, index, offset);
  }
  finish(j, w, parent.list.y, offset);
}
#endif  // !BL_CULL_WIDE

#if BL_CULL_WIDE
shared float wideDc[BL_WG_LINEAR];   // the edit's distance at the child's centre
shared float wideR[BL_WG_LINEAR];    // blend radius
shared float wideInv[BL_WG_LINEAR];  // 1 / (4 r)
shared uint wideOp[BL_WG_LINEAR];
shared uint wideIndex[BL_WG_LINEAR];

void main() {
  uint j = rangedGroupIndex();
  if (j >= counters[BL_CTR_BRICKS + pc.level.index]) return;  // uniform per workgroup
  uint t = gl_LocalInvocationIndex;
  Brick child = bricks[j];
  Brick parent = srcBricks[child.coord.w];
#if BL_CULL_WRITE
  uint offset = scan[j];
  if (parent.list.y <= BL_CULL_MASKED_LIST) {  // the count variant left the kept positions
    uint word = t < 32u ? child.list.z : child.list.w;
    uint bit = 1u << (t & 31u);
    if ((word & bit) != 0u) {
      uint rank = t < 32u ? uint(bitCount(child.list.z & (bit - 1u)))
                          : uint(bitCount(child.list.z)) + uint(bitCount(child.list.w & (bit - 1u)));
      if (offset + rank < pc.listCapacity) lists[offset + rank] = srcLists[parent.list.x + t];
    }
    barrier();  // every thread has read bricks[j] before thread 0 rewrites it
    if (t == 0u) finish(j, Walk(0u, 0u, uvec2(0u, 0u)), parent.list.y, offset);
    return;
  }
  uint start = child.list.z;  // the last restart (0: none), found by the count variant
#else
  uint start = 0u, offset = 0u;
#endif
  vec3 centre = brickCentre(uvec3(child.coord.x, child.coord.y, child.coord.z), pc.level.brickCells,
                            pc.level.halfVoxel);
  float rho = pc.level.cullRadius;
  float sat = pc.level.saturation;
  float m = pc.level.pruneMargin;
  float g = sat;  // thread 0: the running value at the centre
  Walk w = Walk(0u, start, uvec2(0u, 0u));
  for (uint base = start; base < parent.list.y; base += BL_WG_LINEAR) {
    uint n = min(BL_WG_LINEAR, parent.list.y - base);
    barrier();  // thread 0 has read the previous chunk
    if (t < n) {
      uint index = srcLists[parent.list.x + base + t];
      Edit e = edits[index];
      wideDc[t] = editDistance(e, centre);
      wideR[t] = e.transform.z;
      wideInv[t] = e.transform.w;
      wideOp[t] = e.kind.y;
      wideIndex[t] = index;
    }
    barrier();
    if (t == 0u) {
      for (uint k = 0u; k < n; ++k) {
        uint i = base + k;
        float dc = wideDc[k];
        uint op = wideOp[k];
        float r = wideR[k];
        uint act = pruneEntry(i, start, op, r, dc, g, rho, sat, m);
        record(w, act == BL_PRUNE_DROP, act == BL_PRUNE_RESTART, i, wideIndex[k], offset);
        g = combineEdit(g, dc, op, r, wideInv[k], sat);
      }
    }
  }
  barrier();  // every thread has read bricks[j] (also when the loop ran no chunk)
  if (t == 0u) finish(j, w, parent.list.y, offset);
}
#endif  // BL_CULL_WIDE
