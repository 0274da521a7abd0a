// Usage errors of the CLI through the real binary (issue 13): each is one line naming the flag
// and the reason, exit 2; --help alone prints the whole help, on stdout.
#include <gtest/gtest.h>

#include <string>

#include "cli_run.h"

using bl::testing_cli::lineCount;
using bl::testing_cli::expectUsageError;
using bl::testing_cli::runCli;

namespace {
const std::string kScene = BL_SOURCE_DIR "/scenes/default.json";

}  // namespace

// Defect 8: `bricklayer` alone and `bricklayer frobnicate` printed the 15-16 lines of help.
TEST(CliUsage, NoCommandOrUnknownCommandIsOneLinePointingToHelp) {
  expectUsageError("", "bricklayer: no command given (see bricklayer --help)");
  expectUsageError("frobnicate",
                   "bricklayer: unknown command 'frobnicate' (see bricklayer --help)");
  expectUsageError("\"$(printf 'bu\\nild')\"", "unknown command 'bu?ild'");  // still one line
  auto help = runCli("--help", /*stdoutOnly=*/true);
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.output.find("usage: bricklayer COMMAND"), std::string::npos) << help.output;
  EXPECT_NE(help.output.find("3 the machine cannot"), std::string::npos) << help.output;
  EXPECT_GT(lineCount(help.output), 15u);
}

// Defect 3: --threads 100000 ran 25 times slower, 18446744073709551616 was taken (as 2^64 - 1)
// and 4294967296 wrapped to 0 (all cores).
TEST(CliUsage, ThreadsAreParsedStrictlyInTheirRange) {
  for (const char* cmd : {"build", "render", "mesh"}) {
    const std::string base = std::string(cmd) + " " + kScene + " --backend cpu --out /dev/null";
    expectUsageError(base + " --threads 100000", "--threads: must be in 1..1024 (got 100000)");
    expectUsageError(base + " --threads 4294967296",
                     "--threads: must be in 1..1024 (got 4294967296)");
    expectUsageError(base + " --threads 18446744073709551616",
                     "--threads: '18446744073709551616' is too large");
    expectUsageError(base + " --threads 0", "--threads: must be in 1..1024 (got 0)");
    for (const char* bad : {"' 4'", "+4", "-1", "4x", "''"})
      expectUsageError(base + " --threads " + bad, "is not a non-negative integer");
  }
  auto ok = runCli("build " + kScene + " --backend cpu --threads 1024 --json", true);
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_NE(ok.output.find("\"cpu: 1024 threads\""), std::string::npos) << ok.output;
}

// Defect 4: --voxel-size was only checked > 0: 1e30 built 0 bricks (exit 0), 1e39 became inf.
TEST(CliUsage, VoxelSizeFlagHasTheSceneKeysRange) {
  const char* expect = "--voxel-size: must be in [1e-6, 1e7], the range of a scene's voxel_size";
  for (const char* cmd : {"build", "render", "compare", "view", "mesh", "vdb"})
    for (const char* v : {"1e30", "1e39", "1e-7", "0", "-1"}) {
      std::string args = std::string(cmd) + " " + kScene + " --voxel-size " + v;
      if (std::string(cmd) == "compare") args += " --backends cpu,vulkan";
      if (std::string(cmd) == "mesh" || std::string(cmd) == "vdb") args += " --out /dev/null";
      expectUsageError(args, std::string(expect) + " (got ");
    }
  expectUsageError("gen drops --voxel-size 2e7", expect);
  expectUsageError("bench " + kScene + " --backend cpu --voxel-sizes 0.05,1e30",
                   "--voxel-sizes: must be in [1e-6, 1e7]");
  auto edge = runCli("build " + kScene + " --backend cpu --voxel-size 1e7 --json", true);
  EXPECT_EQ(edge.code, 0) << edge.output;
}
