// write_args — CPU reference (GPU: shaders/write_args.comp.glsl): a count into blocks of
// indirect dispatch arguments, none after an overflow.
#include "../../shaders/lib/scan.h"
#include "replay.h"

namespace bl::reference {

using namespace glsl;

void writeArgs(const PassRun& r) {
  const auto c = r.constants<WriteArgsConstants>();
  const uint32_t* counters = r.at<uint32_t>(BL_SLOT_COUNTERS);
  DispatchArgs* args = r.at<DispatchArgs>(BL_SLOT_DISPATCH);
  for (uint32_t range = 0; range < r.groups; ++range) {  // workgroup `range` writes its block
    uint32_t n = counters[BL_CTR_OVERFLOW_KIND] != 0 ? 0 : counters[c.countCounter];
    if (c.rangeLength != 0) n = rangeItems(n, range, c.rangeLength);
    for (uint32_t e = 0; e < BL_ARGS_BLOCK; ++e) {
      const uint32_t groups = argsGroups(n, e);
      const uint32_t x = min(groups, BL_DISPATCH_WIDTH);
      const uint32_t y = max(ceilShift(groups, BL_DISPATCH_WIDTH_LOG2), 1u);
      args[c.firstArgs + range * BL_ARGS_BLOCK + e].groups = uvec4(x, y, 1, n);
    }
  }
}

}  // namespace bl::reference
