// `build`, `bench` and `--gpu-memory` through the real binary on the Vulkan device (lavapipe in
// CI, where a missing device fails these tests), validation layer on: build reads the atlas back
// and says how fast, its .brk is still the CPU reference's byte for byte; bench reads back only
// the leaf bricks and reports throughput and memory per resource; a build larger than the
// device memory it may use is one clear line and exit 2.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_run.h"
#include "temp_path.h"

using bl::testing_files::tempPath;

using bl::testing_cli::runCli;

namespace {
const std::string kScene = BL_SOURCE_DIR "/scenes/default.json";

std::string fileBytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

uint64_t sum(const nlohmann::json& bytes) {
  uint64_t t = 0;
  for (const auto& [name, b] : bytes.items()) t += b.get<uint64_t>();
  return t;
}

void expectNear(double a, double b, const std::string& what) {
  EXPECT_LE(std::fabs(a - b), 1e-9 * std::max(std::fabs(a), std::fabs(b))) << what;
}
}  // namespace

TEST(CliReadback, BuildReportsTheAtlasReadback) {
  auto r =
      runCli("build " + kScene + " --backend vulkan --validation --voxel-size 0.03 --json", true);
  ASSERT_EQ(r.code, 0) << r.output;
  auto j = nlohmann::json::parse(r.output);
  const uint64_t bricks = j["bricks"];
  ASSERT_GT(bricks, 0u);
  // 8-bit distances and RGBA8 colours.
  const uint64_t read = bricks * 512 * (1 + 4);
  EXPECT_EQ(j["readback_bytes"].get<uint64_t>(), read);
  const double ms = j["readback_ms"];
  EXPECT_GT(ms, 0);
  expectNear(j["readback_gb_per_s"].get<double>(), double(read) / (ms * 1e6), "GB/s");
  EXPECT_TRUE(j["leaf_readback_ms"].is_null()) << "read in the atlas's submission";
  EXPECT_FALSE(j["timings_ms"].contains("readback")) << "not a GPU pass";
  EXPECT_EQ(j["memory_used_bytes"]["atlas"].get<uint64_t>(), bricks * 512);
  EXPECT_LE(j["memory_used_bytes"]["atlas"], j["memory_bytes"]["atlas"]);

  auto text = runCli("build " + kScene + " --backend vulkan --validation --voxel-size 0.03");
  ASSERT_EQ(text.code, 0) << text.output;
  EXPECT_NE(text.output.find("  readback: atlas "), std::string::npos) << text.output;
  EXPECT_NE(text.output.find(" GB/s)"), std::string::npos) << text.output;
  EXPECT_EQ(text.output.find("vulkan error"), std::string::npos) << text.output;

  // The CPU reference reads nothing back: the same keys, null.
  auto cpu = runCli("build " + kScene + " --backend cpu --voxel-size 0.03 --json", true);
  ASSERT_EQ(cpu.code, 0) << cpu.output;
  auto c = nlohmann::json::parse(cpu.output);
  EXPECT_EQ(c["bricks"], bricks);
  EXPECT_TRUE(c["readback_ms"].is_null());
  EXPECT_TRUE(c["leaf_readback_ms"].is_null());
}

TEST(CliReadback, GpuBrkIsByteIdenticalToCpu) {
  const std::string gpu = tempPath("gpu.brk"), cpu = tempPath("cpu.brk");
  std::filesystem::remove(gpu);
  std::filesystem::remove(cpu);
  auto g = runCli("build " + kScene + " --backend vulkan --validation --quiet --out " + gpu);
  ASSERT_EQ(g.code, 0) << g.output;
  EXPECT_EQ(g.output.find("vulkan error"), std::string::npos) << g.output;
  auto c = runCli("build " + kScene + " --backend cpu --quiet --out " + cpu);
  ASSERT_EQ(c.code, 0) << c.output;
  const std::string a = fileBytes(gpu), b = fileBytes(cpu);
  EXPECT_GT(a.size(), 4505u * 512) << "the default scene has 4,505 bricks";
  EXPECT_TRUE(a == b) << "the GPU's .brk differs from the CPU reference's";
}

