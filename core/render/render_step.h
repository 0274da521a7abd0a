// render_step.h — the GPU render step described without a graphics API: the structure the
// trace walks — an acceleration structure over the leaf bricks (one AABB per brick, built on
// the GPU from the AABB buffer the construction wrote) for the ray-tracing paths, or the cell
// table of shaders/lib/trace_cells.h (built on the GPU from the leaf bricks by the trace_cells
// pass) for the compute path — then one trace pass (shaders/trace_rayquery.comp.glsl,
// trace_pipeline.*.glsl or trace_compute.comp.glsl) with its push constants. Each frame of it is
// a job list (frame_jobs.h: planFrame), which a backend replays; the CPU renderer
// (render_image.h) is its reference.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "../../shaders/shared/bl_render.h"
#include "../gpu/trace_path.h"
#include "../passes/pass_list.h"
#include "../passes/resources.h"
#include "../result.h"
#include "../scene.h"
#include "../shapes.h"
#include "camera.h"
#include "cpu_tracer.h"
#include "render_image.h"
#include "shading.h"

namespace bl::render {

// The brick BLAS (opaque AABB geometry, primitive i = leaf brick i) and a TLAS of one
// instance of it. The AABBs are world-space floats (shaders/lib/aabb.h); the instance
// transform translates them by -origin, so rays are traced grid-relative as on the CPU.
// Always rebuilt, never refit: every construction may change the brick set.
struct AccelBuildDesc {
  passes::ResourceId aabbs;            // float[6 * capacity]: VkAabbPositionsKHR layout
  uint32_t primitiveCount = 0;         // leaf bricks (the first primitiveCount AABBs)
  uint32_t strideBytes = 24;           // one AABB
  std::array<float, 3> translation{};  // instance transform: world -> grid-relative
  std::string label = "brick acceleration structure";
};

// The compute path's cell table (shaders/lib/trace_cells.h): a dense top grid of superblocks (4 x
// 4 x 4 blocks of 4 x 4 x 4 cells) over the leaf bricks' box, a block page of 64 blocks per
// superblock that holds a leaf, and a page of 64 cells per block that holds one. The header, the
// top grid and the block pages (`head`) come from the CPU and are uploaded; the trace_cells pass
// (one thread per leaf brick) fills the pages, zero-filled before.
struct CellBuildDesc {
  std::string label = "trace_cells";  // its pass: cellShader()
  glsl::TraceCellGrid grid{};  // push constants (and the table's header)
  uint64_t blockCount = 0;     // blocks over the leaves' box (grid.dims multiplied)
  uint64_t superCount = 0;     // the top grid's words; may exceed BL_TRACE_MAX_SUPERS
  uint32_t pageCount = 0;      // blocks that hold a leaf (grid.blockPages: superblocks that do)
  // Header + top grid + block pages (cell_table.h), shared: planned once per build (GpuBackend
  // keeps it for the frames after); null over BL_TRACE_MAX_SUPERS or without
  // RenderStepInput::cellTable.
  std::shared_ptr<const std::vector<uint32_t>> head;
  uint64_t bytes = 0;          // the table: head + the pages (only with a head: pages counted)
  uint64_t maxBytes = 0;       // the device's largest storage buffer (0: not checked)
  std::array<uint32_t, 3> groups{1, 1, 1};
};

// A compute pass of the render step as both backends create it: its shader (the SPIR-V and HLSL
// blob name, core/passes/spirv_blobs.h; the ray-tracing pipeline's stages are <shader>_rgen,
// ...), the slot family its set layout / root signature is made from (core/passes/slots.h) and
// its push constants' size. One definition of which pass each path runs.
struct TraceShader {
  const char* shader;
  passes::SlotFamily family;
  uint32_t constantBytes;
};
// The trace pass of `path` (not Auto): trace_rayquery, trace_pipeline or trace_compute.
TraceShader traceShader(TracePath path);
// trace_cells, the compute path's cell-table pass.
TraceShader cellShader();

// The compute path's refusal of a cell table past BL_TRACE_MAX_SUPERS superblocks, past 2^32
// words or past the device's largest storage buffer: the one-line error naming the size and what
// to do instead; Ok when it has a head.
Status computeTraceFits(const CellBuildDesc& cells);

// Whether --trace auto, where it would take the compute path, keeps it for this table: it fits,
// and its leaf box is at most kAutoComputeMaxBlocks blocks. Past that the rays cross many empty
// superblocks: on lavapipe two spheres 400 units apart at voxel 0.01 (4.6e7 blocks) traced in
// 419 ms with compute against 162 ms with ray queries, 100 units apart (3.0e6 blocks) in 141
// against 166 ms (docs/PERFORMANCE.md); auto then takes ray tracing where the device has it.
constexpr uint64_t kAutoComputeMaxBlocks = uint64_t(1) << 22;
bool autoKeepsCompute(const CellBuildDesc& cells);

// The trace pass (its shader: traceShader(path)).
struct TracePassDesc {
  std::string label = "trace";
  glsl::TraceConstants constants{};
  std::array<uint32_t, 3> groups{1, 1, 1};
};

// What the plan needs to know about the image and the atlas.
struct RenderStepInput {
  int width = 0, height = 0;
  Camera camera;  // world space
  View view = View::Shaded;
  bool shadows = true;
  uint32_t maxStepsPerRay = kMaxStepsPerRay;
  dvec3 origin{0, 0, 0};  // grid origin (BrickAtlas::origin)
  double voxelSize = 0;
  float band = 0;
  std::array<uint32_t, 3> atlasSlots{};   // bricks per atlas axis (ConstructionPlan::atlasSlots)
  std::array<uint32_t, 3> atlasExtent{};  // atlas texels per axis
  uint32_t leafBricks = 0;
  // The leaf bricks' coordinates in brick order (BrickAtlas::coords, which must outlive the
  // planning): the compute path's cell table covers their box.
  std::span<const std::array<uint32_t, 3>> leafCoords;
  bool color = false;  // the build stored colours (ConstructionPlan::color): albedo from them
  bool lod = false;     // the compute path samples coarse bricks by pixel footprint
                        // (TraceConstants::coarseBand)
  // Plan the compute path's cell table head (header, top grid and block pages, O(leaves +
  // superblocks) on the CPU: a 16 MiB top grid near BL_TRACE_MAX_SUPERS); false for a
  // ray-tracing path, which never reads it (its superblock count is planned either way).
  bool cellTable = true;
  // The cell table planned before for these same leaves (GpuBackend's cache of the kept
  // build's): taken as it is instead of planning it again.
  std::optional<CellBuildDesc> cells;
  float coarseBand = 0;  // the build's coarse bricks' storage band (0: it has none)
  // The device's largest storage buffer (PlanLimits::maxBufferBytes; 0: unknown): the compute
  // path refuses a cell table larger than that (computeTraceFits).
  uint64_t maxBufferBytes = 0;
  Aabb bounds;  // world box of the leaf bricks (atlasBounds): the depth view's range
};

struct RenderStep {
  AccelBuildDesc accel;  // the ray-tracing paths
  CellBuildDesc cells;   // the compute path
  TracePassDesc trace;   // its shader: traceShader(path) (frame_jobs.h binds its slots)
};

// The input for rendering `atlas` (grid origin, voxel size, band, bounds) as `options` says
// (size, camera, view, shadows, step limit) on a GPU whose construction placed the leaf bricks
// in an atlas of plan.atlasSlots bricks and `atlasExtent` texels per axis (and colours where
// plan.color).
RenderStepInput renderStepInput(const BrickAtlas& atlas, const RenderOptions& options,
                                const passes::ConstructionPlan& plan,
                                std::array<uint32_t, 3> atlasExtent, uint32_t leafBricks);

// The step for one image; errors: image size, a degenerate camera, an empty atlas description.
// (A top grid over BL_TRACE_MAX_SUPERS is no error here: only the compute path refuses it.)
Result<RenderStep> planRenderStep(const RenderStepInput& input);

}  // namespace bl::render
