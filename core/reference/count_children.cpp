// count_children — CPU reference (GPU: shaders/count_children.comp.glsl).
#include <bit>

#include "reference.h"
#include "replay.h"

namespace bl::reference {

using namespace glsl;
using glsl::Edit;  // the evaluation form, not bl::Edit

float evaluateList(const std::vector<Edit>& edits, const uint32_t* list, uint32_t count, vec3 p,
                   float sat) {
  float f = sat;
  for (uint32_t i = 0; i < count; ++i) f = applyEdit(f, edits[list[i]], p, sat);
  return f;
}

void countChildren(const PassRun& r) {
  const auto c = r.constants<ChildrenConstants>();
  const LevelConstants& lc = c.level;
  const uint32_t n = r.at<uint32_t>(BL_SLOT_COUNTERS)[BL_CTR_BRICKS + lc.index];
  const Edit* edits = r.at<Edit>(BL_SLOT_EDITS);
  const uint32_t* lists = r.at<uint32_t>(BL_SLOT_SRC_LISTS);
  Brick* bricks = r.at<Brick>(BL_SLOT_BRICKS);
  uint32_t* scan = r.at<uint32_t>(BL_SLOT_SCAN);
  r.forItems(c.firstItem, 1, n, [&](uint32_t i) {
    Brick& b = bricks[i];
    const uvec3 coord(b.coord.x, b.coord.y, b.coord.z);
    const uint32_t* list = lists + b.list.x;
    uint64_t mask = 0;
    for (uint32_t m = 0; m < BL_CHILDREN; ++m) {
      // The field's interval over the child's bounding sphere, from its parent's list.
      const vec3 p = brickCentre(childCoord(coord, m), lc.childCells, lc.halfVoxel);
      const float sat = lc.saturation;
      vec2 f(sat, sat);
      for (uint32_t k = 0; k < b.list.y; ++k)
        f = applyEditInterval(f, edits[list[k]], p, lc.childRadius, sat);
      if (intervalMayContainSurface(f, lc.eps)) mask |= uint64_t(1) << m;
    }
    b.list.z = uint32_t(mask);
    b.list.w = uint32_t(mask >> 32);
    scan[i] = uint32_t(std::popcount(mask));
  });
}

}  // namespace bl::reference
