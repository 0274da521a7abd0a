// device.cpp — instance, device choice and requirements, logical device (see device.h).
#include "device.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <mutex>

#include "core/passes/pass_list.h"
#include "core/plural.h"

namespace bl::vk {

namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

// volk's function pointers are process-wide: the live Device's instance and device, so that
// listDevices() (a temporary instance) can point them back when it is done.
VkInstance g_liveInstance = VK_NULL_HANDLE;
VkDevice g_liveDevice = VK_NULL_HANDLE;

Status initializeLoader() {
  static std::once_flag once;
  static VkResult result = VK_SUCCESS;
  std::call_once(once, [] { result = volkInitialize(); });
  if (result != VK_SUCCESS)
    return Error{
        "the Vulkan loader (libvulkan.so.1) was not found; install libvulkan1 and a "
        "driver (mesa-vulkan-drivers provides lavapipe)"};
  return Ok{};
}

bool hasInstanceExtension(const char* name) {
  uint32_t n = 0;
  vkEnumerateInstanceExtensionProperties(nullptr, &n, nullptr);
  std::vector<VkExtensionProperties> ext(n);
  vkEnumerateInstanceExtensionProperties(nullptr, &n, ext.data());
  for (auto& e : ext)
    if (!std::strcmp(e.extensionName, name)) return true;
  return false;
}

bool hasLayer(const char* name) {
  uint32_t n = 0;
  vkEnumerateInstanceLayerProperties(&n, nullptr);
  std::vector<VkLayerProperties> layers(n);
  vkEnumerateInstanceLayerProperties(&n, layers.data());
  for (auto& l : layers)
    if (!std::strcmp(l.layerName, name)) return true;
  return false;
}

bool hasDeviceExtension(VkPhysicalDevice pd, const char* name) {
  uint32_t n = 0;
  vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, nullptr);
  std::vector<VkExtensionProperties> ext(n);
  vkEnumerateDeviceExtensionProperties(pd, nullptr, &n, ext.data());
  for (auto& e : ext)
    if (!std::strcmp(e.extensionName, name)) return true;
  return false;
}

struct Instance {
  VkInstance instance = VK_NULL_HANDLE;
  bool debugUtils = false;
};

Result<Instance> createInstance(bool validation,
                                const std::vector<std::string>& surfaceExtensions = {}) {
  if (auto s = initializeLoader(); !s) return s.failure();
  uint32_t loaderVersion = volkGetInstanceVersion();
  if (loaderVersion < VK_API_VERSION_1_2) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "the Vulkan loader supports Vulkan %u.%u; 1.2 is required",
                  VK_API_VERSION_MAJOR(loaderVersion), VK_API_VERSION_MINOR(loaderVersion));
    return Error{buf};
  }
  if (validation && !hasLayer(kValidationLayer))
    return Error{std::string("the validation layer ") + kValidationLayer +
                 " is not installed (Debian: vulkan-validationlayers)"};
  Instance out;
  out.debugUtils = hasInstanceExtension(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  std::vector<const char*> extensions;
  if (out.debugUtils) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  for (const std::string& e : surfaceExtensions) {
    if (!hasInstanceExtension(e.c_str()))
      return Error{"the Vulkan instance lacks " + e + ", needed for a window surface"};
    extensions.push_back(e.c_str());
  }
  std::vector<const char*> layers;
  if (validation) layers.push_back(kValidationLayer);

  auto app = vkStruct<VkApplicationInfo>(VK_STRUCTURE_TYPE_APPLICATION_INFO);
  app.pApplicationName = "bricklayer";
  app.pEngineName = "bricklayer";
  app.apiVersion = VK_API_VERSION_1_2;
  auto ci = vkStruct<VkInstanceCreateInfo>(VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO);
  ci.pApplicationInfo = &app;
  ci.enabledExtensionCount = uint32_t(extensions.size());
  ci.ppEnabledExtensionNames = extensions.data();
  ci.enabledLayerCount = uint32_t(layers.size());
  ci.ppEnabledLayerNames = layers.data();
  // Also report problems of vkCreateInstance / vkDestroyInstance themselves.
  VkDebugUtilsMessengerCreateInfoEXT messenger = messengerCreateInfo();
  if (out.debugUtils && validation) ci.pNext = &messenger;
  if (VkResult r = vkCreateInstance(&ci, nullptr, &out.instance); r != VK_SUCCESS) {
    if (r == VK_ERROR_INCOMPATIBLE_DRIVER)
      return Error{
          "no Vulkan driver found (vkCreateInstance: VK_ERROR_INCOMPATIBLE_DRIVER); install "
          "a GPU driver or mesa-vulkan-drivers (lavapipe), or use --backend cpu"};
    return vkError("vkCreateInstance", r);
  }
  volkLoadInstance(out.instance);
  return out;
}

