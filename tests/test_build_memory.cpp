// The CPU build's memory estimate (core/build_memory.h, issue 13 defect 1): an upper bound on
// what the reference build takes, and the check's refusal with budgets that do fit.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "core/atlas_file.h"
#include "core/build_memory.h"
#include "core/reference/reference.h"
#include "core/scene_json.h"

using namespace bl;

namespace {
Scene defaultScene() {
  auto s = loadScene(BL_SOURCE_DIR "/scenes/default.json");
  EXPECT_TRUE(s.ok()) << s.error();
  return s.ok() ? *s : Scene{};
}

uint64_t reported(const BuildOutput& out, const std::string& key) {
  for (const auto& [k, v] : out.report.memoryBytes)
    if (k == key) return v;
  ADD_FAILURE() << "no " << key;
  return 0;
}
}  // namespace

TEST(BuildMemory, EstimateBoundsWhatTheReferenceBuildTakes) {
  const Scene scene = defaultScene();
  for (bool cull : {true, false})
    for (uint32_t bits : {8u, 16u}) {
      BuildOptions o;
      o.cull = cull;
      o.quantBits = bits;
      o.color = bits == 8;  // with and without the colours
      o.voxelSize = 0.03;
      auto est = estimateCpuBuildMemory(scene, o, true);
      ASSERT_TRUE(est.ok()) << est.error();
      auto built = reference::construct(scene, o);
      ASSERT_TRUE(built.ok()) << built.error();
      EXPECT_GE(est->levels, reported(*built, "bricks_and_lists_peak"));
      EXPECT_GE(est->atlas, reported(*built, "atlas") + (o.color ? reported(*built, "colors") : 0));
      EXPECT_EQ(est->edits, reported(*built, "edits"));
      EXPECT_GE(est->file, atlasFileBytes(built->atlas));
      EXPECT_GE(est->total, est->edits + est->atlas + est->file);
    }
}

TEST(BuildMemory, RefusalNamesBothFiguresAndBudgetsThatFit) {
  const Scene scene = defaultScene();
  BuildOptions o;
  o.voxelSize = 0.0001;
  o.brickBudget = 1000000000;
  o.listBudget = 100000000000;
  const MemoryLimit limit{4000000000, "test limit"};
  Status s = checkCpuBuildMemory(scene, o, false, limit);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("more than the 4.00 GB (4000000000 bytes) available (test limit)"),
            std::string::npos)
      << s.error();
  unsigned long long bricks = 0, lists = 0;
  const size_t at = s.error().find("); --brick-budget ");
  ASSERT_NE(at, std::string::npos) << s.error();
  ASSERT_EQ(std::sscanf(s.error().c_str() + at, "); --brick-budget %llu --list-budget %llu",
                        &bricks, &lists),
            2);
  o.brickBudget = bricks;
  o.listBudget = lists;
  EXPECT_TRUE(checkCpuBuildMemory(scene, o, false, limit).ok());
  auto est = estimateCpuBuildMemory(scene, o, false);
  ASSERT_TRUE(est.ok());
  EXPECT_LE(est->total, limit.bytes);
  EXPECT_GT(est->total, limit.bytes / 2);  // the largest that fits, not just any
  // A budget of 2^64 - 1 does not overflow the estimate.
  o.brickBudget = o.listBudget = UINT64_MAX;
  EXPECT_FALSE(checkCpuBuildMemory(scene, o, false, limit).ok());
}
