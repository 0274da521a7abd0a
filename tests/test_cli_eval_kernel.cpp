// --eval-kernel: every kernel name is accepted by build and bench and stores the CPU
// reference's bytes; an unknown name is one line naming the choices, exit 2.
#include <gtest/gtest.h>

#include <string>

#include "cli_run.h"

namespace {

using bl::testing_cli::runCli;

const std::string kScene = std::string(BL_SOURCE_DIR) + "/scenes/default.json";

TEST(CliEvalKernel, EveryKernelGivesTheReferenceBytes) {
  const std::string cpu = ::testing::TempDir() + "eval_kernel_cpu.brk";
  ASSERT_EQ(runCli("build " + kScene + " --backend cpu --voxel-size 0.03 --out " + cpu).code, 0);
  for (const char* k : {"column", "column-shared", "half-shared", "sample-shared"}) {
    const std::string gpu = ::testing::TempDir() + "eval_kernel_" + k + ".brk";
    auto b = runCli("build " + kScene +
                    " --backend vulkan --validation --voxel-size 0.03 --eval-kernel " + k +
                    " --out " + gpu);
    ASSERT_EQ(b.code, 0) << k << "\n" << b.output;
    auto d = runCli("diff " + cpu + " " + gpu);
    EXPECT_EQ(d.code, 0) << k << "\n" << d.output;
  }
}

TEST(CliEvalKernel, UnknownNameIsOneLine) {
  for (const std::string& cmd : {"build " + kScene, "bench " + kScene + " --runs 1"}) {
    auto r = runCli(cmd + " --eval-kernel columns");
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << "one line:\n" << r.output;
    EXPECT_NE(
        r.output.find("'columns' is not one of column, column-shared, half-shared, sample-shared"),
        std::string::npos)
        << r.output;
  }
}

}  // namespace
