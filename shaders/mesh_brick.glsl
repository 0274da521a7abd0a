// mesh_brick.glsl — GLSL-only glue of mesh_count and mesh_emit: one leaf brick's samples staged
// in shared memory by a workgroup of BL_WG_MESH threads, and the signs the formulas of
// lib/mesh.h take (the CPU reference reads the same from the atlas: core/mesh/extract_mesh.cpp).
#ifndef BL_MESH_BRICK_GLSL
#define BL_MESH_BRICK_GLSL
#include "lib/mesh.h"

shared int meshQ[BL_BRICK_SAMPLE_COUNT];

// Brick b's samples into meshQ (atlas slot as evaluate_bricks stores it, from pc.atlasSlotsX, Y);
// thread t reads the z column (t % 8, t / 8). Ends with a barrier.
void meshLoadBrick(uint b) {
  uint nx = pc.atlasSlotsX, ny = pc.atlasSlotsY;
  uvec3 slot = uvec3(b % nx, (b / nx) % ny, b / (nx * ny));
  uint x = gl_LocalInvocationIndex % 8u, y = gl_LocalInvocationIndex / 8u;
  for (uint z = 0u; z < 8u; ++z)
    meshQ[meshPoint(x, y, z)] = imageLoad(atlas, ivec3(slot * 8u + uvec3(x, y, z))).x;
  barrier();
}

bool meshInside(uint p) { return meshQ[p] < 0; }

// meshEdgeMask at brick point p.
uint meshPointMask(uint p) {
  uint x = p % 8u, y = (p / 8u) % 8u, z = p / 64u;
  uint far = 0u;
  for (uint d = 1u; d < 8u; ++d) {
    uint fx = x + meshBit(d, 0u), fy = y + meshBit(d, 1u), fz = z + meshBit(d, 2u);
    if (fx < 8u && fy < 8u && fz < 8u && meshInside(meshPoint(fx, fy, fz))) far |= 1u << d;
  }
  return meshEdgeMask(x, y, z, meshInside(p), far);
}

// Bit k: corner k of cell c (index x + 7 y + 49 z) is inside.
uvec3 meshCell(uint c) { return uvec3(c % 7u, (c / 7u) % 7u, c / 49u); }
uint meshCellMask(uvec3 c) {
  uint m = 0u;
  for (uint k = 0u; k < 8u; ++k)
    if (meshInside(meshCornerPoint(c, k))) m |= 1u << k;
  return m;
}

#endif  // BL_MESH_BRICK_GLSL
