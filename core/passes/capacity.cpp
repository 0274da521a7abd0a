// capacity.cpp — first pool sizes and grow-and-rebuild (see capacity.h).
#include "capacity.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace bl::passes {

namespace {
constexpr uint64_t kMaxCapacity = 0xfffffffeull;  // totals saturate at 0xffffffff on the GPU
constexpr uint64_t kMinBricks = 4096;
constexpr uint64_t kMinListEntries = 16384;

uint32_t clampTo(uint64_t want, uint64_t budget) {
  return uint32_t(std::max<uint64_t>(1, std::min({want, budget, kMaxCapacity})));
}
}  // namespace

std::string budgetError(const char* what, uint32_t level, uint64_t need, uint64_t budget,
                        double voxelSize, const char* option) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "voxel_size %g needs %llu %s at level %u, more than the budget of %llu "
                "(raise %s or use a larger voxel size)",
                voxelSize, (unsigned long long)need, what, level, (unsigned long long)budget,
                option);
  return buf;
}

Capacities initialCapacities(const Grid& grid, const BuildOptions& options) {
  // Leaf bricks near a surface: about twice the bounds' surface area in leaf-brick faces.
  double side = grid.brickSide(grid.leafLevel);
  double area = 0;
  const Aabb& b = grid.surfaceBounds;
  double e[3];
  for (int i = 0; i < 3; ++i) e[i] = std::max(b.hi[i] - b.lo[i], 0.0) + 2 * grid.voxelSize;
  area = 2 * (e[0] * e[1] + e[1] * e[2] + e[0] * e[2]);
  double bricks = 2.0 * area / (side * side);
  uint64_t want = std::max<uint64_t>(kMinBricks, uint64_t(std::min(bricks, 1e12)));
  Capacities c;
  c.bricks = clampTo(want, options.brickBudget);
  uint64_t perBrick = std::min<uint64_t>(std::max<uint32_t>(grid.editCount, 1), 8);
  c.listEntries = clampTo(std::max<uint64_t>(kMinListEntries, c.bricks * perBrick),
                          options.listBudget);
  return c;
}

Result<Capacities> grownCapacities(const Grid& grid, const BuildOptions& options,
                                   const Capacities& current, const Overflow& o) {
  const bool bricks = o.kind == BL_OVERFLOW_BRICKS;
  const uint64_t budget = bricks ? options.brickBudget : options.listBudget;
  if (o.need > budget)
    return Error{bricks ? budgetError("bricks", o.level, o.need, budget, grid.voxelSize, "--brick-budget")
                        : budgetError("edit-list entries", o.level, o.need, budget, grid.voxelSize,
                                      "--list-budget")};
  // Deeper levels usually hold more: allow 4x per remaining level, and at least double.
  uint32_t remaining = grid.leafLevel > o.level ? grid.leafLevel - o.level : 0;
  double factor = std::pow(4.0, double(std::min(remaining, 6u))) * 1.25;
  Capacities c = current;
  uint64_t cur = bricks ? current.bricks : current.listEntries;
  uint64_t want = std::max<uint64_t>(uint64_t(double(o.need) * factor), 2 * cur);
  if (bricks) {
    c.bricks = clampTo(want, options.brickBudget);
    double grow = double(c.bricks) / double(current.bricks);
    c.listEntries = clampTo(uint64_t(double(current.listEntries) * grow), options.listBudget);
  } else {
    c.listEntries = clampTo(want, options.listBudget);
  }
  if (c.bricks == current.bricks && c.listEntries == current.listEntries)  // cannot grow further
    return Error{budgetError(bricks ? "bricks" : "edit-list entries", o.level, o.need, cur,
                             grid.voxelSize, bricks ? "--brick-budget" : "--list-budget")};
  return c;
}

}  // namespace bl::passes
