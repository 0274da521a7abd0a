#include "render_step.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

#include "../../shaders/lib/trace_cells.h"
#include "cell_table.h"

namespace bl::render {

// std430 / push-constant layout of the shared structs (shaders/shared/bl_render.h).
static_assert(sizeof(glsl::TraceConstants) == 128, "maxPushConstantsSize is at least 128");
static_assert(offsetof(glsl::TraceConstants, eye) == 0 &&
              offsetof(glsl::TraceConstants, voxelSize) == 12 &&
              offsetof(glsl::TraceConstants, forward) == 16 &&
              offsetof(glsl::TraceConstants, tanHalfFovX) == 28 &&
              offsetof(glsl::TraceConstants, right) == 32 &&
              offsetof(glsl::TraceConstants, tanHalfFovY) == 44 &&
              offsetof(glsl::TraceConstants, up) == 48 &&
              offsetof(glsl::TraceConstants, shadowOffset) == 60 &&
              offsetof(glsl::TraceConstants, invAtlasExtent) == 64 &&
              offsetof(glsl::TraceConstants, invVoxelSize) == 76);
static_assert(offsetof(glsl::TraceConstants, depthNear) == 80 &&
              offsetof(glsl::TraceConstants, depthFar) == 84 &&
              offsetof(glsl::TraceConstants, band) == 88 &&
              offsetof(glsl::TraceConstants, coarseBand) == 92 &&
              offsetof(glsl::TraceConstants, width) == 96 &&
              offsetof(glsl::TraceConstants, height) == 100 &&
              offsetof(glsl::TraceConstants, atlasSlotsX) == 104 &&
              offsetof(glsl::TraceConstants, atlasSlotsY) == 108 &&
              offsetof(glsl::TraceConstants, shadows) == 112 &&
              offsetof(glsl::TraceConstants, maxSteps) == 116 &&
              offsetof(glsl::TraceConstants, view) == 120 &&
              offsetof(glsl::TraceConstants, color) == 124);
static_assert(sizeof(glsl::TracePixel) == 16);
static_assert(sizeof(glsl::TraceCellGrid) == 32 &&
              offsetof(glsl::TraceCellGrid, leafBricks) == 12 &&
              offsetof(glsl::TraceCellGrid, dims) == 16 &&
              offsetof(glsl::TraceCellGrid, blockPages) == 28);

namespace {
// The cell table over the leaves' box: its top grid from the leaf list (cell_table.h).
CellBuildDesc planCells(const RenderStepInput& in) {
  CellBuildDesc c;
  std::array<uint32_t, 3> lo{UINT32_MAX, UINT32_MAX, UINT32_MAX}, hi{0, 0, 0};
  for (const auto& k : in.leafCoords)
    for (size_t a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], k[a]);
      hi[a] = std::max(hi[a], k[a]);
    }
  c.blockCount = 1;
  for (uint32_t a = 0; a < 3; ++a) {
    const bool any = !in.leafCoords.empty();
    const uint32_t first = any ? lo[a] / BL_TRACE_BLOCK_LEAVES : 0;
    c.grid.lo[a] = first;
    c.grid.dims[a] = any ? hi[a] / BL_TRACE_BLOCK_LEAVES - first + 1 : 1;
    c.blockCount *= c.grid.dims[a];
  }
  c.grid.leafBricks = in.leafBricks;
  c.superCount = CellTableHead::superCount(c.grid);
  if (c.superCount <= BL_TRACE_MAX_SUPERS && in.cellTable) {
    CellTableHead head = cellTableHead(in.leafCoords, c.grid);
    c.head = std::make_shared<const std::vector<uint32_t>>(std::move(head.words));
    c.grid.blockPages = head.blockPages;
    c.pageCount = head.pages;
  }
  c.bytes = 4 * (BL_TRACE_CELL_HEADER_WORDS + c.superCount +
                 uint64_t(c.grid.blockPages) * BL_TRACE_BLOCK_PAGE_WORDS +
                 uint64_t(c.pageCount) * BL_TRACE_PAGE_WORDS);
  c.maxBytes = in.maxBufferBytes;
  c.groups = {std::max(1u, (in.leafBricks + BL_TRACE_CELLS_WG - 1) / BL_TRACE_CELLS_WG), 1, 1};
  return c;
}

glsl::vec3 vec3Of(const dvec3& v) {
  return glsl::vec3(float(v[0]), float(v[1]), float(v[2]));
}
}  // namespace

TraceShader traceShader(TracePath path) {
  constexpr uint32_t kBytes = sizeof(glsl::TraceConstants);
  switch (path) {
    case TracePath::Pipeline:
      return {"trace_pipeline", passes::kTraceRaySlots, kBytes};
    case TracePath::Compute:
      return {"trace_compute", passes::kTraceComputeSlots, kBytes};
    case TracePath::Auto:
    case TracePath::RayQuery:
      break;
  }
  return {"trace_rayquery", passes::kTraceRaySlots, kBytes};
}

TraceShader cellShader() {
  return {"trace_cells", passes::kTraceCellSlots, uint32_t(sizeof(glsl::TraceCellGrid))};
}

