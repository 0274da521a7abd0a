// aabb.h — the world-space box of a leaf brick, as stored for ray tracing (shared C++/GLSL).
#ifndef BL_AABB_H
#define BL_AABB_H
#include "sdf_ops.h"

BL_BEGIN

// Leaf brick c covers voxels 7c .. 7c + 7 on each axis; origin = grid origin rounded to float.
// Corner k (0: min, 1: max) = origin + float(7 c + 7 k) * voxel, in float.
BL_FN vec3 leafBrickCorner(uvec3 c, uint k, vec3 origin, float voxel) {
  uint o = k * BL_BRICK_CELLS;
  BL_PRECISE vec3 p = origin + vec3(float(c.x * BL_BRICK_CELLS + o), float(c.y * BL_BRICK_CELLS + o),
                                    float(c.z * BL_BRICK_CELLS + o)) * voxel;
  return p;
}

BL_END
#endif  // BL_AABB_H
