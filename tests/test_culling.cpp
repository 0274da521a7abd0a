// Culling is exact, nothing is lost, and the construction is deterministic.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/atlas_diff.h"
#include "core/generate.h"
#include "core/reference/reference.h"

using namespace bl;

namespace {

// With `lod` the coarse level too (BuildOptions::lod), which compareAtlases then compares.
BuildOutput buildOrDie(const Scene& s, bool cull, unsigned threads = 0, bool lod = false) {
  BuildOptions o;
  o.cull = cull;
  o.threads = threads;
  o.lod = lod;
  auto r = reference::construct(s, o);
  EXPECT_TRUE(r.ok()) << r.error();
  return r.ok() ? std::move(*r) : BuildOutput{};
}

// Returns an empty string when identical, else a description of the first difference.
std::string compareAtlases(const BrickAtlas& a, const BrickAtlas& b) {
  if (a.coords.size() != b.coords.size())
    return "brick counts " + std::to_string(a.coords.size()) + " vs " +
           std::to_string(b.coords.size());
  for (size_t i = 0; i < a.coords.size(); ++i)
    if (a.coords[i] != b.coords[i]) return "brick " + std::to_string(i) + " coordinates differ";
  for (size_t i = 0; i < a.samples.size(); ++i)
    if (a.samples[i] != b.samples[i])
      return "brick " + std::to_string(i / 512) + " sample " + std::to_string(i % 512) + ": " +
             std::to_string(int8_t(a.samples[i])) + " vs " + std::to_string(int8_t(b.samples[i]));
  if (a.colors.size() != b.colors.size()) return "one atlas has colours, the other not";
  for (size_t i = 0; i < a.colors.size(); ++i)
    if (a.colors[i] != b.colors[i])
      return "brick " + std::to_string(i / 512) + " sample " + std::to_string(i % 512) +
             ": colour " + std::to_string(a.colors[i]) + " vs " + std::to_string(b.colors[i]);
  // LOD: the coarse levels, byte for byte (header, bricks in order, samples, colours).
  if (const CoarseDiff d = diffCoarseLevels(a, b); !d.identical()) return coarseDiffToText(d);
  return "";
}

}  // namespace

// The central claim of docs/DESIGN.md: dropping edits never changes a stored byte or a brick.
// With LOD (docs/DESIGN.md, "LOD: coarse bricks"): nor a byte of the coarse level, evaluated
// from the culled lists of level leaf - 1.
TEST(Culling, ExactOnThousandRandomScenes) {
  RandomSceneOptions opt;
  opt.minEdits = 2;
  opt.maxEdits = 12;
  opt.voxelSize = 0.05;
  uint64_t culledEntries = 0, fullEntries = 0, bricks = 0, coarse = 0;
  for (uint64_t seed = 1; seed <= 1000; ++seed) {
    Scene s = randomScene(seed, opt);
    BuildOutput culled = buildOrDie(s, true, 0, true);
    BuildOutput full = buildOrDie(s, false, 0, true);
    ASSERT_EQ(compareAtlases(culled.atlas, full.atlas), "") << "seed " << seed;
    ASSERT_EQ(culled.report.bricksPerLevel, full.report.bricksPerLevel) << "seed " << seed;
    ASSERT_EQ(culled.atlas.coarser.size(), 1u) << "seed " << seed;
    culledEntries += culled.report.editsPerBrick.total;
    fullEntries += full.report.editsPerBrick.total;
    bricks += culled.atlas.brickCount();
    coarse += culled.atlas.coarser[0].brickCount();
  }
  // Culling must actually remove work, or the test proves nothing.
  EXPECT_GT(bricks, 10000u);
  EXPECT_GT(coarse, 1000u);
  EXPECT_LT(double(culledEntries), 0.8 * double(fullEntries));
  std::printf(
      "1000 scenes: %llu leaf bricks, %.2f edits/brick culled vs %.2f unculled; %llu "
      "coarse bricks\n",
      (unsigned long long)bricks, double(culledEntries) / double(bricks),
      double(fullEntries) / double(bricks), (unsigned long long)coarse);
}

