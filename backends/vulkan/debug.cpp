// debug.cpp — debug names, labels and the validation messenger (see debug.h).
#include "debug.h"

#include <atomic>
#include <cstdio>

#include "vulkan_backend.h"

namespace bl::vk {

namespace {
std::atomic<uint32_t> g_validationErrors{0};
std::atomic<bool> g_debugUtils{false};

VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                         VkDebugUtilsMessageTypeFlagsEXT,
                                         const VkDebugUtilsMessengerCallbackDataEXT* data, void*) {
  const bool error = severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  if (error) countValidationError();
  std::fprintf(stderr, "vulkan %s: %s\n", error ? "error" : "warning",
               data && data->pMessage ? data->pMessage : "(no message)");
  return VK_FALSE;
}
}  // namespace

uint32_t validationErrorCount() { return g_validationErrors.load(); }
void countValidationError() { ++g_validationErrors; }

bool debugUtilsEnabled() { return g_debugUtils.load(); }
void setDebugUtilsEnabled(bool on) { g_debugUtils = on; }

void setObjectName(VkDevice device, VkObjectType type, uint64_t handle, const char* name) {
  if (!debugUtilsEnabled() || !vkSetDebugUtilsObjectNameEXT || handle == 0) return;
  auto info = vkStruct<VkDebugUtilsObjectNameInfoEXT>(VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT);
  info.objectType = type;
  info.objectHandle = handle;
  info.pObjectName = name;
  vkSetDebugUtilsObjectNameEXT(device, &info);
}

void beginLabel(VkCommandBuffer cmd, const char* label) {
  if (!debugUtilsEnabled() || !vkCmdBeginDebugUtilsLabelEXT) return;
  auto l = vkStruct<VkDebugUtilsLabelEXT>(VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT);
  l.pLabelName = label;
  vkCmdBeginDebugUtilsLabelEXT(cmd, &l);
}

void endLabel(VkCommandBuffer cmd) {
  if (!debugUtilsEnabled() || !vkCmdEndDebugUtilsLabelEXT) return;
  vkCmdEndDebugUtilsLabelEXT(cmd);
}

VkDebugUtilsMessengerCreateInfoEXT messengerCreateInfo() {
  auto info = vkStruct<VkDebugUtilsMessengerCreateInfoEXT>(VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT);
  info.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = onMessage;
  return info;
}

const char* resultName(VkResult r) {
  switch (r) {
#define BL_CASE(x) \
  case x:          \
    return #x;
    BL_CASE(VK_SUCCESS)
    BL_CASE(VK_NOT_READY)
    BL_CASE(VK_TIMEOUT)
    BL_CASE(VK_INCOMPLETE)
    BL_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    BL_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    BL_CASE(VK_ERROR_INITIALIZATION_FAILED)
    BL_CASE(VK_ERROR_DEVICE_LOST)
    BL_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    BL_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    BL_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    BL_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    BL_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    BL_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    BL_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    BL_CASE(VK_ERROR_FRAGMENTED_POOL)
    BL_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
#undef BL_CASE
    default:
      return "VK_ERROR_(unknown)";
  }
}

}  // namespace bl::vk