TEST(CliBench, JsonHasThroughputMemoryAndNoReadback) {
  auto r = runCli(
      "bench " + kScene + " --backend vulkan --validation --voxel-sizes 0.04 --runs 2 --json",
      true);
  ASSERT_EQ(r.code, 0) << r.output;
  auto j = nlohmann::json::parse(r.output);
  ASSERT_EQ(j["results"].size(), 2u) << r.output;  // culled and not
  for (const auto& e : j["results"]) {
    SCOPED_TRACE(e["culled"].get<bool>() ? "culled" : "not culled");
    const uint64_t bricks = e["bricks"];
    ASSERT_GT(bricks, 0u);
    // Throughput: edit evaluations = the leaf lists' total x 512, over evaluate_bricks' time.
    const uint64_t evaluations = e["edit_evaluations"];
    const double listTotal = e["edits_per_brick"].get<double>() * double(bricks);
    EXPECT_EQ(evaluations, uint64_t(std::llround(listTotal)) * 512);
    if (!e["culled"].get<bool>()) {
      EXPECT_EQ(evaluations, 13u * bricks * 512);  // 13 edits
    }
    for (const char* which : {"median", "best"}) {
      const bool best = which == std::string("best");
      const double ms = e[best ? "eval_ms_min" : "eval_ms_median"];
      const auto& rate = e[std::string("eval_rate_") + which];
      ASSERT_GT(ms, 0);
      expectNear(rate["per_s"].get<double>(), double(evaluations) / (ms * 1e-3), "per_s");
      expectNear(rate["t_per_s"].get<double>(), rate["per_s"].get<double>() / 1e12, "T/s");
      expectNear(rate["g_per_s"].get<double>(), rate["per_s"].get<double>() / 1e9, "G/s");
    }
    EXPECT_GE(e["eval_rate_best"]["per_s"].get<double>(),
              e["eval_rate_median"]["per_s"].get<double>());
    // Total = build + eval of each run.
    EXPECT_LE(e["total_ms_min"].get<double>(), e["total_ms_median"].get<double>());
    EXPECT_GE(e["total_ms_min"].get<double>() + 1e-9,
              e["build_ms_min"].get<double>() + e["eval_ms_min"].get<double>());
    // Memory per resource: allocated and holding data.
    const auto& mem = e["memory_bytes"];
    const auto& used = e["memory_used_bytes"];
    for (const char* name : {"atlas", "bricks_even", "bricks_odd", "aabbs", "counters", "edits"}) {
      EXPECT_TRUE(mem.contains(name)) << name;
      EXPECT_TRUE(used.contains(name)) << name;
    }
    EXPECT_EQ(mem.contains("lists_even"), e["culled"].get<bool>()) << "unculled: no list pools";
    EXPECT_EQ(e["memory_total_bytes"].get<uint64_t>(), sum(mem));
    EXPECT_EQ(e["memory_used_total_bytes"].get<uint64_t>(), sum(used));
    EXPECT_EQ(used["atlas"].get<uint64_t>(), bricks * 512);
    EXPECT_EQ(used["aabbs"].get<uint64_t>(), bricks * 24);
    for (const auto& [name, bytes] : used.items())
      EXPECT_LE(bytes.get<uint64_t>(), mem[name].get<uint64_t>()) << name;
    // The atlas stayed on the GPU: only the leaf bricks were read back.
    for (const char* key : {"readback_ms", "readback_bytes", "readback_gb_per_s"})
      EXPECT_FALSE(e.contains(key)) << key;
    EXPECT_GT(e["leaf_readback_ms_median"].get<double>(), 0);
  }

  const std::string jsonOut = tempPath("bench.json");
  std::filesystem::remove(jsonOut);
  auto text =
      runCli("bench " + kScene +
             " --backend vulkan --validation --voxel-sizes 0.04 --runs 1 --json-out " + jsonOut);
  ASSERT_EQ(text.code, 0) << text.output;
  // --json-out: the tables print, and the file holds the --json object.
  auto written = nlohmann::json::parse(fileBytes(jsonOut));
  ASSERT_EQ(written["results"].size(), 2u);
  EXPECT_EQ(written["results"][0]["bricks"], j["results"][0]["bricks"]);
  EXPECT_TRUE(written["results"][0].contains("eval_rate_median"));
  EXPECT_EQ(text.output.find("vulkan error"), std::string::npos) << text.output;
  for (const char* s :
       {"| total ms (cull) |", "| eval rate T/s (G/s), cull |", "Memory of the culled build",
        "| voxel | bricks | atlas | bricks | lists |"})
    EXPECT_NE(text.output.find(s), std::string::npos) << s << "\n" << text.output;
}

