// `render --runs` and `bench --render` through the real binary on the Vulkan device (lavapipe
// in CI, where a missing device fails these tests), validation layer on: the timing options
// report what they say, and their misuse is a clear error.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_run.h"
#include "temp_path.h"

using bl::testing_files::tempPath;

using bl::testing_cli::runCli;

namespace {
const std::string kScene = BL_SOURCE_DIR "/scenes/default.json";

}  // namespace

TEST(CliGpuTiming, RenderRunsReportsMinAndMedian) {
  const std::string png = tempPath("runs.png");
  std::filesystem::remove(png);
  auto r = runCli("render " + kScene +
                      " --backend vulkan --validation --voxel-size 0.03 --width 96 "
                      "--height 64 --runs 3 --json --out " +
                      png,
                  true);
  ASSERT_EQ(r.code, 0) << r.output;
  auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["runs"], 3);
  EXPECT_GT(j["trace_ms_min"].get<double>(), 0);
  EXPECT_LE(j["trace_ms_min"].get<double>(), j["trace_ms"].get<double>());
  EXPECT_GT(j["as_build_ms_min"].get<double>(), 0);
  EXPECT_LE(j["as_build_ms_min"].get<double>(), j["as_build_ms"].get<double>());
  EXPECT_GT(j["hit_pixels"].get<uint64_t>(), 0u);
  EXPECT_TRUE(std::filesystem::exists(png));
}

TEST(CliGpuTiming, BenchRendersEveryVoxelSize) {
  const std::string prefix = tempPath("bench_");
  std::filesystem::remove(prefix + "0.04.png");
  std::filesystem::remove(prefix + "0.03.png");
  auto r = runCli("bench " + kScene +
                      " --backend vulkan --validation --voxel-sizes 0.04,0.03 "
                      "--runs 2 --no-uncull --render 96x64 --no-shadows --render-out " +
                      prefix + " --json",
                  true);
  ASSERT_EQ(r.code, 0) << r.output;
  auto j = nlohmann::json::parse(r.output);
  ASSERT_EQ(j["render"].size(), 2u) << r.output;
  for (size_t i = 0; i < 2; ++i) {
    const auto& e = j["render"][i];
    EXPECT_EQ(e["bricks"], j["results"][i]["bricks"]);
    EXPECT_EQ(e["width"], 96);
    EXPECT_EQ(e["height"], 64);
    EXPECT_EQ(e["shadows"], false);
    EXPECT_GT(e["trace_ms_min"].get<double>(), 0);
    EXPECT_LE(e["trace_ms_min"].get<double>(), e["trace_ms_median"].get<double>());
    EXPECT_LE(e["as_build_ms_min"].get<double>(), e["as_build_ms_median"].get<double>());
  }
  // Finer voxels, more bricks.
  EXPECT_LT(j["render"][0]["bricks"].get<uint64_t>(), j["render"][1]["bricks"].get<uint64_t>());
  EXPECT_TRUE(std::filesystem::exists(prefix + "0.04.png"));
  EXPECT_TRUE(std::filesystem::exists(prefix + "0.03.png"));
}

// Each --trace path says which it took and what it built: the compute path a cell table and no
// acceleration structure, the ray-query path the reverse; the same hits on this scene; auto on
// lavapipe (a CPU device) is compute; an unknown path is exit 2.
TEST(CliGpuTiming, TracePathsReportWhatTheyBuilt) {
  nlohmann::json by[3];
  const char* paths[3] = {"compute", "rayquery", "auto"};
  for (int i = 0; i < 3; ++i) {
    auto r = runCli("render " + kScene + " --backend vulkan --validation --voxel-size 0.03 " +
                        "--width 96 --height 64 --json --trace " + paths[i] + " --out " +
                        tempPath(std::string("trace_") + paths[i] + ".png"),
                    true);
    ASSERT_EQ(r.code, 0) << r.output;
    by[i] = nlohmann::json::parse(r.output);
  }
  EXPECT_EQ(by[0]["trace_path"], "compute");
  EXPECT_GT(by[0]["cell_bytes"].get<uint64_t>(), 0u);
  EXPECT_EQ(by[0]["blas_bytes"].get<uint64_t>(), 0u);
  EXPECT_EQ(by[1]["trace_path"], "rayquery");
  EXPECT_EQ(by[1]["cell_bytes"].get<uint64_t>(), 0u);
  EXPECT_GT(by[1]["blas_bytes"].get<uint64_t>(), 0u);
  EXPECT_EQ(by[0]["hit_pixels"], by[1]["hit_pixels"]);
  if (by[2]["device"].get<std::string>().find("llvmpipe") != std::string::npos) {
    EXPECT_EQ(by[2]["trace_path"], "compute") << "auto on lavapipe";
  }
  auto bad =
      runCli("render " + kScene + " --backend vulkan --trace bvh --out " + tempPath("bad.png"));
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("unknown trace path 'bvh' (expected rayquery, pipeline, compute or "
                            "auto)"),
            std::string::npos)
      << bad.output;
}

TEST(CliGpuTiming, NoVulkanDriverIsAClearError) {
  ::setenv("VK_DRIVER_FILES", "/nonexistent/icd.json", 1);
  auto r = runCli("render " + kScene + " --backend vulkan --out " + tempPath("none.png"));
  ::unsetenv("VK_DRIVER_FILES");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("bricklayer render: no Vulkan driver found"), std::string::npos)
      << r.output;
}

TEST(CliGpuTiming, MisuseIsAClearError) {
  auto a = runCli("render " + kScene + " --backend cpu --runs 2 --out " + tempPath("x.png"));
  EXPECT_EQ(a.code, 2);
  EXPECT_NE(a.output.find("--runs times the GPU render step"), std::string::npos) << a.output;
  auto b = runCli("bench " + kScene + " --backend vulkan --render 12by4");
  EXPECT_EQ(b.code, 2);
  EXPECT_NE(b.output.find("--render: '12by4' is not WxH"), std::string::npos) << b.output;
  auto c = runCli("bench " + kScene + " --backend cpu --render 64x64");
  EXPECT_EQ(c.code, 2);
  EXPECT_NE(c.output.find("use --backend vulkan"), std::string::npos) << c.output;
  auto d = runCli("bench " + kScene + " --render-out /tmp/x_");
  EXPECT_EQ(d.code, 2);
  EXPECT_NE(d.output.find("--render-out needs --render WxH"), std::string::npos) << d.output;
  auto e = runCli("bench " + kScene + " --no-shadows");
  EXPECT_EQ(e.code, 2);
  EXPECT_NE(e.output.find("--no-shadows needs --render WxH"), std::string::npos) << e.output;
}
