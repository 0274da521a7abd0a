// pipeline.h — descriptor set layouts from the slot table (core/passes/slots.h), and the
// compute pipelines of every construction pass variant. All construction passes share one set
// layout (every slot of the construction family, set 0) and one pipeline layout (that set +
// PassConstants as push constants), so a pass binds only the slots it declares.
#pragma once
#include <array>
#include <span>
#include <string>

#include "core/passes/pass_list.h"
#include "device.h"

namespace bl::vk {

// A shader module of the embedded SPIR-V `name` (core/passes/spirv_blobs.h), named after it;
// the caller destroys it.
Result<VkShaderModule> createShaderModule(const Device& device, const char* name);
// A compute pipeline of the embedded shader `name` ("main") over `layout`, named after it.
Result<VkPipeline> createComputePipeline(const Device& device, const char* name,
                                         VkPipelineLayout layout);

// The Vulkan descriptor type of a slot type.
VkDescriptorType descriptorType(passes::SlotType type);
// The set layout (set 0) of `slots`, one descriptor each, visible to `stages`, named `label`;
// the caller destroys it.
Result<VkDescriptorSetLayout> createSetLayout(const Device& device,
                                              std::span<const passes::SlotInfo> slots,
                                              VkShaderStageFlags stages, const std::string& label);
// The pipeline layout of `setLayout` and one push-constant range of `pushBytes` at offset 0,
// both visible to `stages`, named `label`; the caller destroys it.
Result<VkPipelineLayout> createPipelineLayout(const Device& device, VkDescriptorSetLayout setLayout,
                                              VkShaderStageFlags stages, uint32_t pushBytes,
                                              const std::string& label);

class PassPipelines {
 public:
  static Result<std::unique_ptr<PassPipelines>> create(const Device& device);
  ~PassPipelines();
  PassPipelines(const PassPipelines&) = delete;
  PassPipelines& operator=(const PassPipelines&) = delete;

  VkDescriptorSetLayout setLayout() const { return m_setLayout; }
  VkPipelineLayout layout() const { return m_layout; }
  VkPipeline pipeline(passes::ShaderId id) const { return m_pipelines[uint32_t(id)]; }

 private:
  PassPipelines() = default;
  VkDevice m_device = VK_NULL_HANDLE;
  VkDescriptorSetLayout m_setLayout = VK_NULL_HANDLE;
  VkPipelineLayout m_layout = VK_NULL_HANDLE;
  std::array<VkPipeline, passes::kShaderCount> m_pipelines{};
};

}  // namespace bl::vk
