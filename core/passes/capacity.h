// capacity.h — how big the GPU pools start, and what happens when one overflows: the build
// is repeated with larger pools up to the budgets of BuildOptions (grow-and-rebuild), and a
// total above a budget is the same error the CPU reference gives (core/reference/construct.cpp).
#pragma once
#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "../grid.h"
#include "../result.h"
#include "pass_list.h"

namespace bl::passes {

// A budget (BuildOptions::brickBudget / listBudget) that never binds: a GPU build's pools then
// grow up to what the device's memory holds (PlanLimits::memoryBytes, fittedPlan).
constexpr uint64_t kNoBudget = UINT64_MAX;

// The first overflow of a GPU build, as recorded in the counters buffer.
struct Overflow {
  uint32_t kind = 0;  // BL_OVERFLOW_*
  uint32_t level = 0;
  uint64_t need = 0;  // saturates at 0xffffffff
};

// A first guess from the size of the surface bounds, at most the budgets.
Capacities initialCapacities(const Grid& grid, const BuildOptions& options);

// The pools for the next try after `overflow`, or the budget error when a budget is exceeded.
Result<Capacities> grownCapacities(const Grid& grid, const BuildOptions& options,
                                   const Capacities& current, const Overflow& overflow);

// Bytes of every resource of a plan: what a backend allocates for it.
uint64_t planBytes(const ConstructionPlan& plan);

// The plan for `caps` if it fits the device (limits: its memory, one storage buffer, one 3D
// image); else the plan for the largest capacities between `floor` and `caps` that fit (a grown
// pool may overshoot what the device holds; the floor is what the last run was short of). When
// not even `floor` fits: the plan's own error, or memoryError.
Result<ConstructionPlan> fittedPlan(const Grid& grid, const BuildOptions& options,
                                    const std::vector<glsl::Edit>& edits, const Capacities& caps,
                                    const Capacities& floor, const PlanLimits& limits);

// "voxel_size V needs at least N bytes of GPU memory (...), more than the M bytes available on
// <limits.memorySource>; a voxel size of at least V' or fewer edits should fit". `floor` is
// what was needed (leaf bricks scale with 1/voxel^2, so V' = V * sqrt(N / M), a lower bound
// when the shortage was found above the leaf level).
std::string memoryError(const Grid& grid, uint64_t needBytes, const Capacities& floor,
                        const PlanLimits& limits);

// Grow-and-rebuild, for any GPU backend: plans the construction, runs it with `run` (plan ->
// Result<R>, R with `std::optional<Overflow> overflow`), and while the GPU reports an overflow
// grows the pools and runs again; the budget error once a budget is exceeded, the memory error
// once the device's memory (PlanLimits::memoryBytes) cannot hold what the build needs. Each
// run's resources are released before the next one's are made.
template <class R, class RunFn>
Result<R> runGrowing(const Grid& grid, const BuildOptions& options,
                     const std::vector<glsl::Edit>& edits, const PlanLimits& limits, RunFn&& run) {
  Capacities caps = initialCapacities(grid, options);
  // The first guess is only a guess: any size that fits will do.
  Capacities floor{1, 1, options.mesh ? 1u : 0u, options.mesh ? 1u : 0u, options.lod ? 1u : 0u};
  for (;;) {
    auto plan = fittedPlan(grid, options, edits, caps, floor, limits);
    if (!plan) return plan.failure();
    caps = plan->capacities;
    std::optional<Overflow> overflow;
    {
      Result<R> r = run(*plan);
      if (!r || !r->overflow) return r;
      overflow = r->overflow;
    }  // the overflowed build's resources are freed here
    auto grown = grownCapacities(grid, options, caps, *overflow);
    if (!grown) return grown.failure();
    // At least what the GPU was short of; the rest of the growth only if the device has room.
    floor = caps;
    const uint32_t need = uint32_t(std::min<uint64_t>(overflow->need, 0xfffffffeull));
    switch (overflow->kind) {
      case BL_OVERFLOW_BRICKS: floor.bricks = need; break;
      case BL_OVERFLOW_LISTS: floor.listEntries = need; break;
      case BL_OVERFLOW_MESH_VERTICES: floor.meshVertices = need; break;
      case BL_OVERFLOW_COARSE_SLOTS: floor.coarseSlots = need; break;
      default: floor.meshTriangles = need; break;
    }
    floor.bricks = std::min(floor.bricks, grown->bricks);
    floor.listEntries = std::min(floor.listEntries, grown->listEntries);
    floor.meshVertices = std::min(floor.meshVertices, grown->meshVertices);
    floor.meshTriangles = std::min(floor.meshTriangles, grown->meshTriangles);
    floor.coarseSlots = std::min(floor.coarseSlots, grown->coarseSlots);
    caps = *grown;
  }
}

// The CPU reference's wording: "voxel_size V needs N WHAT at level L, more than the budget of B
// (raise OPTION or use a larger voxel size)".
std::string budgetError(const char* what, uint32_t level, uint64_t need, uint64_t budget,
                        double voxelSize, const char* option);

}  // namespace bl::passes