TEST(CliGpuMemory, TooLittleIsOneClearLine) {
  for (const std::string& cmd : {"build " + kScene + " --backend vulkan --validation",
                                 "bench " + kScene + " --backend vulkan --validation --runs 1"}) {
    auto r = runCli(cmd + " --gpu-memory 1000000");
    EXPECT_EQ(r.code, 2) << r.output;
    ASSERT_FALSE(r.output.empty());
    EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "one line:\n" << r.output;
    for (const char* s : {"voxel_size 0.012 needs at least", "of GPU memory",
                          "more than the 1.00 MB (1000000 bytes) available (--gpu-memory;",
                          "a voxel size of at least", "or fewer edits should fit"})
      EXPECT_NE(r.output.find(s), std::string::npos) << s << "\n" << r.output;
  }
  auto zero = runCli("build " + kScene + " --backend vulkan --gpu-memory 0");
  EXPECT_EQ(zero.code, 2);
  EXPECT_NE(zero.output.find("--gpu-memory must be > 0"), std::string::npos) << zero.output;
}

// Less memory than the pools' first guess but more than the build needs: the pools shrink to
// fit and grow only as far as the limit, and the atlas is still the CPU reference's.
TEST(CliGpuMemory, GrowthStaysWithinTheLimit) {
  auto free = runCli("build " + kScene + " --backend vulkan --validation --json", true);
  ASSERT_EQ(free.code, 0) << free.output;
  auto f = nlohmann::json::parse(free.output);
  const uint64_t allocated = sum(f["memory_bytes"]), used = sum(f["memory_used_bytes"]);
  const uint64_t limit = used + (allocated - used) / 4;  // well below what it allocated
  ASSERT_LT(limit, allocated);
  const std::string gpu = tempPath("limited.brk"), cpu = tempPath("limited_cpu.brk");
  auto r = runCli("build " + kScene + " --backend vulkan --validation --json --gpu-memory " +
                      std::to_string(limit) + " --out " + gpu,
                  true);
  ASSERT_EQ(r.code, 0) << r.output;
  auto j = nlohmann::json::parse(r.output);
  EXPECT_LE(sum(j["memory_bytes"]), limit);
  EXPECT_EQ(j["levels"], f["levels"]);
  auto c = runCli("build " + kScene + " --backend cpu --quiet --out " + cpu);
  ASSERT_EQ(c.code, 0) << c.output;
  EXPECT_TRUE(fileBytes(gpu) == fileBytes(cpu));
}

// Without --brick-budget a GPU build grows up to the device's memory; a budget that is given is
// still the CPU reference's error, word for word.
TEST(CliGpuMemory, GivenBudgetIsStillTheCpuError) {
  auto g = runCli("build " + kScene + " --backend vulkan --validation --brick-budget 100");
  auto c = runCli("build " + kScene + " --backend cpu --brick-budget 100");
  EXPECT_EQ(g.code, 2) << g.output;
  EXPECT_EQ(c.code, 2) << c.output;
  EXPECT_EQ(g.output, c.output);
  EXPECT_NE(g.output.find("more than the budget of 100 (raise --brick-budget"), std::string::npos)
      << g.output;
}
