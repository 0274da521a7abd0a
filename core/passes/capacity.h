// capacity.h — how big the GPU pools start, and what happens when one overflows: the build
// is repeated with larger pools up to the budgets of BuildOptions (grow-and-rebuild), and a
// total above a budget is the same error the CPU reference gives (core/reference/construct.cpp).
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "../grid.h"
#include "../result.h"
#include "pass_list.h"

namespace bl::passes {

// The first overflow of a GPU build, as recorded in the counters buffer.
struct Overflow {
  uint32_t kind = 0;  // BL_OVERFLOW_BRICKS or BL_OVERFLOW_LISTS
  uint32_t level = 0;
  uint64_t need = 0;  // saturates at 0xffffffff
};

// A first guess from the size of the surface bounds, at most the budgets.
Capacities initialCapacities(const Grid& grid, const BuildOptions& options);

// The pools for the next try after `overflow`, or the budget error when a budget is exceeded.
Result<Capacities> grownCapacities(const Grid& grid, const BuildOptions& options,
                                   const Capacities& current, const Overflow& overflow);

// Grow-and-rebuild, for any GPU backend: plans the construction, runs it with `run` (plan ->
// Result<R>, R with `std::optional<Overflow> overflow`), and while the GPU reports an overflow
// grows the pools and runs again; the budget error once a budget is exceeded.
template <class R, class RunFn>
Result<R> runGrowing(const Grid& grid, const BuildOptions& options,
                     const std::vector<glsl::Edit>& edits, const PlanLimits& limits, RunFn&& run) {
  Capacities caps = initialCapacities(grid, options);
  for (;;) {
    auto plan = planConstruction(grid, options, edits, caps, limits);
    if (!plan) return Error{plan.error()};
    Result<R> r = run(*plan);
    if (!r || !r->overflow) return r;
    auto grown = grownCapacities(grid, options, caps, *r->overflow);
    if (!grown) return Error{grown.error()};
    caps = *grown;
  }
}

// The CPU reference's wording: "voxel_size V needs N WHAT at level L, more than the budget of B
// (raise OPTION or use a larger voxel size)".
std::string budgetError(const char* what, uint32_t level, uint64_t need, uint64_t budget,
                        double voxelSize, const char* option);

}  // namespace bl::passes