Status computeTraceFits(const CellBuildDesc& cells) {
  if (cells.superCount > BL_TRACE_MAX_SUPERS)
    return Error{"the compute trace path's cell table would have a top grid of " +
                 std::to_string(cells.superCount) + " superblocks (at most " +
                 std::to_string(BL_TRACE_MAX_SUPERS) +
                 "); use a larger voxel size or --trace rayquery|pipeline"};
  if (!cells.head)
    return Error{"internal: the render step was planned without the compute path's cell table"};
  // Its words are addressed by 32-bit indices.
  if (cells.bytes / 4 > UINT32_MAX)
    return Error{"the compute trace path's cell table would take " +
                 std::to_string(cells.bytes) + " bytes (at most 16 GiB); use a larger voxel "
                 "size or --trace rayquery|pipeline"};
  if (cells.maxBytes && cells.bytes > cells.maxBytes)
    return Error{"the compute trace path's cell table would take " +
                 std::to_string(cells.bytes) +
                 " bytes, more than the device allows in one storage buffer (" +
                 std::to_string(cells.maxBytes) +
                 "); use a larger voxel size or --trace rayquery|pipeline"};
  return Ok{};
}

bool autoKeepsCompute(const CellBuildDesc& cells) {
  return computeTraceFits(cells).ok() && cells.blockCount <= kAutoComputeMaxBlocks;
}

Result<RenderStep> planRenderStep(const RenderStepInput& in) {
  if (in.width < 1 || in.height < 1) return Error{"the image must be at least 1 x 1 pixels"};
  if (in.camera.eye == in.camera.target) return Error{"the camera's eye and target must differ"};
  if (!(in.voxelSize > 0)) return Error{"internal: render step without a voxel size"};
  if (in.lod && !(in.coarseBand > 0))
    return Error{"internal: an LOD render step of a build without LOD"};
  for (int a = 0; a < 3; ++a)
    if (in.atlasSlots[a] == 0 || in.atlasExtent[a] == 0)
      return Error{"internal: render step without an atlas"};

  RenderStep step;
  step.accel.primitiveCount = in.leafBricks;
  step.cells = in.cells ? *in.cells : planCells(in);
  for (int a = 0; a < 3; ++a) step.accel.translation[a] = -float(in.origin[a]);

  const Pinhole pin = makePinhole(in.camera, in.width, in.height);
  glsl::TraceConstants& c = step.trace.constants;
  // Grid-relative eye, subtracted in double (as render_image.cpp).
  const dvec3 eye{pin.eye[0] - in.origin[0], pin.eye[1] - in.origin[1], pin.eye[2] - in.origin[2]};
  c.eye = vec3Of(eye);
  c.voxelSize = float(in.voxelSize);
  c.forward = vec3Of(pin.forward);
  c.tanHalfFovX = float(pin.tanHalfX);
  c.right = vec3Of(pin.right);
  c.tanHalfFovY = float(pin.tanHalfY);
  c.up = vec3Of(pin.up);
  c.shadowOffset = float(double(kShadowOffsetVoxels) * in.voxelSize);
  c.invAtlasExtent = glsl::vec3(float(1.0 / in.atlasExtent[0]), float(1.0 / in.atlasExtent[1]),
                                float(1.0 / in.atlasExtent[2]));
  c.invVoxelSize = float(1.0 / in.voxelSize);
  // Depth view range: the bricks' bounding sphere as seen from the eye (as render_image.cpp).
  float nearT = 0, farT = 1;
  if (!in.bounds.empty) {
    double c2 = 0, r2 = 0;
    for (int a = 0; a < 3; ++a) {
      double m = 0.5 * (in.bounds.lo[a] + in.bounds.hi[a]) - pin.eye[a];
      double e = 0.5 * (in.bounds.hi[a] - in.bounds.lo[a]);
      c2 += m * m;
      r2 += e * e;
    }
    nearT = float(std::max(0.0, std::sqrt(c2) - std::sqrt(r2)));
    farT = float(std::sqrt(c2) + std::sqrt(r2));
  }
  c.depthNear = nearT;
  c.depthFar = farT;
  c.band = in.band;
  c.width = uint32_t(in.width);
  c.height = uint32_t(in.height);
  c.atlasSlotsX = in.atlasSlots[0];
  c.atlasSlotsY = in.atlasSlots[1];
  c.shadows = in.shadows ? 1u : 0u;
  c.maxSteps = in.maxStepsPerRay;
  c.view = uint32_t(in.view);
  c.color = in.color ? 1u : 0u;
  c.coarseBand = in.lod ? in.coarseBand : 0.0f;
  step.trace.groups = {(uint32_t(in.width) + BL_TRACE_WG_X - 1) / BL_TRACE_WG_X,
                       (uint32_t(in.height) + BL_TRACE_WG_Y - 1) / BL_TRACE_WG_Y, 1};
  return step;
}

RenderStepInput renderStepInput(const BrickAtlas& atlas, const RenderOptions& o,
                                const passes::ConstructionPlan& plan,
                                std::array<uint32_t, 3> atlasExtent, uint32_t leafBricks) {
  RenderStepInput in;
  in.width = o.width;
  in.height = o.height;
  in.camera = o.camera;
  in.view = o.view;
  in.shadows = o.shadows;
  in.maxStepsPerRay = o.maxStepsPerRay;
  in.origin = atlas.origin;
  in.voxelSize = atlas.voxelSize;
  in.band = atlas.band;
  in.atlasSlots = plan.atlasSlots;
  in.color = plan.color;
  in.lod = o.lod;
  if (plan.lod && !atlas.coarser.empty()) in.coarseBand = atlas.coarser[0].band;
  in.atlasExtent = atlasExtent;
  in.leafBricks = leafBricks;
  in.bounds = atlasBounds(atlas);
  in.leafCoords = atlas.coords;
  return in;
}

}  // namespace bl::render