const char* typeName(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return "discrete";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return "integrated";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return "virtual";
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return "cpu";
    default:
      return "other";
  }
}

// Higher is better: discrete GPU, then any other GPU, then the CPU (lavapipe).
int typeScore(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return 4;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return 3;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return 1;
    default:
      return 0;
  }
}

DeviceInfo describe(VkPhysicalDevice pd, uint32_t index) {
  VkPhysicalDeviceProperties props{};
  vkGetPhysicalDeviceProperties(pd, &props);
  DeviceInfo info{};
  info.index = index;
  info.name = props.deviceName;
  info.type = typeName(props.deviceType);
  info.apiVersion = props.apiVersion;
  if (props.apiVersion >= VK_API_VERSION_1_2) {
    auto driver = vkStruct<VkPhysicalDeviceDriverProperties>(
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES);
    auto p2 = vkStruct<VkPhysicalDeviceProperties2>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2);
    p2.pNext = &driver;
    vkGetPhysicalDeviceProperties2(pd, &p2);
    info.driver = std::string(driver.driverName) + " " + driver.driverInfo;
  }
  info.rayQuery = hasDeviceExtension(pd, VK_KHR_RAY_QUERY_EXTENSION_NAME);
  info.rayTracingPipeline = hasDeviceExtension(pd, VK_KHR_RAY_TRACING_PIPELINE_EXTENSION_NAME);
  return info;
}

std::vector<VkPhysicalDevice> physicalDevices(VkInstance instance) {
  uint32_t n = 0;
  vkEnumeratePhysicalDevices(instance, &n, nullptr);
  std::vector<VkPhysicalDevice> out(n);
  vkEnumeratePhysicalDevices(instance, &n, out.data());
  out.resize(n);
  return out;
}

int computeQueueFamily(VkPhysicalDevice pd) {
  uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(pd, &n, families.data());
  int best = -1;
  for (uint32_t i = 0; i < n; ++i) {
    if (!(families[i].queueFlags & VK_QUEUE_COMPUTE_BIT)) continue;
    // Prefer a family with timestamps; among those the first (usually graphics + compute).
    if (best < 0 || (families[i].timestampValidBits > 0 && families[best].timestampValidBits == 0))
      best = int(i);
  }
  return best;
}

}  // namespace

std::string missingRayQueryFeature(VkPhysicalDevice pd) {
  for (const char* e :
       {VK_KHR_ACCELERATION_STRUCTURE_EXTENSION_NAME, VK_KHR_RAY_QUERY_EXTENSION_NAME,
        VK_KHR_DEFERRED_HOST_OPERATIONS_EXTENSION_NAME})
    if (!hasDeviceExtension(pd, e)) return std::string("extension ") + e;
  auto as = vkStruct<VkPhysicalDeviceAccelerationStructureFeaturesKHR>(
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_ACCELERATION_STRUCTURE_FEATURES_KHR);
  auto rq = vkStruct<VkPhysicalDeviceRayQueryFeaturesKHR>(
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_RAY_QUERY_FEATURES_KHR);
  auto v12 = vkStruct<VkPhysicalDeviceVulkan12Features>(
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES);
  auto f2 = vkStruct<VkPhysicalDeviceFeatures2>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2);
  f2.pNext = &as;
  as.pNext = &rq;
  rq.pNext = &v12;
  vkGetPhysicalDeviceFeatures2(pd, &f2);
  if (!as.accelerationStructure) return "feature accelerationStructure";
  if (!rq.rayQuery) return "feature rayQuery";
  if (!v12.bufferDeviceAddress) return "feature bufferDeviceAddress";
  return "";
}

