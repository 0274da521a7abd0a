// bl_config.h — constants shared by C++ and GLSL (included by both; plain #defines only).
#ifndef BL_CONFIG_H
#define BL_CONFIG_H

// A leaf brick stores BL_BRICK_SAMPLES^3 distance samples spaced one voxel apart. Neighbouring
// bricks share their face samples, so a brick spans BL_BRICK_CELLS = 7 voxels per side and
// trilinear interpolation is continuous across brick faces.
#define BL_BRICK_SAMPLES 8
#define BL_BRICK_CELLS 7
#define BL_BRICK_SAMPLE_COUNT 512

// Every non-leaf brick splits into BL_CHILDREN_PER_AXIS^3 = 64 children of a quarter side.
#define BL_CHILDREN_PER_AXIS 4
#define BL_CHILDREN 64

// Shapes (Edit.kind.x). Parameters per shape are documented in docs/FORMATS.md.
#define BL_SHAPE_SPHERE 0u
#define BL_SHAPE_BOX 1u
#define BL_SHAPE_TORUS 2u
#define BL_SHAPE_CAPSULE 3u
#define BL_SHAPE_CYLINDER 4u
#define BL_SHAPE_CONE 5u
#define BL_SHAPE_OCTAHEDRON 6u
#define BL_SHAPE_BOX_FRAME 7u
#define BL_SHAPE_COUNT 8u

// Operations (Edit.kind.y): how an edit's distance d combines with the running field f.
#define BL_OP_UNION 0u      // min(f, d)        / smooth: smin(f, d, r)
#define BL_OP_SUBTRACT 1u   // max(f, -d)       / smooth: smax(f, -d, r)
#define BL_OP_INTERSECT 2u  // max(f, d)        / smooth: smax(f, d, r)

// The running field is saturated to [-sat, sat] (LevelConstants.saturation, Grid::saturation) and
// starts at +sat ("nothing here"); see docs/DESIGN.md for why that makes culling exact.

// Hierarchy limits. Leaf coordinates are < 4^BL_MAX_LEVELS per axis; sample positions are
// computed as float(integer half-voxel index) * halfVoxel, exact while the index is < 2^24.
#define BL_MAX_LEVELS 10u

// Quantization of stored samples: q = floor(clamp(f / band, -1, 1) * QMAX + 0.5).
#define BL_QMAX_8 127.0f
#define BL_QMAX_16 32767.0f

// Compute workgroup sizes.
#define BL_WG_LINEAR 64u

#endif  // BL_CONFIG_H
