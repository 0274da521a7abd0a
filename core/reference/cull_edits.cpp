// cull_edits — CPU reference (GPU: shaders/cull_edits.comp.glsl, variants count / write).
#include "reference.h"
#include "../parallel.h"

namespace bl::reference {

using namespace glsl;
using glsl::Edit;  // the evaluation form, not bl::Edit

namespace {
// Walks the parent's list forward from position `start` at the child's centre
// (shaders/lib/cull.h), keeping the running value there; calls keep(k, editIndex) for the
// k-th kept edit after the last restart. Returns (kept count, position of the last restart in
// the parent's list, 0 if none). With start > 0 (the write half) the edit at `start` is the
// last restart the count half found: it is kept, and no restart follows it.
template <class Keep>
std::pair<uint32_t, uint32_t> walkList(const LevelConstants& c, const std::vector<Edit>& edits,
                                       const uint32_t* list, uint32_t count, uint32_t start,
                                       const Brick& child, Keep&& keep) {
  vec3 centre = brickCentre(uvec3(child.coord.x, child.coord.y, child.coord.z), c.sizes.y, c.sample.x);
  float rho = c.radii.y, sat = c.radii.z, m = c.sample.w;
  float g = sat;  // the running value at the centre
  uint32_t kept = 0, restart = start;
  for (uint32_t i = start; i < count; ++i) {
    const Edit& e = edits[list[i]];
    float dc = editDistance(e, centre);
    uint op = e.kind.y;
    float r = e.transform.z;
    uint act = BL_PRUNE_KEEP;
    if (i != start || start == 0) {
      vec2 f = i == 0 ? unknownBounds(sat) : runningBounds(g, rho, sat, m);
      act = pruneEdit(op, r, dc, rho, f, sat, m);
    }
    if (act == BL_PRUNE_RESTART) {
      kept = 0;
      restart = i;
    }
    if (act != BL_PRUNE_DROP) keep(kept++, list[i]);
    g = combineEdit(g, dc, op, r, e.transform.w, sat);
  }
  return {kept, restart};
}
}  // namespace

void cullEditsCount(const LevelConstants& c, const std::vector<Edit>& edits,
                    const LevelData& parents, std::vector<Brick>& children,
                    std::vector<uint32_t>& counts, unsigned threads) {
  counts.resize(children.size());
  parallelFor(children.size(), threads, [&](size_t begin, size_t end) {
    for (size_t j = begin; j < end; ++j) {
      const Brick& p = parents.bricks[children[j].coord.w];
      auto [kept, restart] = walkList(c, edits, parents.lists.data() + p.list.x, p.list.y, 0,
                                      children[j], [](uint32_t, uint32_t) {});
      counts[j] = kept;
      children[j].list.y = kept;
      children[j].list.z = restart;  // read by the write half, then cleared
    }
  });
}

void cullEditsWrite(const LevelConstants& c, const std::vector<Edit>& edits,
                    const LevelData& parents, LevelData& children,
                    const std::vector<uint32_t>& offsets, unsigned threads) {
  parallelFor(children.bricks.size(), threads, [&](size_t begin, size_t end) {
    for (size_t j = begin; j < end; ++j) {
      Brick& child = children.bricks[j];
      const Brick& p = parents.bricks[child.coord.w];
      uint32_t* out = children.lists.data() + offsets[j];
      walkList(c, edits, parents.lists.data() + p.list.x, p.list.y, child.list.z, child,
               [&](uint32_t k, uint32_t index) { out[k] = index; });
      child.list.x = offsets[j];
      child.list.z = 0;
    }
  });
}

}  // namespace bl::reference
