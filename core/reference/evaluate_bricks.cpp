// evaluate_bricks — CPU reference (GPU: shaders/evaluate_bricks.comp.glsl).
#include "../../shaders/lib/color.h"
#include "../parallel.h"
#include "reference.h"

namespace bl::reference {

using namespace glsl;
using glsl::Edit;  // the evaluation form, not bl::Edit

void evaluateBricks(const LevelConstants& c, const std::vector<Edit>& edits,
                    const LevelData& leaves, bool color, BrickAtlas& atlas, unsigned threads) {
  const float sat = c.saturation;
  parallelFor(leaves.bricks.size(), threads, [&](size_t begin, size_t end) {
    for (size_t b = begin; b < end; ++b) {
      const Brick& brick = leaves.bricks[b];
      uvec3 coord(brick.coord.x, brick.coord.y, brick.coord.z);
      const uint32_t* list = leaves.lists.data() + brick.list.x;
      for (uint32_t z = 0; z < BL_BRICK_SAMPLES; ++z)
        for (uint32_t y = 0; y < BL_BRICK_SAMPLES; ++y)
          for (uint32_t x = 0; x < BL_BRICK_SAMPLES; ++x) {
            vec3 p = leafSamplePosition(coord, x, y, z, c.halfVoxel);
            float f = sat;
            vec3 rgb(kStartColor);
            for (uint32_t k = 0; k < brick.list.y; ++k) {
              const Edit& e = edits[list[k]];
              float d = editDistance(e, p);
              if (color) rgb = blendEditColor(rgb, e, f, d);
              f = combineEdit(f, d, e.kind.y, e.transform.z, e.transform.w, sat);
            }
            atlas.setSample(b, x, y, z, quantizeDistance(f, c.invBand, c.qmax));
            if (color) atlas.colors[b * 512 + x + 8 * y + 64 * z] = packStoredColor(rgb);
          }
    }
  });
}

}  // namespace bl::reference
