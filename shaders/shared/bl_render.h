// bl_render.h — the render step's host/GPU shared layout (C++ and GLSL): the trace passes'
// workgroup sizes, limits and push constants (core/render/render_step.h fills them, the
// trace_*.glsl shaders read them).
#ifndef BL_RENDER_H
#define BL_RENDER_H

#include "bl_lang.h"
#include "bl_slots.h"

// The trace passes' bindings are slots of the one scheme (bl_slots.h): BL_SLOT_TLAS,
// ATLAS_TEXTURE, SRC_BRICKS, SRC_COLORS, PICTURE and PIXELS; the compute path SRC_CELLS and
// COARSE_BRICKS instead of the TLAS; trace_cells SRC_BRICKS and CELLS.

// 8 x 8 pixels per workgroup.
#define BL_TRACE_WG_X 8u
#define BL_TRACE_WG_Y 8u
// trace_cells: one thread per leaf brick.
#define BL_TRACE_CELLS_WG 64u
// Largest top grid of the compute path's cell table: 2^22 superblocks of 4 bytes = 16 MiB (a
// leaf box of up to 2^22 x 64^3 leaf positions; the block pages and pages hold at most one per
// leaf brick).
#define BL_TRACE_MAX_SUPERS 4194304u

// TraceConstants.view: the view (same numbering as bl::render::View).
#define BL_VIEW_SHADED 0u
#define BL_VIEW_NORMALS 1u
#define BL_VIEW_DEPTH 2u
#define BL_VIEW_STEPS 3u
#define BL_VIEW_BRICKS 4u
#define BL_VIEW_EDITS 5u   // edit-count heatmap: edits in the hit brick's list
#define BL_VIEW_ALBEDO 6u  // the stored colour at the hit, unlit
#define BL_VIEW_LEVEL 7u   // the hierarchy level sampled at the hit (LOD: leaf or the one above)

#ifdef __cplusplus
namespace bl::glsl {
#endif

// Push constants of the trace pass (8 x 16 = 128 bytes, the guaranteed minimum). Positions
// are grid-relative (world minus the grid origin, in double before rounding), as on the CPU.
// Named fields in 16-byte groups (a vec3 only ever followed by one scalar), so that std430 and
// HLSL cbuffer packing agree; offsets are checked in core/render/render_step.cpp.
struct TraceConstants {
  vec3 eye;              // camera position
  float voxelSize;       // world units
  vec3 forward;          // unit view direction
  float tanHalfFovX;     // tan(fov_x / 2)
  vec3 right;            // unit right vector
  float tanHalfFovY;     // tan(fov_y / 2)
  vec3 up;               // unit up vector
  float shadowOffset;    // the shadow ray's offset along the normal (world units)
  vec3 invAtlasExtent;   // 1 / atlas extent in texels, per axis
  float invVoxelSize;    // 1 / voxel size
  float depthNear;       // the depth view's range of t: near
  float depthFar;        // and far
  float band;            // storage band (world units): a stored 1.0 is this far
  float coarseBand;      // LOD: > 0, the compute path samples the coarse bricks where a pixel
                         // is as wide as their voxel (lib/trace.h lodUseCoarse), and this is
                         // their storage band (world units); 0: leaves only
  uint width;            // the picture, in pixels
  uint height;
  uint atlasSlotsX;      // atlas slots per row (nx)
  uint atlasSlotsY;      // atlas rows per layer (ny)
  uint shadows;          // 1: trace the shadow ray
  uint maxSteps;         // step budget per ray
  uint view;             // BL_VIEW_*
  uint color;            // 1: the build stored colours (the albedo binding holds them)
};

// The compute path's cell table's top grid: a dense grid over the leaf bricks' box whose blocks
// are 4 x 4 x 4 cells (16 x 16 x 16 leaf bricks), each cell a brick of the level above the
// leaves. trace_cells' push constants and the cell table's header (lib/trace_cells.h), where
// trace_compute reads them.
struct TraceCellGrid {
  uvec3 lo;          // coordinate of block (0, 0, 0) (leaf coordinate / 16)
  uint leafBricks;   // trace_cells' threads; with LOD the first coarse brick's atlas slot
  uvec3 dims;        // blocks per axis
  uint blockPages;   // superblocks that hold a leaf (their block pages)
};

// One pixel of the per-pixel output (std430: 16 bytes).
struct TracePixel {
  float t;       // hit distance along the primary ray; +inf (0x7f800000) for a miss
  uint brick;    // brick hit, 0xffffffff for a miss
  uint steps;    // distance samples of the primary ray
  uint flags;    // bit 0: hit; bit 1: a shadow ray was traced
};

#ifdef __cplusplus
}  // namespace bl::glsl
#endif
#endif  // BL_RENDER_H
