// buffer.h — a VkBuffer with its own memory (move-only). Construction makes a few dozen
// buffers per build, so one allocation each is fine (far below maxMemoryAllocationCount).
#pragma once
#include <cstdint>
#include <string>

#include "device.h"

namespace bl::vk {

enum class MemoryKind {
  DeviceLocal,  // pools: device-local, no CPU access
  Upload,       // staging to the GPU: host-visible, coherent
  Readback,     // staging from the GPU: host-visible, coherent, cached where available
};

class Buffer {
 public:
  Buffer() = default;
  // With VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT in `usage` the memory is allocated for device
  // addresses and address() is the buffer's.
  static Result<Buffer> create(const Device& device, const std::string& name, uint64_t bytes,
                               VkBufferUsageFlags usage, MemoryKind kind);
  ~Buffer() { reset(); }
  Buffer(Buffer&& o) noexcept { *this = std::move(o); }
  Buffer& operator=(Buffer&& o) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  VkBuffer handle() const { return m_buffer; }
  uint64_t size() const { return m_size; }
  void* mapped() const { return m_mapped; }              // host-visible kinds only
  VkDeviceAddress address() const { return m_address; }  // device-address buffers only

 private:
  void reset();
  VkDevice m_device = VK_NULL_HANDLE;
  VkBuffer m_buffer = VK_NULL_HANDLE;
  VkDeviceMemory m_memory = VK_NULL_HANDLE;
  uint64_t m_size = 0;
  void* m_mapped = nullptr;
  VkDeviceAddress m_address = 0;
};

// A memory type index with `required` flags (preferring `preferred` too), or -1.
int findMemoryType(const Device& device, uint32_t typeBits, VkMemoryPropertyFlags required,
                   VkMemoryPropertyFlags preferred);

}  // namespace bl::vk
