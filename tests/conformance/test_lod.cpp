// LOD's coarse bricks on the GPU (BuildOptions::lod): the coarse level (samples, colours,
// coordinates, edit counts) equals the CPU reference's byte for byte on the bundled scenes and
// random scenes, 8 and 16 bits, with and without colour, culled and not, with split dispatches
// and every evaluation kernel; a coarse pool that overflows grows and gives the same bytes; a
// build that keeps the atlas on the GPU still reports the coarse bricks. Validation layer on.
#include <filesystem>

#include "backends/vulkan/construction.h"
#include "conformance.h"
#include "core/atlas_diff.h"
#include "core/generate.h"
#include "core/passes/capacity.h"
#include "core/scene_json.h"

namespace bl::conformance {
namespace {

BuildOptions lod(uint32_t bits, bool color) {
  BuildOptions o;
  o.lod = true;
  o.quantBits = bits;
  o.color = color;
  return o;
}

// How many coarse bricks the last GPU build evaluated.
uint32_t lastCoarseCount() {
  const vk::GpuBuild* b = vulkan().lastBuild();
  return b && b->plan.lod ? b->counters[BL_CTR_BRICKS + b->plan.leafLevel - 1] : 0;
}

TEST(Lod, BundledScenesAreByteIdentical) {
  ValidationScope scope;
  ASSERT_TRUE(backend());
  for (const auto& [name, scene] : bundledSceneFiles()) {
    // 8 bits with colour at the scene's voxel size; 16 bits without colour, coarser.
    expectSameBuild(scene, lod(8, true), name + " lod");
    EXPECT_GT(lastCoarseCount(), 10u) << name;
    BuildOptions o = lod(16, false);
    o.voxelSize = scene.voxelSize * 1.5;
    expectSameBuild(scene, o, name + " lod, 16-bit, no colour");
    if (HasFailure()) return;
  }
}

TEST(Lod, RandomScenesAreByteIdentical) {
  ValidationScope v;
  ASSERT_TRUE(backend());
  uint64_t coarse = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    const Scene s = randomScene(seed * 13, RandomSceneOptions{.voxelSize = 0.02});
    const uint32_t bits = seed % 2 ? 8 : 16;
    const bool color = seed % 3 != 0;
    BuildOptions o = lod(bits, color);
    o.cull = seed % 4 != 3;  // every fourth unculled: the coarse level reads the identity list
    expectSameBuild(s, o,
                    "seed " + std::to_string(seed) + ", " + std::to_string(bits) + " bits" +
                        (color ? "" : ", no colour") + (o.cull ? "" : ", no-cull"));
    coarse += lastCoarseCount();
    if (HasFailure()) return;
  }
  EXPECT_GT(coarse, 100u);
}

// Tiny dispatch bounds: the coarse pass is split into ranges like the leaves' (and every kernel
// stores the same bytes).
TEST(Lod, SplitDispatchesAreByteIdentical) {
  ValidationScope v;
  ASSERT_TRUE(backend());
  const Scene s =
      randomScene(2, RandomSceneOptions{.minEdits = 6, .maxEdits = 12, .voxelSize = 0.03});
  for (EvalKernel kernel : {EvalKernel::Column, EvalKernel::SampleShared}) {
    BuildOptions o = lod(8, true);
    o.dispatchWork = 512 * 12 * 4;  // evaluate_bricks: at most 4 bricks per dispatch
    o.evalKernel = kernel;
    expectSameBuild(s, o, std::string("split, ") + evalKernelName(kernel));
    const vk::GpuBuild* b = vulkan().lastBuild();
    ASSERT_NE(b, nullptr);
    size_t coarseRanges = 0;
    for (const passes::Pass& p : b->plan.passes)
      coarseRanges += p.label.rfind("evaluate_bricks coarse", 0) == 0 &&
                      p.label.find(" [") != std::string::npos;
    EXPECT_GT(coarseRanges, 1u) << "the coarse pass was not split";
    EXPECT_GT(lastCoarseCount(), 4u);
  }
}

// A coarse first guess of one slot: the GPU records the overflow, the pools grow, and the
// rebuilt result equals the CPU's (which grows the same way) and the default first guess's.
TEST(Lod, CoarseOverflowGrowsAndRebuilds) {
  ValidationScope v;
  ASSERT_TRUE(backend());
  const Scene s = randomScene(5, RandomSceneOptions{.minEdits = 4, .voxelSize = 0.025});
  BuildOptions o = lod(8, true);
  auto usual = backend()->build(s, o, {});
  ASSERT_TRUE(usual.ok()) << usual.error();
  o.coarseSlotsPerBrick = 0;
  auto grid = makeGrid(s, o);
  ASSERT_TRUE(grid.ok());
  ASSERT_EQ(passes::initialCapacities(*grid, o).coarseSlots, 1u);
  expectSameBuild(s, o, "coarse first guess of 1 slot");
  const vk::GpuBuild* b = vulkan().lastBuild();
  ASSERT_NE(b, nullptr);
  EXPECT_GT(lastCoarseCount(), 1u);
  EXPECT_GE(b->plan.capacities.coarseSlots, lastCoarseCount()) << "expected a rebuild";
  EXPECT_EQ(b->plan.coarseCapacity, b->plan.capacities.coarseSlots);
  auto grown = backend()->build(s, o, {});
  ASSERT_TRUE(grown.ok()) << grown.error();
  EXPECT_TRUE(grown->atlas.samples == usual->atlas.samples);
  const CoarseDiff d = diffCoarseLevels(usual->atlas, grown->atlas);
  EXPECT_TRUE(d.identical()) << coarseDiffToText(d);
}

// A build that keeps the atlas on the GPU (render, bench, the viewer) reads back the coarse
// bricks' coordinates and edit counts, not their samples, and the same figures.
TEST(Lod, BricksOnlyReadbackKeepsTheCoarseBricks) {
  ValidationScope v;
  ASSERT_TRUE(backend());
  const Scene s = randomScene(8, RandomSceneOptions{.voxelSize = 0.03});
  const BuildOptions o = lod(8, true);
  auto cpu = reference::construct(s, o);
  ASSERT_TRUE(cpu.ok()) << cpu.error();
  auto gpu = backend()->buildWithReadback(s, o, {}, AtlasReadback::Bricks);
  ASSERT_TRUE(gpu.ok()) << gpu.error();
  ASSERT_EQ(gpu->atlas.coarser.size(), 1u);
  const BrickAtlas& c = cpu->atlas.coarser[0];
  const BrickAtlas& g = gpu->atlas.coarser[0];
  EXPECT_EQ(g.coords, c.coords);
  EXPECT_EQ(g.editCounts, c.editCounts);
  EXPECT_EQ(g.voxelSize, c.voxelSize);
  EXPECT_EQ(g.leafLevel, c.leafLevel);
  EXPECT_FALSE(g.hasSamples() && g.brickCount() > 0);
  EXPECT_TRUE(g.colors.empty());
  EXPECT_EQ(gpu->report.coarseBricks, cpu->report.coarseBricks);
  EXPECT_EQ(gpu->report.coarseMemoryBytes, cpu->report.coarseMemoryBytes);
  ASSERT_TRUE(gpu->report.leafReadback.has_value());
  EXPECT_EQ(gpu->report.leafReadback->bytes,
            (gpu->atlas.brickCount() + g.brickCount()) * sizeof(glsl::Brick));
}

}  // namespace
}  // namespace bl::conformance
