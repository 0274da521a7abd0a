// trace_layout.cpp — see trace_layout.h.
#include "trace_layout.h"

#include <utility>
#include <vector>

#include "pipeline.h"

namespace bl::vk {

Result<std::unique_ptr<TraceLayout>> TraceLayout::create(const Device& device,
                                                         VkShaderStageFlags stages,
                                                         const render::TraceShader& pass) {
  const std::string label = pass.shader;
  std::unique_ptr<TraceLayout> t(new TraceLayout());
  t->m_device = &device;
  t->m_stages = stages;
  t->m_slots = passes::familySlots(pass.family);
  VkDevice d = device.handle();
  auto setLayout = createSetLayout(device, t->m_slots, stages, label + " set layout");
  if (!setLayout) return setLayout.failure();
  t->m_setLayout = *setLayout;
  auto layout = createPipelineLayout(device, t->m_setLayout, stages, pass.constantBytes,
                                     label + " pipeline layout");
  if (!layout) return layout.failure();
  t->m_layout = *layout;

  // Trilinear, clamped: the shaders keep coordinates inside the brick's texels anyway.
  auto smp = vkStruct<VkSamplerCreateInfo>(VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO);
  smp.magFilter = VK_FILTER_LINEAR;
  smp.minFilter = VK_FILTER_LINEAR;
  smp.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  smp.addressModeU = smp.addressModeV = smp.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  smp.maxLod = 0.0f;
  BL_VK_TRY(vkCreateSampler(d, &smp, nullptr, &t->m_sampler));
  device.name(VK_OBJECT_TYPE_SAMPLER, t->m_sampler, label + " atlas trilinear sampler");
  return t;
}

TraceLayout::~TraceLayout() {
  VkDevice d = m_device ? m_device->handle() : VK_NULL_HANDLE;
  if (m_sampler) vkDestroySampler(d, m_sampler, nullptr);
  if (m_layout) vkDestroyPipelineLayout(d, m_layout, nullptr);
  if (m_setLayout) vkDestroyDescriptorSetLayout(d, m_setLayout, nullptr);
}

Result<VkDescriptorSet> allocateSet(const Device& device, const TraceLayout& layout,
                                    DescriptorPool& pool, const std::string& label) {
  VkDevice d = device.handle();
  std::vector<VkDescriptorPoolSize> sizes;
  for (const passes::SlotInfo& s : layout.slots()) sizes.push_back({descriptorType(s.type), 1});
  auto pci = vkStruct<VkDescriptorPoolCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO);
  pci.maxSets = 1;
  pci.poolSizeCount = uint32_t(sizes.size());
  pci.pPoolSizes = sizes.data();
  BL_VK_TRY(vkCreateDescriptorPool(d, &pci, nullptr, pool.out()));
  VkDescriptorSet set = VK_NULL_HANDLE;
  const VkDescriptorSetLayout setLayout = layout.setLayout();
  auto dai = vkStruct<VkDescriptorSetAllocateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO);
  dai.descriptorPool = pool.get();
  dai.descriptorSetCount = 1;
  dai.pSetLayouts = &setLayout;
  BL_VK_TRY(vkAllocateDescriptorSets(d, &dai, &set));
  device.name(VK_OBJECT_TYPE_DESCRIPTOR_SET, set, label);
  return set;
}

}  // namespace bl::vk
