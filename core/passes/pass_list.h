// pass_list.h — the construction as an ordered list of compute passes, for any backend.
//
// A pass is one shader variant (shaders/<name>.comp.glsl, built with its -D permutation), the
// resources bound to its binding slots, its push constants, a direct or indirect dispatch, the
// barrier before it, and a debug label. The backend replays the list in order, in one command
// stream, with no CPU readback until the end: every count the GPU produces flows through
// prefix sums into the counters buffer, and write_args turns counts into indirect dispatch
// arguments. Adding a pass = one GLSL entry + one ShaderId + its CPU reference function,
// all with the same name.
#pragma once
#include <array>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "../../shaders/shared/bl_passes.h"
#include "../atlas.h"
#include "../gpu_types.h"
#include "../grid.h"
#include "../result.h"
#include "resources.h"
#include "slots.h"

namespace bl::passes {

// Every shader variant; shaderVariantName() is its SPIR-V blob name (spirv_blobs.h).
enum class ShaderId : uint32_t {
  CountChildren,
  ScanBlocks,
  ScanAdd,
  CheckBudget,
  WriteArgs,
  BuildChildren,
  BuildChildrenNoCull,
  CullEditsCount,
  CullEditsWrite,
  EvaluateBricks8,
  EvaluateBricks16,
  WriteAabbs,
  CullEditsCountLeaf,
  CullEditsWriteLeaf,
  // evaluate_bricks kernels other than the column (BuildOptions::evalKernel), 8 / 16 bits.
  EvaluateBricks8ColumnShared,
  EvaluateBricks16ColumnShared,
  EvaluateBricks8HalfShared,
  EvaluateBricks16HalfShared,
  EvaluateBricks8SampleShared,
  EvaluateBricks16SampleShared,
  CullEditsCountWide,
  CullEditsWriteWide,
  // The mesh export (BuildOptions::mesh), 8 / 16 bits.
  MeshCount8,
  MeshCount16,
  MeshEmit8,
  MeshEmit16,
  // A saved atlas into the image (planAtlasLoad), 8 / 16 bits.
  LoadAtlas8,
  LoadAtlas16,
};
constexpr uint32_t kShaderCount = 28;

// The evaluate_bricks variant of a kernel and storage width.
ShaderId evaluateBricksShader(EvalKernel kernel, uint32_t quantBits);

const char* shaderVariantName(ShaderId id);  // "cull_edits_write", ...
// The pass a variant belongs to, the key of BuildReport::timingsMs: "count_children", "scan",
// "check_budget", "write_args", "build_children", "cull_edits", "evaluate_bricks",
// "write_aabbs", "mesh_count", "mesh_emit".
const char* passName(ShaderId id);

struct Binding {
  uint32_t slot;        // BL_SLOT_* (slots.h)
  ResourceId resource;  // the whole buffer / the image's integer storage view
};

enum class Barrier : uint8_t {
  None,
  Compute,             // earlier shader writes -> this pass's shader reads and writes
  ComputeAndIndirect,  // the same, plus indirect-argument reads of this dispatch
};

struct Dispatch {
  std::array<uint32_t, 3> groups{1, 1, 1};  // direct dispatch
  ResourceId argsBuffer;                    // valid: indirect, DispatchArgs at argsOffset
  uint64_t argsOffset = 0;
  bool indirect() const { return argsBuffer.valid(); }
};

struct Pass {
  ShaderId shader = ShaderId::CountChildren;
  std::string label;  // debug label, e.g. "count_children L2"
  std::vector<Binding> bindings;
  // The push constants as uploaded: the pass's struct of shaders/shared/bl_passes.h
  // (ScanConstants, CullEditsConstants, ...) at offset 0, zero-padded to the block every
  // pipeline layout declares. Written and read through the struct, never by offset.
  glsl::PassConstants constants{};
  Dispatch dispatch;
  Barrier barrier = Barrier::Compute;  // before the pass

  template <class C>
  void setConstants(const C& c) {
    checkConstantsType<C>();
    constants = {};
    std::memcpy(&constants, &c, sizeof c);
  }
  template <class C>
  C constantsAs() const {
    checkConstantsType<C>();
    C c;
    std::memcpy(&c, &constants, sizeof c);
    return c;
  }

