// test_render_pipeline.cpp — the Vulkan render step's ray-tracing-pipeline path
// (backends/vulkan/render_pipeline.h) against the CPU renderer (core/render), on the same atlas,
// camera and image size, with the validation layer on: hit masks agree on >= 99.9% of pixels,
// depths within half a voxel where both hit (the pipeline marches bricks independently, so this
// checks the PENDING fallback of trace_pipeline.rint.glsl at brick faces), shaded colours close.
#include <algorithm>
#include <cmath>

#include "backends/vulkan/device.h"
#include "backends/vulkan/render_pipeline.h"
#include "conformance.h"
#include "core/render/render_image.h"
#include "core/render/render_step.h"
#include "core/scene_json.h"

namespace bl::conformance {
namespace {

constexpr int kWidth = 256, kHeight = 192;

struct PipelineImages {
  BrickAtlas atlas;
  render::RenderResult cpu;
  vk::GpuRenderResult gpu;
  bool ok = false;
};

PipelineImages renderBoth(const Scene& scene, render::View view = render::View::Shaded) {
  PipelineImages out;
  vk::VulkanBackend* gpuBackend = backend();
  if (!gpuBackend) return out;
  EXPECT_EQ(gpuBackend->device().rayTracingPipelineMissing(), "")
      << "lavapipe has the ray-tracing pipeline";
  auto built = gpuBackend->build(scene, BuildOptions{}, {});
  EXPECT_TRUE(built.ok()) << (built.ok() ? "" : built.error());
  if (!built.ok()) return out;
  out.atlas = std::move(built->atlas);
  const vk::GpuBuild* build = gpuBackend->lastBuild();
  EXPECT_NE(build, nullptr);
  if (!build) return out;

  const Camera camera =
      scene.camera ? *scene.camera : render::defaultCamera(out.atlas, kWidth, kHeight);
  render::RenderOptions ro;
  ro.width = kWidth;
  ro.height = kHeight;
  ro.camera = camera;
  ro.view = view;
  out.cpu = render::renderAtlas(out.atlas, ro);

  render::RenderStepInput in;
  in.width = kWidth;
  in.height = kHeight;
  in.camera = camera;
  in.view = view;
  in.shadows = ro.shadows;
  in.maxStepsPerRay = ro.maxStepsPerRay;
  in.origin = out.atlas.origin;
  in.voxelSize = out.atlas.voxelSize;
  in.band = out.atlas.band;
  in.atlasSlots = build->plan.atlasSlots;
  in.atlasExtent = build->atlas.extent();
  in.leafBricks = build->leafBrickCount;
  in.bounds = render::atlasBounds(out.atlas);
  auto step = render::planRenderStep(in);
  EXPECT_TRUE(step.ok()) << (step.ok() ? "" : step.error());
  if (!step.ok()) return out;
  auto renderer = vk::RtPipelineRenderer::create(gpuBackend->device());
  EXPECT_TRUE(renderer.ok()) << (renderer.ok() ? "" : renderer.error());
  if (!renderer.ok()) return out;
  auto gpu = (*renderer)->render(*build, *step);
  EXPECT_TRUE(gpu.ok()) << (gpu.ok() ? "" : gpu.error());
  if (!gpu.ok()) return out;
  out.gpu = std::move(*gpu);
  out.ok = true;
  return out;
}

void expectSameHits(const PipelineImages& r, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.gpu.pixels.size(), r.cpu.depth.size());
  const float halfVoxel = float(0.5 * r.atlas.voxelSize);
  size_t disagree = 0, common = 0, farDepth = 0;
  float worst = 0;
  for (size_t i = 0; i < r.cpu.depth.size(); ++i) {
    const bool gpuHit = r.gpu.pixels[i].flags & 1u;
    const bool cpuHit = std::isfinite(r.cpu.depth[i]);
    if (gpuHit != cpuHit) {
      ++disagree;
      continue;
    }
    if (!gpuHit) continue;
    ++common;
    const float e = std::fabs(r.gpu.pixels[i].t - r.cpu.depth[i]);
    worst = std::max(worst, e);
    if (!(e <= halfVoxel)) ++farDepth;
  }
  const size_t n = r.cpu.depth.size();
  EXPECT_GT(common, n / 20) << "the view should show the surface";
  EXPECT_LE(double(disagree), 0.001 * double(n))
      << disagree << " of " << n << " pixels differ in hit/miss";
  EXPECT_EQ(farDepth, 0u) << "worst depth difference " << worst << " (half a voxel: " << halfVoxel
                          << ")";
  std::printf(
      "[ render pipeline ] %s: %zu bricks, %dx%d, %zu hit pixels, %zu hit/miss differences, "
      "worst depth %.3g voxel, AS build %.2f ms, trace %.2f ms\n",
      what.c_str(), r.atlas.brickCount(), r.gpu.width, r.gpu.height, common, disagree,
      double(worst / float(r.atlas.voxelSize)), r.gpu.asBuildMs, r.gpu.traceMs);
}

size_t closeBytes(const PipelineImages& r, int tolerance) {
  size_t close = 0;
  for (size_t i = 0; i < r.gpu.rgba.size(); ++i)
    close += std::abs(int(r.gpu.rgba[i]) - int(r.cpu.rgba[i])) <= tolerance;
  return close;
}

TEST(RenderPipeline, DefaultSceneMatchesCpu) {
  ValidationScope validation;
  auto scene = loadScene(BL_SOURCE_DIR "/scenes/default.json");
  ASSERT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error());
  PipelineImages r = renderBoth(*scene);
  expectSameHits(r, "pipeline, scenes/default.json");
  EXPECT_GE(double(closeBytes(r, 2)), 0.99 * double(r.gpu.rgba.size()));
}

