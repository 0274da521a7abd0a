#version 460
#extension GL_GOOGLE_include_directive : require
// write_args — turns the GPU-side count counters[pc.countCounter] into the block of indirect
// dispatch arguments dispatchArgs[pc.firstArgs .. + BL_ARGS_BLOCK) (entries BL_ARGS_*). After an overflow
// the count is taken as 0, so nothing dispatched from this block runs.
// One workgroup of BL_ARGS_BLOCK threads (thread e writes entry e), direct dispatch (1, 1, 1).
// Ranged (pc.rangeLength = length > 0; core/passes/dispatch_split.h): dispatched (R, 1, 1),
// workgroup r writes the block at pc.firstArgs + r * BL_ARGS_BLOCK for range r of the count,
// rangeItems(n, r, length) items, which a pass dispatch with firstItem = r * length covers.
// Constants: WriteArgsConstants (bl_passes.h).
#define BL_CONSTANTS WriteArgsConstants
#define BL_USE_COUNTERS
#define BL_USE_DISPATCH
#include "pass_common.glsl"

layout(local_size_x = BL_ARGS_BLOCK) in;

void main() {
  uint e = gl_LocalInvocationIndex;
  uint r = gl_WorkGroupID.x;
  uint n = counters[BL_CTR_OVERFLOW_KIND] != 0u ? 0u : counters[pc.countCounter];
  if (pc.rangeLength != 0u) n = rangeItems(n, r, pc.rangeLength);
  uint groups = argsGroups(n, e);
  uint x = min(groups, BL_DISPATCH_WIDTH);
  uint y = max(ceilShift(groups, BL_DISPATCH_WIDTH_LOG2), 1u);
  dispatchArgs[pc.firstArgs + r * BL_ARGS_BLOCK + e].groups = uvec4(x, y, 1u, n);
}