std::string missingRayTracingPipelineFeature(VkPhysicalDevice pd) {
  for (const char* e :
       {VK_KHR_ACCELERATION_STRUCTURE_EXTENSION_NAME, VK_KHR_RAY_TRACING_PIPELINE_EXTENSION_NAME,
        VK_KHR_DEFERRED_HOST_OPERATIONS_EXTENSION_NAME})
    if (!hasDeviceExtension(pd, e)) return std::string("extension ") + e;
  auto as = vkStruct<VkPhysicalDeviceAccelerationStructureFeaturesKHR>(
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_ACCELERATION_STRUCTURE_FEATURES_KHR);
  auto rt = vkStruct<VkPhysicalDeviceRayTracingPipelineFeaturesKHR>(
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_RAY_TRACING_PIPELINE_FEATURES_KHR);
  auto v12 = vkStruct<VkPhysicalDeviceVulkan12Features>(
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES);
  auto f2 = vkStruct<VkPhysicalDeviceFeatures2>(VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2);
  f2.pNext = &as;
  as.pNext = &rt;
  rt.pNext = &v12;
  vkGetPhysicalDeviceFeatures2(pd, &f2);
  if (!as.accelerationStructure) return "feature accelerationStructure";
  if (!rt.rayTracingPipeline) return "feature rayTracingPipeline";
  if (!v12.bufferDeviceAddress) return "feature bufferDeviceAddress";
  return "";
}

std::string missingRequirement(VkPhysicalDevice pd) {
  VkPhysicalDeviceProperties props{};
  vkGetPhysicalDeviceProperties(pd, &props);
  char buf[200];
  if (props.apiVersion < VK_API_VERSION_1_2) {
    std::snprintf(buf, sizeof buf, "Vulkan 1.2 (the device has %u.%u)",
                  VK_API_VERSION_MAJOR(props.apiVersion), VK_API_VERSION_MINOR(props.apiVersion));
    return buf;
  }
  if (computeQueueFamily(pd) < 0) return "a compute queue";
  VkPhysicalDeviceFeatures f{};
  vkGetPhysicalDeviceFeatures(pd, &f);
  if (!f.shaderStorageImageExtendedFormats)
    return "feature shaderStorageImageExtendedFormats (r8i / r16i storage images)";
  const VkPhysicalDeviceLimits& l = props.limits;
  struct LimitCheck {
    const char* name;
    uint64_t have, need;
  };
  const LimitCheck checks[] = {
      {"maxComputeWorkGroupInvocations", l.maxComputeWorkGroupInvocations, BL_SCAN_THREADS},
      {"maxComputeWorkGroupSize[0]", l.maxComputeWorkGroupSize[0], BL_SCAN_THREADS},
      {"maxComputeWorkGroupSize[1]", l.maxComputeWorkGroupSize[1], BL_BRICK_SAMPLES},
      {"maxComputeWorkGroupCount[0]", l.maxComputeWorkGroupCount[0], BL_DISPATCH_WIDTH},
      {"maxComputeSharedMemorySize", l.maxComputeSharedMemorySize, BL_SCAN_THREADS * 4},
      {"maxPushConstantsSize", l.maxPushConstantsSize, sizeof(glsl::PassConstants)},
      {"maxPerStageDescriptorStorageBuffers", l.maxPerStageDescriptorStorageBuffers, 10},
      {"maxImageDimension3D", l.maxImageDimension3D, BL_BRICK_SAMPLES},
  };
  for (const LimitCheck& c : checks)
    if (c.have < c.need) {
      std::snprintf(buf, sizeof buf, "limit %s >= %llu (the device has %llu)", c.name,
                    (unsigned long long)c.need, (unsigned long long)c.have);
      return buf;
    }
  struct FormatCheck {
    VkFormat format;
    VkFormatFeatureFlags features;
    const char* what;
  };
  const FormatCheck formats[] = {
      {VK_FORMAT_R8_SINT, VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT, "R8_SINT storage images"},
      {VK_FORMAT_R16_SINT, VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT, "R16_SINT storage images"},
      {VK_FORMAT_R8_SNORM, VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT,
       "R8_SNORM sampled images"},
      {VK_FORMAT_R16_SNORM,
       VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT,
       "R16_SNORM sampled images"},
  };
  for (const FormatCheck& c : formats) {
    VkFormatProperties fp{};
    vkGetPhysicalDeviceFormatProperties(pd, c.format, &fp);
    if ((fp.optimalTilingFeatures & c.features) != c.features)
      return std::string("format support for ") + c.what;
  }
  return "";
}

