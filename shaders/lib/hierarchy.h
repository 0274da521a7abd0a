// hierarchy.h — brick coordinates, Morton order of children, sample positions (shared C++/GLSL).
#ifndef BL_HIERARCHY_H
#define BL_HIERARCHY_H
#include "sdf_ops.h"

BL_BEGIN

// Child m (0..63) of a brick sits at offset (x, y, z) in 0..3 with m = Morton(x, y, z):
// bit 0 = x0, bit 1 = y0, bit 2 = z0, bit 3 = x1, bit 4 = y1, bit 5 = z1. Children emitted in
// increasing m after parents in Morton order keep every level in global Morton order.
BL_FN uvec3 childOffset(uint m) {
  return uvec3((m & 1u) | ((m >> 2u) & 2u), ((m >> 1u) & 1u) | ((m >> 3u) & 2u),
               ((m >> 2u) & 1u) | ((m >> 4u) & 2u));
}

BL_FN uvec3 childCoord(uvec3 parent, uint m) {
  uvec3 o = childOffset(m);
  return uvec3(parent.x * 4u + o.x, parent.y * 4u + o.y, parent.z * 4u + o.z);
}

// Centre of a brick of `cells` voxels per side at integer coordinate c, in half voxels.
BL_FN vec3 brickCentre(uvec3 c, uint cells, float halfVoxel) {
  return halfVoxelPosition(c.x * 2u * cells + cells, c.y * 2u * cells + cells,
                           c.z * 2u * cells + cells, halfVoxel);
}

// Sample (x, y, z) in 0..7 of the brick at c of a level whose bricks span `brickCells` voxels
// (7 * 4^k: LevelConstants::brickCells): its 8 samples per axis are brickCells / 7 voxels apart,
// at voxel brickCells c + (brickCells / 7) s = 2 (brickCells c + (brickCells / 7) s) halves.
// Leaves (7 cells) sample at 7c + s; a brick of the level above (28 cells, LOD's coarse bricks)
// at 28c + 4s. The position is float(an integer half-voxel index) * halfVoxel, so a coarse sample
// at a voxel where a leaf sample lies has the leaf sample's position bit for bit.
BL_FN vec3 brickSamplePosition(uvec3 c, uint x, uint y, uint z, uint brickCells, float halfVoxel) {
  uint stride = brickCells / 7u;
  return halfVoxelPosition((c.x * brickCells + x * stride) * 2u,
                           (c.y * brickCells + y * stride) * 2u,
                           (c.z * brickCells + z * stride) * 2u, halfVoxel);
}

// Sample (x, y, z) in 0..7 of the leaf brick at c: position (7c + s) voxels = 2(7c + s) halves.
BL_FN vec3 leafSamplePosition(uvec3 c, uint x, uint y, uint z, float halfVoxel) {
  return brickSamplePosition(c, x, y, z, 7u, halfVoxel);
}

// Centre of octant o (bit 0: x, bit 1: y, bit 2: z) of the samples of the leaf brick at c: the
// octant holds samples 4*o_axis .. 4*o_axis + 3 per axis, so its centre is 1.5 voxels in.
BL_FN vec3 leafOctantCentre(uvec3 c, uint o, float halfVoxel) {
  uvec3 h = uvec3((c.x * 7u + 4u * (o & 1u)) * 2u + 3u, (c.y * 7u + 4u * ((o >> 1u) & 1u)) * 2u + 3u,
                  (c.z * 7u + 4u * ((o >> 2u) & 1u)) * 2u + 3u);
  return halfVoxelPosition(h.x, h.y, h.z, halfVoxel);
}

BL_END
#endif  // BL_HIERARCHY_H
