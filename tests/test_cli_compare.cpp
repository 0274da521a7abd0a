// `bricklayer compare` through the real binary: the Vulkan backend (lavapipe in CI, validation
// layer on; a missing device fails the test) against the CPU reference, bit for bit, and the
// errors for backends this build does not have (d3d12 on Linux) or that do not exist.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_run.h"
#include "core/atlas_diff.h"
#include "core/atlas_file.h"

using bl::testing_cli::lineCount;
using bl::testing_cli::runCli;

namespace {
const std::string kScene = BL_SOURCE_DIR "/scenes/default.json";

std::string tempDir() {
  std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "bl_cli_compare";
  std::filesystem::create_directories(dir);
  return dir.string();
}
}  // namespace

TEST(CliCompare, VulkanAndCpuAreIdentical) {
  auto r = runCli("compare " + kScene + " --backends vulkan,cpu --validation --voxel-size 0.02");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("vulkan vs cpu: identical"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("result: identical"), std::string::npos) << r.output;
}

TEST(CliCompare, JsonListsEveryPairAndWritesAtlases) {
  const std::string dir = tempDir();
  std::filesystem::remove(dir + "/cpu.brk");
  std::filesystem::remove(dir + "/vulkan.brk");
  auto r = runCli("compare " + kScene +
                      " --backends cpu,vulkan --validation --voxel-size 0.05 --bits 16 --json "
                      "--out-dir " +
                      dir,
                  true);
  ASSERT_EQ(r.code, 0) << r.output;
  auto j = nlohmann::json::parse(r.output);
  EXPECT_TRUE(j["identical"].get<bool>());
  ASSERT_EQ(j["backends"].size(), 2u);
  EXPECT_EQ(j["backends"][0]["name"], "cpu");
  EXPECT_EQ(j["backends"][1]["name"], "vulkan");
  EXPECT_EQ(j["backends"][1]["validation_errors"], 0);
  EXPECT_GT(j["backends"][0]["bricks"].get<uint64_t>(), 0u);
  EXPECT_EQ(j["backends"][0]["bricks"], j["backends"][1]["bricks"]);
  ASSERT_EQ(j["pairs"].size(), 1u);
  EXPECT_EQ(j["pairs"][0]["a"], "cpu");
  EXPECT_EQ(j["pairs"][0]["b"], "vulkan");
  EXPECT_TRUE(j["pairs"][0]["identical"].get<bool>());

  // The written atlases are the ones compared: diff agrees, and they are 16-bit.
  auto a = bl::readAtlas(dir + "/cpu.brk");
  auto b = bl::readAtlas(dir + "/vulkan.brk");
  ASSERT_TRUE(a.ok()) << a.error();
  ASSERT_TRUE(b.ok()) << b.error();
  EXPECT_EQ(a->quantBits, 16u);
  EXPECT_TRUE(bl::diffAtlases(*a, *b).identical());
}

TEST(CliD3d12, WithoutD3d12InTheBuildEveryCommandSaysSoInOneLine) {
  auto r = runCli("build " + kScene + " --device warp --voxel-size 0.05");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(lineCount(r.output), 1u) << r.output;
  EXPECT_NE(r.output.find("no D3D12 backend"), std::string::npos) << r.output;
  auto d3d12 = runCli("build " + kScene + " --backend d3d12");
  EXPECT_EQ(d3d12.code, 2) << d3d12.output;
  EXPECT_EQ(lineCount(d3d12.output), 1u) << d3d12.output;
  EXPECT_NE(d3d12.output.find("this build has no D3D12 backend"), std::string::npos)
      << d3d12.output;
  auto render = runCli("render " + kScene + " --backend d3d12 --out " + tempDir() + "/x.png");
  EXPECT_EQ(render.code, 2) << render.output;
  EXPECT_NE(render.output.find("this build has no D3D12 backend"), std::string::npos)
      << render.output;
  auto view = runCli("view " + kScene + " --backend d3d12 --frames 1");
  EXPECT_EQ(view.code, 2) << view.output;
  EXPECT_EQ(lineCount(view.output), 1u) << view.output;
  EXPECT_NE(view.output.find("this build has no D3D12 backend"), std::string::npos) << view.output;
}

TEST(CliCompare, BackendNotInThisBuildIsAOneLineError) {
  auto r = runCli("compare " + kScene + " --backends vulkan,d3d12");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_EQ(lineCount(r.output), 1u) << r.output;
  EXPECT_NE(r.output.find("this build has no D3D12 backend"), std::string::npos) << r.output;
}

TEST(CliCompare, BadBackendListsAreUsageErrors) {
  for (const char* list : {"cpu", "cpu,cpu", "cpu,metal", "cpu,"}) {
    auto r = runCli("compare " + kScene + " --backends " + list);
    EXPECT_EQ(r.code, 2) << list << ": " << r.output;
    EXPECT_EQ(lineCount(r.output), 1u) << list << ": " << r.output;
  }
  auto missing = runCli("compare " + kScene);
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.output.find("--backends"), std::string::npos) << missing.output;
  auto single = runCli("compare " + kScene + " --backend vulkan --backends vulkan,cpu");
  EXPECT_EQ(single.code, 2) << single.output;
  auto warp = runCli("compare " + kScene + " --backends vulkan,cpu --device warp");
  EXPECT_EQ(warp.code, 2) << warp.output;
  EXPECT_NE(warp.output.find("d3d12 is not in --backends"), std::string::npos) << warp.output;
  auto warpD3d12 = runCli("compare " + kScene + " --backends d3d12,cpu --device warp");
  EXPECT_EQ(warpD3d12.code, 2) << warpD3d12.output;
  EXPECT_NE(warpD3d12.output.find("this build has no D3D12 backend"), std::string::npos)
      << warpD3d12.output;
}
