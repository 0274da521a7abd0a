// write_aabbs — CPU reference (GPU: shaders/write_aabbs.comp.glsl): one world-space box per leaf
// brick, min xyz then max xyz.
#include "../../shaders/lib/aabb.h"
#include "replay.h"

namespace bl::reference {

using namespace glsl;

void writeAabbs(const PassRun& r) {
  const auto c = r.constants<WriteAabbsConstants>();
  const uint32_t n = r.at<uint32_t>(BL_SLOT_COUNTERS)[BL_CTR_BRICKS + c.level.index];
  const Brick* bricks = r.at<Brick>(BL_SLOT_SRC_BRICKS);
  float* aabbs = r.at<float>(BL_SLOT_AABBS);
  const vec3 origin(c.originX, c.originY, c.originZ);
  r.forItems(0, BL_WG_LINEAR, n, [&](uint32_t b) {
    const uvec3 coord(bricks[b].coord.x, bricks[b].coord.y, bricks[b].coord.z);
    const vec3 lo = leafBrickCorner(coord, 0, origin, c.voxelSize);
    const vec3 hi = leafBrickCorner(coord, 1, origin, c.voxelSize);
    const float box[6] = {lo.x, lo.y, lo.z, hi.x, hi.y, hi.z};
    for (uint32_t k = 0; k < 6; ++k) aabbs[6 * b + k] = box[k];
  });
}

}  // namespace bl::reference