// A long chain of overlapping smooth blends at fine resolution: the dependency case.
TEST(Culling, ExactOnSmoothChains) {
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    Scene s;
    s.voxelSize = 0.02;
    for (int i = 0; i < 24; ++i) {
      Edit e;
      e.shape = i % 3 == 0 ? Shape::Box : Shape::Sphere;
      e.params = e.shape == Shape::Box ? std::array<double, 4>{0.12, 0.08, 0.1, 0.02}
                                       : std::array<double, 4>{0.1 + 0.01 * double(i % 5), 0, 0, 0};
      double t = double(i) * 0.09;
      e.position = {t - 1.0, 0.15 * std::sin(t * 3.0 + double(seed)), 0.1 * std::cos(t * 2.0)};
      e.blend = 0.05 + 0.03 * double((i + seed) % 4);
      e.op = (i % 7 == 6) ? Op::Subtract : Op::Union;
      s.edits.push_back(e);
    }
    BuildOutput culled = buildOrDie(s, true, 0, true), full = buildOrDie(s, false, 0, true);
    ASSERT_EQ(compareAtlases(culled.atlas, full.atlas), "") << "seed " << seed;
    ASSERT_FALSE(culled.atlas.coarser.empty());
    // Every kept smooth edit widens the thresholds (docs/DESIGN.md), so chains cull less.
    EXPECT_LT(culled.report.editsPerBrick.mean, 0.75 * full.report.editsPerBrick.mean);
  }
}

// Every leaf-resolution cell whose corners change sign (dense brute force over the whole grid
// plus a margin outside it, full edit list) lies inside a leaf brick.
TEST(Construction, NothingIsLost) {
  RandomSceneOptions opt;
  opt.minEdits = 1;
  opt.maxEdits = 8;
  opt.voxelSize = 0.1;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    Scene s = randomScene(seed * 7919, opt);
    BuildOutput out = buildOrDie(s, true);
    const Grid& g = out.grid;
    std::set<std::array<uint32_t, 3>> bricks(out.atlas.coords.begin(), out.atlas.coords.end());
    auto edits = gpuEdits(s, g);
    std::vector<uint32_t> all(edits.size());
    for (uint32_t i = 0; i < all.size(); ++i) all[i] = i;
    const int64_t n = int64_t(g.cells[0]);  // voxels per axis of the grid
    const int64_t margin = 7;
    const int64_t m = n + 2 * margin + 1;
    // Sample the field at every voxel corner (as float, from grid-relative integer positions).
    std::vector<float> f(size_t(m * m * m));
    for (int64_t z = 0; z < m; ++z)
      for (int64_t y = 0; y < m; ++y)
        for (int64_t x = 0; x < m; ++x) {
          glsl::vec3 p(float(x - margin) * float(g.voxelSize),
                       float(y - margin) * float(g.voxelSize),
                       float(z - margin) * float(g.voxelSize));
          f[size_t((z * m + y) * m + x)] =
              reference::evaluateList(edits, all.data(), uint32_t(all.size()), p, g.saturation);
        }
    uint64_t surfaceCells = 0;
    for (int64_t z = 0; z + 1 < m; ++z)
      for (int64_t y = 0; y + 1 < m; ++y)
        for (int64_t x = 0; x + 1 < m; ++x) {
          bool neg = false, pos = false;
          for (int c = 0; c < 8; ++c) {
            float v = f[size_t(((z + (c >> 2)) * m + y + ((c >> 1) & 1)) * m + x + (c & 1))];
            neg |= v <= 0;
            pos |= v >= 0;
          }
          if (!(neg && pos)) continue;
          ++surfaceCells;
          int64_t cx = x - margin, cy = y - margin, cz = z - margin;
          ASSERT_TRUE(cx >= 0 && cy >= 0 && cz >= 0 && cx < n && cy < n && cz < n)
              << "seed " << seed << ": surface outside the grid at cell " << cx << "," << cy << ","
              << cz;
          std::array<uint32_t, 3> b{uint32_t(cx / 7), uint32_t(cy / 7), uint32_t(cz / 7)};
          ASSERT_TRUE(bricks.count(b)) << "seed " << seed << ": surface cell " << cx << "," << cy
                                       << "," << cz << " is in no leaf brick";
        }
    EXPECT_GT(surfaceCells, 0u) << "seed " << seed;
  }
}

