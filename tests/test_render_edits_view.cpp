// The edit-count heatmap (--view edits): per-brick list sizes reach the renderer from a build.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <string>

#include "core/reference/reference.h"
#include "core/render/render_image.h"

using namespace bl;

TEST(RenderEditsView, BuildReportsPerBrickEditCounts) {
  Scene s;
  s.voxelSize = 0.05;
  for (int i = 0; i < 6; ++i) {
    Edit e;
    e.shape = Shape::Sphere;
    e.params = {0.3, 0, 0, 0};
    e.position = {0.25 * i, 0, 0};
    e.blend = 0.1;
    s.edits.push_back(e);
  }
  auto out = reference::construct(s, BuildOptions{});
  ASSERT_TRUE(out.ok()) << out.error();
  const BrickAtlas& a = out->atlas;
  ASSERT_EQ(a.editCounts.size(), a.brickCount());
  uint64_t total = 0;
  uint32_t lo = UINT32_MAX, hi = 0;
  for (uint32_t c : a.editCounts) {
    total += c;
    lo = std::min(lo, c);
    hi = std::max(hi, c);
  }
  EXPECT_EQ(total, out->report.editsPerBrick.total);
  EXPECT_EQ(lo, out->report.editsPerBrick.min);
  EXPECT_EQ(hi, out->report.editsPerBrick.max);
  EXPECT_LT(lo, hi);  // bricks at the chain's ends see fewer edits than those in the middle
}

TEST(RenderEditsView, CliRendersScenesAndRefusesAtlases) {
  std::string dir = testing::TempDir();
  std::string cli = BL_CLI_PATH;
  std::string scene = std::string(BL_SOURCE_DIR) + "/scenes/default.json";
  auto run = [](const std::string& cmd) {
    int status = std::system((cmd + " >/dev/null 2>&1").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  EXPECT_EQ(run(cli + " render " + scene + " --view edits --width 96 --height 64 --out " + dir + "/e.png"), 0);
  EXPECT_EQ(run(cli + " build " + scene + " --backend cpu --quiet --out " + dir + "/e.brk"), 0);
  EXPECT_EQ(run(cli + " render " + dir + "/e.brk --view edits --out " + dir + "/e2.png"), 2);
}
