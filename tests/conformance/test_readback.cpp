// test_readback.cpp — AtlasReadback::Bricks (bench, render --backend vulkan, the viewer: the
// samples stay on the GPU) against AtlasReadback::Samples (build, compare: everything read
// back), on lavapipe with the validation layer on: the same report, the same brick
// coordinates, no samples, and the same rendered image, byte for byte — which the render
// conformance tests compare with the CPU renderer.
#include <algorithm>
#include <cstring>

#include "core/render/render_step.h"
#include "core/scene_json.h"
#include "render_compare.h"

namespace bl::conformance {
namespace {

// The render step over the last build, through core's driver (GpuBackend::render).
Result<GpuRenderResult> renderLast(const BrickAtlas& atlas, const render::RenderOptions& ro) {
  auto runs = backend()->render(atlas, ro, TracePath::RayQuery);
  if (!runs) return runs.failure();
  return std::move(runs->runs.back());
}

TEST(Readback, BricksOnlyKeepsTheReportAndTheImage) {
  ValidationScope validation;
  ASSERT_TRUE(backend());
  auto scene = loadScene(BL_SOURCE_DIR "/scenes/default.json");
  ASSERT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error());
  const BuildOptions o;  // the scene's voxel size, as the render conformance tests use

  auto full = backend()->buildWithReadback(*scene, o, {}, AtlasReadback::Samples);
  ASSERT_TRUE(full.ok()) << full.error();
  render::RenderOptions ro;
  ro.width = kRenderWidth;
  ro.height = kRenderHeight;
  ro.camera =
      scene->camera ? *scene->camera : render::defaultCamera(full->atlas, ro.width, ro.height);
  auto fullImage = renderLast(full->atlas, ro);
  ASSERT_TRUE(fullImage.ok()) << fullImage.error();

  auto bricks = backend()->buildWithReadback(*scene, o, {}, AtlasReadback::Bricks);
  ASSERT_TRUE(bricks.ok()) << bricks.error();
  auto bricksImage = renderLast(bricks->atlas, ro);
  ASSERT_TRUE(bricksImage.ok()) << bricksImage.error();

  // The report needs only the counters and the leaf bricks.
  const BuildReport& a = full->report;
  const BuildReport& b = bricks->report;
  EXPECT_EQ(a.bricksPerLevel, b.bricksPerLevel);
  EXPECT_EQ(a.listEntriesPerLevel, b.listEntriesPerLevel);
  EXPECT_EQ(a.editsPerBrick.min, b.editsPerBrick.min);
  EXPECT_EQ(a.editsPerBrick.max, b.editsPerBrick.max);
  EXPECT_EQ(a.editsPerBrick.mean, b.editsPerBrick.mean);
  EXPECT_EQ(a.editsPerBrick.total, b.editsPerBrick.total);
  EXPECT_EQ(a.memoryBytes, b.memoryBytes);
  EXPECT_EQ(a.memoryUsedBytes, b.memoryUsedBytes);
  EXPECT_GT(b.editsPerBrick.total, 0u);

  // What was read back, and what each report says about it.
  const size_t leaves = full->atlas.brickCount();
  ASSERT_GT(leaves, 1000u);
  EXPECT_TRUE(full->atlas.hasSamples());
  ASSERT_TRUE(a.atlasReadback.has_value());
  ASSERT_TRUE(full->atlas.hasColors());
  EXPECT_EQ(a.atlasReadback->bytes, full->atlas.samples.size() + full->atlas.colors.size() * 4);
  EXPECT_GT(a.atlasReadback->ms, 0);
  EXPECT_FALSE(a.leafReadback.has_value());
  EXPECT_TRUE(bricks->atlas.samples.empty());
  EXPECT_TRUE(bricks->atlas.colors.empty()) << "the colours stay on the GPU too";
  EXPECT_FALSE(bricks->atlas.hasSamples());
  EXPECT_FALSE(b.atlasReadback.has_value());
  ASSERT_TRUE(b.leafReadback.has_value());
  EXPECT_EQ(b.leafReadback->bytes, leaves * sizeof(glsl::Brick));
  EXPECT_EQ(bricks->atlas.coords, full->atlas.coords);
  EXPECT_EQ(bricks->atlas.origin, full->atlas.origin);
  EXPECT_EQ(bricks->atlas.voxelSize, full->atlas.voxelSize);
  EXPECT_EQ(bricks->atlas.band, full->atlas.band);

  // The render step reads the GPU's atlas either way: the same image.
  EXPECT_EQ(bricksImage->hitPixels, fullImage->hitPixels);
  EXPECT_GT(bricksImage->hitPixels, 0u);
  EXPECT_TRUE(bricksImage->rgba == fullImage->rgba) << "the two images differ";
  ASSERT_EQ(bricksImage->pixels.size(), fullImage->pixels.size());
  EXPECT_EQ(std::memcmp(bricksImage->pixels.data(), fullImage->pixels.data(),
                        fullImage->pixels.size() * sizeof(glsl::TracePixel)),
            0)
      << "per-pixel depth / brick / steps / flags differ";

  // And that image still matches the CPU renderer on the read-back atlas.
  BothImages both;
  both.atlas = full->atlas;
  both.camera = ro.camera;
  both.cpu = render::renderAtlas(both.atlas, ro);
  both.gpu = std::move(*bricksImage);
  both.ok = true;
  expectSameHits(both, "scenes/default.json, samples kept on the GPU");
}

// Builds of the same backend, one after the other, of several sizes: the readback buffer is
// reused or grown, and every atlas is still the CPU reference's, byte for byte.
TEST(Readback, ReusedReadbackBufferStaysExact) {
  ValidationScope validation;
  ASSERT_TRUE(backend());
  Scene s;
  s.edits.push_back(makeEdit(Shape::Torus, {0.5, 0.2, 0, 0}, {0, 0, 0}));
  for (double voxel : {0.03, 0.015, 0.04}) {
    s.voxelSize = voxel;
    auto bricksOnly = backend()->buildWithReadback(s, BuildOptions{}, {}, AtlasReadback::Bricks);
    ASSERT_TRUE(bricksOnly.ok()) << bricksOnly.error();
    EXPECT_GT(expectSameBuild(s, BuildOptions{}, "torus at " + std::to_string(voxel)), 0u);
  }
}

}  // namespace
}  // namespace bl::conformance
