// gpu_render.cpp — see gpu_render.h.
#ifdef BL_HAVE_VULKAN
#include "app/gpu_render.h"

#include <memory>

#include "backends/vulkan/device.h"

namespace bl::app {

namespace {
template <class Renderer>
Status runAll(const vk::Device& device, const vk::GpuBuild& build, const render::RenderStep& step,
              int runs, std::vector<vk::GpuRenderResult>& out) {
  auto renderer = Renderer::create(device);
  if (!renderer) return renderer.failure();
  for (int i = 0; i < runs; ++i) {
    auto img = (*renderer)->render(build, step);
    if (!img) return img.failure();
    out.push_back(std::move(*img));
  }
  return Ok{};
}
}  // namespace

Result<GpuRenderRuns> renderOnVulkan(vk::VulkanBackend& backend, const BrickAtlas& atlas,
                                     const render::RenderOptions& ro, vk::TracePath trace,
                                     int runs) {
  const vk::GpuBuild* build = backend.lastBuild();
  if (!build) return Error{"internal: the Vulkan backend kept no build"};
  const render::RenderStepInput in = render::renderStepInput(
      atlas, ro, build->plan, build->atlas.extent(), build->leafBrickCount);
  auto step = render::planRenderStep(in);
  if (!step) return step.failure();
  auto path = vk::chooseTracePath(backend.device(), trace);
  if (!path) return path.failure();
  GpuRenderRuns result;
  result.path = *path;
  Status s =
      *path == vk::TracePath::RayQuery
          ? runAll<vk::RayQueryRenderer>(backend.device(), *build, *step, runs, result.runs)
      : *path == vk::TracePath::Pipeline
          ? runAll<vk::RtPipelineRenderer>(backend.device(), *build, *step, runs, result.runs)
          : runAll<vk::ComputeRenderer>(backend.device(), *build, *step, runs, result.runs);
  if (!s) return s.failure();
  return result;
}

}  // namespace bl::app
#endif
