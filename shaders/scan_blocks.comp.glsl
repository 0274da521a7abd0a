#version 460
#extension GL_GOOGLE_include_directive : require
// scan_blocks — up-sweep of the exclusive prefix sum (CPU reference: bl::reference::
// scanBlocks, core/reference/scan.cpp). Scan level k holds
// scanLevelItems(n, k) values; each workgroup scans BL_SCAN_BLOCK of them in place and writes
// its block total to scanSums (the values of level k + 1), or, at the top level (one block),
// to counters[pc.totalCounter]: the total of the whole scan. Constants: ScanConstants
// (bl_passes.h). Args: BL_ARGS_SCAN + k of the block made from counters[pc.countCounter].
#define BL_CONSTANTS ScanConstants
#define BL_USE_COUNTERS
#define BL_USE_SCAN
#define BL_USE_SCAN_SUMS
#include "pass_common.glsl"

layout(local_size_x = BL_SCAN_THREADS) in;

shared uint partial[BL_SCAN_THREADS];

void main() {
  uint n = scanLevelItems(counters[pc.countCounter], pc.scanLevel);
  uint block = linearGroupIndex();
  if (block * BL_SCAN_BLOCK >= n) return;  // uniform per workgroup
  uint t = gl_LocalInvocationIndex;
  uint base = block * BL_SCAN_BLOCK + t * BL_SCAN_ITEMS;

  uint v[BL_SCAN_ITEMS];
  uint sum = 0u;
  for (uint j = 0u; j < BL_SCAN_ITEMS; ++j) {
    v[j] = base + j < n ? scan[base + j] : 0u;
    sum = saturatingAdd(sum, v[j]);
  }
  partial[t] = sum;
  barrier();
  // Inclusive Hillis-Steele scan of the per-thread sums.
  for (uint d = 1u; d < BL_SCAN_THREADS; d <<= 1u) {
    uint add = t >= d ? partial[t - d] : 0u;
    barrier();
    partial[t] = saturatingAdd(partial[t], add);
    barrier();
  }
  uint running = t > 0u ? partial[t - 1u] : 0u;
  for (uint j = 0u; j < BL_SCAN_ITEMS; ++j) {
    if (base + j < n) scan[base + j] = running;
    running = saturatingAdd(running, v[j]);
  }
  if (t == BL_SCAN_THREADS - 1u) {
    if (pc.writeTotal != 0u)
      counters[pc.totalCounter] = partial[t];
    else
      scanSums[block] = partial[t];
  }
}
