// test_overflow.cpp — pool overflow is detected on the GPU (counters buffer), nothing is
// written out of bounds, and the result is either a rebuild with larger pools or, above a
// budget, the CPU reference's error, word for word.
#include "backends/vulkan/construction.h"
#include "conformance.h"
#include "core/passes/capacity.h"

namespace bl::conformance {
namespace {

Scene sphere(double voxel) {
  Scene s;
  s.voxelSize = voxel;
  s.edits.push_back(makeEdit(Shape::Sphere, {1, 0, 0, 0}, {0, 0, 0}));
  return s;
}

// 48 overlapping smooth spheres: every leaf brick keeps dozens of edits, far more than the
// first guess of the list pool (8 per brick).
Scene crowd(double voxel) {
  Scene s;
  s.voxelSize = voxel;
  for (int i = 0; i < 48; ++i) {
    double a = i * 0.61803398875, b = i * 0.41421356237;
    dvec3 p{0.3 * (a - int(a) - 0.5), 0.3 * (b - int(b) - 0.5), 0.006 * i - 0.15};
    s.edits.push_back(makeEdit(Shape::Sphere, {0.45, 0, 0, 0}, p, Op::Union, 0.3));
  }
  return s;
}

void expectSameError(const Scene& scene, const BuildOptions& o, const char* fragment) {
  auto cpu = reference::construct(scene, o);
  ASSERT_FALSE(cpu.ok());
  auto gpu = backend()->build(scene, o, {});
  ASSERT_FALSE(gpu.ok()) << "the GPU build should have failed like the CPU one: " << cpu.error();
  EXPECT_EQ(gpu.error(), cpu.error());
  EXPECT_NE(gpu.error().find(fragment), std::string::npos) << gpu.error();
}

TEST(Overflow, BrickBudgetErrorMatchesCpu) {
  ValidationScope v;
  ASSERT_TRUE(backend());
  BuildOptions o;
  o.brickBudget = 40;
  expectSameError(sphere(0.05), o, "bricks at level");
  o.cull = false;
  expectSameError(sphere(0.05), o, "--brick-budget");
  // The backend is still fine afterwards.
  expectSameBuild(sphere(0.05), BuildOptions{}, "sphere after an overflow");
}

TEST(Overflow, ListBudgetErrorMatchesCpu) {
  ValidationScope v;
  ASSERT_TRUE(backend());
  BuildOptions o;
  o.listBudget = 300;
  expectSameError(crowd(0.05), o, "edit-list entries at level");
  expectSameBuild(crowd(0.05), BuildOptions{}, "crowd after an overflow");
}

// The list pool's first guess is too small: the GPU reports it, the pools grow, the build is
// repeated, and the result is still identical to the CPU's.
TEST(Overflow, GrowAndRebuild) {
  ValidationScope v;
  ASSERT_TRUE(backend());
  const Scene s = crowd(0.015);
  const BuildOptions o;
  auto grid = makeGrid(s, o);
  ASSERT_TRUE(grid.ok());
  const passes::Capacities first = passes::initialCapacities(*grid, o);
  expectSameBuild(s, o, "crowd, voxel 0.015");
  const vk::GpuBuild* b = vulkan().lastBuild();
  ASSERT_NE(b, nullptr);
  EXPECT_GT(b->plan.capacities.listEntries, first.listEntries) << "expected a rebuild";
  uint64_t peakLists = 0;
  for (uint32_t l = 0; l <= b->plan.leafLevel; ++l)
    peakLists = std::max<uint64_t>(peakLists, b->counters[BL_CTR_LISTS + l]);
  EXPECT_GT(peakLists, first.listEntries);
  EXPECT_LE(peakLists, b->plan.capacities.listEntries);
}

TEST(Overflow, CapacityPolicy) {
  Scene s = sphere(0.05);
  BuildOptions o;
  auto grid = makeGrid(s, o);
  ASSERT_TRUE(grid.ok());
  passes::Capacities c = passes::initialCapacities(*grid, o);
  EXPECT_GE(c.bricks, 1u);
  EXPECT_LE(c.bricks, o.brickBudget);
  // Within the budget: at least the need, and at least double.
  auto g = passes::grownCapacities(*grid, o, c, {BL_OVERFLOW_LISTS, 2, uint64_t(c.listEntries) + 1});
  ASSERT_TRUE(g.ok()) << g.error();
  EXPECT_GE(g->listEntries, 2ull * c.listEntries);
  // Above the budget: the CPU's wording.
  o.brickBudget = 100;
  auto e = passes::grownCapacities(*grid, o, c, {BL_OVERFLOW_BRICKS, 3, 150});
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error(), passes::budgetError("bricks", 3, 150, 100, 0.05, "--brick-budget"));
}

}  // namespace
}  // namespace bl::conformance
