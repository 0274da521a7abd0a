// count_children — CPU reference (GPU: shaders/count_children.comp.glsl).
#include "../parallel.h"
#include "reference.h"

namespace bl::reference {

using namespace glsl;
using glsl::Edit;  // the evaluation form, not bl::Edit

float evaluateList(const std::vector<Edit>& edits, const uint32_t* list, uint32_t count, vec3 p,
                   float sat) {
  float f = sat;
  for (uint32_t i = 0; i < count; ++i) f = applyEdit(f, edits[list[i]], p, sat);
  return f;
}

void countChildren(const LevelConstants& c, const std::vector<Edit>& edits, LevelData& level,
                   unsigned threads) {
  parallelFor(level.bricks.size(), threads, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      Brick& b = level.bricks[i];
      uvec3 coord(b.coord.x, b.coord.y, b.coord.z);
      const uint32_t* list = level.lists.data() + b.list.x;
      uint64_t mask = 0;
      for (uint32_t m = 0; m < BL_CHILDREN; ++m) {
        // The field's interval over the child's bounding sphere, from its parent's list.
        vec3 p = brickCentre(childCoord(coord, m), c.childCells, c.halfVoxel);
        float sat = c.saturation;
        vec2 f(sat, sat);
        for (uint32_t k = 0; k < b.list.y; ++k)
          f = applyEditInterval(f, edits[list[k]], p, c.childRadius, sat);
        if (intervalMayContainSurface(f, c.eps)) mask |= uint64_t(1) << m;
      }
      b.list.z = uint32_t(mask);
      b.list.w = uint32_t(mask >> 32);
    }
  });
}

}  // namespace bl::reference
