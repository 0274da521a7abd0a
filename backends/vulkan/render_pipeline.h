// render_pipeline.h — which trace path a Vulkan device takes, and the pipeline of the second
// one: a ray-tracing pipeline (raygen, procedural-AABB intersection, closest hit, miss:
// shaders/trace_pipeline.*.glsl) for devices with VK_KHR_ray_tracing_pipeline but no ray queries
// (the NVIDIA H100 reports exactly that). The frame replayer (render.h) records its TraceRays job
// with it over the same acceleration structures, bindings and push constants as ray queries.
#pragma once
#include <memory>

#include "buffer.h"
#include "core/gpu/trace_path.h"
#include "device.h"
#include "trace_layout.h"

namespace bl::vk {

// The path `requested` (core/gpu/trace_path.h) resolves to on `device`. Auto: compute on a CPU
// device (lavapipe: measured fastest there), else ray queries if the device has them, else the
// ray-tracing pipeline, else compute (which every Vulkan 1.2 device has); a forced ray-tracing path the device lacks is an error naming the missing
// extension or feature.
Result<TracePath> chooseTracePath(const Device& device, TracePath requested);

// Every stage of the ray-tracing pipeline may read the trace pass's bindings and push constants.
constexpr VkShaderStageFlags kRtPipelineStages =
    VK_SHADER_STAGE_RAYGEN_BIT_KHR | VK_SHADER_STAGE_INTERSECTION_BIT_KHR |
    VK_SHADER_STAGE_CLOSEST_HIT_BIT_KHR | VK_SHADER_STAGE_MISS_BIT_KHR;

// The ray-tracing pipeline of trace_pipeline (its five stages over `layout`, the family of
// render::traceShader(Pipeline)) and its shader binding table.
class RtPipeline {
 public:
  // Fails with the missing extension or feature when the device has no ray-tracing pipeline.
  static Result<std::unique_ptr<RtPipeline>> create(const Device& device,
                                                    const TraceLayout& layout);
  ~RtPipeline();
  RtPipeline(const RtPipeline&) = delete;
  RtPipeline& operator=(const RtPipeline&) = delete;
  VkPipeline pipeline() const { return m_pipeline; }
  // vkCmdTraceRaysKHR over width x height rays (pipeline, set and constants bound).
  void traceRays(VkCommandBuffer cmd, uint32_t width, uint32_t height) const;

 private:
  RtPipeline() = default;
  const Device* m_device = nullptr;
  VkPipeline m_pipeline = VK_NULL_HANDLE;
  // The shader binding table: raygen, miss, hit group regions (one record each).
  Buffer m_sbt;
  VkStridedDeviceAddressRegionKHR m_raygenRegion{}, m_missRegion{}, m_hitRegion{},
      m_callableRegion{};
};

}  // namespace bl::vk
