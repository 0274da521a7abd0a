#version 460
#extension GL_GOOGLE_include_directive : require
// scan_add — down-sweep of the prefix sum: adds the scanned block totals of level k + 1
// (scanSums) to every value of level k (scan). See scan_blocks.comp.glsl.
// Constants: ScanConstants (bl_passes.h; k = scanLevel). Args: BL_ARGS_SCAN + k.
#define BL_CONSTANTS ScanConstants
#define BL_USE_COUNTERS
#define BL_USE_SCAN
#define BL_USE_SCAN_SUMS
#include "pass_common.glsl"

layout(local_size_x = BL_SCAN_THREADS) in;

void main() {
  uint n = scanLevelItems(counters[pc.countCounter], pc.scanLevel);
  uint block = linearGroupIndex();
  if (block * BL_SCAN_BLOCK >= n) return;
  uint add = scanSums[block];
  for (uint j = 0u; j < BL_SCAN_ITEMS; ++j) {
    uint i = block * BL_SCAN_BLOCK + j * BL_SCAN_THREADS + gl_LocalInvocationIndex;
    if (i < n) scan[i] = saturatingAdd(scan[i], add);
  }
}