TEST(RenderPipeline, SphereMatchesCpu) {
  ValidationScope validation;
  Scene scene;
  scene.voxelSize = 0.02;
  scene.edits.push_back(makeEdit(Shape::Sphere, {0.6, 0, 0, 0}, {0.1, -0.2, 0.3}));
  PipelineImages r = renderBoth(scene);
  expectSameHits(r, "pipeline, sphere");
  EXPECT_GE(double(closeBytes(r, 2)), 0.99 * double(r.gpu.rgba.size()));
}

// Grazing incidence at many brick faces: where a refinement runs past a brick's exit.
TEST(RenderPipeline, TorusDepthViewMatchesCpu) {
  ValidationScope validation;
  Scene scene;
  scene.voxelSize = 0.025;
  scene.edits.push_back(makeEdit(Shape::Torus, {0.5, 0.15, 0, 0}, {0, 0, 0}, Op::Union, 0, 1,
                                 quatFromEulerDegrees(30, 0, 20)));
  PipelineImages r = renderBoth(scene, render::View::Depth);
  expectSameHits(r, "pipeline, torus, depth view");
  EXPECT_GE(double(closeBytes(r, 1)), 0.999 * double(r.gpu.rgba.size()));
}

TEST(RenderPipeline, TracePathChoice) {
  vk::VulkanBackend* gpuBackend = backend();
  ASSERT_NE(gpuBackend, nullptr);
  const vk::Device& device = gpuBackend->device();
  auto autoPath = vk::chooseTracePath(device, vk::TracePath::Auto);
  ASSERT_TRUE(autoPath.ok()) << (autoPath.ok() ? "" : autoPath.error());
  EXPECT_EQ(*autoPath, vk::TracePath::RayQuery) << "ray queries first where the device has them";
  auto forced = vk::chooseTracePath(device, vk::TracePath::Pipeline);
  ASSERT_TRUE(forced.ok());
  EXPECT_EQ(*forced, vk::TracePath::Pipeline);
  EXPECT_FALSE(vk::parseTracePath("bogus").ok());
  EXPECT_EQ(*vk::parseTracePath("pipeline"), vk::TracePath::Pipeline);
}

}  // namespace
}  // namespace bl::conformance
