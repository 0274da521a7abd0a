// render_image.h — a whole image of an atlas on the CPU: one primary ray per pixel centre (and
// a shadow ray per hit in the shaded view), rows in parallel (core/parallel.h), then the
// per-view colour (shading.h). Besides the RGBA8 image it keeps the per-pixel data the views
// are made from, so tests can check depth, normals and step counts directly.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "../atlas.h"
#include "../scene.h"
#include "camera.h"
#include "cpu_tracer.h"
#include "shading.h"

namespace bl::render {

// The shadow ray starts this far (voxels) off the surface along the normal, well outside the
// quarter-voxel hit distance, so it does not hit its own surface (the CPU renderer; the GPU
// paths get it as TraceConstants::shadowOffset, render_step.cpp).
inline constexpr float kShadowOffsetVoxels = 2.0f;

struct RenderOptions {
  int width = 960;
  int height = 540;
  Camera camera;  // world space
  View view = View::Shaded;
  bool shadows = true;  // shaded view only
  uint32_t maxStepsPerRay = kMaxStepsPerRay;
  unsigned threads = 0;  // 0: hardware concurrency
  // LOD: where a pixel is at least as wide as a coarse voxel, sample the coarse bricks of the
  // level above the leaves (BrickAtlas::coarser, a build with BuildOptions::lod) instead of the
  // leaves. GPU backends: the compute trace path only.
  bool lod = false;
  // Called with (rows done, rows) from the worker threads, after each chunk of rows.
  std::function<void(int, int)> progress;
};

struct RenderResult {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;       // width * height * 4, row 0 at the top
  std::vector<float> depth;        // distance along the primary ray; +inf for a miss
  std::vector<uint32_t> steps;     // distance samples of the primary ray
  std::vector<uint32_t> brick;     // brick hit, kNoBrick for a miss
  std::vector<glsl::vec3> normal;  // outward unit normal at the hit (0 for a miss)
  uint64_t hitPixels = 0;
  uint64_t rays = 0;        // primary + shadow rays
  double milliseconds = 0;  // tracing and shading (not building the tracer)
};

// Requires width, height >= 1. An atlas without bricks renders the sky.
RenderResult renderAtlas(const CpuTracer& tracer, const RenderOptions& options);
RenderResult renderAtlas(const BrickAtlas& atlas, const RenderOptions& options);

// A camera that frames the atlas's bricks (frameBox of atlasBounds) for this image size.
Camera defaultCamera(const BrickAtlas& atlas, int width, int height,
                     double fovDegrees = kDefaultFovDegrees);

}  // namespace bl::render
