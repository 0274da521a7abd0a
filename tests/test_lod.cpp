// LOD's coarse bricks on the CPU reference (BuildOptions::lod, docs/DESIGN.md "LOD: coarse
// bricks"): the leaves do not change by a byte, a coarse sample where a leaf sample lies is that
// sample (same position, so the same float: the same colour, and stored integers over the two
// bands that stand for it), every coarse sample is the full edit
// list's value, the header and bricks are level leaf - 1's, and a coarse pool that overflows
// grows and gives the same bytes. Culled == unculled for the coarse level: test_culling.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <numeric>
#include <string>

#include "core/atlas_diff.h"
#include "core/generate.h"
#include "core/passes/capacity.h"
#include "core/reference/reference.h"
#include "core/reference/replay.h"
#include "core/scene_json.h"
#include "shaders/lib/hierarchy.h"

namespace bl {
namespace {

using Coord = std::array<uint32_t, 3>;

BuildOutput build(const Scene& s, BuildOptions o) {
  auto r = reference::construct(s, o);
  EXPECT_TRUE(r.ok()) << r.error();
  return r.ok() ? std::move(*r) : BuildOutput{};
}

BuildOptions lodOptions(uint32_t bits = 8, bool color = true) {
  BuildOptions o;
  o.lod = true;
  o.quantBits = bits;
  o.color = color;
  return o;
}

// The bundled default scene (13 edits: a few hundred coarse bricks at its voxel size).
Scene defaultScene() {
  auto scene = loadScene(BL_SOURCE_DIR "/scenes/default.json");
  EXPECT_TRUE(scene.ok()) << scene.error();
  return scene.ok() ? *scene : Scene{};
}

std::vector<Scene> bundledScenes() {
  std::vector<Scene> out;
  for (const auto& entry : std::filesystem::directory_iterator(BL_SOURCE_DIR "/scenes")) {
    if (entry.path().extension() != ".json") continue;
    auto scene = loadScene(entry.path().string());
    EXPECT_TRUE(scene.ok()) << scene.error();
    if (scene.ok()) out.push_back(std::move(*scene));
  }
  EXPECT_GE(out.size(), 3u);
  return out;
}

uint32_t floatBits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

// The leaf atlas and every leaf figure of two builds are the same; "" or the first difference.
std::string sameLeaves(const BuildOutput& a, const BuildOutput& b) {
  if (a.atlas.coords != b.atlas.coords) return "leaf coordinates differ";
  if (a.atlas.samples != b.atlas.samples) return "leaf samples differ";
  if (a.atlas.colors != b.atlas.colors) return "leaf colours differ";
  if (a.atlas.editCounts != b.atlas.editCounts) return "leaf edit counts differ";
  if (a.report.bricksPerLevel != b.report.bricksPerLevel) return "bricks per level differ";
  if (a.report.listEntriesPerLevel != b.report.listEntriesPerLevel) return "list entries differ";
  if (a.report.editsPerBrick.total != b.report.editsPerBrick.total) return "edits per brick differ";
  const BrickAtlas& x = a.atlas;
  const BrickAtlas& y = b.atlas;
  if (x.voxelSize != y.voxelSize || x.origin != y.origin || x.leafLevel != y.leafLevel ||
      x.band != y.band || x.quantBits != y.quantBits)
    return "leaf headers differ";
  return "";
}

// Coarse samples that coincide with a leaf sample (the coarse voxel 28c + 4s is a leaf brick's
// 7b + t, t in 0..7, for a leaf brick the build kept): each has the leaf sample's position bit
// for bit, and the same stored value and colour. Returns how many were compared.
// The values q / qmax * band stands for (floor(clamp(f / band, -1, 1) * qmax + 0.5) = q), as a
// closed range widened by a float rounding of the quantization; saturated ends are open.
std::pair<double, double> quantizedRange(int32_t q, float band, float qmax) {
  const double slack = 1e-5 * band, inf = std::numeric_limits<double>::infinity();
  const double lo = q <= -qmax ? -inf : (q - 0.5) / qmax * band - slack;
  const double hi = q >= qmax ? inf : (q + 0.5) / qmax * band + slack;
  return {lo, hi};
}
bool quantizedRangesOverlap(int32_t a, float bandA, int32_t b, float bandB, float qmax) {
  const auto ra = quantizedRange(a, bandA, qmax), rb = quantizedRange(b, bandB, qmax);
  return ra.first <= rb.second && rb.first <= ra.second;
}

uint64_t expectCoincidentSamplesMatch(const BuildOutput& out, const std::string& what) {
  const BrickAtlas& leaves = out.atlas;
  EXPECT_EQ(leaves.coarser.size(), 1u) << what;
  if (leaves.coarser.size() != 1) return 0;
  const BrickAtlas& coarse = leaves.coarser[0];
  std::map<Coord, size_t> leafIndex;
  for (size_t b = 0; b < leaves.brickCount(); ++b) leafIndex[leaves.coords[b]] = b;
  const uint32_t coarseCells = out.grid.cells[out.grid.leafLevel - 1];
  EXPECT_EQ(coarseCells, 4u * BL_BRICK_CELLS);
  const float halfVoxel = out.grid.halfVoxel;
  uint64_t compared = 0, mismatches = 0;
  for (size_t j = 0; j < coarse.brickCount(); ++j) {
    const Coord& c = coarse.coords[j];
    for (uint32_t z = 0; z < 8; ++z)
      for (uint32_t y = 0; y < 8; ++y)
        for (uint32_t x = 0; x < 8; ++x) {
          const uint32_t s[3] = {x, y, z};
          // Per axis: the leaf bricks whose samples hold this voxel (two on a shared face).
          std::array<std::vector<std::pair<uint32_t, uint32_t>>, 3> axis;  // (brick, sample)
          for (int a = 0; a < 3; ++a) {
            const uint32_t v = c[a] * coarseCells + s[a] * 4;
            axis[a].push_back({v / 7, v % 7});
            if (v % 7 == 0 && v > 0) axis[a].push_back({v / 7 - 1, 7});
          }
          const glsl::vec3 pc = glsl::brickSamplePosition(glsl::uvec3(c[0], c[1], c[2]), x, y, z,
                                                          coarseCells, halfVoxel);
          for (auto [bx, tx] : axis[0])
            for (auto [by, ty] : axis[1])
              for (auto [bz, tz] : axis[2]) {
                auto it = leafIndex.find({bx, by, bz});
                if (it == leafIndex.end()) continue;
                const glsl::vec3 pl =
                    glsl::leafSamplePosition(glsl::uvec3(bx, by, bz), tx, ty, tz, halfVoxel);
                EXPECT_TRUE(floatBits(pc.x) == floatBits(pl.x) &&
                            floatBits(pc.y) == floatBits(pl.y) &&
                            floatBits(pc.z) == floatBits(pl.z))
                    << what << ": positions differ";
                ++compared;
                // The coarse level stores over its own band (Grid::coarseBand): the two
                // integers must stand for value ranges that hold one float, the field there.
                const bool same =
                    quantizedRangesOverlap(leaves.sample(it->second, tx, ty, tz), leaves.band,
                                           coarse.sample(j, x, y, z), coarse.band,
                                           leaves.qmax()) &&
                    (!leaves.hasColors() ||
                     coarse.color(j, x, y, z) == leaves.color(it->second, tx, ty, tz));
                if (!same && mismatches++ < 5)
                  ADD_FAILURE() << what << ": coarse brick " << j << " sample " << x << "," << y
                                << "," << z << " = " << coarse.sample(j, x, y, z)
                                << ", the leaf sample there = "
                                << leaves.sample(it->second, tx, ty, tz);
              }
        }
  }
  EXPECT_EQ(mismatches, 0u) << what;
  return compared;
}

// The generalized sample position is the leaf formula for leaves (the same integer, so the same
// float), and a coarse sample at a leaf sample's voxel has its position bit for bit.
TEST(Lod, SamplePositionOfLeavesIsUnchanged) {
  const float halfVoxels[] = {0.025f, 0.0033f, 0.5f, 1e-4f};
  for (float h : halfVoxels)
    for (uint32_t c = 0; c < 300; c += 7)
      for (uint32_t s = 0; s < 8; ++s) {
        const glsl::uvec3 cc(c, c / 2 + 1, 299 - c);
        const glsl::vec3 general = glsl::brickSamplePosition(cc, s, 7 - s, s / 2, 7, h);
        const glsl::vec3 old((float((cc.x * 7 + s) * 2)) * h, (float((cc.y * 7 + 7 - s) * 2)) * h,
                             (float((cc.z * 7 + s / 2) * 2)) * h);
        ASSERT_EQ(floatBits(general.x), floatBits(old.x));
        ASSERT_EQ(floatBits(general.y), floatBits(old.y));
        ASSERT_EQ(floatBits(general.z), floatBits(old.z));
        ASSERT_EQ(floatBits(glsl::leafSamplePosition(cc, s, 7 - s, s / 2, h).x), floatBits(old.x));
        // Coarse brick c, sample s: voxel 28c + 4s = leaf brick 4c + (4s / 7), sample 4s % 7.
        const glsl::vec3 coarse = glsl::brickSamplePosition(cc, s, s, s, 28, h);
        const glsl::vec3 leaf = glsl::leafSamplePosition(
            glsl::uvec3(cc.x * 4 + 4 * s / 7, cc.y * 4 + 4 * s / 7, cc.z * 4 + 4 * s / 7),
            4 * s % 7, 4 * s % 7, 4 * s % 7, h);
        ASSERT_EQ(floatBits(coarse.x), floatBits(leaf.x));
        ASSERT_EQ(floatBits(coarse.z), floatBits(leaf.z));
      }
}

// LOD adds the coarse level and changes nothing else: the leaf atlas, colours, edit counts and
// every per-level figure are those of the build without LOD, on random and bundled scenes, 8
// and 16 bits, with and without colour; without LOD there is no coarse level.
TEST(Lod, LeavesAreByteIdenticalWithAndWithoutLod) {
  RandomSceneOptions opt;
  opt.minEdits = 2;
  opt.maxEdits = 12;
  opt.voxelSize = 0.04;
  std::vector<Scene> scenes = bundledScenes();
  for (uint64_t seed = 1; seed <= 150; ++seed) scenes.push_back(randomScene(seed * 31, opt));
  size_t coarse = 0;
  for (size_t i = 0; i < scenes.size(); ++i) {
    const uint32_t bits = i % 3 == 1 ? 16 : 8;
    const bool color = i % 4 != 2;
    BuildOptions off = lodOptions(bits, color);
    off.lod = false;
    const BuildOutput a = build(scenes[i], off);
    const BuildOutput b = build(scenes[i], lodOptions(bits, color));
    ASSERT_EQ(sameLeaves(a, b), "") << "scene " << i;
    EXPECT_TRUE(a.atlas.coarser.empty());
    EXPECT_FALSE(a.report.coarseBricks.has_value());
    EXPECT_FALSE(a.report.coarseMemoryBytes.has_value());
    ASSERT_EQ(b.atlas.coarser.size(), 1u);
    coarse += b.atlas.coarser[0].brickCount();
  }
  EXPECT_GT(coarse, 500u);
}

// coarser[0] is an atlas of level leaf - 1: voxel 4x, leaf level one less, the leaves' origin,
// band and quantization; its bricks are the level's (count, Morton order, children of level
// leaf - 2's bricks), with the level's edit-list lengths; the report's figures match it.
TEST(Lod, CoarseLevelIsTheLevelAboveTheLeaves) {
  for (uint32_t bits : {8u, 16u})
    for (bool color : {true, false}) {
      SCOPED_TRACE(std::to_string(bits) + " bits" + (color ? ", colour" : ""));
      const BuildOutput out = build(defaultScene(), lodOptions(bits, color));
      ASSERT_EQ(out.atlas.coarser.size(), 1u);
      const BrickAtlas& c = out.atlas.coarser[0];
      const uint32_t level = out.grid.leafLevel - 1;
      EXPECT_EQ(c.voxelSize, out.atlas.voxelSize * 4);
      EXPECT_EQ(c.leafLevel, out.atlas.leafLevel - 1);
      EXPECT_EQ(c.origin, out.atlas.origin);
      EXPECT_EQ(c.band, out.grid.coarseBand);  // its own band: 4 coarse voxels, or the saturation
      EXPECT_EQ(c.band, std::min(out.grid.saturation, 4 * out.atlas.band));
      EXPECT_GT(c.band, out.atlas.band);
      EXPECT_EQ(c.quantBits, out.atlas.quantBits);
      ASSERT_EQ(c.brickCount(), out.report.bricksPerLevel[level]);
      ASSERT_GT(c.brickCount(), 20u);
      EXPECT_TRUE(c.hasSamples());
      EXPECT_EQ(c.hasColors(), color);
      EXPECT_TRUE(c.coarser.empty());
      ASSERT_EQ(c.editCounts.size(), c.brickCount());
      EXPECT_EQ(std::accumulate(c.editCounts.begin(), c.editCounts.end(), uint64_t(0)),
                out.report.listEntriesPerLevel[level]);
      auto morton = [](const Coord& k) {
        uint64_t m = 0;
        for (int bit = 0; bit < 21; ++bit)
          for (int a = 0; a < 3; ++a) m |= uint64_t((k[a] >> bit) & 1) << (3 * bit + a);
        return m;
      };
      for (size_t i = 1; i < c.brickCount(); ++i)
        ASSERT_LT(morton(c.coords[i - 1]), morton(c.coords[i]));
      // Every leaf is a child of a coarse brick.
      std::map<Coord, bool> parents;
      for (const Coord& k : c.coords) parents[k] = true;
      for (const Coord& k : out.atlas.coords)
        ASSERT_TRUE(parents.count({k[0] / 4, k[1] / 4, k[2] / 4}));
      ASSERT_TRUE(out.report.coarseBricks.has_value());
      EXPECT_EQ(*out.report.coarseBricks, c.brickCount());
      EXPECT_EQ(*out.report.coarseMemoryBytes, c.samples.size() + c.colors.size() * 4);
    }
}

// Where a coarse sample and a leaf sample lie at the same voxel, they are the same float (both
// are the full list's value there: docs/DESIGN.md, "LOD: coarse bricks"): the same colour, and
// integers over the leaf band and the coarse band that stand for one value.
TEST(Lod, CoincidentSamplesEqualTheLeafSamples) {
  uint64_t compared = 0;
  std::vector<Scene> scenes = bundledScenes();
  for (uint64_t seed = 1; seed <= 40; ++seed)
    scenes.push_back(randomScene(seed * 977, RandomSceneOptions{.voxelSize = 0.03}));
  DropsOptions d;
  d.edits = 160;
  d.voxelSize = 0.05;
  scenes.push_back(dropsScene(d));
  for (size_t i = 0; i < scenes.size(); ++i) {
    const uint32_t bits = i % 2 ? 16 : 8;
    compared += expectCoincidentSamplesMatch(build(scenes[i], lodOptions(bits, true)),
                                             "scene " + std::to_string(i));
    if (HasFailure()) break;
  }
  EXPECT_GT(compared, 10000u) << "too few coincident samples to prove anything";
}

// Every coarse sample is the full edit list evaluated at its position from +C, quantized: the
// claim itself, without the unculled build in between.
TEST(Lod, CoarseSamplesAreTheFullListsValues) {
  size_t bricks = 0;
  for (uint64_t seed : {0u, 3u, 17u, 29u, 101u}) {
    const Scene s = seed ? randomScene(seed, RandomSceneOptions{.minEdits = 4, .voxelSize = 0.04})
                         : defaultScene();
    const BuildOutput out = build(s, lodOptions(seed % 2 ? 16 : 8, false));
    ASSERT_EQ(out.atlas.coarser.size(), 1u);
    const BrickAtlas& c = out.atlas.coarser[0];
    const Grid& g = out.grid;
    const glsl::LevelConstants lc = g.coarseLevelConstants();
    const std::vector<glsl::Edit> edits = gpuEdits(s, g);
    std::vector<uint32_t> all(edits.size());
    std::iota(all.begin(), all.end(), 0u);
    uint64_t mismatches = 0;
    for (size_t j = 0; j < c.brickCount(); ++j)
      for (uint32_t i = 0; i < 512; ++i) {
        const uint32_t x = i % 8, y = i / 8 % 8, z = i / 64;
        const glsl::vec3 p =
            glsl::brickSamplePosition(glsl::uvec3(c.coords[j][0], c.coords[j][1], c.coords[j][2]),
                                      x, y, z, lc.brickCells, lc.halfVoxel);
        const float f =
            reference::evaluateList(edits, all.data(), uint32_t(all.size()), p, lc.saturation);
        mismatches += glsl::quantizeDistance(f, lc.invBand, lc.qmax) != c.sample(j, x, y, z);
      }
    EXPECT_EQ(mismatches, 0u) << "seed " << seed;
    bricks += c.brickCount();
  }
  EXPECT_GT(bricks, 200u);
}

// The plan: without LOD no coarse pass and no coarse slots; with it, the passes of the build
// without LOD, then (after the leaf evaluate_bricks) the coarse slots' check, its arguments and
// the coarse evaluate_bricks of level leaf - 1 reading the counter of the leaves for its slots,
// and an atlas and colours of bricks + coarse slots.
TEST(Lod, PlanAddsOnlyTheCoarsePass) {
  const Scene s = randomScene(7, RandomSceneOptions{.voxelSize = 0.03});
  BuildOptions o;
  auto grid = makeGrid(s, o);
  ASSERT_TRUE(grid.ok());
  const auto edits = gpuEdits(s, *grid);
  const passes::PlanLimits limits{4096, UINT64_MAX};
  auto off = passes::planConstruction(*grid, o, edits, {5000, 50000}, limits);
  ASSERT_TRUE(off.ok()) << off.error();
  EXPECT_FALSE(off->lod);
  EXPECT_EQ(off->coarseCapacity, 0u);
  o.lod = true;
  EXPECT_FALSE(passes::planConstruction(*grid, o, edits, {5000, 50000}, limits).ok())
      << "LOD needs coarse slots";
  auto on = passes::planConstruction(*grid, o, edits, {5000, 50000, 0, 0, 1000}, limits);
  ASSERT_TRUE(on.ok()) << on.error();
  EXPECT_TRUE(on->lod);
  EXPECT_EQ(on->coarseCapacity, 1000u);
  const uint32_t leaf = grid->leafLevel;
  EXPECT_EQ(on->coarseBricks, on->brickPools[(leaf - 1) % 2]);
  // The leaf passes are the same passes (labels, shaders, constants, bindings).
  std::vector<const passes::Pass*> extra;
  size_t k = 0;
  for (const passes::Pass& p : on->passes) {
    if (k < off->passes.size() && p.label == off->passes[k].label) {
      EXPECT_EQ(p.shader, off->passes[k].shader);
      EXPECT_EQ(p.bindings.size(), off->passes[k].bindings.size());
      // 4096 slots a row either way here, so even evaluate_bricks' atlas layout is the same.
      EXPECT_EQ(std::memcmp(&p.constants, &off->passes[k].constants, sizeof p.constants), 0)
          << p.label;
      ++k;
    } else {
      extra.push_back(&p);
    }
  }
  EXPECT_EQ(k, off->passes.size());
  ASSERT_EQ(extra.size(), 3u);
  EXPECT_EQ(extra[0]->shader, passes::ShaderId::CheckBudget);
  const auto check = extra[0]->constantsAs<glsl::CheckBudgetConstants>();
  EXPECT_EQ(check.totalCounter, BL_CTR_BRICKS + leaf - 1);
  EXPECT_EQ(check.capacity, 1000u);
  EXPECT_EQ(check.overflowKind, BL_OVERFLOW_COARSE_SLOTS);
  EXPECT_EQ(extra[1]->shader, passes::ShaderId::WriteArgs);
  EXPECT_EQ(extra[2]->shader, passes::ShaderId::EvaluateBricks8);
  const auto ev = extra[2]->constantsAs<glsl::EvaluateBricksConstants>();
  EXPECT_EQ(ev.level.index, leaf - 1);
  EXPECT_EQ(ev.level.brickCells, 28u);
  EXPECT_EQ(ev.slotBaseCounter, BL_CTR_BRICKS + leaf);
  for (const passes::Pass& p : off->passes) {
    if (passes::passName(p.shader) == std::string("evaluate_bricks")) {
      EXPECT_EQ(p.constantsAs<glsl::EvaluateBricksConstants>().slotBaseCounter, 0u);
    }
  }
  const auto& atlas = on->resource(on->atlas);
  EXPECT_GE(uint64_t(atlas.extent[0] / 8) * (atlas.extent[1] / 8) * (atlas.extent[2] / 8), 6000u);
  EXPECT_EQ(on->resource(on->colors).bytes, 6000ull * 512 * 4);
  EXPECT_EQ(off->resource(off->colors).bytes, 5000ull * 512 * 4);
}

// Too few coarse slots: the CPU replay records BL_OVERFLOW_COARSE_SLOTS at level leaf - 1 with
// the level's count and evaluates nothing into the atlas's coarse slots; grown, the same plan
// gives every coarse brick.
TEST(Lod, CoarseOverflowIsRecordedAndGrown) {
  const Scene s = defaultScene();
  BuildOptions o = lodOptions();
  auto grid = makeGrid(s, o);
  ASSERT_TRUE(grid.ok());
  const auto edits = gpuEdits(s, *grid);
  const passes::PlanLimits limits{4096, UINT64_MAX};
  const passes::Capacities tiny{20000, 400000, 0, 0, 2};
  auto plan = passes::planConstruction(*grid, o, edits, tiny, limits);
  ASSERT_TRUE(plan.ok()) << plan.error();
  reference::HostMemory memory(*plan);
  reference::replayPlan(*plan, memory, 2);
  const uint32_t* counters = memory.as<uint32_t>(plan->counters);
  const uint32_t level = grid->leafLevel - 1;
  const uint32_t need = counters[BL_CTR_BRICKS + level];
  ASSERT_GT(need, 2u);
  EXPECT_EQ(counters[BL_CTR_OVERFLOW_KIND], BL_OVERFLOW_COARSE_SLOTS);
  EXPECT_EQ(counters[BL_CTR_OVERFLOW_LEVEL], level);
  EXPECT_EQ(counters[BL_CTR_OVERFLOW_NEED], need);
  auto grown = passes::grownCapacities(*grid, o, tiny, {BL_OVERFLOW_COARSE_SLOTS, level, need});
  ASSERT_TRUE(grown.ok()) << grown.error();
  EXPECT_GE(grown->coarseSlots, need);
  EXPECT_LE(grown->coarseSlots, tiny.bricks);
  EXPECT_EQ(grown->bricks, tiny.bricks);
  EXPECT_EQ(grown->listEntries, tiny.listEntries);
  auto again = passes::planConstruction(*grid, o, edits, *grown, limits);
  ASSERT_TRUE(again.ok());
  reference::HostMemory second(*again);
  reference::replayPlan(*again, second, 2);
  EXPECT_EQ(second.as<uint32_t>(again->counters)[BL_CTR_OVERFLOW_KIND], 0u);
}

// The whole CPU build with a coarse first guess of one slot: it overflows, grows, and gives the
// same bytes as the default first guess.
TEST(Lod, TinyCoarseFirstGuessGivesTheSameBuild) {
  for (uint64_t seed : {5u, 6u}) {
    const Scene s = randomScene(seed, RandomSceneOptions{.minEdits = 4, .voxelSize = 0.025});
    BuildOptions o = lodOptions();
    const BuildOutput usual = build(s, o);
    o.coarseSlotsPerBrick = 0;  // a first guess of 1 slot
    auto grid = makeGrid(s, o);
    ASSERT_TRUE(grid.ok());
    ASSERT_EQ(passes::initialCapacities(*grid, o).coarseSlots, 1u);
    const BuildOutput grown = build(s, o);
    ASSERT_EQ(sameLeaves(usual, grown), "");
    ASSERT_EQ(grown.atlas.coarser.size(), 1u);
    EXPECT_GT(grown.atlas.coarser[0].brickCount(), 1u) << "no overflow to grow from";
    const CoarseDiff d = diffCoarseLevels(usual.atlas, grown.atlas);
    EXPECT_TRUE(d.identical()) << coarseDiffToText(d);
    EXPECT_EQ(usual.atlas.coarser[0].editCounts, grown.atlas.coarser[0].editCounts);
  }
}

TEST(Lod, CoarseCapacityPolicy) {
  const Scene s = randomScene(9, RandomSceneOptions{});
  BuildOptions o = lodOptions();
  auto grid = makeGrid(s, o);
  ASSERT_TRUE(grid.ok());
  const passes::Capacities first = passes::initialCapacities(*grid, o);
  EXPECT_EQ(first.coarseSlots, first.bricks / 4);
  o.lod = false;
  EXPECT_EQ(passes::initialCapacities(*grid, o).coarseSlots, 0u);
  o.lod = true;
  // The bricks' growth carries the coarse slots along.
  auto g = passes::grownCapacities(*grid, o, first, {BL_OVERFLOW_BRICKS, 2, first.bricks + 1ull});
  ASSERT_TRUE(g.ok());
  EXPECT_GT(g->coarseSlots, first.coarseSlots);
  EXPECT_LE(g->coarseSlots, g->bricks);
  // A coarse overflow: at least the need, at most the bricks' pool.
  auto c = passes::grownCapacities(*grid, o, first,
                                   {BL_OVERFLOW_COARSE_SLOTS, 1, first.coarseSlots + 1ull});
  ASSERT_TRUE(c.ok());
  EXPECT_GT(c->coarseSlots, first.coarseSlots);
  EXPECT_LE(c->coarseSlots, first.bricks);
  // Past the brick budget: the user's wording, naming the option.
  o.brickBudget = 100;
  auto e = passes::grownCapacities(*grid, o, first, {BL_OVERFLOW_COARSE_SLOTS, 1, 150});
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error(),
            passes::budgetError("coarse bricks", 1, 150, 100, grid->voxelSize, "--brick-budget"));
}

// diffCoarseLevels: identical coarse levels, a changed sample, a changed colour, a missing level
// and a level without samples are told apart.
TEST(Lod, CoarseDiff) {
  const Scene s = randomScene(21, RandomSceneOptions{.voxelSize = 0.04});
  const BuildOutput a = build(s, lodOptions());
  BuildOutput b = build(s, lodOptions());
  ASSERT_EQ(a.atlas.coarser.size(), 1u);
  EXPECT_TRUE(diffCoarseLevels(a.atlas, b.atlas).identical());
  EXPECT_EQ(coarseDiffToText(diffCoarseLevels(a.atlas, b.atlas)), "coarse levels: identical\n");
  b.atlas.coarser[0].samples[100] ^= 1;
  CoarseDiff d = diffCoarseLevels(a.atlas, b.atlas);
  EXPECT_FALSE(d.identical());
  ASSERT_EQ(d.levels.size(), 1u);
  EXPECT_EQ(d.levels[0].differingSamples, 1u);
  b.atlas.coarser[0].samples[100] ^= 1;
  b.atlas.coarser[0].colors[7] ^= 0x100;
  EXPECT_EQ(diffCoarseLevels(a.atlas, b.atlas).levels[0].differingColors, 1u);
  b.atlas.coarser[0].samples.clear();
  b.atlas.coarser[0].colors.clear();
  d = diffCoarseLevels(a.atlas, b.atlas);
  EXPECT_FALSE(d.identical());
  EXPECT_NE(coarseDiffToText(d).find("samples: stored vs none"), std::string::npos)
      << coarseDiffToText(d);
  b.atlas.coarser.clear();
  d = diffCoarseLevels(a.atlas, b.atlas);
  EXPECT_FALSE(d.identical());
  EXPECT_EQ(d.levelsA, 1u);
  EXPECT_EQ(d.levelsB, 0u);
  // The leaves alone (`bricklayer diff`) are still identical.
  EXPECT_TRUE(diffAtlases(a.atlas, b.atlas).identical());
}

}  // namespace
}  // namespace bl
