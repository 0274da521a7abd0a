#version 460
#extension GL_GOOGLE_include_directive : require
// evaluate_bricks — every sample of every leaf brick from its edit list, quantized and stored
// in the atlas image (CPU reference: bl::reference::evaluateBricks,
// core/reference/evaluate_bricks.cpp). One workgroup of 8x8 = 64 threads per leaf brick (args
// BL_ARGS_PER_ITEM of bricks[leaf]); thread (x, y) computes the column of samples (x, y, 0..7),
// so each edit is loaded once per 8 samples. Measured on lavapipe (drops scene, 256 edits,
// 18k bricks): 2.5 s this way, 7.3 s with 512 threads (one per sample) and 9.6 s with 512
// threads staging the edits in shared memory. The edits of one brick are applied in list
// order, exactly as the CPU reference does.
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

layout(local_size_x = BL_BRICK_SAMPLES, local_size_y = BL_BRICK_SAMPLES) in;  // BL_WG_EVALUATE

void main() {
  uint b = linearGroupIndex();
  if (b >= counters[BL_CTR_BRICKS + pc.level.sizes.x]) return;  // uniform per workgroup
  Brick brick = srcBricks[b];
  uvec3 c = uvec3(brick.coord.x, brick.coord.y, brick.coord.z);
  uvec2 s = gl_LocalInvocationID.xy;
  float f[BL_BRICK_SAMPLES];
  float sat = pc.level.radii.z;  // the running field starts at +sat, saturated to [-sat, sat]
  for (uint z = 0u; z < BL_BRICK_SAMPLES; ++z) f[z] = sat;
  for (uint k = 0u; k < brick.list.y; ++k) {
    Edit e = edits[srcLists[brick.list.x + k]];
    for (uint z = 0u; z < BL_BRICK_SAMPLES; ++z)
      f[z] = applyEdit(f[z], e, leafSamplePosition(c, s.x, s.y, z, pc.level.sampleParams.x), sat);
  }
  uint nx = pc.params.x, ny = pc.params.y;
  uvec3 slot = uvec3(b % nx, (b / nx) % ny, b / (nx * ny));
  for (uint z = 0u; z < BL_BRICK_SAMPLES; ++z) {
    int q = quantizeDistance(f[z], pc.level.sampleParams.y, pc.level.sampleParams.z);
    imageStore(atlas, ivec3(slot * BL_BRICK_SAMPLES + uvec3(s, z)), ivec4(q, 0, 0, 0));
  }
}
