// gpu_render.h — the render step on the Vulkan backend, shared by `render` and `bench
// --render`: plans the step (core/render/render_step.h) over the backend's last build and runs
// it on the chosen trace path (ray queries, the ray-tracing pipeline or compute) one or more times.
#pragma once
#ifdef BL_HAVE_VULKAN
#include <vector>

#include "backends/vulkan/render.h"
#include "backends/vulkan/render_compute.h"
#include "backends/vulkan/render_pipeline.h"
#include "backends/vulkan/vulkan_backend.h"
#include "core/atlas.h"
#include "core/render/render_image.h"

namespace bl::app {

struct GpuRenderRuns {
  vk::TracePath path = vk::TracePath::Auto;  // the path taken (never Auto)
  std::vector<vk::GpuRenderResult> runs;     // one per run, in order; each rebuilds the AS
};

// Renders the backend's last build `runs` times with one renderer; every run rebuilds the
// acceleration structures (compute: the cell table) and traces the whole image (GPU timestamps).
// `atlas` is that build's BuildOutput::atlas: its header and leaf coordinates are used, never its
// samples (the trace samples the GPU's atlas image), so AtlasReadback::Bricks is enough.

Result<GpuRenderRuns> renderOnVulkan(vk::VulkanBackend& backend, const BrickAtlas& atlas,
                                     const render::RenderOptions& options, vk::TracePath trace,
                                     int runs = 1);

}  // namespace bl::app
#endif
