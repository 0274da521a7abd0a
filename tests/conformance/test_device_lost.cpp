// Every Vulkan call of the backends fails through vk::vkError (BL_VK_TRY): VK_ERROR_DEVICE_LOST
// from any of them is the one-line GPU fault of core/gpu_fault.h (exit 3), other codes are not.
#include <gtest/gtest.h>

#include "backends/vulkan/vk_common.h"

namespace bl {
namespace {

Status failingCall(VkResult r) {
  BL_VK_TRY(r);
  return Ok{};
}

TEST(DeviceLost, VkErrorMapsDeviceLostToTheFaultLine) {
  const Error lost = vk::vkError("vkQueueSubmit", VK_ERROR_DEVICE_LOST);
  EXPECT_EQ(lost.kind, ErrorKind::Machine);
  EXPECT_EQ(lost.message, vulkanDeviceLostError("vkQueueSubmit").message);

  Status viaTry = failingCall(VK_ERROR_DEVICE_LOST);
  ASSERT_FALSE(viaTry.ok());
  EXPECT_EQ(viaTry.errorKind(), ErrorKind::Machine);
  EXPECT_NE(viaTry.error().find("VK_ERROR_DEVICE_LOST from r"), std::string::npos)
      << viaTry.error();

  const Error oom = vk::vkError("vkAllocateMemory", VK_ERROR_OUT_OF_DEVICE_MEMORY);
  EXPECT_EQ(oom.kind, ErrorKind::Input);
  EXPECT_EQ(oom.message, "vkAllocateMemory failed: VK_ERROR_OUT_OF_DEVICE_MEMORY");
}

}  // namespace
}  // namespace bl
