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
  if (options.mesh) {
    const uint64_t v = uint64_t(c.bricks) * std::max<uint32_t>(options.meshVerticesPerBrick, 1);
    c.meshVertices = clampTo(v, kMaxCapacity);
    c.meshTriangles = clampTo(2 * v, kMaxCapacity);  // about two triangles a vertex
  }
  // LOD: level leaf - 1 holds about a sixteenth of the leaves near a surface (a brick's
  // children on it: 4^2 of 64); a quarter (the default coarseSlotsPerBrick) leaves room, and
  // never more than the bricks' pool.
  if (options.lod)
    c.coarseSlots = clampTo(
        uint64_t(std::clamp(options.coarseSlotsPerBrick, 0.0, 1.0) * double(c.bricks)), c.bricks);
  return c;
}

Result<Capacities> grownCapacities(const Grid& grid, const BuildOptions& options,
                                   const Capacities& current, const Overflow& o) {
  if (o.kind == BL_OVERFLOW_MESH_VERTICES || o.kind == BL_OVERFLOW_MESH_TRIANGLES) {
    // The totals are exact (the leaf level is complete): what was needed, no budget but the
    // device's memory (fittedPlan) and the largest count a uint holds.
    if (o.need > kMaxCapacity)
      return Error{"the mesh has more than 4294967294 vertices or triangles; use a larger voxel size"};
    Capacities c = current;
    (o.kind == BL_OVERFLOW_MESH_VERTICES ? c.meshVertices : c.meshTriangles) = uint32_t(o.need);
    return c;
  }
  if (o.kind == BL_OVERFLOW_COARSE_SLOTS) {
    // The total is exact (level leaf - 1 is complete) and fits the bricks' pool, so it is
    // within the brick budget; a quarter more (or double, as other pools grow), at most the
    // bricks' pool, which level leaf - 1 never exceeds.
    if (o.need > options.brickBudget || o.need > current.bricks)
      return Error{budgetError("coarse bricks", o.level, o.need,
                               std::min<uint64_t>(options.brickBudget, current.bricks),
                               grid.voxelSize, "--brick-budget")};
    Capacities c = current;
    const uint64_t want = std::max<uint64_t>(o.need + o.need / 4, 2ull * current.coarseSlots);
    c.coarseSlots = uint32_t(std::max<uint64_t>(o.need, std::min<uint64_t>(want, current.bricks)));
    return c;
  }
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
    if (current.meshVertices) {  // the mesh pools follow the bricks
      c.meshVertices = clampTo(uint64_t(double(current.meshVertices) * grow), kMaxCapacity);
      c.meshTriangles = clampTo(uint64_t(double(current.meshTriangles) * grow), kMaxCapacity);
    }
    if (current.coarseSlots)  // so do LOD's coarse slots
      c.coarseSlots = clampTo(uint64_t(double(current.coarseSlots) * grow), c.bricks);
  } else {
    c.listEntries = clampTo(want, options.listBudget);
  }
  if (c.bricks == current.bricks && c.listEntries == current.listEntries)  // cannot grow further
    return Error{budgetError(bricks ? "bricks" : "edit-list entries", o.level, o.need, cur,
                             grid.voxelSize, bricks ? "--brick-budget" : "--list-budget")};
  return c;
}

uint64_t planBytes(const ConstructionPlan& plan) {
  uint64_t total = 0;
  for (const ResourceDesc& d : plan.resources) total += d.sizeInBytes();
  return total;
}

namespace {
// "12.35 GB (12345678901 bytes)", "3.20 MB (3200000 bytes)": decimal units, as device memory
// is usually quoted.
std::string bytesText(uint64_t bytes) {
  char buf[80];
  const bool gb = bytes >= 1000000000;
  std::snprintf(buf, sizeof buf, "%.2f %s (%llu bytes)", double(bytes) / (gb ? 1e9 : 1e6),
                gb ? "GB" : "MB", (unsigned long long)bytes);
  return buf;
}
}  // namespace

std::string memoryError(const Grid& grid, uint64_t needBytes, const Capacities& floor,
                        const PlanLimits& limits) {
  const double avail = double(std::max<uint64_t>(limits.memoryBytes, 1));
  // Two significant digits, rounded up, so the suggestion is not below the estimate.
  double voxel = grid.voxelSize * std::sqrt(double(needBytes) / avail);
  const double unit = std::pow(10.0, std::floor(std::log10(voxel)) - 1);
  voxel = std::ceil(voxel / unit - 1e-6) * unit;
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "voxel_size %g needs at least %s of GPU memory (pools for %u bricks and %u "
                "edit-list entries per level), more than the %s available (%s); a voxel size of "
                "at least %.2g or fewer edits should fit",
                grid.voxelSize, bytesText(needBytes).c_str(), floor.bricks, floor.listEntries,
                bytesText(limits.memoryBytes).c_str(),
                limits.memorySource.empty() ? "device memory" : limits.memorySource.c_str(), voxel);
  return buf;
}

Result<ConstructionPlan> fittedPlan(const Grid& grid, const BuildOptions& options,
                                    const std::vector<glsl::Edit>& edits, const Capacities& caps,
                                    const Capacities& floor, const PlanLimits& limits) {
  auto fits = [&](const Result<ConstructionPlan>& p) {
    return p.ok() && (limits.memoryBytes == 0 || planBytes(*p) <= limits.memoryBytes);
  };
  auto plan = planConstruction(grid, options, edits, caps, limits);
  if (fits(plan)) return plan;
  auto low = planConstruction(grid, options, edits, floor, limits);
  if (!low) return low;  // a buffer or image limit, already one clear line
  if (!fits(low)) return Error{memoryError(grid, planBytes(*low), floor, limits)};
  // Capacities floor + t (caps - floor): the largest t in [0, 1] that fits, by bisection (the
  // plan's bytes grow with t; 20 steps get within 1e-6 of it).
  auto at = [&](double t) {
    auto between = [t](uint32_t lo, uint32_t hi) {
      return lo + uint32_t(t * double(hi - std::min(hi, lo)));
    };
    Capacities c;
    c.bricks = between(floor.bricks, caps.bricks);
    c.listEntries = between(floor.listEntries, caps.listEntries);
    c.meshVertices = between(floor.meshVertices, caps.meshVertices);
    c.meshTriangles = between(floor.meshTriangles, caps.meshTriangles);
    c.coarseSlots = between(floor.coarseSlots, caps.coarseSlots);
    return c;
  };
  double lo = 0, hi = 1;
  for (int i = 0; i < 20; ++i) {
    const double mid = 0.5 * (lo + hi);
    auto p = planConstruction(grid, options, edits, at(mid), limits);
    if (fits(p)) {
      lo = mid;
      low = std::move(p);
    } else {
      hi = mid;
    }
  }
  return low;
}

}  // namespace bl::passes
