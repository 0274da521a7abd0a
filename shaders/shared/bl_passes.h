// bl_passes.h — what the construction passes share with the C++ pass list (core/passes):
// the counters buffer, indirect-dispatch argument blocks, workgroup sizes and every pass's push
// constants (the binding scheme of every pass: bl_slots.h). Included by C++ and GLSL; plain #defines and structs.
#ifndef BL_PASSES_H
#define BL_PASSES_H
#include "bl_config.h"
#include "bl_slots.h"
#include "bl_types.h"

// ---- The counters buffer (uint words) -----------------------------------------------------
// The first pool overflow is recorded once (kind, level, count needed) and every later
// indirect dispatch gets zero workgroups, so nothing reads or writes beyond a capacity.
#define BL_CTR_OVERFLOW_KIND 0u   // 0: none, else BL_OVERFLOW_*
#define BL_CTR_OVERFLOW_LEVEL 1u  // level whose pool overflowed
#define BL_CTR_OVERFLOW_NEED 2u   // what it needed (scan totals saturate at 0xffffffff)
#define BL_CTR_BRICKS 4u          // + level: bricks of that level (scan total)
#define BL_CTR_LISTS (BL_CTR_BRICKS + BL_MAX_LEVELS + 1u)  // + level: edit-list entries
#define BL_CTR_MESH_VERTICES (BL_CTR_LISTS + BL_MAX_LEVELS + 1u)  // mesh export: scan totals
#define BL_CTR_MESH_TRIANGLES (BL_CTR_MESH_VERTICES + 1u)
#define BL_CTR_COUNT (BL_CTR_MESH_TRIANGLES + 1u)
#define BL_OVERFLOW_BRICKS 1u
#define BL_OVERFLOW_LISTS 2u
#define BL_OVERFLOW_MESH_VERTICES 3u
#define BL_OVERFLOW_MESH_TRIANGLES 4u
#define BL_OVERFLOW_COARSE_SLOTS 5u  // LOD: level leaf - 1 has more bricks than the coarse slots

// ---- Indirect dispatch arguments ------------------------------------------------------------
// write_args turns one GPU-side count n into a block of BL_ARGS_BLOCK DispatchArgs, one per way
// of covering n items. Workgroup counts above BL_DISPATCH_WIDTH continue along y (Vulkan only
// guarantees 65535 per axis); passes rebuild the linear index and skip groups past n.
#define BL_ARGS_PER_ITEM 0u    // one workgroup per item
#define BL_ARGS_PER_THREAD 1u  // one thread per item, BL_WG_LINEAR threads per workgroup
#define BL_ARGS_SCAN 2u        // + k: scan level k, one workgroup per BL_SCAN_BLOCK^(k+1) items
#define BL_ARGS_BLOCK 8u       // DispatchArgs per block (2 + BL_SCAN_MAX_LEVELS used)
#define BL_DISPATCH_WIDTH 32768u
#define BL_DISPATCH_WIDTH_LOG2 15u

// cull_edits: for a parent list of at most this many edits the count variant hands the kept
// positions to the write variant as a 64-bit mask in Brick.list.zw (else the last restart).
#define BL_CULL_MASKED_LIST 64u

// ---- Workgroup sizes --------------------------------------------------------------------------
#define BL_WG_LINEAR_LOG2 6u       // BL_WG_LINEAR (bl_config.h) = 64 = 1 << 6
#define BL_WG_CHILDREN BL_CHILDREN  // count_children / build_children: a thread per child
#define BL_WG_EVALUATE 64u         // evaluate_bricks: 8x8 threads, 8 samples (a z column) each
#define BL_WG_MESH 64u             // mesh_count / mesh_emit: a workgroup per leaf brick
#define BL_SCAN_THREADS 256u       // scan_blocks / scan_add
#define BL_SCAN_ITEMS 4u           // consecutive items per thread
#define BL_SCAN_BLOCK 1024u        // items per workgroup = BL_SCAN_THREADS * BL_SCAN_ITEMS
#define BL_SCAN_LOG2_BLOCK 10u
#define BL_SCAN_MAX_LEVELS 4u      // 1024^4 > 2^32: enough for any uint count

