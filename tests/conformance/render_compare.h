// render_compare.h — the render conformance tests' shared half: build a scene on the GPU, render
// it with one of the Vulkan trace paths and with the CPU renderer (core/render) on the same
// atlas (the GPU build's, read back), camera and image size, and compare the two.
#pragma once
#include <optional>
#include <string>

#include "backends/vulkan/render.h"
#include "backends/vulkan/render_pipeline.h"
#include "conformance.h"
#include "core/render/render_image.h"

namespace bl::conformance {

constexpr int kRenderWidth = 256, kRenderHeight = 192;

struct BothImages {
  BrickAtlas atlas;
  render::RenderResult cpu;
  GpuRenderResult gpu;
  Camera camera;
  bool ok = false;
};

// What else a render case sets: LOD (a build with coarse bricks, rendered with them: the
// compute path), a camera other than the scene's (or the one framing the bricks), the size.
struct RenderCase {
  bool lod = false;
  std::optional<Camera> camera;
  int width = kRenderWidth, height = kRenderHeight;
  bool buildLod = false;  // build coarse bricks even when the render does not sample them
};

// `path` RayQuery, Pipeline (the device must have it: lavapipe has both) or Compute.
BothImages renderBoth(const Scene& scene, TracePath path,
                      render::View view = render::View::Shaded, const RenderCase& c = {});

// Hit masks agree on >= 99.9% of pixels; depths within `depthVoxels` voxels (default half a
// voxel) on common hits; the GPU's hit count is its own mask's; the view shows the surface on
// more than `minHits` of the pixels.
void expectSameHits(const BothImages& r, const std::string& what, double depthVoxels = 0.5,
                    double minHits = 0.05);

// scenes/<name> (a failed load fails the test and gives an empty scene).
Scene bundledScene(const std::string& name);
// The analytic cases every path is checked on: a sphere (voxel 0.02) and a tilted torus (voxel
// 0.025, grazing incidence at many brick faces: refinements that run past a brick's exit).
Scene sphereTestScene();
Scene torusTestScene();

// renderBoth, then expectSameHits, then at least `fraction` of the RGBA bytes within
// `tolerance`; returns the images for further checks.
BothImages expectMatchesCpu(const Scene& scene, TracePath path, render::View view,
                            const std::string& what, int tolerance = 2, double fraction = 0.99);

// A tilted box whose faces cross brick faces along many lines, rendered on `path`: every pixel
// whose ray hits the box shrunk by two voxels (an analytic silhouette) must be a hit.
void expectNoHolesAtBrickSeams(TracePath path);

// RGBA bytes of the two images within `tolerance` of each other.
size_t closeBytes(const BothImages& r, int tolerance);

}  // namespace bl::conformance
