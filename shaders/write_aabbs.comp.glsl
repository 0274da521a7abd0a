#version 460
#extension GL_GOOGLE_include_directive : require
// write_aabbs — one world-space AABB per leaf brick (6 floats: min xyz, max xyz, the layout of
// VkAabbPositionsKHR) for the ray-tracing render step (C++ counterpart: shaders/lib/aabb.h,
// checked in tests/conformance). One thread per leaf brick (args BL_ARGS_PER_THREAD of
// bricks[leaf]). Constants: WriteAabbsConstants (bl_passes.h).
#define BL_CONSTANTS WriteAabbsConstants
#define BL_USE_SRC_BRICKS
#define BL_USE_COUNTERS
#define BL_USE_AABBS
#include "pass_common.glsl"
#include "lib/aabb.h"

layout(local_size_x = BL_WG_LINEAR) in;

void main() {
  uint b = linearThreadIndex(BL_WG_LINEAR);
  if (b >= counters[BL_CTR_BRICKS + pc.level.index]) return;
  uvec3 c = uvec3(srcBricks[b].coord.x, srcBricks[b].coord.y, srcBricks[b].coord.z);
  vec3 origin = vec3(pc.originX, pc.originY, pc.originZ);
  vec3 lo = leafBrickCorner(c, 0u, origin, pc.voxelSize);
  vec3 hi = leafBrickCorner(c, 1u, origin, pc.voxelSize);
  aabbs[6u * b + 0u] = lo.x;
  aabbs[6u * b + 1u] = lo.y;
  aabbs[6u * b + 2u] = lo.z;
  aabbs[6u * b + 3u] = hi.x;
  aabbs[6u * b + 4u] = hi.y;
  aabbs[6u * b + 5u] = hi.z;
}
