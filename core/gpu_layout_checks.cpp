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

static_assert(sizeof(LevelConstants) == 48);
static_assert(offsetof(LevelConstants, sizes) == 0);
static_assert(offsetof(LevelConstants, radii) == 16);
static_assert(offsetof(LevelConstants, sample) == 32);

static_assert(sizeof(DispatchArgs) == 16);
static_assert(offsetof(DispatchArgs, groups) == 0);

// Push constants: Vulkan guarantees 128 bytes; D3D12 root constants are 4-byte words.
static_assert(sizeof(PassConstants) == 80 && sizeof(PassConstants) <= 128);
static_assert(offsetof(PassConstants, level) == 0);
static_assert(offsetof(PassConstants, params) == 48);
static_assert(offsetof(PassConstants, origin) == 64);

// Counters and argument blocks fit their layouts.
static_assert(BL_CTR_COUNT * 4 <= 256);
static_assert(BL_ARGS_SCAN + BL_SCAN_MAX_LEVELS <= BL_ARGS_BLOCK);
static_assert(BL_SCAN_BLOCK == BL_SCAN_THREADS * BL_SCAN_ITEMS);
static_assert((1u << BL_SCAN_LOG2_BLOCK) == BL_SCAN_BLOCK);
static_assert((1u << BL_WG_LINEAR_LOG2) == BL_WG_LINEAR);
static_assert((1u << BL_DISPATCH_WIDTH_LOG2) == BL_DISPATCH_WIDTH);
static_assert(BL_WG_EVALUATE == BL_BRICK_SAMPLES * BL_BRICK_SAMPLES);

}  // namespace bl::glsl