// The device index to use: `requested` if it is usable, else (requested < 0) the best usable.
static Result<int> chooseDevice(const std::vector<VkPhysicalDevice>& pds, int requested) {
  if (pds.empty())
    return Error{"no Vulkan device found (install mesa-vulkan-drivers for lavapipe)"};
  if (requested >= 0) {
    if (requested >= int(pds.size()))
      return Error{"--device " + std::to_string(requested) + ": there " +
                   (pds.size() == 1 ? "is only " : "are only ") +
                   plural(pds.size(), "Vulkan device") + " (see 'bricklayer devices')"};
    std::string missing = missingRequirement(pds[requested]);
    if (!missing.empty())
      return Error{"Vulkan device " + std::to_string(requested) + " (" +
                   describe(pds[requested], requested).name + ") lacks " + missing};
    return requested;
  }
  std::string firstMissing;
  int bestScore = -1, chosen = -1;
  for (uint32_t i = 0; i < pds.size(); ++i) {
    std::string missing = missingRequirement(pds[i]);
    if (!missing.empty()) {
      if (firstMissing.empty()) firstMissing = describe(pds[i], i).name + " lacks " + missing;
      continue;
    }
    VkPhysicalDeviceProperties p{};
    vkGetPhysicalDeviceProperties(pds[i], &p);
    if (typeScore(p.deviceType) > bestScore) {
      bestScore = typeScore(p.deviceType);
      chosen = int(i);
    }
  }
  if (chosen < 0) return Error{"no usable Vulkan device: " + firstMissing};
  return chosen;
}

Result<std::vector<DeviceInfo>> listDevices() {
  auto inst = createInstance(false);
  if (!inst) return inst.failure();
  std::vector<DeviceInfo> out;
  auto pds = physicalDevices(inst->instance);
  for (uint32_t i = 0; i < pds.size(); ++i) out.push_back(describe(pds[i], i));
  vkDestroyInstance(inst->instance, nullptr);
  if (g_liveInstance) {
    volkLoadInstanceOnly(g_liveInstance);
    if (g_liveDevice) volkLoadDevice(g_liveDevice);
  }
  return out;
}

Result<uint32_t> defaultDeviceIndex() {
  auto inst = createInstance(false);
  if (!inst) return inst.failure();
  auto chosen = chooseDevice(physicalDevices(inst->instance), -1);
  vkDestroyInstance(inst->instance, nullptr);
  if (g_liveInstance) {
    volkLoadInstanceOnly(g_liveInstance);
    if (g_liveDevice) volkLoadDevice(g_liveDevice);
  }
  if (!chosen) return chosen.failure();
  return uint32_t(*chosen);
}

