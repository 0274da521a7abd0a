// scan_blocks + scan_add — CPU reference (GPU: shaders/scan_blocks.comp.glsl, scan_add.comp.glsl):
// the exclusive prefix sum of the plan, level by level. Saturating addition is associative, so
// a block summed in order gives the GPU's tree of partial sums exactly.
#include "../../shaders/lib/scan.h"

#include "replay.h"

namespace bl::reference {

using namespace glsl;

void scanBlocks(const PassRun& r) {
  const auto c = r.constants<ScanConstants>();
  uint32_t* counters = r.at<uint32_t>(BL_SLOT_COUNTERS);
  uint32_t* values = r.at<uint32_t>(BL_SLOT_SCAN);
  uint32_t* sums = r.at<uint32_t>(BL_SLOT_SCAN_SUMS);
  const uint32_t n = scanLevelItems(counters[c.countCounter], c.scanLevel);
  const uint32_t blocks = std::min<uint32_t>(r.groups, ceilShift(n, BL_SCAN_LOG2_BLOCK));
  r.forItems(0, 1, blocks, [&](uint32_t block) {
    const uint32_t begin = block * BL_SCAN_BLOCK, end = std::min(n, begin + BL_SCAN_BLOCK);
    uint32_t running = 0;
    for (uint32_t i = begin; i < end; ++i) {
      const uint32_t v = values[i];
      values[i] = running;
      running = saturatingAdd(running, v);
    }
    if (c.writeTotal != 0)
      counters[c.totalCounter] = running;
    else
      sums[block] = running;
  });
}

void scanAdd(const PassRun& r) {
  const auto c = r.constants<ScanConstants>();
  const uint32_t* counters = r.at<uint32_t>(BL_SLOT_COUNTERS);
  uint32_t* values = r.at<uint32_t>(BL_SLOT_SCAN);
  const uint32_t* sums = r.at<uint32_t>(BL_SLOT_SCAN_SUMS);
  const uint32_t n = scanLevelItems(counters[c.countCounter], c.scanLevel);
  const uint32_t blocks = std::min<uint32_t>(r.groups, ceilShift(n, BL_SCAN_LOG2_BLOCK));
  r.forItems(0, 1, blocks, [&](uint32_t block) {
    const uint32_t begin = block * BL_SCAN_BLOCK, end = std::min(n, begin + BL_SCAN_BLOCK);
    for (uint32_t i = begin; i < end; ++i) values[i] = saturatingAdd(values[i], sums[block]);
  });
}

}  // namespace bl::reference
