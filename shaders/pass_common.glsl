// pass_common.glsl — GLSL-only glue of the pass entry points: the binding declarations of the
// roles in shaders/shared/bl_slots.h and a few helpers. An entry defines BL_USE_<ROLE> for
// each role it uses before including this file, so its SPIR-V declares exactly the bindings
// its pass description lists (tests/conformance compares them), and names its push-constant
// struct (bl_passes.h) in BL_CONSTANTS.
#ifndef BL_PASS_COMMON_GLSL
#define BL_PASS_COMMON_GLSL

#include "shared/bl_passes.h"
#include "lib/scan.h"

#ifndef BL_CONSTANTS
#error "define BL_CONSTANTS (the pass's push-constant struct, shared/bl_passes.h) first"
#endif
// The block keeps one name for every pass: shaders/check_hlsl_bindings.cmake and the D3D12 root
// signature expect `cbuffer PassConstantsBlock` at b0.
layout(push_constant) uniform PassConstantsBlock { BL_CONSTANTS pc; };

#ifdef BL_USE_EDITS
layout(std430, set = 0, binding = BL_SLOT_EDITS) readonly buffer EditsBuffer { Edit edits[]; };
#endif
#ifdef BL_USE_SRC_BRICKS
layout(std430, set = 0, binding = BL_SLOT_SRC_BRICKS) readonly buffer SrcBricksBuffer { Brick srcBricks[]; };
#endif
#ifdef BL_USE_SRC_LISTS
layout(std430, set = 0, binding = BL_SLOT_SRC_LISTS) readonly buffer SrcListsBuffer { uint srcLists[]; };
#endif
#ifdef BL_USE_SAMPLES
layout(std430, set = 0, binding = BL_SLOT_SAMPLES) readonly buffer SamplesBuffer { uint samples[]; };
#endif
#ifdef BL_USE_COUNTERS
layout(std430, set = 0, binding = BL_SLOT_COUNTERS) buffer CountersBuffer { uint counters[]; };
#endif
#ifdef BL_USE_BRICKS
layout(std430, set = 0, binding = BL_SLOT_BRICKS) buffer BricksBuffer { Brick bricks[]; };
#endif
#ifdef BL_USE_LISTS
layout(std430, set = 0, binding = BL_SLOT_LISTS) buffer ListsBuffer { uint lists[]; };
#endif
#ifdef BL_USE_SCAN
layout(std430, set = 0, binding = BL_SLOT_SCAN) buffer ScanBuffer { uint scan[]; };
#endif
#ifdef BL_USE_SCAN_SUMS
layout(std430, set = 0, binding = BL_SLOT_SCAN_SUMS) buffer ScanSumsBuffer { uint scanSums[]; };
#endif
#ifdef BL_USE_DISPATCH
layout(std430, set = 0, binding = BL_SLOT_DISPATCH) buffer DispatchBuffer { DispatchArgs dispatchArgs[]; };
#endif
#ifdef BL_USE_ATLAS
// BL_READ_ATLAS: the passes after evaluate_bricks read what it stored.
#ifdef BL_READ_ATLAS
#define BL_ATLAS_ACCESS readonly
#else
#define BL_ATLAS_ACCESS writeonly
#endif
#if BL_ATLAS_BITS == 16
layout(set = 0, binding = BL_SLOT_ATLAS, r16i) uniform BL_ATLAS_ACCESS iimage3D atlas;
#else
layout(set = 0, binding = BL_SLOT_ATLAS, r8i) uniform BL_ATLAS_ACCESS iimage3D atlas;
#endif
#endif
#ifdef BL_USE_COLORS
#ifdef BL_READ_ATLAS
layout(std430, set = 0, binding = BL_SLOT_COLORS) buffer ColorsBuffer { uint colors[]; };
#else
layout(std430, set = 0, binding = BL_SLOT_COLORS) writeonly buffer ColorsBuffer { uint colors[]; };
#endif
#endif
#ifdef BL_USE_MESH
layout(std430, set = 0, binding = BL_SLOT_MESH_VERTEX_OFFSETS) buffer MeshVertexOffsetsBuffer { uint meshVertexOffsets[]; };
layout(std430, set = 0, binding = BL_SLOT_MESH_TRIANGLE_OFFSETS) buffer MeshTriangleOffsetsBuffer { uint meshTriangleOffsets[]; };
#endif
#ifdef BL_USE_MESH_OUTPUT
layout(std430, set = 0, binding = BL_SLOT_MESH_VERTICES) writeonly buffer MeshVerticesBuffer { MeshVertex meshVertices[]; };
layout(std430, set = 0, binding = BL_SLOT_MESH_TRIANGLES) writeonly buffer MeshTrianglesBuffer { uint meshTriangles[]; };
#endif
#ifdef BL_USE_AABBS
layout(std430, set = 0, binding = BL_SLOT_AABBS) buffer AabbsBuffer { float aabbs[]; };
#endif

// Linear workgroup index of a dispatch made by write_args (x wraps at BL_DISPATCH_WIDTH).
uint linearGroupIndex() { return gl_WorkGroupID.y * BL_DISPATCH_WIDTH + gl_WorkGroupID.x; }
uint linearThreadIndex(uint groupSize) {
  return linearGroupIndex() * groupSize + gl_LocalInvocationIndex;
}
// The item of a pass the planner may split into ranges (core/passes/dispatch_split.h): the
// dispatch of range r covers items pc.firstItem = r * length onwards (0 for a whole dispatch).
// Macros, so that passes whose constants have no firstItem still compile.
#define rangedGroupIndex() (pc.firstItem + linearGroupIndex())
#define rangedThreadIndex(groupSize) (pc.firstItem + linearThreadIndex(groupSize))

#endif  // BL_PASS_COMMON_GLSL
