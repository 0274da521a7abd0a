// check_budget — CPU reference (GPU: shaders/check_budget.comp.glsl): the first total above its
// pool's capacity is recorded in the counters (kind, level, need).
#include "replay.h"

namespace bl::reference {

void checkBudget(const PassRun& r) {
  const auto c = r.constants<glsl::CheckBudgetConstants>();
  uint32_t* counters = r.at<uint32_t>(BL_SLOT_COUNTERS);
  if (counters[BL_CTR_OVERFLOW_KIND] != 0) return;
  const uint32_t need = counters[c.totalCounter];
  if (need > c.capacity) {
    counters[BL_CTR_OVERFLOW_KIND] = c.overflowKind;
    counters[BL_CTR_OVERFLOW_LEVEL] = c.level;
    counters[BL_CTR_OVERFLOW_NEED] = need;
  }
}

}  // namespace bl::reference
