// Issue 13, defect 7: a failed build named voxel_size whatever caused it. It names the cause: the
// budget flag that was given, --voxel-size when that set the voxel size, the edit that alone is
// too large for any grid, and the scene key voxel_size only when nothing else did.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_run.h"

using bl::testing_cli::runCli;

namespace {
const std::string kScene = BL_SOURCE_DIR "/scenes/default.json";

void expectError(const std::string& args, const std::string& start) {
  auto r = runCli(args);
  EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
  EXPECT_EQ(r.output.rfind(start, 0), 0u) << args << "\n" << r.output;
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << r.output;
}
}  // namespace

TEST(CliBuildErrors, NameTheFlagOrJsonPathThatCausedThem) {
  const std::string build = "build " + kScene + " --backend cpu ";
  expectError(build + "--brick-budget 10",
              kScene + ": --brick-budget: voxel_size 0.012 needs 12 bricks");
  expectError(build + "--voxel-size 0.002 --list-budget 100",
              kScene + ": --list-budget: voxel_size 0.002 needs 227 edit-list entries");
  // The default budget is not the user's doing: the voxel size is.
  expectError(build + "--voxel-size 0.0001", kScene + ": --voxel-size: voxel_size 0.0001 needs");
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "bl_build_errors";
  std::filesystem::create_directories(dir);
  const std::string fine = (dir / "fine.json").string(), huge = (dir / "huge.json").string();
  std::ofstream(fine) << R"({ "bricklayer": 1, "voxel_size": 0.0001,
    "edits": [ { "shape": "sphere", "radius": 0.5 } ] })";
  expectError("build " + fine + " --backend cpu", fine + ": voxel_size: voxel_size 0.0001 needs");
  std::ofstream(huge) << R"({ "bricklayer": 1, "edits": [ { "shape": "sphere", "radius": 0.5 },
    { "shape": "box", "half_extents": [1, 1, 1], "scale": 1e7 } ] })";
  expectError("build " + huge + " --backend cpu",
              huge + ": edits[1]: this box alone spans 2e+07 units; voxel_size 0.02 is too small");
  expectError("bench " + kScene + " --backend cpu --voxel-sizes 0.0001 --runs 1",
              kScene + ": --voxel-sizes: voxel_size 0.0001 needs");
  expectError("bench " + kScene + " --backend cpu --brick-budget 10 --runs 1",
              kScene + ": --brick-budget: ");
}

// Issue 13, defect 2: `build /dev/zero` read until std::bad_alloc (abort).
TEST(CliBuildErrors, SceneFromDevZeroIsOneLine) {
  expectError("build /dev/zero --backend cpu",
              "/dev/zero: too large: more than the 64 MiB (67108864 bytes) a scene file may hold");
}
