#version 460
#extension GL_GOOGLE_include_directive : require
// load_atlas — a saved atlas (a .brk file's samples, uploaded in brick order) into the atlas
// image, so that the render step can trace an atlas that no construction on this device made
// (core/passes/atlas_load.h). One thread per word of samples: 4 samples of a row (8-bit) or 2
// (16-bit), sign-extended and stored through the integer view as evaluate_bricks stores them.
// Variants load_atlas_8 / load_atlas_16 (-DBL_ATLAS_BITS). Constants: LoadAtlasConstants.
#define BL_CONSTANTS LoadAtlasConstants
#define BL_USE_SAMPLES
#define BL_USE_ATLAS
#include "pass_common.glsl"

layout(local_size_x = BL_WG_LINEAR) in;

#define kSamplesPerWord (32u / BL_ATLAS_BITS)

void main() {
  uint w = linearThreadIndex(BL_WG_LINEAR);
  if (w >= pc.brickCount * (BL_BRICK_SAMPLE_COUNT / kSamplesPerWord)) return;
  uint first = w * kSamplesPerWord;  // sample index b * 512 + x + 8 y + 64 z; x fastest
  uint b = first / BL_BRICK_SAMPLE_COUNT, s = first % BL_BRICK_SAMPLE_COUNT;
  uint nx = pc.atlasSlotsX, ny = pc.atlasSlotsY;
  uvec3 base = uvec3(b % nx, (b / nx) % ny, b / (nx * ny)) * BL_BRICK_SAMPLES +
               uvec3(s % 8u, (s / 8u) % 8u, s / 64u);
  uint word = samples[w];
  for (uint k = 0u; k < kSamplesPerWord; ++k) {
    // Sample k of the word, sign-extended: shift it to the top, then arithmetically down.
    int q = int(word << (32u - BL_ATLAS_BITS * (k + 1u))) >> (32u - BL_ATLAS_BITS);
    imageStore(atlas, ivec3(base + uvec3(k, 0u, 0u)), ivec4(q, 0, 0, 0));
  }
}
