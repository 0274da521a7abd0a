// render.h — the render step on Vulkan with ray queries: replays a core/render RenderStep over
// the resources of a GpuBuild (atlas image, leaf bricks, AABBs): the acceleration structures
// (accel.h), then the trace pass (shaders/trace_rayquery.comp.glsl) into an RGBA8 storage
// image and a per-pixel buffer (depth, brick, steps), both read back. One submission, GPU
// timestamps around the AS build and the trace.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "accel.h"
#include "commands.h"
#include "construction.h"
#include "core/gpu/trace_path.h"
#include "core/render/render_step.h"
#include "device.h"

namespace bl::vk {

// GpuRenderResult: core/gpu/trace_path.h (one result type for every API).

// Where the colour image goes. The viewer skips the host readback and copies the image to a
// swapchain image on the GPU, in the same command buffer.
struct RenderTarget {
  bool readback = true;  // copy colour and per-pixel results to the host (rgba, pixels, hits)
  // Recorded after the trace with the colour image (w x h, R8G8B8A8_UNORM) in
  // TRANSFER_SRC_OPTIMAL, its shader writes made visible to transfers.
  std::function<void(VkCommandBuffer cmd, VkImage color, uint32_t w, uint32_t h)> recordCopy;
};

class TraceLayout;

class RayQueryRenderer {
 public:
  // Fails with the missing extension or feature when the device has no ray queries.
  static Result<std::unique_ptr<RayQueryRenderer>> create(const Device& device);
  ~RayQueryRenderer();
  RayQueryRenderer(const RayQueryRenderer&) = delete;
  RayQueryRenderer& operator=(const RayQueryRenderer&) = delete;

  // Rebuilds the acceleration structures from `build` (always: the brick set may have changed)
  // and traces the image.
  Result<GpuRenderResult> render(const GpuBuild& build, const render::RenderStep& step,
                                 const RenderTarget& target = {});

 private:
  RayQueryRenderer() = default;
  const Device* m_device = nullptr;
  std::unique_ptr<CommandContext> m_commands;
  std::unique_ptr<TraceLayout> m_traceLayout;
  VkPipeline m_pipeline = VK_NULL_HANDLE;
};

}  // namespace bl::vk
