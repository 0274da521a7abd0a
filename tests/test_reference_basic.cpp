#include <gtest/gtest.h>

#include "core/reference/reference.h"

using namespace bl;

TEST(Reference, SphereBuilds) {
  Scene s;
  s.voxelSize = 0.05;
  Edit e;
  e.shape = Shape::Sphere;
  e.params = {1, 0, 0, 0};
  s.edits.push_back(e);
  auto out = reference::construct(s, BuildOptions{});
  ASSERT_TRUE(out.ok()) << out.error();
  EXPECT_GT(out->atlas.brickCount(), 10u);
  for (auto n : out->report.bricksPerLevel) std::printf("%llu ", (unsigned long long)n);
  std::printf("\n");
}
