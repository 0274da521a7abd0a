// capacity.h — how big the GPU pools start, and what happens when one overflows: the build
// is repeated with larger pools up to the budgets of BuildOptions (grow-and-rebuild), and a
// total above a budget is the same error the CPU reference gives (core/reference/construct.cpp).
#pragma once
#include <cstdint>
#include <string>

#include "../grid.h"
#include "../result.h"
#include "pass_list.h"

namespace bl::passes {

// The first overflow of a GPU build, as recorded in the counters buffer.
struct Overflow {
  uint32_t kind = 0;   // BL_OVERFLOW_BRICKS or BL_OVERFLOW_LISTS
  uint32_t level = 0;
  uint64_t need = 0;   // saturates at 0xffffffff
};

// A first guess from the size of the surface bounds, at most the budgets.
Capacities initialCapacities(const Grid& grid, const BuildOptions& options);

// The pools for the next try after `overflow`, or the budget error when a budget is exceeded.
Result<Capacities> grownCapacities(const Grid& grid, const BuildOptions& options,
                                   const Capacities& current, const Overflow& overflow);

// The CPU reference's wording: "voxel_size V needs N WHAT at level L, more than the budget of B
// (raise OPTION or use a larger voxel size)".
std::string budgetError(const char* what, uint32_t level, uint64_t need, uint64_t budget,
                        double voxelSize, const char* option);

}  // namespace bl::passes
