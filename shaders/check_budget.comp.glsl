#version 460
#extension GL_GOOGLE_include_directive : require
// check_budget — compares a new pool total with the pool's capacity; the first overflow of
// the build is recorded (kind, level, need) and makes every later write_args write zero
// workgroups (CPU reference: bl::reference::checkBudget, core/reference/check_budget.cpp).
// Constants: CheckBudgetConstants (bl_passes.h).
// One thread, direct dispatch (1, 1, 1).
#define BL_CONSTANTS CheckBudgetConstants
#define BL_USE_COUNTERS
#include "pass_common.glsl"

layout(local_size_x = 1) in;

void main() {
  if (counters[BL_CTR_OVERFLOW_KIND] != 0u) return;
  uint need = counters[pc.totalCounter];
  if (need > pc.capacity) {
    counters[BL_CTR_OVERFLOW_KIND] = pc.overflowKind;
    counters[BL_CTR_OVERFLOW_LEVEL] = pc.level;
    counters[BL_CTR_OVERFLOW_NEED] = need;
  }
}
