// pipeline.cpp — descriptor set layout, pipeline layout, and one compute pipeline per shader
// variant from the embedded SPIR-V (see pipeline.h).
#include "pipeline.h"

#include <vector>

#include "core/passes/spirv_blobs.h"

namespace bl::vk {

Result<VkShaderModule> createShaderModule(const Device& device, const char* name) {
  const passes::SpirvBlob* blob = passes::findSpirv(name);
  if (!blob) return Error{std::string("internal: no embedded SPIR-V for shader ") + name};
  auto mci = vkStruct<VkShaderModuleCreateInfo>(VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO);
  mci.codeSize = blob->wordCount * 4;
  mci.pCode = blob->words;
  VkShaderModule module = VK_NULL_HANDLE;
  BL_VK_TRY(vkCreateShaderModule(device.handle(), &mci, nullptr, &module));
  device.name(VK_OBJECT_TYPE_SHADER_MODULE, module, name);
  return module;
}

Result<VkPipeline> createComputePipeline(const Device& device, const char* name,
                                         VkPipelineLayout layout) {
  auto module = createShaderModule(device, name);
  if (!module) return module.failure();
  auto ci = vkStruct<VkComputePipelineCreateInfo>(VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO);
  ci.stage = vkStruct<VkPipelineShaderStageCreateInfo>(
      VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO);
  ci.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
  ci.stage.module = *module;
  ci.stage.pName = "main";
  ci.layout = layout;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VkResult r =
      vkCreateComputePipelines(device.handle(), VK_NULL_HANDLE, 1, &ci, nullptr, &pipeline);
  vkDestroyShaderModule(device.handle(), *module, nullptr);
  if (r != VK_SUCCESS) return vkError("vkCreateComputePipelines", r);
  device.name(VK_OBJECT_TYPE_PIPELINE, pipeline, name);
  return pipeline;
}

VkDescriptorType descriptorType(passes::SlotType type) {
  switch (type) {
    case passes::SlotType::StorageBuffer:
      return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    case passes::SlotType::StorageImage3D:
    case passes::SlotType::StorageImage2D:
      return VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    case passes::SlotType::SampledImage3D:
      return VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    case passes::SlotType::AccelerationStructure:
      return VK_DESCRIPTOR_TYPE_ACCELERATION_STRUCTURE_KHR;
  }
  return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
}

Result<VkDescriptorSetLayout> createSetLayout(const Device& device,
                                              std::span<const passes::SlotInfo> slots,
                                              VkShaderStageFlags stages, const std::string& label) {
  std::vector<VkDescriptorSetLayoutBinding> bindings;
  for (const passes::SlotInfo& s : slots) {
    VkDescriptorSetLayoutBinding b{};
    b.binding = s.binding;
    b.descriptorType = descriptorType(s.type);
    b.descriptorCount = 1;
    b.stageFlags = stages;
    bindings.push_back(b);
  }
  auto sci = vkStruct<VkDescriptorSetLayoutCreateInfo>(
      VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO);
  sci.bindingCount = uint32_t(bindings.size());
  sci.pBindings = bindings.data();
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  BL_VK_TRY(vkCreateDescriptorSetLayout(device.handle(), &sci, nullptr, &layout));
  device.name(VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT, layout, label);
  return layout;
}

Result<VkPipelineLayout> createPipelineLayout(const Device& device, VkDescriptorSetLayout setLayout,
                                              VkShaderStageFlags stages, uint32_t pushBytes,
                                              const std::string& label) {
  VkPushConstantRange range{stages, 0, pushBytes};
  auto lci = vkStruct<VkPipelineLayoutCreateInfo>(VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO);
  lci.setLayoutCount = 1;
  lci.pSetLayouts = &setLayout;
  lci.pushConstantRangeCount = 1;
  lci.pPushConstantRanges = &range;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  BL_VK_TRY(vkCreatePipelineLayout(device.handle(), &lci, nullptr, &layout));
  device.name(VK_OBJECT_TYPE_PIPELINE_LAYOUT, layout, label);
  return layout;
}

Result<std::unique_ptr<PassPipelines>> PassPipelines::create(const Device& device) {
  std::unique_ptr<PassPipelines> p(new PassPipelines());
  p->m_device = device.handle();

  auto setLayout = createSetLayout(device, passes::familySlots(passes::kConstructionSlots),
                                   VK_SHADER_STAGE_COMPUTE_BIT, "pass set layout");
  if (!setLayout) return setLayout.failure();
  p->m_setLayout = *setLayout;

  auto layout = createPipelineLayout(device, p->m_setLayout, VK_SHADER_STAGE_COMPUTE_BIT,
                                     sizeof(glsl::PassConstants), "pass pipeline layout");
  if (!layout) return layout.failure();
  p->m_layout = *layout;

  for (uint32_t i = 0; i < passes::kShaderCount; ++i) {
    auto pipeline =
        createComputePipeline(device, passes::shaderVariantName(passes::ShaderId(i)), p->m_layout);
    if (!pipeline) return pipeline.failure();
    p->m_pipelines[i] = *pipeline;
  }
  return p;
}

PassPipelines::~PassPipelines() {
  for (VkPipeline pl : m_pipelines)
    if (pl) vkDestroyPipeline(m_device, pl, nullptr);
  if (m_layout) vkDestroyPipelineLayout(m_device, m_layout, nullptr);
  if (m_setLayout) vkDestroyDescriptorSetLayout(m_device, m_setLayout, nullptr);
}

}  // namespace bl::vk
