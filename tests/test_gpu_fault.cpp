// A GPU that stops mid-command (issue 13, "GPU faults"): the codes of both APIs map to one line
// that says what happened, its likely cause and what to try, of kind Machine, so exit 3.
// Vulkan's own call site (vk::vkError) is checked in tests/conformance/test_device_lost.cpp,
// and the line reaching the CLI in test_cli_gpu_fault.cpp.
#include <gtest/gtest.h>

#include "app/commands.h"
#include "core/gpu_fault.h"

namespace bl {
namespace {

void expectFaultLine(const Error& e, const std::string& what) {
  EXPECT_EQ(e.kind, ErrorKind::Machine);
  EXPECT_EQ(app::exitCodeOf(e), app::kExitMachine);
  EXPECT_EQ(e.message.find('\n'), std::string::npos) << e.message;
  EXPECT_EQ(e.message.rfind("the GPU stopped during the command (" + what + "): ", 0), 0u)
      << e.message;
  for (const char* hint : {"--voxel-size", "--no-cull", "--backend cpu"})
    EXPECT_NE(e.message.find(hint), std::string::npos) << hint << ": " << e.message;
}

TEST(GpuFault, VulkanDeviceLostIsOneMachineLineNamingTheWatchdog) {
  const Error e = vulkanDeviceLostError("vkQueueSubmit");
  expectFaultLine(e, "VK_ERROR_DEVICE_LOST from vkQueueSubmit");
  EXPECT_NE(e.message.find("watchdog (TDR)"), std::string::npos) << e.message;
}

TEST(GpuFault, D3d12RemovalCodesAreFaultsOthersAreNot) {
  for (uint32_t hr : {kDxgiDeviceRemoved, kDxgiDeviceHung, kDxgiDeviceReset,
                      kDxgiDriverInternalError})
    EXPECT_TRUE(isD3d12DeviceRemoval(hr)) << std::hex << hr;
  for (uint32_t hr : {0u, 0x8007000Eu /* E_OUTOFMEMORY */, 0x80070057u /* E_INVALIDARG */,
                      kDxgiInvalidCall})
    EXPECT_FALSE(isD3d12DeviceRemoval(hr)) << std::hex << hr;
}

TEST(GpuFault, D3d12RemovedReasonSaysWhy) {
  const Error hung = d3d12DeviceRemovedError("ExecuteCommandLists", kDxgiDeviceRemoved,
                                             kDxgiDeviceHung);
  expectFaultLine(hung,
                  "DXGI_ERROR_DEVICE_REMOVED from ExecuteCommandLists, reason "
                  "DXGI_ERROR_DEVICE_HUNG");
  EXPECT_NE(hung.message.find("took too long"), std::string::npos) << hung.message;
  EXPECT_NE(hung.message.find("TDR"), std::string::npos) << hung.message;

  const Error reset = d3d12DeviceRemovedError("Signal", kDxgiDeviceReset, 0);
  expectFaultLine(reset, "DXGI_ERROR_DEVICE_RESET from Signal");
  EXPECT_NE(reset.message.find("was reset"), std::string::npos) << reset.message;

  const Error driver =
      d3d12DeviceRemovedError("ExecuteCommandLists", kDxgiDeviceRemoved, kDxgiDriverInternalError);
  EXPECT_NE(driver.message.find("driver failed"), std::string::npos) << driver.message;

  // An unknown reason is shown as its code.
  const Error other = d3d12DeviceRemovedError("Map", kDxgiDeviceRemoved, 0x80004005u);
  expectFaultLine(other, "DXGI_ERROR_DEVICE_REMOVED from Map, reason 0x80004005");
}

// The kind survives being passed on, with or without context, as backends and commands do.
TEST(GpuFault, KindSurvivesPropagation) {
  Result<int> lost = vulkanDeviceLostError("vkWaitForFences");
  ASSERT_FALSE(lost.ok());
  EXPECT_EQ(lost.errorKind(), ErrorKind::Machine);
  Status passed = lost.failure();
  EXPECT_EQ(passed.errorKind(), ErrorKind::Machine);
  EXPECT_EQ(passed.error(), lost.error());
  const Error withContext = passed.failure("scene.json: ");
  EXPECT_EQ(withContext.kind, ErrorKind::Machine);
  EXPECT_EQ(withContext.message, "scene.json: " + lost.error());
  // Ordinary errors stay the user's (exit 2).
  Status bad = Error{"scene.json: edits[0].shape: unknown shape"};
  EXPECT_EQ(bad.errorKind(), ErrorKind::Input);
  EXPECT_EQ(app::exitCodeOf(bad.failure()), app::kExitInput);
}

}  // namespace
}  // namespace bl