#ifdef __cplusplus
namespace bl::glsl {
#endif

// One indirect dispatch: xyz = workgroup counts (VkDispatchIndirectCommand / D3D12
// D3D12_DISPATCH_ARGUMENTS read the first 12 bytes), w = the item count it covers.
struct DispatchArgs {
  uvec4 groups;
};

// ---- Push constants --------------------------------------------------------------------------
// Every pass's pipeline layout has one push-constant range of BL_PASS_CONSTANT_BYTES (D3D12: as
// many root constants at b0); a pass reads its own struct below from offset 0 (its entry names
// it in BL_CONSTANTS before including pass_common.glsl) and the rest of the block is zero.
// Fields are named scalars in groups of four, 16 bytes each (no vectors, nothing straddling a
// 16-byte boundary), so that std430 and HLSL cbuffer packing agree; sizes and offsets are
// checked in core/gpu_layout_checks.cpp. firstItem, in every pass the planner may split into
// ranges (core/passes/dispatch_split.h), is the first item of the dispatch (0 for a whole one).

// scan_blocks and scan_add: one level k of the prefix sum over counters[countCounter] items.
struct ScanConstants {
  uint countCounter;  // counter holding n, the items of scan level 0
  uint scanLevel;     // k (args BL_ARGS_SCAN + k of the block made from countCounter)
  uint totalCounter;  // scan_blocks: counter receiving the total of the whole scan
  uint writeTotal;    // scan_blocks: 1 at the top level (one block), whose sum is the total
};

// check_budget: counters[totalCounter] against a pool capacity.
struct CheckBudgetConstants {
  uint totalCounter;  // counter holding the total
  uint capacity;      // the pool's capacity, in elements
  uint overflowKind;  // BL_OVERFLOW_* recorded when the total exceeds it
  uint level;         // level recorded with it
};

// write_args: the block(s) of dispatch arguments for counters[countCounter] items.
struct WriteArgsConstants {
  uint countCounter;  // counter holding the count
  uint firstArgs;     // index of the first DispatchArgs written (a block's first entry)
  uint rangeLength;   // > 0: ranged, workgroup r writes the block of range r of this length
  uint pad0;
};

// count_children and build_children over the bricks of level l.
struct ChildrenConstants {
  LevelConstants level;  // Grid::levelConstants(l)
  uint brickCapacity;    // build_children: capacity of the child brick pool (writes past it
                         // are dropped; check_budget has recorded the overflow)
  uint pad0;
  uint pad1;
  uint firstItem;        // count_children: first brick of this dispatch
};

// cull_edits (every variant) over the bricks of level l + 1.
struct CullEditsConstants {
  LevelConstants level;  // Grid::levelConstants(l + 1)
  uint listCapacity;     // write variants: capacity of the list pool (writes past it dropped)
  uint pad0;
  uint pad1;
  uint firstItem;        // first child brick of this dispatch
};

// evaluate_bricks (every kernel) over the leaf bricks, and with LOD (BuildOptions::lod) once
// more over the bricks of level leaf - 1 (the coarse bricks). Brick b is stored in atlas slot
// t = base + b, (t % atlasSlotsX, t / atlasSlotsX % atlasSlotsY, t / (atlasSlotsX atlasSlotsY)),
// and its colours at colors[t * 512 ..]: base = 0 for the leaves, counters[slotBaseCounter]
// (the leaf count) for the coarse bricks, which follow the leaves.
struct EvaluateBricksConstants {
  LevelConstants level;  // Grid::levelConstants(leaf), or coarseLevelConstants() (level leaf - 1)
  uint atlasSlotsX;      // atlas slots per row
  uint atlasSlotsY;      // atlas rows per layer
  uint color;            // 1: colours are blended along and stored, 0: distances only
  uint firstItem;        // first brick of this dispatch
  uint slotBaseCounter;  // 0: base 0 (the leaves; counter 0 is the overflow kind, never a
                         // count); else the counter holding the first slot: BL_CTR_BRICKS + leaf
  uint pad0;
  uint pad1;
  uint pad2;
};

// mesh_count and mesh_emit over the leaf bricks (atlas slots as in EvaluateBricksConstants).
struct MeshConstants {
  LevelConstants level;  // Grid::levelConstants(leaf)
  uint atlasSlotsX;
  uint atlasSlotsY;
  uint color;            // mesh_emit: 1: vertices get the stored colours
  uint pad0;
  float originX;         // mesh_emit: the grid origin in world units, rounded to float
  float originY;
  float originZ;
  float voxelSize;       // mesh_emit: the voxel size in world units
};

// write_aabbs over the leaf bricks.
struct WriteAabbsConstants {
  LevelConstants level;  // Grid::levelConstants(leaf)
  float originX;         // the grid origin in world units, rounded to float
  float originY;
  float originZ;
  float voxelSize;       // the voxel size in world units
};

// load_atlas: a saved atlas's samples (a .brk file's, brick order, packed 4 (8-bit) or 2
// (16-bit) to a word, little-endian) into the atlas image, slots as in EvaluateBricksConstants.
struct LoadAtlasConstants {
  uint brickCount;   // bricks to load
  uint atlasSlotsX;  // atlas slots per row
  uint atlasSlotsY;  // atlas rows per layer
  uint pad0;
};

// sqrt_check (a self-check, not a construction pass; tests/conformance/test_sqrt_check.cpp).
struct SqrtCheckConstants {
  uint count;   // values to take the root of
  uint stride;  // threads dispatched (HLSL has no register for gl_NumWorkGroups)
  uint pad0;
  uint pad1;
};

#define BL_PASS_CONSTANT_BYTES 80u  // the largest above (MeshConstants, EvaluateBricksConstants)

#ifdef __cplusplus
// The push-constant block as the backends upload it: one pass's struct, zero-padded to
// BL_PASS_CONSTANT_BYTES (Pass::setConstants, core/passes/pass_list.h).
struct alignas(16) PassConstants {
  uint words[BL_PASS_CONSTANT_BYTES / 4u];
};
#endif

#ifdef __cplusplus
}  // namespace bl::glsl
#endif
#endif  // BL_PASSES_H
