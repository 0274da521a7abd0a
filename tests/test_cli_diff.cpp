// `bricklayer diff` and `bricklayer info` through the real binary: exit codes and output.
#include <gtest/gtest.h>
#include <sys/wait.h>  // POSIX: CLI tests run on the Linux CI

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_run.h"
#include "core/atlas_file.h"

using namespace bl;

namespace {

using testing_cli::CliRun;
CliRun run(const std::string& args) {
  return testing_cli::runCli(args);
}

// Only stdout (for JSON).
CliRun runStdout(const std::string& args) {
  return testing_cli::runCli(args, true);
}

std::string tempDir() {
  std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "bl_cli_diff_tests";
  std::filesystem::create_directories(dir);
  return dir.string();
}

BrickAtlas smallAtlas() {
  BrickAtlas a;
  a.voxelSize = 0.5;
  a.origin = {-4, -4, -4};
  a.leafLevel = 2;
  a.band = 1.0f;
  a.quantBits = 8;
  a.coords = {{0, 0, 0}, {1, 0, 0}, {1, 2, 3}};
  a.samples.assign(3 * 512, 0);
  for (uint32_t i = 0; i < 512; ++i) {
    a.setSample(0, i % 8, i / 8 % 8, i / 64, -127);  // clamped inside
    a.setSample(1, i % 8, i / 8 % 8, i / 64, 127);   // clamped outside
    a.setSample(2, i % 8, i / 8 % 8, i / 64, int32_t(i % 101) - 50);
  }
  return a;
}

std::string write(const std::string& name, const BrickAtlas& a) {
  std::string path = tempDir() + "/" + name;
  Status s = writeAtlas(path, a);
  EXPECT_TRUE(s.ok()) << s.error();
  return path;
}

}  // namespace