 private:
  template <class C>
  static constexpr void checkConstantsType() {
    static_assert(std::is_trivially_copyable_v<C> && sizeof(C) % 16 == 0 &&
                      sizeof(C) <= sizeof(glsl::PassConstants),
                  "a pass's constants are a bl_passes.h struct of whole 16-byte groups");
  }
};

// Pool sizes, in elements. Every GPU write is guarded by them; totals above them are recorded
// in the counters buffer (BL_CTR_OVERFLOW_*) and stop the build (capacity.h).
struct Capacities {
  uint32_t bricks = 0;       // bricks of any one level (also atlas slots and AABBs)
  uint32_t listEntries = 0;  // edit-list entries of any one level
  uint32_t meshVertices = 0;   // the mesh export's vertices (0 without BuildOptions::mesh)
  uint32_t meshTriangles = 0;  // and triangles
  // LOD (BuildOptions::lod; 0 without): atlas slots and colour bricks for the coarse bricks
  // (level leafLevel - 1), after the bricks' own. At most `bricks` are ever needed (level
  // leafLevel - 1 fits its brick pool); the first guess is a quarter of them
  // (initialCapacities), and more are grown like any pool (BL_OVERFLOW_COARSE_SLOTS).
  uint32_t coarseSlots = 0;
};

// Device limits the plan must respect.
struct PlanLimits {
  uint32_t maxAtlasSlotsPerAxis = 32;    // maxImageDimension3D / 8
  uint64_t maxBufferBytes = 1ull << 27;  // maxStorageBufferRange
  // Device memory the plan's resources may take, in bytes (0: unknown, no limit), and where the
  // figure comes from, for the error that names it (capacity.h's memoryError).
  uint64_t memoryBytes = 0;
  std::string memorySource{};  // e.g. "llvmpipe, heap 0: budget 24.6 GB, 0.1 GB in use"
};

struct ConstructionPlan {
  std::vector<ResourceDesc> resources;
  std::vector<Pass> passes;
  Capacities capacities;
  uint32_t leafLevel = 0;
  uint32_t editCount = 0;
  bool cull = true;
  std::array<uint32_t, 3>
      atlasSlots{};       // nx, ny, nz: brick b at (b % nx, b / nx % ny, b / (nx ny))
  ResourceId counters;    // uint[BL_CTR_COUNT], read back at the end
  ResourceId leafBricks;  // Brick[]: the leaf level, read back at the end
  ResourceId atlas;       // the atlas image, read back at the end
  ResourceId aabbs;       // float[6 * bricks]
  ResourceId colors;      // uint[512 * bricks] RGBA8 (a 4-byte placeholder without colour)
  bool color = false;     // evaluate_bricks stores colours
  // The mesh export (BuildOptions::mesh; invalid without): per leaf brick its first vertex and
  // first triangle, and every brick's vertices (glsl::MeshVertex) and triangles (3 uint each).
  bool mesh = false;
  ResourceId meshVertexOffsets, meshTriangleOffsets, meshVertices, meshTriangles;
  ResourceId edits;
  // LOD (BuildOptions::lod): evaluate_bricks also runs over level leafLevel - 1 (its bricks stay
  // in coarseBricks = brickPools[(leafLevel - 1) % 2]); coarse brick j is stored at atlas slot
  // (leaf bricks + j) and its colours at (leaf bricks + j) * 512. The atlas and colours hold
  // capacities.bricks + coarseCapacity slots (coarseCapacity = capacities.coarseSlots; a
  // check_budget before the coarse pass records BL_OVERFLOW_COARSE_SLOTS past it).
  bool lod = false;
  uint32_t coarseCapacity = 0;
  ResourceId coarseBricks;
  // The ping-pong pools: level l's bricks and edit lists live in [l % 2] (no lists unculled).
  std::array<ResourceId, 2> brickPools, listPools;

  const ResourceDesc& resource(ResourceId id) const { return resources[id.index]; }
};

// The whole construction of `grid` with pools of `capacities`.
Result<ConstructionPlan> planConstruction(const Grid& grid, const BuildOptions& options,
                                          const std::vector<glsl::Edit>& edits,
                                          const Capacities& capacities, const PlanLimits& limits);

// The plan that puts a saved atlas (a .brk file's, with its samples) on a GPU as a construction
// would have left it, so that the render step can trace it: the leaf bricks, counters and
// colours uploaded, the samples uploaded and stored into the atlas image by load_atlas, and the
// AABBs written by write_aabbs, the construction's own pass. Errors: no bricks, no samples.
// The atlas image has max(bricks, slotCapacity) slots: the render step samples it through
// coordinates normalized by its extent, so only an image of a build's own slot count
// (Capacities::bricks) renders that build's image bit for bit; any size renders the same
// surface (tests/conformance/test_atlas_load.cpp).
Result<ConstructionPlan> planAtlasLoad(const BrickAtlas& atlas, const PlanLimits& limits,
                                       uint32_t slotCapacity = 0);

}  // namespace bl::passes
