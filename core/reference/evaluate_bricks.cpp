// evaluate_bricks — CPU reference (GPU: shaders/evaluate_bricks.comp.glsl).
#include "reference.h"
#include "../parallel.h"

namespace bl::reference {

using namespace glsl;
using glsl::Edit;  // the evaluation form, not bl::Edit

void evaluateBricks(const LevelConstants& c, const std::vector<Edit>& edits,
                    const LevelData& leaves, BrickAtlas& atlas, unsigned threads) {
  parallelFor(leaves.bricks.size(), threads, [&](size_t begin, size_t end) {
    for (size_t b = begin; b < end; ++b) {
      const Brick& brick = leaves.bricks[b];
      uvec3 coord(brick.coord.x, brick.coord.y, brick.coord.z);
      const uint32_t* list = leaves.lists.data() + brick.list.x;
      for (uint32_t z = 0; z < BL_BRICK_SAMPLES; ++z)
        for (uint32_t y = 0; y < BL_BRICK_SAMPLES; ++y)
          for (uint32_t x = 0; x < BL_BRICK_SAMPLES; ++x) {
            vec3 p = leafSamplePosition(coord, x, y, z, c.sample.x);
            float f = evaluateList(edits, list, brick.list.y, p, c.radii.z);
            atlas.setSample(b, x, y, z, quantizeDistance(f, c.sample.y, c.sample.z));
          }
    }
  });
}

}  // namespace bl::reference
