// trace_layout.h — the layouts of the render step's passes (core/render/frame_jobs.h): a pass's
// set layout and pipeline layout, made from its slot family (core/passes/slots.h), the atlas's
// trilinear sampler, and the descriptor set of one frame's job.
#pragma once
#include <span>
#include <string>
#include <vector>

#include "core/render/render_step.h"
#include "device.h"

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

}  // namespace bl::vk
