// vk_common.h — what every file of the Vulkan backend includes: volk (function pointers are
// loaded at run time, no link-time dependency on libvulkan), result-to-error helpers.
#pragma once
#include <volk.h>

#include <string>

#include "core/check.h"
#include "core/gpu_fault.h"
#include "core/result.h"

namespace bl::vk {

const char* resultName(VkResult r);

// "vkCreateDevice failed: VK_ERROR_OUT_OF_DEVICE_MEMORY"
// A zeroed Vulkan info struct with its sType set.
template <class T>
T vkStruct(VkStructureType type) {
  T s{};
  s.sType = type;
  return s;
}

// VK_ERROR_DEVICE_LOST, from any call: the one-line GPU fault of core/gpu_fault.h (exit 3).
inline Error vkError(const char* call, VkResult r) {
  if (r == VK_ERROR_DEVICE_LOST) return vulkanDeviceLostError(call);
  return Error{std::string(call) + " failed: " + resultName(r)};
}

}  // namespace bl::vk

// Environment errors (out of memory, device lost): return them as a value from a function
// returning Result<...> or Status.
#define BL_VK_TRY(call)                                       \
  do {                                                        \
    VkResult bl_vk_r_ = (call);                               \
    if (bl_vk_r_ != VK_SUCCESS) return ::bl::vk::vkError(#call, bl_vk_r_); \
  } while (0)

// Calls that fail only on programmer error (or a lost device we cannot recover from).
#define BL_VK_CHECK(call)                                                                  \
  do {                                                                                     \
    VkResult bl_vk_r_ = (call);                                                            \
    if (bl_vk_r_ != VK_SUCCESS) {                                                          \
      std::fprintf(stderr, "%s:%d: %s failed: %s\n", __FILE__, __LINE__, #call,            \
                   ::bl::vk::resultName(bl_vk_r_));                                        \
      std::abort();                                                                        \
    }                                                                                      \
  } while (0)
