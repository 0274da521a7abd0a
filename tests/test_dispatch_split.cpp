// The construction's dispatches are bounded (issue 13, "long dispatches split"): replaying the
// plan's indirect arguments as write_args computes them (shaders/lib/scan.h, the same
// functions the shader runs) with every level as full as its pool allows, no dispatch of a
// list-walking pass does more than BuildOptions::dispatchWork edit evaluations
// (core/passes/dispatch_split.h), and the ranges of a split pass cover its items exactly once.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "core/generate.h"
#include "core/grid.h"
#include "core/passes/dispatch_split.h"
#include "core/passes/pass_list.h"
#include "shaders/lib/scan.h"
#include "small_plan.h"

namespace bl {
namespace {

using passes::ConstructionPlan;
using passes::Pass;
using passes::ShaderId;

struct PlanCase {
  ConstructionPlan plan;
  BuildOptions options;
};

PlanCase planFor(const Scene& scene, BuildOptions o, passes::Capacities caps) {
  auto grid = makeGrid(scene, o);
  EXPECT_TRUE(grid.ok()) << grid.error();
  auto plan = passes::planConstruction(*grid, o, gpuEdits(scene, *grid), caps,
                                       passes::PlanLimits{256, 1ull << 40});
  EXPECT_TRUE(plan.ok()) << plan.error();
  return {std::move(*plan), o};
}

// Bricks counted at level l when the level holds `fill` (0..1) of what it can: its pool's
// capacity and 64^l.
uint32_t levelCount(const ConstructionPlan& plan, uint32_t level, double fill) {
  uint64_t most = 1;
  for (uint32_t k = 0; k < level && most < plan.capacities.bricks; ++k) most *= BL_CHILDREN;
  return uint32_t(double(std::min<uint64_t>(most, plan.capacities.bricks)) * fill);
}

// The first item of a list-walking pass's dispatch (its constants' firstItem).
uint32_t firstItem(const Pass& p) {
  const std::string pass = passes::passName(p.shader);
  if (pass == "count_children") return p.constantsAs<glsl::ChildrenConstants>().firstItem;
  if (pass == "cull_edits") return p.constantsAs<glsl::CullEditsConstants>().firstItem;
  EXPECT_EQ(pass, "evaluate_bricks") << p.label;
  return p.constantsAs<glsl::EvaluateBricksConstants>().firstItem;
}

struct Replay {
  uint64_t maxWork = 0;        // the most work of one dispatch
  uint32_t splitPasses = 0;    // passes recorded as more than one dispatch
  uint32_t evalDispatches = 0;
};

// Replays the plan's dispatches of list-walking passes with every level at `fill`.
Replay replay(const PlanCase& c, double fill) {
  const ConstructionPlan& plan = c.plan;
  struct Source {
    uint32_t counter, length, range;
  };
  std::map<uint32_t, Source> blocks;  // args block -> what write_args wrote into it
  // label without the range suffix -> items covered, in order
  std::map<std::string, std::vector<std::pair<uint32_t, uint32_t>>> covered;
  std::map<std::string, uint32_t> itemsOf;
  Replay out;
  for (const Pass& p : plan.passes) {
    if (p.shader == ShaderId::WriteArgs) {
      const auto a = p.constantsAs<glsl::WriteArgsConstants>();
      for (uint32_t r = 0; r < p.dispatch.groups[0]; ++r)
        blocks[a.firstArgs / BL_ARGS_BLOCK + r] = {a.countCounter, a.rangeLength, r};
      continue;
    }
    const uint64_t perItem = passes::workPerItem(p.shader, plan.editCount);
    if (perItem == 0) continue;
    EXPECT_TRUE(p.dispatch.indirect()) << p.label;
    const uint32_t entryIndex = uint32_t(p.dispatch.argsOffset / sizeof(glsl::DispatchArgs));
    const uint32_t entry = entryIndex % BL_ARGS_BLOCK;
    EXPECT_TRUE(blocks.count(entryIndex / BL_ARGS_BLOCK)) << p.label << ": no write_args";
    if (!blocks.count(entryIndex / BL_ARGS_BLOCK)) continue;
    const Source src = blocks.at(entryIndex / BL_ARGS_BLOCK);
    EXPECT_GE(src.counter, BL_CTR_BRICKS) << p.label;
    EXPECT_LE(src.counter, BL_CTR_BRICKS + BL_MAX_LEVELS) << p.label;
    const uint32_t n = levelCount(plan, src.counter - BL_CTR_BRICKS, fill);
    const uint32_t items = src.length ? glsl::rangeItems(n, src.range, src.length) : n;
    const uint32_t groups = glsl::argsGroups(items, entry);
    const uint32_t perGroup = entry == BL_ARGS_PER_THREAD ? BL_WG_LINEAR : 1;
    const uint32_t first = firstItem(p);  // the shader skips items at or past n
    const uint32_t end = std::min<uint64_t>(uint64_t(first) + uint64_t(groups) * perGroup, n);
    const uint64_t work = uint64_t(end > first ? end - first : 0) * perItem;
    EXPECT_LE(work, c.options.dispatchWork) << p.label << ": " << end - first << " items";
    out.maxWork = std::max(out.maxWork, work);
    const std::string name = p.label.substr(0, p.label.find(" ["));
    if (end > first) covered[name].push_back({first, end});
    itemsOf[name] = n;
    if (p.label != name && src.range == 1) ++out.splitPasses;
    if (passes::passName(p.shader) == std::string("evaluate_bricks")) ++out.evalDispatches;
  }
  for (auto& [name, ranges] : covered) {
    std::sort(ranges.begin(), ranges.end());
    uint32_t at = 0;
    for (auto [first, end] : ranges) {
      EXPECT_EQ(first, at) << name << ": a gap or an overlap at item " << at;
      at = end;
    }
    EXPECT_EQ(at, itemsOf[name]) << name << ": items left out";
  }
  return out;
}

Scene drops(uint32_t edits) { return dropsScene({.edits = edits, .seed = 3, .voxelSize = 0.01}); }

TEST(DispatchSplit, UnculledEvaluationOfAThousandEditsIsSplitAndBounded) {
  BuildOptions o;
  o.cull = false;
  const PlanCase c = planFor(drops(1024), o, {300000, 1});
  for (double fill : {1.0, 0.37, 0.001, 0.0}) {
    const Replay r = replay(c, fill);
    EXPECT_LE(r.maxWork, o.dispatchWork);
  }
  const Replay full = replay(c, 1.0);
  // 300000 bricks x 1024 edits x 512 = 1.6e14 evaluations: 2048 bricks (2^30) per dispatch.
  EXPECT_EQ(full.evalDispatches, (300000 + 2047) / 2048);
  EXPECT_GT(full.splitPasses, 1u);  // count_children too, at the deep levels
  EXPECT_GT(full.maxWork, o.dispatchWork / 2) << "ranges far shorter than the bound";
}

TEST(DispatchSplit, CulledPassesAreBoundedToo) {
  BuildOptions o;
  const PlanCase c = planFor(drops(4096), o, {200000, 4000000});
  for (double fill : {1.0, 0.5, 0.01}) replay(c, fill);
  EXPECT_GT(replay(c, 1.0).splitPasses, 2u);
}

TEST(DispatchSplit, ASmallBoundSplitsEveryListPassOfASmallScene) {
  BuildOptions o;
  o.dispatchWork = 512 * 3;  // 3 bricks of one edit per evaluate_bricks dispatch
  const PlanCase c = planFor(testing_plan::oneEditScene(Shape::Sphere, {1, 0, 0, 0}), o,
                             {5000, 50000});
  for (double fill : {1.0, 0.3, 0.0}) replay(c, fill);
  const Replay r = replay(c, 1.0);
  const uint32_t leaves = levelCount(c.plan, c.plan.leafLevel, 1.0);  // 64^2 < 5000 here
  EXPECT_EQ(r.evalDispatches, (leaves + 2) / 3);
  // Thread-per-item cull passes: whole workgroups (64 items) per range, none straddling two.
  for (const Pass& p : c.plan.passes) {
    if (p.shader == ShaderId::CullEditsCount || p.shader == ShaderId::CullEditsWriteLeaf) {
      EXPECT_EQ(firstItem(p) % BL_WG_LINEAR, 0u) << p.label;
    }
  }
}

// LOD's coarse evaluate_bricks (level leaf - 1) is split like the leaves' and covers its bricks.
TEST(DispatchSplit, TheCoarsePassIsSplitToo) {
  BuildOptions o;
  o.lod = true;
  o.dispatchWork = 512 * 3;
  const PlanCase c = planFor(testing_plan::oneEditScene(Shape::Sphere, {1, 0, 0, 0}), o,
                             {5000, 50000, 0, 0, 5000});
  for (double fill : {1.0, 0.3, 0.0}) replay(c, fill);
  const uint32_t leaves = levelCount(c.plan, c.plan.leafLevel, 1.0);
  const uint32_t coarse = levelCount(c.plan, c.plan.leafLevel - 1, 1.0);
  EXPECT_EQ(replay(c, 1.0).evalDispatches, (leaves + 2) / 3 + (coarse + 2) / 3);
}

TEST(DispatchSplit, SmallBuildsKeepOneDispatchPerPass) {
  BuildOptions o;
  Scene s = drops(16);
  const PlanCase c = planFor(s, o, {5000, 50000});
  for (const Pass& p : c.plan.passes) EXPECT_EQ(p.label.find(" ["), std::string::npos) << p.label;
  EXPECT_EQ(replay(c, 1.0).splitPasses, 0u);
}

TEST(DispatchSplit, RangeLengthModel) {
  using passes::rangeLength;
  // evaluate_bricks: 512 evaluations per edit per brick.
  EXPECT_EQ(passes::workPerItem(ShaderId::EvaluateBricks8, 1024), 512u * 1024);
  EXPECT_EQ(passes::workPerItem(ShaderId::CountChildren, 10), 640u);
  EXPECT_EQ(passes::workPerItem(ShaderId::BuildChildren, 1024), 0u);  // not a list walk
  EXPECT_EQ(rangeLength(ShaderId::EvaluateBricks8, 1024, 1000, 1ull << 30, 1), 1000u);
  EXPECT_EQ(rangeLength(ShaderId::EvaluateBricks8, 1024, 100000, 1ull << 30, 1), 2048u);
  EXPECT_EQ(rangeLength(ShaderId::CullEditsCountLeaf, 65535, 1u << 20, 1ull << 30, 64), 2048u);
  // At least one aligned group, even when one item alone is over the bound.
  EXPECT_EQ(rangeLength(ShaderId::EvaluateBricks8, 65535, 100, 1000, 1), 1u);
  EXPECT_EQ(rangeLength(ShaderId::CullEditsCount, 65535, 1000, 10, 64), 64u);
  // Never more than kMaxRanges ranges (the direct dispatch of their write_args).
  const uint32_t items = 1u << 26;
  const uint32_t len = rangeLength(ShaderId::EvaluateBricks8, 65535, items, 1ull << 30, 1);
  EXPECT_LE((items + len - 1) / len, passes::kMaxRanges);
}

// A range wider than one row of the dispatch grid (BL_DISPATCH_WIDTH workgroups) is whole rows:
// write_args' grid covers whole rows, so a partial last row would run the next range's first
// items a second time, concurrently with that range.
TEST(DispatchSplit, RangesWiderThanARowAreWholeRows) {
  using passes::rangeLength;
  struct Case {
    ShaderId shader;
    uint32_t edits;
    uint32_t align;
  };
  for (const Case& c : {Case{ShaderId::EvaluateBricks8, 3, 1}, Case{ShaderId::EvaluateBricks8, 1, 1},
                        Case{ShaderId::CountChildren, 5, 1},
                        Case{ShaderId::CullEditsCountLeaf, 7, 64}}) {
    for (uint32_t items : {3u << 20, 10000000u, 100000000u}) {
      const uint32_t len = rangeLength(c.shader, c.edits, items, 1ull << 30, c.align);
      const uint64_t row = uint64_t(BL_DISPATCH_WIDTH) * c.align;
      SCOPED_TRACE(std::string(passes::shaderVariantName(c.shader)) + ", " +
                   std::to_string(items) + " items: length " + std::to_string(len));
      EXPECT_EQ(len % c.align, 0u);
      if (len < items && len > row) {
        EXPECT_EQ(len % row, 0u);
      }
      EXPECT_LE((uint64_t(items) + len - 1) / len, passes::kMaxRanges);
    }
  }
  // evaluate_bricks with 3 edits: 2^30 / 1536 = 699050 bricks, 21.3 rows, down to 21 rows.
  EXPECT_EQ(rangeLength(ShaderId::EvaluateBricks8, 3, 10000000, 1ull << 30, 1),
            21u * BL_DISPATCH_WIDTH);
}

}  // namespace
}  // namespace bl
