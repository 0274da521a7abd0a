// trace_frame.h — what the two trace paths of the render step share (render.cpp: ray queries
// in a compute shader; render_pipeline.cpp: a ray-tracing pipeline): the trace bindings' set
// and pipeline layouts with the atlas sampler, and one frame — build the acceleration
// structures, make the colour image, per-pixel buffer, readback and descriptor set, record
// [AS build, the path's dispatch, readback or the target's copy] in one submission with GPU
// timestamps, and return the image, the per-pixel records and the times.
#pragma once
#include <functional>

#include "render.h"

namespace bl::vk {

// The set layout of render::traceSlots() and the pipeline layout (push constants:
// glsl::TraceConstants), both visible to `stages`, and the atlas's trilinear sampler.
class TraceLayout {
 public:
  static Result<std::unique_ptr<TraceLayout>> create(const Device& device,
                                                     VkShaderStageFlags stages,
                                                     const std::string& label);
  ~TraceLayout();
  TraceLayout(const TraceLayout&) = delete;
  TraceLayout& operator=(const TraceLayout&) = delete;
  VkDescriptorSetLayout setLayout() const { return m_setLayout; }
  VkPipelineLayout pipelineLayout() const { return m_layout; }
  VkSampler sampler() const { return m_sampler; }
  VkShaderStageFlags stages() const { return m_stages; }

 private:
  TraceLayout() = default;
  const Device* m_device = nullptr;
  VkShaderStageFlags m_stages = 0;
  VkDescriptorSetLayout m_setLayout = VK_NULL_HANDLE;
  VkPipelineLayout m_layout = VK_NULL_HANDLE;
  VkSampler m_sampler = VK_NULL_HANDLE;
};

// Records the trace itself: bind the path's pipeline and `set`, push the constants, dispatch.
using RecordTrace = std::function<void(VkCommandBuffer cmd, VkDescriptorSet set)>;

// One frame of the render step over `build`. `traceStage` is the pipeline stage the trace
// runs in (compute shader or ray-tracing shader); `label` names the frame's objects.
Result<GpuRenderResult> traceFrame(const Device& device, CommandContext& commands,
                                   const TraceLayout& layout, const GpuBuild& build,
                                   const render::RenderStep& step, const RenderTarget& target,
                                   VkPipelineStageFlags traceStage, const std::string& label,
                                   const RecordTrace& recordTrace);

}  // namespace bl::vk
