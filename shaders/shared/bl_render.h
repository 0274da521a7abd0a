// bl_render.h — the render step's host/GPU shared layout (C++ and GLSL): the trace pass's
// binding numbers, workgroup size and push constants (core/render/render_step.h fills them,
// shaders/trace_rayquery.comp.glsl reads them).
#ifndef BL_RENDER_H
#define BL_RENDER_H

#include "bl_lang.h"

// Bindings of the trace pass (set 0). Its own set layout: the construction's slot table
// (bl_passes.h) has no acceleration-structure or sampled-image class.
#define BL_TRACE_BINDING_TLAS 0u    // accelerationStructureEXT: one instance of the brick BLAS
#define BL_TRACE_BINDING_ATLAS 1u   // sampler3D: the atlas, snorm view, linear, clamp to edge
#define BL_TRACE_BINDING_BRICKS 2u  // Brick[]: the leaf bricks (primitive index = brick index)
#define BL_TRACE_BINDING_ALBEDO 3u  // uint[512 n]: the build's RGBA8 colours (bl_passes.h colors)
#define BL_TRACE_BINDING_COLOR 4u   // rgba8 image2D: the picture (sRGB-encoded for lit views)
#define BL_TRACE_BINDING_PIXELS 5u  // TracePixel[]: per-pixel depth, brick, steps (tests)
#define BL_TRACE_BINDING_CELLS 6u   // uint[]: the compute path's cell table (lib/trace_cells.h)
// (The read-only bindings 0-3 come first and the written ones after: D3D12's SRV and UAV
// tables are then contiguous ranges.)

// (The compute path has no TLAS binding; its cell table is read-only in trace_compute and
// written by trace_cells.)

// 8 x 8 pixels per workgroup.
#define BL_TRACE_WG_X 8u
#define BL_TRACE_WG_Y 8u
// trace_cells: one thread per leaf brick.
#define BL_TRACE_CELLS_WG 64u
// Largest cell table of the compute path: 2^22 cells of 16 bytes = 64 MiB.
#define BL_TRACE_MAX_CELLS 4194304u

// TraceConstants.options.z: the view (same numbering as bl::render::View).
#define BL_VIEW_SHADED 0u
#define BL_VIEW_NORMALS 1u
#define BL_VIEW_DEPTH 2u
#define BL_VIEW_STEPS 3u
#define BL_VIEW_BRICKS 4u
#define BL_VIEW_EDITS 5u   // edit-count heatmap: edits in the hit brick's list
#define BL_VIEW_ALBEDO 6u  // the stored colour at the hit, unlit

#ifdef __cplusplus
namespace bl::glsl {
#endif

// Push constants of the trace pass (8 x 16 = 128 bytes, the guaranteed minimum). Positions
// are grid-relative (world minus the grid origin, in double before rounding), as on the CPU.
struct TraceConstants {
  vec4 eye;      // xyz: camera position; w: voxel size
  vec4 forward;  // xyz: unit view direction; w: tan(fov_x / 2)
  vec4 right;    // xyz: unit right vector; w: tan(fov_y / 2)
  vec4 up;       // xyz: unit up vector; w: shadow ray offset along the normal (world units)
  vec4 atlas;    // xyz: 1 / atlas extent in texels; w: 1 / voxel size
  vec4 depth;    // x: near t, y: far t (depth view range), z: band (world units), w: 0
  uvec4 size;    // x: width, y: height, z: atlas slots per row (nx), w: slots per layer (ny)
  uvec4 options; // x: shadows (0/1), y: step budget per ray, z: BL_VIEW_*, w: colours (0/1)
};

// The compute path's cell grid: a dense grid over the leaf bricks' box whose cells are bricks of
// the level above the leaves (4 x 4 x 4 leaf bricks). trace_cells' push constants; it also
// writes them as the cell table's header (lib/trace_cells.h), where trace_compute reads them.
struct TraceCellGrid {
  uvec4 lo;    // xyz: coordinate of cell (0, 0, 0) (leaf coordinate / 4); w: leaf bricks
  uvec4 dims;  // xyz: cells per axis; w: cells in all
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
