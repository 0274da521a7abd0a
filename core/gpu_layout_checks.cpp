// gpu_layout_checks.cpp — the C++ view of every struct shared with GLSL (shaders/shared) must
// match std430 exactly: sizes and member offsets checked at compile time.
#include <cstddef>

#include "gpu_types.h"
#include "../shaders/shared/bl_passes.h"

namespace bl::glsl {

static_assert(sizeof(vec4) == 16 && alignof(vec4) == 16);
static_assert(sizeof(uvec4) == 16 && alignof(uvec4) == 16);

static_assert(sizeof(Edit) == 96);
static_assert(offsetof(Edit, rot0) == 0);
static_assert(offsetof(Edit, rot1) == 16);
static_assert(offsetof(Edit, rot2) == 32);
static_assert(offsetof(Edit, params) == 48);
static_assert(offsetof(Edit, transform) == 64);
static_assert(offsetof(Edit, kind) == 80);

static_assert(sizeof(Brick) == 32);
static_assert(sizeof(MeshVertex) == 32 && offsetof(MeshVertex, normalYZ) == 16);
static_assert(offsetof(MeshVertex, color) == 24 && offsetof(MeshVertex, edge) == 28);
static_assert(offsetof(Brick, coord) == 0);
static_assert(offsetof(Brick, list) == 16);

// LevelConstants: three groups of four scalars.
static_assert(sizeof(LevelConstants) == 48);
static_assert(offsetof(LevelConstants, index) == 0 && offsetof(LevelConstants, brickCells) == 4 &&
              offsetof(LevelConstants, childCells) == 8 && offsetof(LevelConstants, editCount) == 12);
static_assert(offsetof(LevelConstants, childRadius) == 16 &&
              offsetof(LevelConstants, cullRadius) == 20 &&
              offsetof(LevelConstants, saturation) == 24 && offsetof(LevelConstants, eps) == 28);
static_assert(offsetof(LevelConstants, halfVoxel) == 32 && offsetof(LevelConstants, invBand) == 36 &&
              offsetof(LevelConstants, qmax) == 40 && offsetof(LevelConstants, pruneMargin) == 44);

static_assert(sizeof(DispatchArgs) == 16);
static_assert(offsetof(DispatchArgs, groups) == 0);

// Push constants: Vulkan guarantees 128 bytes; D3D12 root constants are 4-byte words. Every
// pass's struct is whole 16-byte groups of scalars within the block (bl_passes.h); the checks
// below spell out each field's offset, so a reordered or resized field fails here.
static_assert(sizeof(PassConstants) == BL_PASS_CONSTANT_BYTES && BL_PASS_CONSTANT_BYTES <= 128);
static_assert(sizeof(ScanConstants) == 16 && offsetof(ScanConstants, countCounter) == 0 &&
              offsetof(ScanConstants, scanLevel) == 4 &&
              offsetof(ScanConstants, totalCounter) == 8 &&
              offsetof(ScanConstants, writeTotal) == 12);
static_assert(sizeof(CheckBudgetConstants) == 16 &&
              offsetof(CheckBudgetConstants, totalCounter) == 0 &&
              offsetof(CheckBudgetConstants, capacity) == 4 &&
              offsetof(CheckBudgetConstants, overflowKind) == 8 &&
              offsetof(CheckBudgetConstants, level) == 12);
static_assert(sizeof(WriteArgsConstants) == 16 &&
              offsetof(WriteArgsConstants, countCounter) == 0 &&
              offsetof(WriteArgsConstants, firstArgs) == 4 &&
              offsetof(WriteArgsConstants, rangeLength) == 8);
static_assert(sizeof(ChildrenConstants) == 64 && offsetof(ChildrenConstants, level) == 0 &&
              offsetof(ChildrenConstants, brickCapacity) == 48 &&
              offsetof(ChildrenConstants, firstItem) == 60);
static_assert(sizeof(CullEditsConstants) == 64 && offsetof(CullEditsConstants, level) == 0 &&
              offsetof(CullEditsConstants, listCapacity) == 48 &&
              offsetof(CullEditsConstants, firstItem) == 60);
static_assert(sizeof(EvaluateBricksConstants) == 80 &&
              offsetof(EvaluateBricksConstants, level) == 0 &&
              offsetof(EvaluateBricksConstants, atlasSlotsX) == 48 &&
              offsetof(EvaluateBricksConstants, atlasSlotsY) == 52 &&
              offsetof(EvaluateBricksConstants, color) == 56 &&
              offsetof(EvaluateBricksConstants, firstItem) == 60 &&
              offsetof(EvaluateBricksConstants, slotBaseCounter) == 64);
static_assert(sizeof(MeshConstants) == 80 && offsetof(MeshConstants, level) == 0 &&
              offsetof(MeshConstants, atlasSlotsX) == 48 &&
              offsetof(MeshConstants, atlasSlotsY) == 52 && offsetof(MeshConstants, color) == 56 &&
              offsetof(MeshConstants, originX) == 64 && offsetof(MeshConstants, originY) == 68 &&
              offsetof(MeshConstants, originZ) == 72 && offsetof(MeshConstants, voxelSize) == 76);
static_assert(sizeof(WriteAabbsConstants) == 64 && offsetof(WriteAabbsConstants, level) == 0 &&
              offsetof(WriteAabbsConstants, originX) == 48 &&
              offsetof(WriteAabbsConstants, originY) == 52 &&
              offsetof(WriteAabbsConstants, originZ) == 56 &&
              offsetof(WriteAabbsConstants, voxelSize) == 60);
static_assert(sizeof(LoadAtlasConstants) == 16 && offsetof(LoadAtlasConstants, brickCount) == 0 &&
              offsetof(LoadAtlasConstants, atlasSlotsX) == 4 &&
              offsetof(LoadAtlasConstants, atlasSlotsY) == 8);
static_assert(sizeof(SqrtCheckConstants) == 16 && offsetof(SqrtCheckConstants, count) == 0 &&
              offsetof(SqrtCheckConstants, stride) == 4);

// Counters and argument blocks fit their layouts.
static_assert(BL_CTR_COUNT * 4 <= 256);
static_assert(BL_ARGS_SCAN + BL_SCAN_MAX_LEVELS <= BL_ARGS_BLOCK);
static_assert(BL_SCAN_BLOCK == BL_SCAN_THREADS * BL_SCAN_ITEMS);
static_assert((1u << BL_SCAN_LOG2_BLOCK) == BL_SCAN_BLOCK);
static_assert((1u << BL_WG_LINEAR_LOG2) == BL_WG_LINEAR);
static_assert((1u << BL_DISPATCH_WIDTH_LOG2) == BL_DISPATCH_WIDTH);
static_assert(BL_WG_EVALUATE == BL_BRICK_SAMPLES * BL_BRICK_SAMPLES);

}  // namespace bl::glsl