Result<std::unique_ptr<Device>> Device::create(const VulkanOptions& options) {
  auto inst = createInstance(options.validation, options.surfaceInstanceExtensions);
  if (!inst) return inst.failure();
  std::unique_ptr<Device> d(new Device());
  d->m_instance = inst->instance;
  setDebugUtilsEnabled(inst->debugUtils);
  if (inst->debugUtils) {
    VkDebugUtilsMessengerCreateInfoEXT mi = messengerCreateInfo();
    BL_VK_TRY(vkCreateDebugUtilsMessengerEXT(d->m_instance, &mi, nullptr, &d->m_messenger));
  }

  auto pds = physicalDevices(d->m_instance);
  auto choice = chooseDevice(pds, options.deviceIndex);
  if (!choice) return choice.failure();
  const int chosen = *choice;
  d->m_physical = pds[chosen];
  d->m_info = describe(d->m_physical, uint32_t(chosen));
  vkGetPhysicalDeviceMemoryProperties(d->m_physical, &d->m_memory);

  VkPhysicalDeviceProperties props{};
  vkGetPhysicalDeviceProperties(d->m_physical, &props);
  d->m_queueFamily = uint32_t(computeQueueFamily(d->m_physical));
  {
    uint32_t n = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(d->m_physical, &n, nullptr);
    std::vector<VkQueueFamilyProperties> families(n);
    vkGetPhysicalDeviceQueueFamilyProperties(d->m_physical, &n, families.data());
    d->m_limits.timestampValidBits = families[d->m_queueFamily].timestampValidBits;
  }
  d->m_limits.maxImageDimension3D = props.limits.maxImageDimension3D;
  d->m_limits.maxStorageBufferRange = props.limits.maxStorageBufferRange;
  d->m_limits.minStorageBufferOffsetAlignment = props.limits.minStorageBufferOffsetAlignment;
  d->m_limits.timestampPeriodNs = d->m_limits.timestampValidBits ? props.limits.timestampPeriod : 0;

  float priority = 1.0f;
  auto qi = vkStruct<VkDeviceQueueCreateInfo>(VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO);
  qi.queueFamilyIndex = d->m_queueFamily;
  qi.queueCount = 1;
  qi.pQueuePriorities = &priority;
  VkPhysicalDeviceFeatures features{};
  features.shaderStorageImageExtendedFormats = VK_TRUE;
  auto ci = vkStruct<VkDeviceCreateInfo>(VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO);
  // Ray queries and/or the ray-tracing pipeline (the render step's two trace paths) are
  // enabled where the device has them; construction never needs them.
  d->m_rayQueryMissing = missingRayQueryFeature(d->m_physical);
  d->m_rayTracingPipelineMissing = missingRayTracingPipelineFeature(d->m_physical);
  std::vector<const char*> rtExtensions;
  auto asOn = vkStruct<VkPhysicalDeviceAccelerationStructureFeaturesKHR>(
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_ACCELERATION_STRUCTURE_FEATURES_KHR);
  auto rqOn = vkStruct<VkPhysicalDeviceRayQueryFeaturesKHR>(
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_RAY_QUERY_FEATURES_KHR);
  auto rtOn = vkStruct<VkPhysicalDeviceRayTracingPipelineFeaturesKHR>(
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_RAY_TRACING_PIPELINE_FEATURES_KHR);
  auto v12On = vkStruct<VkPhysicalDeviceVulkan12Features>(
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES);
  if (d->m_rayQueryMissing.empty() || d->m_rayTracingPipelineMissing.empty()) {
    rtExtensions = {VK_KHR_ACCELERATION_STRUCTURE_EXTENSION_NAME,
                    VK_KHR_DEFERRED_HOST_OPERATIONS_EXTENSION_NAME};
    asOn.accelerationStructure = VK_TRUE;
    v12On.bufferDeviceAddress = VK_TRUE;
    void** tail = &asOn.pNext;
    if (d->m_rayQueryMissing.empty()) {
      rtExtensions.push_back(VK_KHR_RAY_QUERY_EXTENSION_NAME);
      rqOn.rayQuery = VK_TRUE;
      *tail = &rqOn;
      tail = &rqOn.pNext;
    }
    if (d->m_rayTracingPipelineMissing.empty()) {
      rtExtensions.push_back(VK_KHR_RAY_TRACING_PIPELINE_EXTENSION_NAME);
      rtOn.rayTracingPipeline = VK_TRUE;
      *tail = &rtOn;
      tail = &rtOn.pNext;
    }
    *tail = &v12On;
    ci.pNext = &asOn;
    ci.enabledExtensionCount = uint32_t(rtExtensions.size());
    ci.ppEnabledExtensionNames = rtExtensions.data();
  }
  std::vector<const char*> extensions(ci.ppEnabledExtensionNames,
                                      ci.ppEnabledExtensionNames + ci.enabledExtensionCount);
  // A window (the viewer) presents from the compute queue's family: VK_KHR_swapchain too.
  if (options.swapchain) {
    if (!hasDeviceExtension(d->m_physical, VK_KHR_SWAPCHAIN_EXTENSION_NAME))
      return Error{"the Vulkan device " + d->m_info.name + " lacks " +
                   VK_KHR_SWAPCHAIN_EXTENSION_NAME + ", needed to show a window"};
    extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  }
  // How much device memory is free (construction's pools grow up to it), where the device says.
  d->m_memoryBudgetExtension =
      hasDeviceExtension(d->m_physical, VK_EXT_MEMORY_BUDGET_EXTENSION_NAME);
  if (d->m_memoryBudgetExtension) extensions.push_back(VK_EXT_MEMORY_BUDGET_EXTENSION_NAME);
  ci.enabledExtensionCount = uint32_t(extensions.size());
  ci.ppEnabledExtensionNames = extensions.data();
  ci.queueCreateInfoCount = 1;
  ci.pQueueCreateInfos = &qi;
  ci.pEnabledFeatures = &features;
  BL_VK_TRY(vkCreateDevice(d->m_physical, &ci, nullptr, &d->m_device));
  volkLoadDevice(d->m_device);
  g_liveInstance = d->m_instance;
  g_liveDevice = d->m_device;
  vkGetDeviceQueue(d->m_device, d->m_queueFamily, 0, &d->m_queue);
  d->name(VK_OBJECT_TYPE_DEVICE, d->m_device, "bricklayer device");
  d->name(VK_OBJECT_TYPE_QUEUE, d->m_queue, "compute queue");
  // (The instance and physical device are not device children; lavapipe crashes naming them.)
  return d;
}

