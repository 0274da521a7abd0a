// diffAtlases and its reports: identical atlases, shifted bricks, one changed sample, header
// differences, brick order, list limits, JSON.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "core/atlas_diff.h"

using namespace bl;

namespace {

// Bricks along x at (x0 + i, 1, 2); samples depend on the coordinate only, so a brick has the
// same content whichever atlas (and position) it is in.
BrickAtlas lineAtlas(uint32_t bits, uint32_t x0, uint32_t count) {
  BrickAtlas a;
  a.voxelSize = 0.02;
  a.origin = {-1.0, -1.0, -1.0};
  a.leafLevel = 3;
  a.band = 0.08f;
  a.quantBits = bits;
  a.samples.resize(size_t(count) * 512 * (bits / 8));
  const int32_t qmax = bits == 16 ? 32767 : 127;
  for (uint32_t i = 0; i < count; ++i) {
    uint32_t x = x0 + i;
    a.coords.push_back({x, 1, 2});
    std::mt19937 rng(x);
    for (uint32_t s = 0; s < 512; ++s)
      a.setSample(i, s % 8, s / 8 % 8, s / 64, int32_t(rng() % uint32_t(2 * qmax + 1)) - qmax);
  }
  return a;
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST(AtlasDiff, IdenticalAtlases) {
  for (uint32_t bits : {8u, 16u}) {
    BrickAtlas a = lineAtlas(bits, 0, 6);
    AtlasDiff d = diffAtlases(a, a);
    EXPECT_TRUE(d.identical());
    EXPECT_TRUE(d.samplesCompared);
    EXPECT_EQ(d.bricksA, 6u);
    EXPECT_EQ(d.bricksB, 6u);
    EXPECT_EQ(d.common, 6u);
    EXPECT_TRUE(d.onlyInA.empty());
    EXPECT_TRUE(d.onlyInB.empty());
    EXPECT_EQ(d.differingSamples, 0u);
    EXPECT_EQ(d.maxDifferenceLsb, 0);
    EXPECT_FALSE(d.brickOrderDiffers);
    std::string text = diffToText(d);
    EXPECT_TRUE(contains(text, "result: identical")) << text;
    EXPECT_TRUE(contains(text, "samples: 0 of 3072 differ")) << text;
    auto j = nlohmann::json::parse(diffToJson(d));
    EXPECT_TRUE(j["identical"].get<bool>());
  }
  EXPECT_TRUE(diffAtlases(BrickAtlas{}, BrickAtlas{}).identical());
}

TEST(AtlasDiff, ShiftedBricks) {
  BrickAtlas a = lineAtlas(8, 0, 5);  // x = 0..4
  BrickAtlas b = lineAtlas(8, 1, 5);  // x = 1..5
  AtlasDiff d = diffAtlases(a, b);
  EXPECT_FALSE(d.identical());
  EXPECT_EQ(d.common, 4u);
  ASSERT_EQ(d.onlyInA.size(), 1u);
  EXPECT_EQ(d.onlyInA[0], (std::array<uint32_t, 3>{0, 1, 2}));
  ASSERT_EQ(d.onlyInB.size(), 1u);
  EXPECT_EQ(d.onlyInB[0], (std::array<uint32_t, 3>{5, 1, 2}));
  // Matched by coordinate, so the common bricks (same content) do not differ, and their
  // relative order is the same.
  EXPECT_EQ(d.differingSamples, 0u);
  EXPECT_FALSE(d.brickOrderDiffers);
  std::string text = diffToText(d);
  EXPECT_TRUE(contains(text, "only in A: 1 brick\n  (0, 1, 2)\n")) << text;
  EXPECT_TRUE(contains(text, "only in B: 1 brick\n  (5, 1, 2)\n")) << text;
  EXPECT_TRUE(contains(text, "result: different")) << text;
}

TEST(AtlasDiff, OneSampleChanged) {
  for (uint32_t bits : {8u, 16u}) {
    BrickAtlas a = lineAtlas(bits, 10, 4);
    BrickAtlas b = a;
    int32_t old = a.sample(2, 3, 4, 5);
    int32_t changed = old > 0 ? old - 9 : old + 9;
    b.setSample(2, 3, 4, 5, changed);
    AtlasDiff d = diffAtlases(a, b);
    EXPECT_FALSE(d.identical());
    EXPECT_EQ(d.differingSamples, 1u);
    EXPECT_EQ(d.maxDifferenceLsb, 9);
    ASSERT_EQ(d.firstDifferences.size(), 1u);
    const SampleDifference& s = d.firstDifferences[0];
    EXPECT_EQ(s.brick, (std::array<uint32_t, 3>{12, 1, 2}));
    EXPECT_EQ(s.x, 3u);
    EXPECT_EQ(s.y, 4u);
    EXPECT_EQ(s.z, 5u);
    EXPECT_EQ(s.a, old);
    EXPECT_EQ(s.b, changed);
    std::string text = diffToText(d);
    EXPECT_TRUE(contains(text, "largest difference 9 LSB")) << text;
    // Voxel = 7 * brick + sample.
    EXPECT_TRUE(contains(text, "brick (12, 1, 2) sample (3, 4, 5) voxel (87, 11, 19): " +
                                   std::to_string(old) + " vs " + std::to_string(changed)))
        << text;
    auto j = nlohmann::json::parse(diffToJson(d));
    EXPECT_EQ(j["differing_samples"], 1);
    EXPECT_EQ(j["max_difference_lsb"], 9);
    EXPECT_EQ(j["first_differences"][0]["voxel"], (std::vector<int>{87, 11, 19}));
    EXPECT_EQ(j["first_differences"][0]["a"], old);
  }
}

TEST(AtlasDiff, LargestDifference16Bit) {
  BrickAtlas a = lineAtlas(16, 0, 1);
  BrickAtlas b = a;
  a.setSample(0, 0, 0, 0, -32767);
  b.setSample(0, 0, 0, 0, 32767);
  EXPECT_EQ(diffAtlases(a, b).maxDifferenceLsb, 65534);
}

TEST(AtlasDiff, SamplesMatchedByCoordinateAndOrderReported) {
  BrickAtlas a = lineAtlas(8, 0, 4);
  BrickAtlas b = lineAtlas(8, 0, 4);
  // B holds the same bricks in reverse order.
  std::reverse(b.coords.begin(), b.coords.end());
  BrickAtlas rev = b;
  for (size_t i = 0; i < 4; ++i)
    std::copy_n(a.samples.begin() + long(512 * (3 - i)), 512, rev.samples.begin() + long(512 * i));
  AtlasDiff d = diffAtlases(a, rev);
  EXPECT_EQ(d.common, 4u);
  EXPECT_EQ(d.differingSamples, 0u);
  EXPECT_TRUE(d.brickOrderDiffers);
  EXPECT_FALSE(d.identical());  // the order is part of the contract
  EXPECT_TRUE(contains(diffToText(d), "brick order differs")) << diffToText(d);
  EXPECT_TRUE(nlohmann::json::parse(diffToJson(d))["brick_order_differs"].get<bool>());

  // A changed sample in the reordered B is found at the right brick.
  rev.setSample(0, 0, 0, 0, rev.sample(0, 0, 0, 0) == 5 ? 6 : 5);  // B's brick 0 = (3, 1, 2)
  d = diffAtlases(a, rev);
  EXPECT_EQ(d.differingSamples, 1u);
  ASSERT_EQ(d.firstDifferences.size(), 1u);
  EXPECT_EQ(d.firstDifferences[0].brick, (std::array<uint32_t, 3>{3, 1, 2}));
}

TEST(AtlasDiff, HeaderDifferences) {
  BrickAtlas a = lineAtlas(8, 0, 2);
  BrickAtlas b = a;
  b.voxelSize = 0.01;
  AtlasDiff d = diffAtlases(a, b);
  ASSERT_EQ(d.headerDifferences.size(), 1u);
  EXPECT_EQ(d.headerDifferences[0], "voxel_size: 0.02 vs 0.01");
  EXPECT_FALSE(d.samplesCompared);
  EXPECT_FALSE(d.identical());  // a header difference alone makes them different
  EXPECT_TRUE(contains(diffToText(d), "samples: not compared")) << diffToText(d);

  b = a;
  b.origin[1] = -0.5;
  b.leafLevel = 4;
  b.band = 0.16f;
  d = diffAtlases(a, b);
  ASSERT_EQ(d.headerDifferences.size(), 3u);
  EXPECT_EQ(d.headerDifferences[0], "origin: (-1, -1, -1) vs (-1, -0.5, -1)");
  EXPECT_EQ(d.headerDifferences[1], "leaf_level: 3 vs 4");
  EXPECT_EQ(d.headerDifferences[2], "band: 0.08 vs 0.16");

  // Different quantization: the integers mean different distances, so none are compared.
  BrickAtlas c = lineAtlas(16, 0, 2);
  d = diffAtlases(a, c);
  ASSERT_EQ(d.headerDifferences.size(), 1u);
  EXPECT_EQ(d.headerDifferences[0], "quant_bits: 8 vs 16");
  EXPECT_EQ(d.common, 2u);
  EXPECT_EQ(d.differingSamples, 0u);
  auto j = nlohmann::json::parse(diffToJson(d));
  EXPECT_FALSE(j["samples_compared"].get<bool>());
  EXPECT_EQ(j["header_differences"][0], "quant_bits: 8 vs 16");
}

TEST(AtlasDiff, ListsAreCutToMaxListed) {
  BrickAtlas a = lineAtlas(8, 0, 30);   // x = 0..29
  BrickAtlas b = lineAtlas(8, 20, 30);  // x = 20..49
  for (uint32_t s = 0; s < 7; ++s) b.setSample(s, s, 0, 0, b.sample(s, s, 0, 0) == 0 ? 1 : 0);
  AtlasDiff d = diffAtlases(a, b, 3);
  EXPECT_EQ(d.onlyInA.size(), 20u);  // all of them are kept
  EXPECT_EQ(d.onlyInB.size(), 20u);
  EXPECT_EQ(d.common, 10u);
  EXPECT_EQ(d.differingSamples, 7u);
  ASSERT_EQ(d.firstDifferences.size(), 3u);
  // In A's brick order: A's bricks 20, 21, 22 (x = 20, 21, 22).
  for (uint32_t i = 0; i < 3; ++i) {
    EXPECT_EQ(d.firstDifferences[i].brick[0], 20 + i);
    EXPECT_EQ(d.firstDifferences[i].x, i);
  }
  std::string text = diffToText(d);
  EXPECT_TRUE(contains(text,
                       "only in A: 20 bricks\n  (0, 1, 2)\n  (1, 1, 2)\n  (2, 1, 2)\n"
                       "  ... and 17 more\n"))
      << text;
  auto j = nlohmann::json::parse(diffToJson(d));
  EXPECT_EQ(j["only_in_a_count"], 20);
  EXPECT_EQ(j["only_in_a"].size(), 3u);
  EXPECT_EQ(j["first_differences"].size(), 3u);
  EXPECT_EQ(diffAtlases(a, b).firstDifferences.size(), 7u);
}
