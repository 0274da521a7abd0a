// buffer.cpp — buffers and memory types (see buffer.h).
#include "buffer.h"

#include <utility>

namespace bl::vk {

int findMemoryType(const Device& device, uint32_t typeBits, VkMemoryPropertyFlags required,
                   VkMemoryPropertyFlags preferred) {
  const VkPhysicalDeviceMemoryProperties& m = device.memory();
  int fallback = -1;
  for (uint32_t i = 0; i < m.memoryTypeCount; ++i) {
    if (!(typeBits & (1u << i))) continue;
    VkMemoryPropertyFlags f = m.memoryTypes[i].propertyFlags;
    if ((f & required) != required) continue;
    if ((f & preferred) == preferred) return int(i);
    if (fallback < 0) fallback = int(i);
  }
  return fallback;
}

Result<Buffer> Buffer::create(const Device& device, const std::string& name, uint64_t bytes,
                              VkBufferUsageFlags usage, MemoryKind kind) {
  Buffer b;
  b.m_device = device.handle();
  b.m_size = bytes;
  auto ci = vkStruct<VkBufferCreateInfo>(VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO);
  ci.size = bytes;
  ci.usage = usage;
  ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  BL_VK_TRY(vkCreateBuffer(b.m_device, &ci, nullptr, &b.m_buffer));
  device.name(VK_OBJECT_TYPE_BUFFER, b.m_buffer, name);

  VkMemoryRequirements req{};
  vkGetBufferMemoryRequirements(b.m_device, b.m_buffer, &req);
  VkMemoryPropertyFlags required = 0, preferred = 0;
  switch (kind) {
    case MemoryKind::DeviceLocal:
      preferred = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
      break;
    case MemoryKind::Upload:
      required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
      break;
    case MemoryKind::Readback:
      required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
      preferred = required | VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
      break;
  }
  int type = findMemoryType(device, req.memoryTypeBits, required, preferred | required);
  if (type < 0) return Error{"no suitable Vulkan memory type for buffer " + name};
  const bool addressed = usage & VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT;
  auto flags = vkStruct<VkMemoryAllocateFlagsInfo>(VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO);
  flags.flags = VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT;
  auto ai = vkStruct<VkMemoryAllocateInfo>(VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO);
  if (addressed) ai.pNext = &flags;
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = uint32_t(type);
  VkResult r = vkAllocateMemory(b.m_device, &ai, nullptr, &b.m_memory);
  if (r != VK_SUCCESS)
    return Error{"allocating " + std::to_string(req.size) + " bytes for buffer " + name +
                 " failed: " + resultName(r)};
  device.name(VK_OBJECT_TYPE_DEVICE_MEMORY, b.m_memory, name + " memory");
  BL_VK_TRY(vkBindBufferMemory(b.m_device, b.m_buffer, b.m_memory, 0));
  if (kind != MemoryKind::DeviceLocal)
    BL_VK_TRY(vkMapMemory(b.m_device, b.m_memory, 0, VK_WHOLE_SIZE, 0, &b.m_mapped));
  if (addressed) {
    auto di = vkStruct<VkBufferDeviceAddressInfo>(VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO);
    di.buffer = b.m_buffer;
    b.m_address = vkGetBufferDeviceAddress(b.m_device, &di);
  }
  return b;
}

Buffer& Buffer::operator=(Buffer&& o) noexcept {
  if (this != &o) {
    reset();
    m_device = std::exchange(o.m_device, VK_NULL_HANDLE);
    m_buffer = std::exchange(o.m_buffer, VK_NULL_HANDLE);
    m_memory = std::exchange(o.m_memory, VK_NULL_HANDLE);
    m_size = std::exchange(o.m_size, 0);
    m_mapped = std::exchange(o.m_mapped, nullptr);
    m_address = std::exchange(o.m_address, 0);
  }
  return *this;
}

void Buffer::reset() {
  if (m_buffer) vkDestroyBuffer(m_device, m_buffer, nullptr);
  if (m_memory) vkFreeMemory(m_device, m_memory, nullptr);
  m_buffer = VK_NULL_HANDLE;
  m_memory = VK_NULL_HANDLE;
  m_mapped = nullptr;
}

}  // namespace bl::vk