MemoryBudget Device::memoryBudget() const {
  MemoryBudget m;
  // The heap of the first device-local memory type: where MemoryKind::DeviceLocal buffers go.
  for (uint32_t i = 0; i < m_memory.memoryTypeCount; ++i)
    if (m_memory.memoryTypes[i].propertyFlags & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT) {
      m.heap = m_memory.memoryTypes[i].heapIndex;
      break;
    }
  m.heapSize = m_memory.memoryHeaps[m.heap].size;
  m.budget = m.heapSize;
  if (m_memoryBudgetExtension) {
    auto budget = vkStruct<VkPhysicalDeviceMemoryBudgetPropertiesEXT>(
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MEMORY_BUDGET_PROPERTIES_EXT);
    auto props = vkStruct<VkPhysicalDeviceMemoryProperties2>(
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MEMORY_PROPERTIES_2);
    props.pNext = &budget;
    vkGetPhysicalDeviceMemoryProperties2(m_physical, &props);
    m.budget = budget.heapBudget[m.heap];
    m.usage = budget.heapUsage[m.heap];
    m.fromExtension = true;
  }
  return m;
}

std::string MemoryBudget::describe() const {
  char buf[200];
  if (fromExtension)
    std::snprintf(buf, sizeof buf, "heap %u: budget %.2f GB, %.2f GB in use (VK_EXT_memory_budget)",
                  heap, double(budget) / 1e9, double(usage) / 1e9);
  else
    std::snprintf(buf, sizeof buf,
                  "heap %u: %.2f GB in all (no VK_EXT_memory_budget: its size, not what is free)",
                  heap, double(heapSize) / 1e9);
  return buf;
}

Device::~Device() {
  if (g_liveInstance == m_instance) g_liveInstance = VK_NULL_HANDLE;
  if (g_liveDevice == m_device) g_liveDevice = VK_NULL_HANDLE;
  if (m_device) {
    vkDeviceWaitIdle(m_device);
    vkDestroyDevice(m_device, nullptr);
  }
  if (m_messenger) vkDestroyDebugUtilsMessengerEXT(m_instance, m_messenger, nullptr);
  if (m_instance) vkDestroyInstance(m_instance, nullptr);
  if (g_liveInstance) {  // another Device is alive (this one failed half way): point volk back
    volkLoadInstanceOnly(g_liveInstance);
    if (g_liveDevice) volkLoadDevice(g_liveDevice);
  }
}

}  // namespace bl::vk
