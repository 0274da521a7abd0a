// debug.h — VK_EXT_debug_utils in one place: object names, command-buffer labels, and the
// validation-layer messenger that prints and counts errors (validationErrorCount()).
#pragma once
#include <cstdint>

#include "vk_common.h"

namespace bl::vk {

// True once the instance enabled VK_EXT_debug_utils; names and labels are no-ops otherwise.
bool debugUtilsEnabled();
void setDebugUtilsEnabled(bool on);

void setObjectName(VkDevice device, VkObjectType type, uint64_t handle, const char* name);
template <class T>
void setName(VkDevice device, VkObjectType type, T handle, const std::string& name) {
  setObjectName(device, type, reinterpret_cast<uint64_t>(handle), name.c_str());
}

void beginLabel(VkCommandBuffer cmd, const char* label);
void endLabel(VkCommandBuffer cmd);

// The messenger: warnings and errors are printed to stderr; errors are counted.
VkDebugUtilsMessengerCreateInfoEXT messengerCreateInfo();
void countValidationError();

}  // namespace bl::vk
