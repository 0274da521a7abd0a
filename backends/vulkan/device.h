// device.h — the Vulkan instance, the chosen physical device, the logical device and its
// compute queue (one per backend; volk's global function pointers point at this device, so a
// process drives one Vulkan device at a time).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "vk_common.h"
#include "vulkan_backend.h"

namespace bl::vk {

struct DeviceLimits {
  uint32_t maxImageDimension3D = 0;
  uint64_t maxStorageBufferRange = 0;
  uint64_t minStorageBufferOffsetAlignment = 0;
  float timestampPeriodNs = 0;   // 0: no timestamps on the compute queue
  uint32_t timestampValidBits = 0;
};

// The device-local heap that construction's pools come from, and how much of it is free.
struct MemoryBudget {
  uint32_t heap = 0;
  uint64_t heapSize = 0;
  // VK_EXT_memory_budget: what this process may use of the heap (else the heap's size), and
  // what it uses of it now (else 0).
  uint64_t budget = 0;
  uint64_t usage = 0;
  bool fromExtension = false;
  uint64_t available() const { return budget > usage ? budget - usage : 0; }
  // "heap 0: budget 24.60 GB, 0.12 GB in use (VK_EXT_memory_budget)", or the heap's size alone.
  std::string describe() const;
};

class Device {
 public:
  static Result<std::unique_ptr<Device>> create(const VulkanOptions& options);
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  VkInstance instance() const { return m_instance; }
  VkDevice handle() const { return m_device; }
  VkPhysicalDevice physical() const { return m_physical; }
  VkQueue queue() const { return m_queue; }
  uint32_t queueFamily() const { return m_queueFamily; }
  const DeviceInfo& info() const { return m_info; }
  const DeviceLimits& limits() const { return m_limits; }
  const VkPhysicalDeviceMemoryProperties& memory() const { return m_memory; }
  // Queried now (the budget changes as memory is allocated, by this process and others).
  MemoryBudget memoryBudget() const;
  // Ray queries and acceleration structures (the render step): "" when enabled, else the
  // first missing extension or feature.
  const std::string& rayQueryMissing() const { return m_rayQueryMissing; }
  // The ray-tracing pipeline (the render step's other trace path), the same way.
  const std::string& rayTracingPipelineMissing() const { return m_rayTracingPipelineMissing; }
  // Ray queries or the ray-tracing pipeline: acceleration structures are enabled.
  bool hasAccelerationStructures() const {
    return m_rayQueryMissing.empty() || m_rayTracingPipelineMissing.empty();
  }

  template <class T>
  void name(VkObjectType type, T handle, const std::string& n) const;

 private:
  Device() = default;
  VkInstance m_instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT m_messenger = VK_NULL_HANDLE;
  VkPhysicalDevice m_physical = VK_NULL_HANDLE;
  VkDevice m_device = VK_NULL_HANDLE;
  VkQueue m_queue = VK_NULL_HANDLE;
  uint32_t m_queueFamily = 0;
  DeviceInfo m_info{};
  DeviceLimits m_limits{};
  VkPhysicalDeviceMemoryProperties m_memory{};
  std::string m_rayQueryMissing;
  std::string m_rayTracingPipelineMissing;
  bool m_memoryBudgetExtension = false;  // VK_EXT_memory_budget enabled
};

// What a device lacks for construction ("" if nothing): the first missing feature, by name.
std::string missingRequirement(VkPhysicalDevice physical);
// What a device lacks for ray queries ("" if nothing): VK_KHR_acceleration_structure,
// VK_KHR_ray_query, VK_KHR_deferred_host_operations, accelerationStructure, rayQuery,
// bufferDeviceAddress.
std::string missingRayQueryFeature(VkPhysicalDevice physical);
// What a device lacks for the ray-tracing pipeline ("" if nothing): VK_KHR_acceleration_structure,
// VK_KHR_ray_tracing_pipeline, VK_KHR_deferred_host_operations, accelerationStructure,
// rayTracingPipeline, bufferDeviceAddress.
std::string missingRayTracingPipelineFeature(VkPhysicalDevice physical);

}  // namespace bl::vk

#include "debug.h"
template <class T>
void bl::vk::Device::name(VkObjectType type, T handle, const std::string& n) const {
  setName(m_device, type, handle, n);
}
