#include <gtest/gtest.h>

#include "backends/vulkan/vulkan_backend.h"
#include "core/reference/reference.h"

using namespace bl;

TEST(Smoke, Sphere) {
  auto backend = vk::makeVulkanBackend({-1, true});
  ASSERT_TRUE(backend.ok()) << backend.error();
  Scene s;
  s.voxelSize = 0.05;
  Edit e;
  e.params = {1, 0, 0, 0};
  s.edits.push_back(e);
  auto cpu = reference::construct(s, BuildOptions{});
  ASSERT_TRUE(cpu.ok()) << cpu.error();
  auto gpu = (*backend)->build(s, BuildOptions{}, {});
  ASSERT_TRUE(gpu.ok()) << gpu.error();
  EXPECT_EQ(cpu->report.bricksPerLevel, gpu->report.bricksPerLevel);
  EXPECT_EQ(cpu->atlas.coords, gpu->atlas.coords);
  EXPECT_EQ(cpu->atlas.samples, gpu->atlas.samples);
  EXPECT_EQ(vk::validationErrorCount(), 0u);
}
