// One JSON schema per command (issue 12): `build`, `render` and `bench --json` print the same
// keys, recursively, on `--backend cpu` and `--backend vulkan` (lavapipe here; a missing device
// fails these tests, as the other CLI tests on Vulkan do); one line unless --pretty; `devices
// --json` parses. The objects whose keys are names (passes, resources) are maps, not schema:
// docs/FORMATS.md, "Command output (--json)".
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "cli_run.h"
#include "temp_path.h"

using bl::testing_files::tempPath;

using bl::testing_cli::lineCount;
using bl::testing_cli::runCli;

namespace {
const std::string kScene = BL_SOURCE_DIR "/scenes/default.json";

// Keys whose value maps a pass or resource name to a figure: which names depends on the backend.
const std::set<std::string> kMaps = {"timings_ms", "memory_bytes", "memory_used_bytes",
                                     "build_timings_ms"};

// Every key path of `j` ("results[].eval_rate_best.per_s"); a map key, an array's elements (all
// of them) and nulls contribute their own path only.
void keyPaths(const nlohmann::json& j, const std::string& at, std::set<std::string>& out) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      const std::string path = at.empty() ? key : at + "." + key;
      out.insert(path);
      if (!kMaps.count(key)) keyPaths(value, path, out);
    }
  } else if (j.is_array()) {
    for (const auto& e : j) keyPaths(e, at + "[]", out);
  }
}

std::set<std::string> keyPaths(const nlohmann::json& j) {
  std::set<std::string> out;
  keyPaths(j, "", out);
  return out;
}

nlohmann::json runJson(const std::string& args) {
  auto r = runCli(args, /*stdoutOnly=*/true);
  EXPECT_EQ(r.code, 0) << args << "\n" << r.output;
  EXPECT_EQ(lineCount(r.output), 1u) << "one line without --pretty: " << r.output;
  return nlohmann::json::parse(r.output, nullptr, /*allow_exceptions=*/false);
}

// The key paths on the CPU and on Vulkan are the same set; both objects say which ran.
void expectSameKeys(const std::string& args) {
  const auto cpu = runJson(args + " --backend cpu");
  const auto gpu = runJson(args + " --backend vulkan");
  ASSERT_TRUE(cpu.is_object() && gpu.is_object()) << args;
  EXPECT_EQ(cpu["backend"], "cpu");
  EXPECT_EQ(gpu["backend"], "vulkan");
  const auto a = keyPaths(cpu), b = keyPaths(gpu);
  for (const auto& k : a) EXPECT_TRUE(b.count(k)) << args << ": only the CPU has " << k;
  for (const auto& k : b) EXPECT_TRUE(a.count(k)) << args << ": only Vulkan has " << k;
  EXPECT_GT(a.size(), 10u);
}
}  // namespace

TEST(CliJsonSchema, BuildHasTheSameKeysOnCpuAndVulkan) {
  expectSameKeys("build " + kScene + " --voxel-size 0.05 --json");
}

// --lod: the same keys again (coarse_bricks, coarse_memory_bytes are null without it), the
// same coarse figures on both backends.
TEST(CliJsonSchema, BuildWithLodHasTheSameKeysAndCoarseFigures) {
  expectSameKeys("build " + kScene + " --voxel-size 0.05 --lod on --json");
  const auto cpu = runJson("build " + kScene + " --voxel-size 0.05 --lod on --json --backend cpu");
  const auto gpu = runJson("build " + kScene + " --voxel-size 0.05 --lod on --json --backend vulkan");
  ASSERT_TRUE(cpu["coarse_bricks"].is_number()) << cpu.dump();
  EXPECT_GT(cpu["coarse_bricks"].get<uint64_t>(), 0u);
  EXPECT_EQ(cpu["coarse_bricks"], gpu["coarse_bricks"]);
  EXPECT_EQ(cpu["coarse_memory_bytes"], gpu["coarse_memory_bytes"]);
  // 512 samples of 1 byte + 4 of colour per coarse brick.
  EXPECT_EQ(cpu["coarse_memory_bytes"].get<uint64_t>(),
            cpu["coarse_bricks"].get<uint64_t>() * 512 * 5);
  const auto off = runJson("build " + kScene + " --voxel-size 0.05 --json --backend cpu");
  EXPECT_TRUE(off["coarse_bricks"].is_null());
  EXPECT_TRUE(off["coarse_memory_bytes"].is_null());
  EXPECT_EQ(off["bricks"], cpu["bricks"]);
  EXPECT_EQ(off["levels"], cpu["levels"]);
}

TEST(CliJsonSchema, RenderHasTheSameKeysOnCpuAndVulkan) {
  expectSameKeys("render " + kScene + " --voxel-size 0.05 --width 48 --height 32 --json --out " +
                 tempPath("schema.png"));
}

TEST(CliJsonSchema, BenchHasTheSameKeysOnCpuAndVulkan) {
  expectSameKeys("bench " + kScene + " --voxel-sizes 0.08 --runs 1 --json");
}

TEST(CliJsonSchema, PrettyIsTheSameObjectIndented) {
  auto line = runCli("build " + kScene + " --backend cpu --voxel-size 0.1 --json", true);
  auto pretty = runCli("build " + kScene + " --backend cpu --voxel-size 0.1 --json --pretty", true);
  ASSERT_EQ(pretty.code, 0) << pretty.output;
  EXPECT_GT(lineCount(pretty.output), 10u);
  auto a = nlohmann::json::parse(line.output), b = nlohmann::json::parse(pretty.output);
  a.erase("timings_ms");  // wall times differ run to run
  b.erase("timings_ms");
  EXPECT_EQ(a, b);
  auto alone = runCli("build " + kScene + " --backend cpu --pretty");
  EXPECT_EQ(alone.code, 2);
  EXPECT_NE(alone.output.find("--pretty formats --json"), std::string::npos) << alone.output;
}

TEST(CliJsonSchema, DevicesJsonParses) {
  const auto j = runJson("devices --json");
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j["vulkan"], true);
  ASSERT_TRUE(j["devices"].is_array());
  ASSERT_FALSE(j["devices"].empty()) << "lavapipe at least";
  int defaults = 0;
  for (const auto& d : j["devices"]) {
    for (const char* key : {"api", "index", "name", "type", "api_version", "driver", "default",
                            "ray_query", "ray_tracing_pipeline"})
      EXPECT_TRUE(d.contains(key)) << key << " in " << d.dump();
    defaults += d["default"].get<bool>();
  }
  EXPECT_EQ(defaults, 1);
  // The text form lists the same devices.
  auto text = runCli("devices", true);
  for (const auto& d : j["devices"])
    EXPECT_NE(text.output.find(d["name"].get<std::string>()), std::string::npos) << text.output;
}
