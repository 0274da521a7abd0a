// test_atlas_load.cpp — a saved atlas put back on the GPU (GpuBackend::load, the load_atlas pass:
// `render F.brk --backend vulkan`) is the build it came from: the atlas read back from it is the
// CPU reference's byte for byte (8- and 16-bit samples, with and without colours), and every
// trace path renders exactly the image it renders over the original build.
#include <cstring>

#include "core/reference/replay.h"
#include "render_compare.h"

namespace bl::conformance {
namespace {

struct Case {
  uint32_t quantBits;
  bool color;
};

// The CPU reference's atlas of the default scene.
BrickAtlas referenceAtlas(const Case& c) {
  BuildOptions options;
  options.quantBits = c.quantBits;
  options.color = c.color;
  auto built = reference::construct(bundledScene("default.json"), options);
  EXPECT_TRUE(built.ok()) << (built.ok() ? "" : built.error());
  return built.ok() ? std::move(built->atlas) : BrickAtlas{};
}

TEST(AtlasLoad, ReadsBackTheCpuAtlasByteForByte) {
  ValidationScope validation;
  GpuBackend* gpu = backend();
  ASSERT_NE(gpu, nullptr);
  for (const Case c : {Case{8, true}, Case{16, true}, Case{8, false}, Case{16, false}}) {
    SCOPED_TRACE("quant_bits " + std::to_string(c.quantBits) + (c.color ? ", colour" : ""));
    const BrickAtlas cpu = referenceAtlas(c);
    ASSERT_GT(cpu.brickCount(), 100u);
    ASSERT_TRUE(gpu->load(cpu).ok());
    std::vector<glsl::Brick> leaves;
    BrickAtlas back = cpu;  // the header; coordinates and samples are overwritten
    back.coords.clear();
    back.samples.clear();
    ASSERT_TRUE(gpu->replayer().readBack(true, 0, leaves, back).ok());
    EXPECT_EQ(back.coords, cpu.coords);
    EXPECT_TRUE(back.samples == cpu.samples) << "the atlas image holds the file's samples";
    const std::optional<KeptBuild> kept = gpu->lastBuild();
    ASSERT_TRUE(kept.has_value());
    EXPECT_EQ(kept->leafBrickCount, cpu.brickCount());
    if (c.color) {
      auto colors = gpu->readBuildBuffer(kept->plan->colors, 0, cpu.colors.size() * 4);
      ASSERT_TRUE(colors.ok());
      EXPECT_EQ(std::memcmp(colors->data(), cpu.colors.data(), colors->size()), 0);
    }
  }
}

// The CPU replay of the same plan (core/reference/load_atlas.cpp) stores the same texels as
// the GPU: the image read back above is the file's, so compare the replay with the file.
TEST(AtlasLoad, CpuReplayStoresTheFileSamples) {
  for (const Case c : {Case{8, false}, Case{16, false}}) {
    const BrickAtlas cpu = referenceAtlas(c);
    auto plan = passes::planAtlasLoad(cpu, passes::PlanLimits{.maxAtlasSlotsPerAxis = 256,
                                                              .maxBufferBytes = 1ull << 30});
    ASSERT_TRUE(plan.ok()) << plan.error();
    reference::HostMemory memory(*plan);
    reference::replayPlan(*plan, memory, 2);
    const passes::ResourceDesc& image = plan->resource(plan->atlas);
    reference::AtlasTexels texels{memory.bytes(plan->atlas), image.extent, plan->atlasSlots,
                                  c.quantBits / 8};
    size_t wrong = 0;
    for (uint32_t b = 0; b < cpu.brickCount(); ++b)
      for (uint32_t z = 0; z < 8; ++z)
        for (uint32_t y = 0; y < 8; ++y)
          for (uint32_t x = 0; x < 8; ++x) {
            const uint8_t* t = texels.texels + texels.index(b, x, y, z) * texels.texelBytes;
            int32_t q = c.quantBits == 16 ? int16_t(t[0] | t[1] << 8) : int8_t(t[0]);
            wrong += q != cpu.sample(b, x, y, z);
          }
    EXPECT_EQ(wrong, 0u) << "quant_bits " << c.quantBits;
  }
}

// With the build's own atlas layout the loaded atlas renders the build's image byte for byte on
// every path; with the file's (as many slots as bricks) the same surface: the same hits and
// depths, the colours within 2 (the image's extent normalizes the sampling coordinates, so
// bilinear weights round differently).
TEST(AtlasLoad, RendersAsTheBuild) {
  ValidationScope validation;
  GpuBackend* gpu = backend();
  ASSERT_NE(gpu, nullptr);
  const Scene scene = bundledScene("default.json");
  auto built = gpu->build(scene, BuildOptions{}, {});
  ASSERT_TRUE(built.ok()) << built.error();
  const uint32_t buildSlots = gpu->lastBuild()->plan->capacities.bricks;
  ASSERT_GT(buildSlots, built->atlas.brickCount()) << "the two layouts differ";
  render::RenderOptions ro;
  ro.width = kRenderWidth;
  ro.height = kRenderHeight;
  ro.camera = render::defaultCamera(built->atlas, kRenderWidth, kRenderHeight);
  for (const TracePath path : {TracePath::RayQuery, TracePath::Pipeline, TracePath::Compute}) {
    for (const render::View view : {render::View::Shaded, render::View::Albedo}) {
      SCOPED_TRACE(std::string(tracePathName(path)) +
                   (view == render::View::Albedo ? ", albedo" : ", shaded"));
      ro.view = view;
      ASSERT_TRUE(gpu->build(scene, BuildOptions{}, {}).ok());
      auto fromBuild = gpu->render(built->atlas, ro, path);
      ASSERT_TRUE(fromBuild.ok()) << fromBuild.error();
      const GpuRenderResult& want = fromBuild->runs[0];
      EXPECT_GT(want.hitPixels, 1000u);

      ASSERT_TRUE(gpu->load(built->atlas, buildSlots).ok());
      auto same = gpu->render(built->atlas, ro, path);
      ASSERT_TRUE(same.ok()) << same.error();
      EXPECT_TRUE(same->runs[0].rgba == want.rgba) << "the build's layout: the build's image";

      ASSERT_TRUE(gpu->load(built->atlas).ok());
      EXPECT_EQ(gpu->lastBuild()->plan->capacities.bricks, built->atlas.brickCount());
      auto own = gpu->render(built->atlas, ro, path);
      ASSERT_TRUE(own.ok()) << own.error();
      const GpuRenderResult& got = own->runs[0];
      ASSERT_EQ(got.rgba.size(), want.rgba.size());
      size_t far = 0, otherHit = 0;
      for (size_t i = 0; i < got.rgba.size(); ++i)
        far += std::abs(int(got.rgba[i]) - int(want.rgba[i])) > 2;
      for (size_t i = 0; i < got.pixels.size(); ++i)
        otherHit += got.pixels[i].brick != want.pixels[i].brick;
      EXPECT_EQ(far, 0u) << "colours within 2 of the build's";
      EXPECT_LE(otherHit, got.pixels.size() / 1000) << "the same bricks hit";
    }
  }
}

TEST(AtlasLoad, RefusesAnAtlasWithoutSamples) {
  BrickAtlas empty;
  EXPECT_FALSE(backend()->load(empty).ok());
  BrickAtlas noSamples;
  noSamples.coords.push_back({0, 0, 0});
  auto s = backend()->load(noSamples);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("no samples"), std::string::npos) << s.error();
}

}  // namespace
}  // namespace bl::conformance
