// render_compute.h — the render step's third trace path: compute only (Vulkan 1.2, no ray query,
// no ray-tracing pipeline, no acceleration structure). Each frame builds the cell table of
// shaders/lib/trace_cells.h from the leaf bricks on the GPU (trace_cells.comp.glsl, one thread per
// leaf, into a zero-filled buffer), then traces with shaders/trace_compute.comp.glsl (a DDA over
// the cells, the shared lib/trace.h march inside the leaves) over the same bindings, push
// constants and result as the ray-tracing paths (render.h, render_pipeline.h).
#pragma once
#include <memory>

#include "commands.h"
#include "construction.h"
#include "core/render/render_step.h"
#include "device.h"
#include "render.h"

namespace bl::vk {

class ComputeRenderer {
 public:
  static Result<std::unique_ptr<ComputeRenderer>> create(const Device& device);
  ~ComputeRenderer();
  ComputeRenderer(const ComputeRenderer&) = delete;
  ComputeRenderer& operator=(const ComputeRenderer&) = delete;

  // Builds the cell table from `build` (every frame: the brick set may have changed) and traces
  // the image; fails (one line) when its top grid would exceed BL_TRACE_MAX_BLOCKS blocks. The
  // result's asBuildMs is the cell table's build, cellBytes its size.
  Result<GpuRenderResult> render(const GpuBuild& build, const render::RenderStep& step,
                                 const RenderTarget& target = {});

 private:
  ComputeRenderer() = default;
  const Device* m_device = nullptr;
  std::unique_ptr<CommandContext> m_commands;
  std::unique_ptr<TraceLayout> m_traceLayout, m_cellLayout;
  VkPipeline m_trace = VK_NULL_HANDLE, m_cells = VK_NULL_HANDLE;
};

}  // namespace bl::vk
