// evaluate_bricks — CPU reference (GPU: shaders/evaluate_bricks.comp.glsl, every kernel): the
// leaf bricks, and with LOD the bricks of level leaf - 1 into the slots after the leaves.
#include "../../shaders/lib/color.h"
#include "replay.h"

namespace bl::reference {

using namespace glsl;
using glsl::Edit;  // the evaluation form, not bl::Edit

void evaluateBricks(const PassRun& r) {
  const auto c = r.constants<EvaluateBricksConstants>();
  const LevelConstants& lc = c.level;
  const uint32_t* counters = r.at<uint32_t>(BL_SLOT_COUNTERS);
  const uint32_t n = counters[BL_CTR_BRICKS + lc.index];
  // The first atlas slot (and colour brick): 0 for the leaves, the leaf count for LOD's coarse
  // bricks (EvaluateBricksConstants::slotBaseCounter).
  const uint32_t base = c.slotBaseCounter != 0 ? counters[c.slotBaseCounter] : 0;
  const Edit* edits = r.at<Edit>(BL_SLOT_EDITS);
  const Brick* bricks = r.at<Brick>(BL_SLOT_SRC_BRICKS);
  const uint32_t* lists = r.at<uint32_t>(BL_SLOT_SRC_LISTS);
  uint32_t* colors = r.at<uint32_t>(BL_SLOT_COLORS);
  const AtlasTexels atlas = atlasTexels(r);
  const bool color = c.color != 0;
  const float sat = lc.saturation;  // the running field starts at +sat, saturated to [-sat, sat]
  r.forItems(c.firstItem, 1, n, [&](uint32_t b) {
    const Brick& brick = bricks[b];
    const uvec3 coord(brick.coord.x, brick.coord.y, brick.coord.z);
    const uint32_t* list = lists + brick.list.x;
    for (uint32_t z = 0; z < BL_BRICK_SAMPLES; ++z)
      for (uint32_t y = 0; y < BL_BRICK_SAMPLES; ++y)
        for (uint32_t x = 0; x < BL_BRICK_SAMPLES; ++x) {
          const vec3 p = brickSamplePosition(coord, x, y, z, lc.brickCells, lc.halfVoxel);
          float f = sat;
          vec3 rgb(kStartColor);
          for (uint32_t k = 0; k < brick.list.y; ++k) {
            const Edit& e = edits[list[k]];
            const float d = editDistance(e, p);
            if (color) rgb = blendEditColor(rgb, e, f, d);
            f = combineEdit(f, d, e.kind.y, e.transform.z, e.transform.w, sat);
          }
          const uint32_t t = base + b;
          atlas.store(t, x, y, z, quantizeDistance(f, lc.invBand, lc.qmax));
          if (color) colors[t * BL_BRICK_SAMPLE_COUNT + x + 8 * y + 64 * z] = packStoredColor(rgb);
        }
  });
}

}  // namespace bl::reference
