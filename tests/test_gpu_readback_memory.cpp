// test_gpu_readback_memory.cpp — the backend-neutral parts of reading a GPU atlas back and of
// fitting a build into the device's memory (core/passes/atlas_readback.h, capacity.h), without
// a GPU: unpacking the atlas image's used box into brick order, the samples' allocator, and
// the plan that grows only as far as the memory limit allows.
#include <gtest/gtest.h>

#include <numeric>
#include <string>

#include "core/atlas.h"
#include "core/grid.h"
#include "core/passes/atlas_readback.h"
#include "core/passes/capacity.h"
#include "core/scene.h"

namespace bl {
namespace {

// A texel value that names its position (and byte k of a 16-bit texel).
uint8_t texel(uint32_t x, uint32_t y, uint32_t z, uint32_t k) {
  return uint8_t(x * 7 + y * 13 + z * 29 + k * 101);
}

TEST(AtlasReadback, UsedBoxCoversTheFilledSlots) {
  const std::array<uint32_t, 3> slots{4, 3, 5};
  EXPECT_EQ(passes::usedAtlasBox(0, slots).width, 0u);
  const passes::AtlasBox one = passes::usedAtlasBox(1, slots);
  EXPECT_EQ(one.width, 8u);
  EXPECT_EQ(one.height, 8u);
  EXPECT_EQ(one.depth, 8u);
  const passes::AtlasBox row = passes::usedAtlasBox(6, slots);  // one full slot row + 2
  EXPECT_EQ(row.width, 32u);
  EXPECT_EQ(row.height, 16u);
  EXPECT_EQ(row.depth, 8u);
  const passes::AtlasBox slices = passes::usedAtlasBox(13, slots);  // into the second slice
  EXPECT_EQ(slices.width, 32u);
  EXPECT_EQ(slices.height, 24u);
  EXPECT_EQ(slices.depth, 16u);
}

// Every brick's 512 samples land contiguously, x fastest, whatever the pitches, texel size,
// brick count (partial slot rows and slices) and thread count.
TEST(AtlasReadback, UnpackGivesBrickOrder) {
  const std::array<uint32_t, 3> slots{4, 3, 5};
  for (uint32_t texelBytes : {1u, 2u})
    for (uint32_t count : {1u, 4u, 5u, 12u, 13u, 31u, 60u})
      for (uint64_t padding : {0u, 40u}) {
        const passes::AtlasBox box = passes::usedAtlasBox(count, slots);
        const uint64_t rowPitch = uint64_t(box.width) * texelBytes + padding;
        const uint64_t slicePitch = rowPitch * box.height + padding;
        std::vector<uint8_t> image(slicePitch * box.depth, 0xee);
        for (uint32_t z = 0; z < box.depth; ++z)
          for (uint32_t y = 0; y < box.height; ++y)
            for (uint32_t x = 0; x < box.width; ++x)
              for (uint32_t k = 0; k < texelBytes; ++k)
                image[z * slicePitch + y * rowPitch + x * texelBytes + k] = texel(x, y, z, k);
        const passes::AtlasCopyLayout copy{image.data(), rowPitch, slicePitch, texelBytes};
        for (unsigned threads : {1u, 3u}) {
          SampleBytes samples;
          samples.resize(size_t(count) * 512 * texelBytes);
          passes::unpackAtlasSlots(copy, count, slots, samples.data(), threads);
          size_t wrong = 0;
          for (uint32_t b = 0; b < count; ++b) {
            const uint32_t sx = b % 4, sy = b / 4 % 3, sz = b / 12;
            for (uint32_t i = 0; i < 512; ++i)
              for (uint32_t k = 0; k < texelBytes; ++k)
                wrong += samples[(size_t(b) * 512 + i) * texelBytes + k] !=
                         texel(sx * 8 + i % 8, sy * 8 + i / 8 % 8, sz * 8 + i / 64, k);
          }
          EXPECT_EQ(wrong, 0u) << "texel bytes " << texelBytes << ", " << count << " bricks, "
                               << threads << " threads, padding " << padding;
        }
      }
}

// The samples' allocator: resize leaves bytes as they are (the readback writes them all),
// assign(n, 0) zeroes; large blocks (huge-page aligned) and small ones both work.
TEST(AtlasReadback, SampleAllocator) {
  for (size_t n : {size_t(100), size_t(24) << 20}) {
    SampleBytes s;
    s.assign(n, 0);
    EXPECT_EQ(std::accumulate(s.begin(), s.end(), uint64_t(0)), 0u);
    s[n - 1] = 7;
    s.resize(2 * n);  // grows: the old bytes are kept
    EXPECT_EQ(s[n - 1], 7);
    EXPECT_EQ(s.size(), 2 * n);
    if (n >= kLargeSampleBlock) {
      EXPECT_EQ(reinterpret_cast<uintptr_t>(s.data()) % (2u << 20), 0u) << "huge-page aligned";
    }
  }
}

struct SphereBuild {
  Scene scene;
  Grid grid;
  std::vector<glsl::Edit> edits;
  BuildOptions options;
};

SphereBuild sphere(double voxel) {
  SphereBuild s;
  s.scene.voxelSize = voxel;
  Edit e;
  e.shape = Shape::Sphere;
  e.params = {1, 0, 0, 0};
  s.scene.edits.push_back(e);
  s.options.brickBudget = s.options.listBudget = passes::kNoBudget;
  auto grid = makeGrid(s.scene, s.options);
  EXPECT_TRUE(grid.ok()) << grid.error();
  s.grid = *grid;
  s.edits = gpuEdits(s.scene, s.grid);
  return s;
}

passes::PlanLimits limitsWithMemory(uint64_t bytes) {
  passes::PlanLimits l;
  l.maxAtlasSlotsPerAxis = 2048;
  l.maxBufferBytes = uint64_t(1) << 32;
  l.memoryBytes = bytes;
  l.memorySource = "test device";
  return l;
}

TEST(DeviceMemory, PlanWithinTheLimitIsUnchanged) {
  const SphereBuild s = sphere(0.01);
  const passes::Capacities caps{50000, 400000};
  auto free = passes::fittedPlan(s.grid, s.options, s.edits, caps, {1, 1}, limitsWithMemory(0));
  ASSERT_TRUE(free.ok()) << free.error();
  const uint64_t bytes = passes::planBytes(*free);
  auto fitted =
      passes::fittedPlan(s.grid, s.options, s.edits, caps, {1, 1}, limitsWithMemory(bytes));
  ASSERT_TRUE(fitted.ok()) << fitted.error();
  EXPECT_EQ(fitted->capacities.bricks, caps.bricks);
  EXPECT_EQ(fitted->capacities.listEntries, caps.listEntries);
  EXPECT_EQ(passes::planBytes(*fitted), bytes);
}

// A grown plan larger than the device shrinks to fit, never below what the GPU was short of.
TEST(DeviceMemory, GrowthStopsAtTheLimit) {
  const SphereBuild s = sphere(0.01);
  const passes::Capacities want{400000, 3000000}, floor{20000, 100000};
  auto big = passes::fittedPlan(s.grid, s.options, s.edits, want, floor, limitsWithMemory(0));
  ASSERT_TRUE(big.ok()) << big.error();
  const uint64_t limit = passes::planBytes(*big) / 3;
  auto fitted =
      passes::fittedPlan(s.grid, s.options, s.edits, want, floor, limitsWithMemory(limit));
  ASSERT_TRUE(fitted.ok()) << fitted.error();
  const uint64_t bytes = passes::planBytes(*fitted);
  EXPECT_LE(bytes, limit);
  EXPECT_GT(bytes, limit * 9 / 10) << "bisection should get close to the limit";
  EXPECT_GE(fitted->capacities.bricks, floor.bricks);
  EXPECT_GE(fitted->capacities.listEntries, floor.listEntries);
  EXPECT_LT(fitted->capacities.bricks, want.bricks);
}

// Not even the need fits: one line with both figures and a voxel size that should fit.
TEST(DeviceMemory, NeedAboveTheLimitIsOneClearLine) {
  const SphereBuild s = sphere(0.01);
  const passes::Capacities floor{200000, 1000000};
  auto need = passes::fittedPlan(s.grid, s.options, s.edits, floor, floor, limitsWithMemory(0));
  ASSERT_TRUE(need.ok()) << need.error();
  const uint64_t needBytes = passes::planBytes(*need);
  auto e =
      passes::fittedPlan(s.grid, s.options, s.edits, floor, floor, limitsWithMemory(needBytes / 4));
  ASSERT_FALSE(e.ok());
  const std::string& m = e.error();
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  EXPECT_NE(m.find("voxel_size 0.01 needs at least"), std::string::npos) << m;
  EXPECT_NE(m.find("(" + std::to_string(needBytes) + " bytes) of GPU memory"), std::string::npos)
      << m;
  EXPECT_NE(m.find("(" + std::to_string(needBytes / 4) + " bytes) available (test device)"),
            std::string::npos)
      << m;
  // Leaf bricks scale with 1/voxel^2: a quarter of the memory wants twice the voxel size
  // (two significant digits, rounded up).
  const size_t at = m.find("a voxel size of at least ");
  ASSERT_NE(at, std::string::npos) << m;
  EXPECT_NE(m.find(" or fewer edits should fit", at), std::string::npos) << m;
  const double suggested = std::stod(m.substr(at + 25));
  EXPECT_GE(suggested, 0.02) << m;
  EXPECT_LE(suggested, 0.021) << m;
  EXPECT_EQ(m, passes::memoryError(s.grid, needBytes, floor, limitsWithMemory(needBytes / 4)));
}

}  // namespace
}  // namespace bl
