// cull_edits — CPU reference (GPU: shaders/cull_edits.comp.glsl, variants count / write).
#include <bit>

#include "../../shaders/shared/bl_passes.h"
#include "../parallel.h"
#include "reference.h"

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
Walk walkList(const LevelConstants& c, bool leaf, const std::vector<Edit>& edits,
              const uint32_t* list, uint32_t count, uint32_t start, const Brick& child,
              Keep&& keep) {
  // The regions tested: the brick's bounding sphere, or for a leaf the 8 octants of its samples.
  const uint32_t regions = leaf ? 8 : 1;
  uvec3 coord(child.coord.x, child.coord.y, child.coord.z);
  vec3 centres[8];
  float g[8];  // the running value at each region's centre
  for (uint32_t o = 0; o < regions; ++o) {
    centres[o] =
        leaf ? leafOctantCentre(coord, o, c.halfVoxel) : brickCentre(coord, c.brickCells, c.halfVoxel);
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
}  // namespace

void cullEditsCount(const LevelConstants& c, bool leaf, const std::vector<Edit>& edits,
                    const LevelData& parents, std::vector<Brick>& children,
                    std::vector<uint32_t>& counts, unsigned threads) {
  counts.resize(children.size());
  parallelFor(children.size(), threads, [&](size_t begin, size_t end) {
    for (size_t j = begin; j < end; ++j) {
      const Brick& p = parents.bricks[children[j].coord.w];
      Walk w = walkList(c, leaf, edits, parents.lists.data() + p.list.x, p.list.y, 0, children[j],
                        [](uint32_t, uint32_t) {});
      counts[j] = w.kept;
      children[j].list.y = w.kept;
      // For the write half, then cleared: the kept positions, or where to walk from.
      if (p.list.y <= BL_CULL_MASKED_LIST) {
        children[j].list.z = uint32_t(w.mask);
        children[j].list.w = uint32_t(w.mask >> 32);
      } else {
        children[j].list.z = w.restart;
      }
    }
  });
}

void cullEditsWrite(const LevelConstants& c, bool leaf, const std::vector<Edit>& edits,
                    const LevelData& parents, LevelData& children,
                    const std::vector<uint32_t>& offsets, unsigned threads) {
  parallelFor(children.bricks.size(), threads, [&](size_t begin, size_t end) {
    for (size_t j = begin; j < end; ++j) {
      Brick& child = children.bricks[j];
      const Brick& p = parents.bricks[child.coord.w];
      uint32_t* out = children.lists.data() + offsets[j];
      const uint32_t* parentList = parents.lists.data() + p.list.x;
      if (p.list.y <= BL_CULL_MASKED_LIST) {
        uint32_t k = 0;
        for (uint64_t bits = uint64_t(child.list.z) | uint64_t(child.list.w) << 32; bits;
             bits &= bits - 1)
          out[k++] = parentList[std::countr_zero(bits)];
      } else {
        walkList(c, leaf, edits, parentList, p.list.y, child.list.z, child,
                 [&](uint32_t k, uint32_t index) { out[k] = index; });
      }
      child.list.x = offsets[j];
      child.list.z = 0;
      child.list.w = 0;
    }
  });
}

}  // namespace bl::reference
