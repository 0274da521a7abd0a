// A lost device reaches the user as one line and exit 3 (issue 13, "GPU faults"). No CI device
// loses itself, so BL_TEST_DEVICE_LOST=1 makes the Vulkan backend's fence wait report
// VK_ERROR_DEVICE_LOST (backends/vulkan/commands.cpp); the builds run on lavapipe.
#include <gtest/gtest.h>

#include <string>

#include "cli_run.h"

using bl::testing_cli::lineCount;
using bl::testing_cli::runCli;

namespace {
const std::string kScene = BL_SOURCE_DIR "/scenes/default.json";

void expectFault(const std::string& args, const std::string& command) {
  auto r = runCli(args, false, "BL_TEST_DEVICE_LOST=1 ");
  EXPECT_EQ(r.code, 3) << args << "\n" << r.output;
  EXPECT_EQ(lineCount(r.output), 1u) << args << "\n" << r.output;
  EXPECT_EQ(r.output.rfind("bricklayer " + command + ": ", 0), 0u) << r.output;
  for (const char* part : {"the GPU stopped during the command (VK_ERROR_DEVICE_LOST from "
                           "vkWaitForFences): most likely the driver's watchdog (TDR)",
                           "try a larger --voxel-size"})
    EXPECT_NE(r.output.find(part), std::string::npos) << part << "\n" << r.output;
}
}  // namespace

TEST(CliGpuFault, DeviceLostIsOneLineAndExit3) {
  expectFault("build " + kScene + " --backend vulkan --quiet", "build");
  expectFault("build " + kScene + " --backend vulkan --no-cull --json", "build");
  expectFault("render " + kScene + " --backend vulkan --out /dev/null", "render");
  expectFault("mesh " + kScene + " --backend vulkan --quiet --out /tmp/bl_device_lost.ply",
              "mesh");
  expectFault("compare " + kScene + " --backends vulkan,cpu", "compare");
  // Without the variable the same build succeeds.
  auto ok = runCli("build " + kScene + " --backend vulkan --quiet");
  EXPECT_EQ(ok.code, 0) << ok.output;
}
