// cull_edits — CPU reference (GPU: shaders/cull_edits_count.comp.glsl, cull_edits_write.comp.glsl).
#include "reference.h"
#include "../parallel.h"

namespace bl::reference {

using namespace glsl;
using glsl::Edit;  // the evaluation form, not bl::Edit

namespace {
// Walks the parent's list backwards (shaders/lib/cull.h); calls keep(position, editIndex) for
// every kept edit, last first. Returns the kept count.
template <class Keep>
uint32_t walkList(const LevelConstants& c, const std::vector<Edit>& edits, const uint32_t* list,
                  uint32_t count, const Brick& child, Keep&& keep) {
  vec3 centre = brickCentre(uvec3(child.coord.x, child.coord.y, child.coord.z), c.sizes.y, c.sample.x);
  float radius = c.radii.y, sat = c.radii.z, eps = c.radii.w;
  uint32_t kept = 0;
  for (uint32_t i = count; i-- > 0;) {
    const Edit& e = edits[list[i]];
    float dc = editDistance(e, centre);
    uint op = e.kind.y;
    float r = e.transform.z;
    if (editIsNoOp(op, r, dc, radius, sat, eps)) continue;
    keep(kept++, list[i]);
    if (editResets(op, r, dc, radius, sat, eps)) break;  // nothing before it matters here
  }
  return kept;
}
}  // namespace

void cullEditsCount(const LevelConstants& c, const std::vector<Edit>& edits,
                    const LevelData& parents, const std::vector<Brick>& children,
                    std::vector<uint32_t>& counts, unsigned threads) {
  counts.resize(children.size());
  parallelFor(children.size(), threads, [&](size_t begin, size_t end) {
    for (size_t j = begin; j < end; ++j) {
      const Brick& p = parents.bricks[children[j].coord.w];
      counts[j] = walkList(c, edits, parents.lists.data() + p.list.x, p.list.y, children[j],
                           [](uint32_t, uint32_t) {});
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
      // Kept edits arrive last first; the count pass told how many, so write from the end.
      uint32_t total = child.list.y;
      walkList(c, edits, parents.lists.data() + p.list.x, p.list.y, child,
               [&](uint32_t k, uint32_t index) { out[total - 1 - k] = index; });
      child.list.x = offsets[j];
    }
  });
}

}  // namespace bl::reference
