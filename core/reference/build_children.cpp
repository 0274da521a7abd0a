// build_children + scan — CPU reference (GPU: shaders/build_children.comp.glsl, scan_*.comp.glsl).
#include <bit>

#include "reference.h"
#include "../parallel.h"

namespace bl::reference {

using namespace glsl;
using glsl::Edit;  // the evaluation form, not bl::Edit

uint64_t exclusiveScan(const std::vector<uint32_t>& counts, std::vector<uint32_t>& offsets) {
  offsets.resize(counts.size());
  uint64_t sum = 0;
  for (size_t i = 0; i < counts.size(); ++i) {
    offsets[i] = uint32_t(sum);
    sum += counts[i];
  }
  return sum;
}

std::vector<uint32_t> childCounts(const LevelData& level) {
  std::vector<uint32_t> counts(level.bricks.size());
  for (size_t i = 0; i < counts.size(); ++i)
    counts[i] = uint32_t(std::popcount(level.bricks[i].list.z) + std::popcount(level.bricks[i].list.w));
  return counts;
}

void buildChildren(const LevelData& parents, const std::vector<uint32_t>& offsets,
                   std::vector<Brick>& children, unsigned threads) {
  parallelFor(parents.bricks.size(), threads, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i) {
      const Brick& p = parents.bricks[i];
      uint64_t mask = uint64_t(p.list.z) | (uint64_t(p.list.w) << 32);
      uint32_t out = offsets[i];
      uvec3 coord(p.coord.x, p.coord.y, p.coord.z);
      for (uint32_t m = 0; m < BL_CHILDREN; ++m) {
        if (!((mask >> m) & 1)) continue;
        uvec3 cc = childCoord(coord, m);
        children[out++] = Brick{uvec4(cc.x, cc.y, cc.z, uint32_t(i)), uvec4(0, 0, 0, 0)};
      }
    }
  });
}

}  // namespace bl::reference
