// build_children — CPU reference (GPU: shaders/build_children.comp.glsl; its variant
// build_children_no_cull gives every child the whole identity list).
#include <bit>

#include "replay.h"

namespace bl::reference {

using namespace glsl;

void buildChildren(const PassRun& r) {
  const auto c = r.constants<ChildrenConstants>();
  const bool noCull = r.pass.shader == passes::ShaderId::BuildChildrenNoCull;
  const uint32_t n = r.at<uint32_t>(BL_SLOT_COUNTERS)[BL_CTR_BRICKS + c.level.index];
  const Brick* parents = r.at<Brick>(BL_SLOT_SRC_BRICKS);
  Brick* children = r.at<Brick>(BL_SLOT_BRICKS);
  const uint32_t* offsets = r.at<uint32_t>(BL_SLOT_SCAN);
  const uint32_t listCount = noCull ? c.level.editCount : 0;
  r.forItems(0, 1, n, [&](uint32_t i) {
    const Brick& p = parents[i];
    const uint64_t mask = uint64_t(p.list.z) | (uint64_t(p.list.w) << 32);
    const uvec3 coord(p.coord.x, p.coord.y, p.coord.z);
    uint32_t out = offsets[i];
    for (uint32_t m = 0; m < BL_CHILDREN; ++m) {
      if (!((mask >> m) & 1)) continue;
      // Writes at or past the pool's capacity are dropped (check_budget recorded the overflow).
      if (out < c.brickCapacity) {
        const uvec3 cc = childCoord(coord, m);
        children[out] = Brick{uvec4(cc.x, cc.y, cc.z, i), uvec4(0, listCount, 0, 0)};
      }
      ++out;
    }
  });
}

}  // namespace bl::reference
