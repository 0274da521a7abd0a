// bl_types.h — structs shared by C++ (CPU reference, upload) and GLSL (std430 buffers).
// Every struct is a whole number of 16-byte vectors, so std430 and C++ agree; the C++ side
// checks sizes and offsets with static_assert in core/gpu_layout_checks.cpp.
#ifndef BL_TYPES_H
#define BL_TYPES_H

#include "bl_lang.h"

#ifdef __cplusplus
namespace bl::glsl {
#endif

// One edit, in grid-relative coordinates (the grid origin is subtracted in double precision on
// the CPU, so scenes far from the world origin keep full float precision).
// local = M * (p - t) * invScale, d(p) = scale * shape(local).
struct Edit {
  vec4 rot0;       // xyz: row 0 of M (world->local rotation); w: t.x
  vec4 rot1;       // xyz: row 1 of M; w: t.y
  vec4 rot2;       // xyz: row 2 of M; w: t.z
  vec4 params;     // shape parameters, already in evaluation form (docs/FORMATS.md)
  vec4 transform;  // x: scale, y: 1/scale, z: blend radius r (0 = hard), w: 1/(4r) (0 if hard)
  uvec4 kind;      // x: BL_SHAPE_*, y: BL_OP_*, z: colour RGBA8, w: 0
};

// One brick of a level. Bricks of a level are stored in Morton order of their coordinates.
struct Brick {
  uvec4 coord;  // xyz: integer coordinate at the brick's level; w: index of the parent brick
  uvec4 list;   // x: offset of its edit list, y: edit count, z/w: child mask bits 0-31 / 32-63
};

// One vertex of the mesh export before welding (shaders/lib/mesh.h): the zero of the field on
// one lattice edge of a leaf brick (mesh_emit, core/mesh/extract_mesh.cpp). 32 bytes.
struct MeshVertex {
  vec4 position;  // xyz: world position; w: the normal's x
  vec2 normalYZ;  // the normal's y and z (unit, outward: towards positive distance)
  uint color;     // RGBA8 (alpha 255), the edge's two sample colours mixed; 0 without colour
  uint edge;      // the brick-local edge name: point (x + 8 y + 64 z) * 8 + direction bits
};

// Constants of the passes over one level l (Grid::levelConstants; the first 48 bytes of the
// push constants of every pass that reads bricks, bl_passes.h). Named scalars in groups of four
// (no vectors), so that std430 and HLSL cbuffer packing agree.
struct LevelConstants {
  uint index;          // l: the level of the bricks read
  uint brickCells;     // voxels per side of a level-l brick
  uint childCells;     // voxels per side of a child (level l+1) brick; 0 at the leaf level
  uint editCount;      // edits of the scene
  float childRadius;   // child test radius: the child's half diagonal + eps; at the leaf level
                       // the radius of a leaf's 8 sample octants (leaf cull_edits)
  float cullRadius;    // cull region radius of the level-l bricks: their half diagonal + eps
  float saturation;    // the running field is clamped to [-saturation, saturation]
  float eps;           // rounding margin (docs/DESIGN.md)
  float halfVoxel;     // half the voxel size
  float invBand;       // 1 / storage band (world units)
  float qmax;          // largest stored magnitude: 127 or 32767
  float pruneMargin;   // margin of the pruning and brick tests (Grid::pruneMargin, lib/cull.h)
};

#ifdef __cplusplus
}  // namespace bl::glsl
#endif
#endif  // BL_TYPES_H
