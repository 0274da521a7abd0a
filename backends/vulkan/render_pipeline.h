// render_pipeline.h — the render step's second trace path: a ray-tracing pipeline (raygen,
// procedural-AABB intersection, closest hit, miss: shaders/trace_pipeline.*.glsl) for devices
// with VK_KHR_ray_tracing_pipeline but no ray queries (the NVIDIA H100 reports exactly that).
// Replays the same core/render RenderStep as RayQueryRenderer (render.h) over the same brick
// acceleration structures (accel.h), with the same bindings and push constants, and returns the
// same GpuRenderResult: the RGBA8 image and the per-pixel record. Also: which path to take.
#pragma once
#include <memory>

#include "accel.h"
#include "commands.h"
#include "construction.h"
#include "core/render/render_step.h"
#include "device.h"
#include "render.h"

namespace bl::vk {

// The path `requested` (core/gpu/trace_path.h) resolves to on `device`. Auto: compute on a CPU device (lavapipe: measured fastest there), else ray queries if the
// device has them, else the ray-tracing pipeline, else compute (which every device has:
// render_compute.h); a forced ray-tracing path the device lacks is an error naming the missing
// extension or feature.
Result<TracePath> chooseTracePath(const Device& device, TracePath requested);

class RtPipelineRenderer {
 public:
  // Fails with the missing extension or feature when the device has no ray-tracing pipeline.
  static Result<std::unique_ptr<RtPipelineRenderer>> create(const Device& device);
  ~RtPipelineRenderer();
  RtPipelineRenderer(const RtPipelineRenderer&) = delete;
  RtPipelineRenderer& operator=(const RtPipelineRenderer&) = delete;

  // Rebuilds the acceleration structures from `build` and traces the image (one launch per
  // pixel), then reads the image and the per-pixel buffer back (target.readback) and/or hands
  // the colour image to target.recordCopy, as RayQueryRenderer::render does.
  Result<GpuRenderResult> render(const GpuBuild& build, const render::RenderStep& step,
                                 const RenderTarget& target = {});

 private:
  RtPipelineRenderer() = default;
  const Device* m_device = nullptr;
  std::unique_ptr<CommandContext> m_commands;
  std::unique_ptr<TraceLayout> m_traceLayout;
  VkPipeline m_pipeline = VK_NULL_HANDLE;
  // The shader binding table: raygen, miss, hit group regions (one record each).
  Buffer m_sbt;
  VkStridedDeviceAddressRegionKHR m_raygenRegion{}, m_missRegion{}, m_hitRegion{},
      m_callableRegion{};
};

}  // namespace bl::vk
