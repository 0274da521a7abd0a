// cull_edits — CPU reference (GPU: shaders/cull_edits.comp.glsl, variants count / write, each
// also _leaf and _wide).
#include <bit>

#include "../../shaders/shared/bl_passes.h"
#include "replay.h"

namespace bl::reference {

using namespace glsl;
using glsl::Edit;  // the evaluation form, not bl::Edit

namespace {
// Walks the parent's list forward from position `start` at the child's centre, or at the
// centres of a leaf's 8 sample octants (shaders/lib/cull.h), keeping the running values there;
// calls keep(k, editIndex) for the k-th kept edit after the last restart. Returns the kept
// count, the position of the last restart in the parent's list (0 if none) and the kept
// positions below 64 (a parent list of at most BL_CULL_MASKED_LIST edits hands them to the write
// half in Brick.list.zw, which then copies instead of walking again). With start > 0 (the write
// half) the edit at `start` is the last restart the count half found: it is kept, and no
// restart follows it.
struct Walk {
  uint32_t kept = 0, restart = 0;
  uint64_t mask = 0;  // kept positions < 64
};
template <class Keep>
Walk walkList(const LevelConstants& c, bool leaf, const Edit* edits, const uint32_t* list,
              uint32_t count, uint32_t start, const Brick& child, Keep&& keep) {
  // The regions tested: the brick's bounding sphere, or for a leaf the 8 octants of its samples.
  const uint32_t regions = leaf ? 8 : 1;
  uvec3 coord(child.coord.x, child.coord.y, child.coord.z);
  vec3 centres[8];
  float g[8];  // the running value at each region's centre
  for (uint32_t o = 0; o < regions; ++o) {
    centres[o] = leaf ? leafOctantCentre(coord, o, c.halfVoxel)
                      : brickCentre(coord, c.brickCells, c.halfVoxel);
    g[o] = c.saturation;
  }
  float rho = leaf ? c.childRadius : c.cullRadius, sat = c.saturation, m = c.pruneMargin;
  Walk w{0, start, 0};
  for (uint32_t i = start; i < count; ++i) {
    const Edit& e = edits[list[i]];
    uint op = e.kind.y;
    float r = e.transform.z;
    bool allDrop = true, allRestart = true;
    for (uint32_t o = 0; o < regions; ++o) {
      float dc = editDistance(e, centres[o]);
      uint act = pruneEntry(i, start, op, r, dc, g[o], rho, sat, m);
      allDrop = allDrop && act == BL_PRUNE_DROP;
      allRestart = allRestart && act == BL_PRUNE_RESTART;
      g[o] = combineEdit(g[o], dc, op, r, e.transform.w, sat);
    }
    if (allRestart) {
      w.kept = 0;
      w.restart = i;
      w.mask = 0;
    }
    if (!allDrop) {
      if (i < 64) w.mask |= uint64_t(1) << i;
      keep(w.kept++, list[i]);
    }
  }
  return w;
}

// What both halves read: the variant (leaf: octant tests; the wide variants run a workgroup
// per brick, the others a thread per brick, with the same decisions and results) and the
// resources both bind.
struct CullPass {
  explicit CullPass(const PassRun& r)
      : c(r.constants<CullEditsConstants>()),
        leaf(r.pass.shader == passes::ShaderId::CullEditsCountLeaf ||
             r.pass.shader == passes::ShaderId::CullEditsWriteLeaf),
        perGroup(r.pass.shader == passes::ShaderId::CullEditsCountWide ||
                         r.pass.shader == passes::ShaderId::CullEditsWriteWide
                     ? 1
                     : BL_WG_LINEAR),
        n(r.at<uint32_t>(BL_SLOT_COUNTERS)[BL_CTR_BRICKS + c.level.index]),
        edits(r.at<Edit>(BL_SLOT_EDITS)),
        parents(r.at<Brick>(BL_SLOT_SRC_BRICKS)),
        parentLists(r.at<uint32_t>(BL_SLOT_SRC_LISTS)),
        children(r.at<Brick>(BL_SLOT_BRICKS)) {}
  CullEditsConstants c;
  bool leaf;
  uint32_t perGroup;  // bricks per workgroup
  uint32_t n;         // bricks of the level
  const Edit* edits;
  const Brick* parents;
  const uint32_t* parentLists;
  Brick* children;
};
}  // namespace

void cullEditsCount(const PassRun& r) {
  const CullPass cp(r);
  uint32_t* counts = r.at<uint32_t>(BL_SLOT_SCAN);
  r.forItems(cp.c.firstItem, cp.perGroup, cp.n, [&](uint32_t j) {
    Brick& child = cp.children[j];
    const Brick& p = cp.parents[child.coord.w];
    Walk w = walkList(cp.c.level, cp.leaf, cp.edits, cp.parentLists + p.list.x, p.list.y, 0, child,
                      [](uint32_t, uint32_t) {});
    counts[j] = w.kept;
    child.list.y = w.kept;
    // For the write half, then cleared: the kept positions, or where to walk from.
    if (p.list.y <= BL_CULL_MASKED_LIST) {
      child.list.z = uint32_t(w.mask);
      child.list.w = uint32_t(w.mask >> 32);
    } else {
      child.list.z = w.restart;
    }
  });
}

void cullEditsWrite(const PassRun& r) {
  const CullPass cp(r);
  const uint32_t* offsets = r.at<uint32_t>(BL_SLOT_SCAN);
  uint32_t* lists = r.at<uint32_t>(BL_SLOT_LISTS);
  r.forItems(cp.c.firstItem, cp.perGroup, cp.n, [&](uint32_t j) {
    Brick& child = cp.children[j];
    const Brick& p = cp.parents[child.coord.w];
    const uint32_t offset = offsets[j];
    // Entries at or past the pool's capacity are dropped (check_budget recorded the overflow).
    auto put = [&](uint32_t k, uint32_t index) {
      if (uint64_t(offset) + k < cp.c.listCapacity) lists[offset + k] = index;
    };
    const uint32_t* parentList = cp.parentLists + p.list.x;
    if (p.list.y <= BL_CULL_MASKED_LIST) {
      uint32_t k = 0;
      for (uint64_t bits = uint64_t(child.list.z) | uint64_t(child.list.w) << 32; bits;
           bits &= bits - 1)
        put(k++, parentList[std::countr_zero(bits)]);
    } else {
      walkList(cp.c.level, cp.leaf, cp.edits, parentList, p.list.y, child.list.z, child, put);
    }
    child.list = uvec4(offset, child.list.y, 0, 0);
  });
}

}  // namespace bl::reference
