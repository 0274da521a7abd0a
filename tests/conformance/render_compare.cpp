// render_compare.cpp — see render_compare.h.
#include "render_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "backends/vulkan/device.h"
#include "core/render/render_step.h"

namespace bl::conformance {

namespace {
template <class Renderer>
Result<vk::GpuRenderResult> renderWith(const vk::Device& device, const vk::GpuBuild& build,
                                       const render::RenderStep& step) {
  auto renderer = Renderer::create(device);
  if (!renderer) return Error{renderer.error()};
  return (*renderer)->render(build, step);
}
}  // namespace

BothImages renderBoth(const Scene& scene, vk::TracePath path, render::View view) {
  BothImages out;
  vk::VulkanBackend* gpuBackend = backend();
  if (!gpuBackend) return out;
  const bool rayQuery = path == vk::TracePath::RayQuery;
  EXPECT_EQ(rayQuery ? gpuBackend->device().rayQueryMissing()
                     : gpuBackend->device().rayTracingPipelineMissing(),
            "")
      << "lavapipe has ray queries and the ray-tracing pipeline";
  auto built = gpuBackend->build(scene, BuildOptions{}, {});
  EXPECT_TRUE(built.ok()) << (built.ok() ? "" : built.error());
  if (!built.ok()) return out;
  out.atlas = std::move(built->atlas);
  const vk::GpuBuild* build = gpuBackend->lastBuild();
  EXPECT_NE(build, nullptr);
  if (!build) return out;

  out.camera =
      scene.camera ? *scene.camera : render::defaultCamera(out.atlas, kRenderWidth, kRenderHeight);
  render::RenderOptions ro;
  ro.width = kRenderWidth;
  ro.height = kRenderHeight;
  ro.camera = out.camera;
  ro.view = view;
  out.cpu = render::renderAtlas(out.atlas, ro);

  auto step = render::planRenderStep(render::renderStepInput(
      out.atlas, ro, build->plan, build->atlas.extent(), build->leafBrickCount));
  EXPECT_TRUE(step.ok()) << (step.ok() ? "" : step.error());
  if (!step.ok()) return out;
  auto gpu = rayQuery ? renderWith<vk::RayQueryRenderer>(gpuBackend->device(), *build, *step)
                      : renderWith<vk::RtPipelineRenderer>(gpuBackend->device(), *build, *step);
  EXPECT_TRUE(gpu.ok()) << (gpu.ok() ? "" : gpu.error());
  if (!gpu.ok()) return out;
  out.gpu = std::move(*gpu);
  out.ok = true;
  return out;
}

void expectSameHits(const BothImages& r, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.gpu.pixels.size(), r.cpu.depth.size());
  const float halfVoxel = float(0.5 * r.atlas.voxelSize);
  size_t disagree = 0, cpuOnly = 0, common = 0, farDepth = 0;
  float worst = 0;
  for (size_t i = 0; i < r.cpu.depth.size(); ++i) {
    const bool gpuHit = r.gpu.pixels[i].flags & 1u;
    const bool cpuHit = std::isfinite(r.cpu.depth[i]);
    if (gpuHit != cpuHit) {
      ++disagree;
      cpuOnly += cpuHit;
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
  EXPECT_EQ(r.gpu.hitPixels, uint64_t(common + (disagree - cpuOnly)));
  std::printf(
      "[ render ] %s: %zu bricks, %dx%d, %zu hit pixels, %zu hit/miss differences, worst "
      "depth %.3g voxel, AS build %.2f ms, trace %.2f ms, BLAS %llu bytes\n",
      what.c_str(), r.atlas.brickCount(), r.gpu.width, r.gpu.height, common, disagree,
      double(worst / float(r.atlas.voxelSize)), r.gpu.asBuildMs, r.gpu.traceMs,
      (unsigned long long)r.gpu.accelSizes.blasBytes);
}

size_t closeBytes(const BothImages& r, int tolerance) {
  size_t close = 0;
  for (size_t i = 0; i < r.gpu.rgba.size(); ++i)
    close += std::abs(int(r.gpu.rgba[i]) - int(r.cpu.rgba[i])) <= tolerance;
  return close;
}

}  // namespace bl::conformance
