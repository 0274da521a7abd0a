// A CPU build's memory, through the real binary (issue 13, defect 1): a build that cannot fit is
// refused before it allocates, in one line with both figures and budgets that fit; exit 3 when
// the machine's memory is the limit, exit 2 when --max-memory is.
#include <gtest/gtest.h>

#include <cstdio>
#include <initializer_list>
#include <string>
#include <vector>

#include "cli_run.h"

using bl::testing_cli::lineCount;
using bl::testing_cli::runCli;

namespace {
const std::string kScene = BL_SOURCE_DIR "/scenes/default.json";

// Exit `code`, one line, holding each of `parts`.
void expectRefusal(const bl::testing_cli::CliRun& r, int code,
                   std::initializer_list<std::string> parts) {
  EXPECT_EQ(r.code, code) << r.output;
  EXPECT_EQ(lineCount(r.output), 1u) << r.output;
  for (const std::string& p : parts)
    EXPECT_NE(r.output.find(p), std::string::npos) << p << "\n" << r.output;
}

// "--brick-budget B --list-budget L would fit" -> B, L.
bool suggestedBudgets(const std::string& out, unsigned long long& bricks,
                      unsigned long long& lists) {
  size_t at = out.find("); --brick-budget ");
  return at != std::string::npos &&
         std::sscanf(out.c_str() + at, "); --brick-budget %llu --list-budget %llu would fit",
                     &bricks, &lists) == 2;
}
}  // namespace

// The reproduction: under a 4 GB address-space limit this died of an uncaught
// std::bad_alloc (abort, exit 134).
TEST(CliMemory, BuildBeyondTheAddressSpaceLimitIsRefusedNotAborted) {
  const std::string args = "build " + kScene +
                           " --backend cpu --voxel-size 1e-4 --brick-budget 1000000000 "
                           "--list-budget 100000000000";
  auto r = runCli(args, false, "ulimit -v 4000000; ");
  expectRefusal(r, 3,
                {kScene + ": a CPU build at voxel size 0.0001 with --brick-budget 1000000000 and "
                          "--list-budget 100000000000 may take up to ",
                 "available (address-space limit (ulimit -v) 4.10 GB less"});
  unsigned long long bricks = 0, lists = 0;
  ASSERT_TRUE(suggestedBudgets(r.output, bricks, lists)) << r.output;
  EXPECT_GT(bricks, 0u);
  EXPECT_LT(bricks, 1000000000u);
  // What it says fits does pass the check (and then stops at its budget, exit 2, no abort).
  auto fit = runCli("build " + kScene + " --backend cpu --voxel-size 1e-4 --brick-budget " +
                        std::to_string(bricks) + " --list-budget " + std::to_string(lists),
                    false, "ulimit -v 4000000; ");
  EXPECT_EQ(fit.code, 2) << fit.output;
  EXPECT_NE(fit.output.find("--brick-budget: voxel_size 0.0001 needs"), std::string::npos)
      << fit.output;
}

TEST(CliMemory, MaxMemoryRefusesWithExit2AndFitsWhenLarger) {
  auto r = runCli("build " + kScene + " --backend cpu --max-memory 1000000");
  expectRefusal(r, 2,
                {kScene + ": --max-memory: a CPU build at voxel size 0.012",
                 "more than the 1.00 MB (1000000 bytes) available (--max-memory)"});
  unsigned long long bricks = 0, lists = 0;
  EXPECT_TRUE(suggestedBudgets(r.output, bricks, lists)) << r.output;
  auto none = runCli("build " + kScene + " --backend cpu --max-memory 100");
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.output.find("no budget fits"), std::string::npos) << none.output;
  // --out adds the encoded file to the estimate.
  auto withFile = runCli("build " + kScene + " --backend cpu --max-memory 1000000 --out /dev/null");
  EXPECT_NE(withFile.output.find(", .brk file "), std::string::npos) << withFile.output;
  auto ok = runCli("build " + kScene + " --backend cpu --max-memory 1000000000 --json", true);
  EXPECT_EQ(ok.code, 0) << ok.output;
  auto bad = runCli("build " + kScene + " --backend cpu --max-memory 0");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("--max-memory must be > 0 bytes"), std::string::npos) << bad.output;
}

// render, compare and bench build on the CPU too: the same check, before the build.
TEST(CliMemory, OtherCommandsCheckTheirCpuBuild) {
  // 400 MB: less than the estimate at voxel size 0.001 with the default budgets (about 0.7 GB:
  // the atlas of 1048576 leaf bricks), more than the binary needs before it builds.
  const std::string prefix = "ulimit -v 400000; ";
  for (const std::string& args :
       {"render " + kScene + " --backend cpu --voxel-size 0.001 --out /dev/null",
        "bench " + kScene + " --backend cpu --voxel-sizes 0.001 --runs 1",
        "compare " + kScene + " --backends cpu,vulkan --voxel-size 0.001"}) {
    expectRefusal(runCli(args, false, prefix), 3,
                  {"a CPU build at voxel size 0.001 with --brick-budget 1048576"});
  }
}

// mesh and vdb build on the CPU too (issue 13): the same check, before the build, and
// --max-memory.
TEST(CliMemory, MeshAndVdbCheckTheirCpuBuild) {
  const std::string out = ::testing::TempDir() + "bl_memory_check";
  std::vector<std::string> commands = {"mesh " + kScene + " --backend cpu --out " + out + ".ply"};
#if BL_TEST_OPENVDB
  commands.push_back("vdb " + kScene + " --backend cpu --out " + out + ".vdb");
#endif
  for (const std::string& c : commands) {
    expectRefusal(runCli(c + " --max-memory 1000000"), 2,
                  {kScene + ": --max-memory: a CPU build at voxel size 0.012",
                   "more than the 1.00 MB (1000000 bytes) available (--max-memory)"});
    auto bad = runCli(c + " --max-memory 0");
    EXPECT_EQ(bad.code, 2) << bad.output;
    EXPECT_NE(bad.output.find("--max-memory must be > 0 bytes"), std::string::npos) << bad.output;
    auto fits = runCli(c + " --max-memory 1000000000 --json", true);
    EXPECT_EQ(fits.code, 0) << c << "\n" << fits.output;
  }
}

// The machine's memory as the limit: exit 3 (ulimit -v, as OtherCommandsCheckTheirCpuBuild).
TEST(CliMemory, OtherCommandsMeshAndVdbCheckTheMachine) {
  const std::string out = ::testing::TempDir() + "bl_memory_machine";
  std::vector<std::string> commands = {"mesh " + kScene +
                                       " --backend cpu --voxel-size 0.001 --out " + out + ".ply"};
#if BL_TEST_OPENVDB
  commands.push_back("vdb " + kScene + " --backend cpu --voxel-size 0.001 --out " + out + ".vdb");
#endif
  for (const std::string& c : commands)
    expectRefusal(runCli(c, false, "ulimit -v 400000; "), 3,
                  {"a CPU build at voxel size 0.001 with --brick-budget 1048576"});
}
