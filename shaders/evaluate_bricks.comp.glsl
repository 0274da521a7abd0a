#version 460
#extension GL_GOOGLE_include_directive : require
// evaluate_bricks — every sample of every leaf brick from its edit list, quantized and stored
// in the atlas image (CPU reference: bl::reference::evaluateBricks,
// core/reference/evaluate_bricks.cpp). One workgroup of 8x8x8 = 512 threads per leaf brick
// (args BL_ARGS_PER_ITEM of bricks[leaf]); thread (x, y, z) computes sample (x, y, z). The
// brick's edits are staged in shared memory BL_EVAL_STAGE at a time (each is read 512 times).
// Brick b goes to atlas slot (b % nx, (b / nx) % ny, b / (nx ny)), 8 texels per axis, through
// an integer view (r8i / r16i) so the stored bits are exactly the quantized value.
// Variants: evaluate_bricks_8 / evaluate_bricks_16 (-DBL_ATLAS_BITS=8 / 16).
// pc.level = levelConstants(leaf). params: x = nx, y = ny (atlas slots per axis).
#define BL_USE_EDITS
#define BL_USE_SRC_BRICKS
#define BL_USE_SRC_LISTS
#define BL_USE_COUNTERS
#define BL_USE_ATLAS
#include "pass_common.glsl"
#include "lib/hierarchy.h"

layout(local_size_x = BL_BRICK_SAMPLES, local_size_y = BL_BRICK_SAMPLES,
       local_size_z = BL_BRICK_SAMPLES) in;

shared Edit staged[BL_EVAL_STAGE];

void main() {
  uint b = linearGroupIndex();
  if (b >= counters[BL_CTR_BRICKS + pc.level.sizes.x]) return;  // uniform per workgroup
  Brick brick = srcBricks[b];
  uvec3 s = gl_LocalInvocationID;
  vec3 p = leafSamplePosition(uvec3(brick.coord.x, brick.coord.y, brick.coord.z), s.x, s.y, s.z,
                              pc.level.sampleParams.x);
  float f = BL_FAR;
  for (uint base = 0u; base < brick.list.y; base += BL_EVAL_STAGE) {
    uint count = min(BL_EVAL_STAGE, brick.list.y - base);
    barrier();  // the previous round is done with `staged`
    if (gl_LocalInvocationIndex < count)
      staged[gl_LocalInvocationIndex] = edits[srcLists[brick.list.x + base + gl_LocalInvocationIndex]];
    barrier();
    for (uint k = 0u; k < count; ++k) f = applyEdit(f, staged[k], p);
  }
  int q = quantizeDistance(f, pc.level.sampleParams.y, pc.level.sampleParams.z);
  uint nx = pc.params.x, ny = pc.params.y;
  uvec3 slot = uvec3(b % nx, (b / nx) % ny, b / (nx * ny));
  imageStore(atlas, ivec3(slot * BL_BRICK_SAMPLES + s), ivec4(q, 0, 0, 0));
}
