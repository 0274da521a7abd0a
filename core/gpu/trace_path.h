// trace_path.h — how a GPU render step finds the candidate bricks, and what one run of it
// gives back: the same result type for every API (backends/<api> fill it, app/ reads it).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "../../shaders/shared/bl_render.h"
#include "../result.h"

namespace bl {

// rayquery: inline ray queries over the brick BLAS (VK_KHR_ray_query / DXR 1.1); pipeline: a
// ray-tracing pipeline (VK_KHR_ray_tracing_pipeline); compute: a DDA over the cell table
// (shaders/lib/trace_cells.h), compute only. Auto: the backend's choice (chooseTracePath).
enum class TracePath : uint8_t { Auto, RayQuery, Pipeline, Compute };
const char* tracePathName(TracePath p);  // "auto", "rayquery", "pipeline", "compute"
// "rayquery" | "pipeline" | "compute" | "auto", or the one-line error that lists them.
Result<TracePath> parseTracePath(const std::string& s);
// The path for an LOD render (`--lod on`): only compute samples the coarse bricks, so auto
// becomes compute and another path is the one-line error "--lod on needs --trace compute (P
// traces the leaf bricks only)".
Result<TracePath> lodTracePath(TracePath requested);

// Bytes of the ray-tracing paths' acceleration structures.
struct AccelSizes {
  uint64_t blasBytes = 0, tlasBytes = 0, scratchBytes = 0, inputBytes = 0;
};

// One run of the render step on a GPU.
struct GpuRenderResult {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;             // width * height * 4, row 0 at the top (empty: no readback)
  std::vector<glsl::TracePixel> pixels;  // per pixel: depth, brick, steps, flags
  uint64_t hitPixels = 0;
  uint64_t rays = 0;                  // primary + shadow rays
  double asBuildMs = 0, traceMs = 0;  // GPU timestamps (0 without timestamps)
  AccelSizes accelSizes;              // the ray-tracing paths' acceleration structures
  uint64_t cellBytes = 0;             // the compute path's cell table
};

}  // namespace bl