TEST(CliDiff, ExitCodes) {
  BrickAtlas a = smallAtlas();
  std::string pa = write("a.brk", a);
  std::string pa2 = write("a_copy.brk", a);
  BrickAtlas b = a;
  b.setSample(2, 7, 6, 5, 100);
  std::string pb = write("b.brk", b);

  CliRun same = run("diff '" + pa + "' '" + pa2 + "'");
  EXPECT_EQ(same.code, 0) << same.output;
  EXPECT_NE(same.output.find("result: identical"), std::string::npos) << same.output;

  CliRun differ = run("diff '" + pa + "' '" + pb + "'");
  EXPECT_EQ(differ.code, 1) << differ.output;
  EXPECT_NE(differ.output.find("samples: 1 of 1536 differ"), std::string::npos) << differ.output;
  EXPECT_NE(differ.output.find("brick (1, 2, 3) sample (7, 6, 5) voxel (14, 20, 26): "),
            std::string::npos)
      << differ.output;

  std::string missing = tempDir() + "/missing.brk";
  std::filesystem::remove(missing);
  CliRun err = run("diff '" + pa + "' '" + missing + "'");
  EXPECT_EQ(err.code, 2) << err.output;
  EXPECT_NE(err.output.find(missing + ": cannot open"), std::string::npos) << err.output;

  std::string corrupt = tempDir() + "/corrupt.brk";
  std::filesystem::copy_file(pa, corrupt, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(corrupt, 100);
  err = run("diff '" + corrupt + "' '" + pa + "'");
  EXPECT_EQ(err.code, 2) << err.output;
  EXPECT_NE(err.output.find("truncated file"), std::string::npos) << err.output;
}

TEST(CliDiff, BadArguments) {
  std::string pa = write("args.brk", smallAtlas());
  EXPECT_EQ(run("diff").code, 2);
  EXPECT_EQ(run("diff '" + pa + "'").code, 2);
  EXPECT_EQ(run("diff '" + pa + "' '" + pa + "' '" + pa + "'").code, 2);
  EXPECT_EQ(run("diff '" + pa + "' '" + pa + "' --bogus").code, 2);
  EXPECT_EQ(run("diff '" + pa + "' '" + pa + "' --max-listed").code, 2);
  CliRun r = run("diff '" + pa + "' '" + pa + "' --max-listed x");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--max-listed"), std::string::npos) << r.output;
  r = run("diff --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("usage: bricklayer diff"), std::string::npos) << r.output;
}

TEST(CliDiff, JsonAndMaxListed) {
  BrickAtlas a = smallAtlas();
  BrickAtlas b = a;
  for (uint32_t x = 0; x < 8; ++x) b.setSample(0, x, 0, 0, 0);
  std::string pa = write("j_a.brk", a), pb = write("j_b.brk", b);
  CliRun r = runStdout("diff '" + pa + "' '" + pb + "' --json --max-listed 2");
  EXPECT_EQ(r.code, 1);
  auto j = nlohmann::json::parse(r.output, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.output;
  EXPECT_FALSE(j["identical"].get<bool>());
  EXPECT_EQ(j["differing_samples"], 8);
  EXPECT_EQ(j["max_difference_lsb"], 127);
  EXPECT_EQ(j["first_differences"].size(), 2u);

  r = runStdout("diff --json '" + pa + "' '" + pa + "'");
  EXPECT_EQ(r.code, 0);
  j = nlohmann::json::parse(r.output, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.output;
  EXPECT_TRUE(j["identical"].get<bool>());
}

TEST(CliDiff, HeaderAndOrderDifferencesExitOne) {
  BrickAtlas a = smallAtlas();
  BrickAtlas b = a;
  b.voxelSize = 0.25;
  CliRun r = run("diff '" + write("h_a.brk", a) + "' '" + write("h_b.brk", b) + "'");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("voxel_size: 0.5 vs 0.25"), std::string::npos) << r.output;

  BrickAtlas swapped = a;  // bricks 0 and 1 swapped, with their samples
  std::swap(swapped.coords[0], swapped.coords[1]);
  std::swap_ranges(swapped.samples.begin(), swapped.samples.begin() + 512,
                   swapped.samples.begin() + 512);
  r = run("diff '" + write("o_a.brk", a) + "' '" + write("o_b.brk", swapped) + "'");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("brick order differs"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("samples: 0 of 1536 differ"), std::string::npos) << r.output;
}

TEST(CliInfo, TextAndJson) {
  std::string pa = write("info.brk", smallAtlas());
  CliRun r = run("info '" + pa + "'");
  EXPECT_EQ(r.code, 0) << r.output;
  for (const char* part :
       {"version:      1", "voxel size:   0.5", "leaf level:   2", "quant bits:   8",
        "bricks:       3", "world bounds: (-4, -4, -4) .. (3, 6.5, 10)", "bytes:        1656"})
    EXPECT_NE(r.output.find(part), std::string::npos) << part << "\n" << r.output;

  r = runStdout("info --json '" + pa + "'");
  EXPECT_EQ(r.code, 0);
  auto j = nlohmann::json::parse(r.output, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << r.output;
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["bricks"], 3);
  EXPECT_EQ(j["bytes"], 72 + 3 * (16 + 512));
  EXPECT_EQ(j["samples"]["total"], 1536);
  EXPECT_EQ(j["samples"]["clamped_negative"], 512);
  EXPECT_EQ(j["samples"]["clamped_positive"], 512);
  EXPECT_EQ(j["samples"]["in_band"], 512);
  uint64_t binned = 0;
  for (const auto& bin : j["samples"]["histogram"]) binned += bin["count"].get<uint64_t>();
  EXPECT_EQ(binned, 512u);
  EXPECT_EQ(j["world_bounds"]["max"], (std::vector<double>{3, 6.5, 10}));
}

TEST(CliInfo, Errors) {
  EXPECT_EQ(run("info").code, 2);
  CliRun r = run("info --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("usage: bricklayer info"), std::string::npos);
  std::string bad = tempDir() + "/info_bad.brk";
  std::FILE* f = std::fopen(bad.c_str(), "wb");
  ASSERT_TRUE(f);
  std::fputs("BRKLAYER", f);
  std::fclose(f);
  r = run("info '" + bad + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find(bad + ": truncated file"), std::string::npos) << r.output;
  std::string pa = write("info2.brk", smallAtlas());
  EXPECT_EQ(run("info '" + pa + "' --bogus").code, 2);
}

// Issue 13, defect 5: a .brk whose voxel size is DBL_MAX passed, `info` showed infinite bounds
// and `render` failed on the camera. Both now reject the file on read, naming the field.
TEST(CliInfo, VoxelSizeDblMaxIsRejectedOnRead) {
  std::string bytes = encodeAtlas(smallAtlas());
  const uint64_t bits = 0x7fefffffffffffffull;  // DBL_MAX, little-endian at offset 16
  for (int i = 0; i < 8; ++i) bytes[16 + i] = char(uint8_t(bits >> (8 * i)));
  const std::string path = tempDir() + "/dbl_max.brk";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_TRUE(f);
  std::fwrite(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
  for (const std::string& args :
       {"info '" + path + "'", "render '" + path + "' --out " + tempDir() + "/dbl_max.png"}) {
    CliRun r = run(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(path + ": voxel size 1.79769e+308 is outside [1e-06, 1e+07]"),
              std::string::npos)
        << r.output;
    EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << r.output;
  }
}
