#version 460
#extension GL_GOOGLE_include_directive : require
// evaluate_bricks — every sample of every leaf brick from its edit list, quantized and stored
// in the atlas image (CPU reference: bl::reference::evaluateBricks,
// core/reference/evaluate_bricks.cpp); with LOD also every sample of every brick of level
// leaf - 1 (the coarse bricks: 8 samples per axis pc.level.brickCells / 7 = 4 voxels apart,
// lib/hierarchy.h's brickSamplePosition) from that brick's own list, stored in the slots after
// the leaves. One workgroup per brick (args BL_ARGS_PER_ITEM of the level's count) of
// 8 x 8 x (8 / BL_EVAL_SPT) threads; thread (x, y, g) computes the samples
// (x, y, g * BL_EVAL_SPT + i), i < BL_EVAL_SPT. With BL_EVAL_SHARED the workgroup first stages
// up to BL_EVAL_CHUNK edits of the list in shared memory (one load per edit per brick instead
// of one per thread). The edits of one brick are applied in list order, exactly as the CPU
// reference does, whatever the mapping.
// Kernels (BuildOptions::evalKernel, `--eval-kernel`): column (BL_EVAL_SPT 8, no staging),
// column_shared (8, staged), half_shared (4, staged), sample_shared (1, staged). Each in two
// storage variants: evaluate_bricks_<8|16>[_<kernel>] (-DBL_ATLAS_BITS=8 / 16).
// Brick b goes to atlas slot t = base + b, (t % nx, (t / nx) % ny, t / (nx ny)) (nx, ny =
// pc.atlasSlotsX, Y; base = 0, or counters[pc.slotBaseCounter] for the coarse bricks), 8 texels
// per axis, through an integer view (r8i / r16i) so the stored bits are exactly the quantized
// value. With pc.color = 1 the running colour is blended along (shaders/lib/color.h) and stored
// as RGBA8 in colors[t * 512 + x + 8 y + 64 z] (the CPU reference's order); with 0 it is not
// computed and colors is a placeholder.
// A ranged pass (pass_common.glsl). Constants: EvaluateBricksConstants (bl_passes.h).
#define BL_CONSTANTS EvaluateBricksConstants
#define BL_USE_EDITS
#define BL_USE_SRC_BRICKS
#define BL_USE_SRC_LISTS
#define BL_USE_COUNTERS
#define BL_USE_ATLAS
#define BL_USE_COLORS
#include "pass_common.glsl"
#include "lib/color.h"
#include "lib/hierarchy.h"

#ifndef BL_EVAL_SPT
#define BL_EVAL_SPT 8u
#endif
#ifndef BL_EVAL_SHARED
#define BL_EVAL_SHARED 0
#endif
#define BL_EVAL_CHUNK 64u

layout(local_size_x = BL_BRICK_SAMPLES, local_size_y = BL_BRICK_SAMPLES,
       local_size_z = BL_BRICK_SAMPLES / BL_EVAL_SPT) in;

#if BL_EVAL_SHARED
shared Edit chunkEdits[BL_EVAL_CHUNK];
#endif

// One edit at sample (s, z) of the brick at c: the colour first (it needs the value before).
void applyEditWithColor(inout float f, inout vec3 rgb, bool color, Edit e, uvec3 c, uvec2 s, uint z, float sat) {
  float d = editDistance(e, brickSamplePosition(c, s.x, s.y, z, pc.level.brickCells, pc.level.halfVoxel));
  if (color) rgb = blendEditColor(rgb, e, f, d);
  f = combineEdit(f, d, e.kind.y, e.transform.z, e.transform.w, sat);
}

void main() {
  uint b = rangedGroupIndex();
  if (b >= counters[BL_CTR_BRICKS + pc.level.index]) return;  // uniform per workgroup
  Brick brick = srcBricks[b];
  uvec3 c = uvec3(brick.coord.x, brick.coord.y, brick.coord.z);
  uvec2 s = gl_LocalInvocationID.xy;
  uint z0 = gl_LocalInvocationID.z * BL_EVAL_SPT;
  float f[BL_EVAL_SPT];
  vec3 rgb[BL_EVAL_SPT];
  float sat = pc.level.saturation;  // the running field starts at +sat, saturated to [-sat, sat]
  bool color = pc.color != 0u;  // uniform
  for (uint i = 0u; i < BL_EVAL_SPT; ++i) {
    f[i] = sat;
    rgb[i] = vec3(kStartColor);
  }
#if BL_EVAL_SHARED
  uint count = brick.list.y;  // uniform per workgroup: the barriers below are too
  for (uint base = 0u; base < count; base += BL_EVAL_CHUNK) {
    uint n = min(BL_EVAL_CHUNK, count - base);
    barrier();  // the previous chunk is no longer read
    if (gl_LocalInvocationIndex < n)
      chunkEdits[gl_LocalInvocationIndex] = edits[srcLists[brick.list.x + base + gl_LocalInvocationIndex]];
    barrier();
    for (uint k = 0u; k < n; ++k) {
      Edit e = chunkEdits[k];
      for (uint i = 0u; i < BL_EVAL_SPT; ++i) applyEditWithColor(f[i], rgb[i], color, e, c, s, z0 + i, sat);
    }
  }
#else
  for (uint k = 0u; k < brick.list.y; ++k) {
    Edit e = edits[srcLists[brick.list.x + k]];
    for (uint i = 0u; i < BL_EVAL_SPT; ++i) applyEditWithColor(f[i], rgb[i], color, e, c, s, z0 + i, sat);
  }
#endif
  uint t = b + (pc.slotBaseCounter != 0u ? counters[pc.slotBaseCounter] : 0u);  // uniform
  uint nx = pc.atlasSlotsX, ny = pc.atlasSlotsY;
  uvec3 slot = uvec3(t % nx, (t / nx) % ny, t / (nx * ny));
  for (uint i = 0u; i < BL_EVAL_SPT; ++i) {
    int q = quantizeDistance(f[i], pc.level.invBand, pc.level.qmax);
    imageStore(atlas, ivec3(slot * BL_BRICK_SAMPLES + uvec3(s, z0 + i)), ivec4(q, 0, 0, 0));
    if (color)
      colors[t * BL_BRICK_SAMPLE_COUNT + s.x + 8u * s.y + 64u * (z0 + i)] = packStoredColor(rgb[i]);
  }
}
