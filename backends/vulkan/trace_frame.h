// trace_frame.h — what the three trace paths of the render step share (render.cpp: ray queries
// in a compute shader; render_pipeline.cpp: a ray-tracing pipeline; render_compute.cpp: compute
// only): the trace bindings' set and pipeline layouts with the atlas sampler, and one frame —
// make the colour image, per-pixel buffer, readback and descriptor set, record [the structure
// the path walks (acceleration structures or cell table), the path's dispatch, readback or the
// target's copy] in one submission with GPU timestamps, and return the image, the per-pixel
// records and the times.
#pragma once
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "render.h"

namespace bl::vk {

// The set layout of a render pass's slot family (core/passes/slots.h) and the pipeline layout
// (its push constants), both visible to `stages` and named after its shader, and the atlas's
// trilinear sampler.
class TraceLayout {
 public:
  static Result<std::unique_ptr<TraceLayout>> create(const Device& device,
                                                      VkShaderStageFlags stages,
                                                      const render::TraceShader& pass);
  ~TraceLayout();
  TraceLayout(const TraceLayout&) = delete;
  TraceLayout& operator=(const TraceLayout&) = delete;
  VkDescriptorSetLayout setLayout() const { return m_setLayout; }
  VkPipelineLayout pipelineLayout() const { return m_layout; }
  VkSampler sampler() const { return m_sampler; }
  VkShaderStageFlags stages() const { return m_stages; }
  std::span<const passes::SlotInfo> slots() const { return m_slots; }

 private:
  TraceLayout() = default;
  const Device* m_device = nullptr;
  VkShaderStageFlags m_stages = 0;
  std::vector<passes::SlotInfo> m_slots;
  VkDescriptorSetLayout m_setLayout = VK_NULL_HANDLE;
  VkPipelineLayout m_layout = VK_NULL_HANDLE;
  VkSampler m_sampler = VK_NULL_HANDLE;
};

// A descriptor pool holding one set (move-only owner).
class DescriptorPool {
 public:
  explicit DescriptorPool(VkDevice d) : m_device(d) {}
  ~DescriptorPool() {
    if (m_pool) vkDestroyDescriptorPool(m_device, m_pool, nullptr);
  }
  DescriptorPool(const DescriptorPool&) = delete;
  DescriptorPool& operator=(const DescriptorPool&) = delete;
  VkDescriptorPool* out() { return &m_pool; }
  VkDescriptorPool get() const { return m_pool; }

 private:
  VkDevice m_device;
  VkDescriptorPool m_pool = VK_NULL_HANDLE;
};

// Creates `pool` with room for one set of `layout`'s slots and allocates that set (named label).
Result<VkDescriptorSet> allocateSet(const Device& device, const TraceLayout& layout,
                                    DescriptorPool& pool, const std::string& label);

// Records the trace itself: bind the path's pipeline and `set`, push the constants, dispatch.
using RecordTrace = std::function<void(VkCommandBuffer cmd, VkDescriptorSet set)>;

// The structure a path's trace walks, built on the GPU before the trace in the same submission
// (timed as the frame's asBuildMs): `record` ends with its writes visible to the trace stage.
// The layout's TLAS slot is bound to `tlas`, its cells slot to `cells`.
struct TraceStructure {
  std::string label;
  std::function<void(VkCommandBuffer cmd)> record;
  VkAccelerationStructureKHR tlas = VK_NULL_HANDLE;
  VkBuffer cells = VK_NULL_HANDLE;
};

// The acceleration structures of the ray-tracing paths over `build` as a TraceStructure
// (`accel` keeps them alive until the frame is done; its sizes go into the result).
Result<TraceStructure> accelStructure(const Device& device, const GpuBuild& build,
                                      const render::RenderStep& step,
                                      VkPipelineStageFlags traceStage,
                                      std::unique_ptr<BrickAccel>& accel);

// One frame of the render step over `build`. `traceStage` is the pipeline stage the trace
// runs in (compute shader or ray-tracing shader); `label` names the frame's objects.
Result<GpuRenderResult> traceFrame(const Device& device, CommandContext& commands,
                                   const TraceLayout& layout, const GpuBuild& build,
                                   const render::RenderStep& step, const RenderTarget& target,
                                   VkPipelineStageFlags traceStage, const std::string& label,
                                   const TraceStructure& structure, const RecordTrace& recordTrace);

}  // namespace bl::vk