TEST(Construction, DeterministicAcrossThreadCounts) {
  RandomSceneOptions opt;
  opt.minEdits = 10;
  opt.maxEdits = 20;
  opt.voxelSize = 0.01;
  // The first scene of the sequence with enough bricks to split across threads.
  Scene s;
  BuildOutput one;
  for (uint64_t seed = 4242; one.atlas.brickCount() < 500; ++seed) {
    s = randomScene(seed, opt);
    one = buildOrDie(s, true, 1);
    ASSERT_LT(seed, 4342u) << "no random scene with 500 bricks";
  }
  for (unsigned t : {2u, 3u, 8u}) {
    BuildOutput other = buildOrDie(s, true, t);
    EXPECT_EQ(compareAtlases(one.atlas, other.atlas), "") << t << " threads";
    EXPECT_EQ(one.report.listEntriesPerLevel, other.report.listEntriesPerLevel);
  }
  BuildOutput again = buildOrDie(s, true, 2);
  EXPECT_EQ(compareAtlases(one.atlas, again.atlas), "");
}

TEST(Construction, LeavesAreInMortonOrder) {
  RandomSceneOptions opt;
  opt.voxelSize = 0.04;
  Scene s = randomScene(77, opt);
  BuildOutput out = buildOrDie(s, true);
  auto morton = [](const std::array<uint32_t, 3>& c) {
    uint64_t m = 0;
    for (int bit = 0; bit < 21; ++bit)
      for (int a = 0; a < 3; ++a) m |= uint64_t((c[a] >> bit) & 1) << (3 * bit + a);
    return m;
  };
  ASSERT_GT(out.atlas.brickCount(), 10u);
  for (size_t i = 1; i < out.atlas.brickCount(); ++i)
    ASSERT_LT(morton(out.atlas.coords[i - 1]), morton(out.atlas.coords[i])) << i;
}

// A scene 10,000 units from the origin gives the same bricks and samples as at the origin.
TEST(Construction, FarFromOriginBuildsTheSame) {
  RandomSceneOptions opt;
  opt.voxelSize = 0.05;
  Scene s = randomScene(31337, opt);
  Scene far = s;
  for (Edit& e : far.edits) {
    e.position[0] += 10000.0;
    e.position[1] -= 7500.0;
    e.position[2] += 12000.0;
  }
  BuildOutput a = buildOrDie(s, true), b = buildOrDie(far, true);
  ASSERT_EQ(a.atlas.brickCount(), b.atlas.brickCount());
  EXPECT_EQ(a.atlas.coords, b.atlas.coords);
  size_t differing = 0;
  int maxDiff = 0;
  for (size_t i = 0; i < a.atlas.samples.size(); ++i) {
    int d = std::abs(int(int8_t(a.atlas.samples[i])) - int(int8_t(b.atlas.samples[i])));
    differing += d != 0;
    maxDiff = std::max(maxDiff, d);
  }
  // Translations are rounded to float relative to the grid, so samples may move by 1 LSB.
  EXPECT_LE(maxDiff, 1);
  EXPECT_LT(double(differing), 0.01 * double(a.atlas.samples.size()));
}

// The benchmark's kind of scene: many overlapping smooth blends, lists longer than 64 edits at
// the upper levels (the write half walks again from the last restart) and at most 64 below
// (it copies the count half's mask), restarts where a drop swallows its neighbours.
TEST(Culling, ExactOnDrops) {
  for (uint64_t seed : {1u, 2u}) {
    DropsOptions d;
    d.edits = 160;
    d.seed = seed;
    d.voxelSize = 0.06;
    Scene s = dropsScene(d);
    BuildOutput culled = buildOrDie(s, true, 0, true), full = buildOrDie(s, false, 0, true);
    ASSERT_FALSE(culled.atlas.coarser.empty());
    ASSERT_EQ(compareAtlases(culled.atlas, full.atlas), "") << "seed " << seed;
    ASSERT_EQ(culled.report.bricksPerLevel, full.report.bricksPerLevel) << "seed " << seed;
    EXPECT_GT(culled.report.listEntriesPerLevel[1], 64 * culled.report.bricksPerLevel[1] / 2)
        << "the upper lists should be long enough to take the walking path";
    EXPECT_LT(culled.report.editsPerBrick.mean, 0.25 * full.report.editsPerBrick.mean);
  }
}
