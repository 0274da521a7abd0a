// small_plan.h — a construction plan of a one-edit scene (voxel 0.05, small fixed pools) for
// tests of what backends derive from the pass list, without building anything.
#pragma once
#include <gtest/gtest.h>

#include <array>

#include "core/grid.h"
#include "core/passes/pass_list.h"
#include "core/scene.h"

namespace bl::testing_plan {

// One edit at the origin, voxel size 0.05.
inline Scene oneEditScene(Shape shape, std::array<double, 4> params) {
  Scene s;
  s.voxelSize = 0.05;
  Edit e;
  e.shape = shape;
  e.params = params;
  s.edits.push_back(e);
  return s;
}

inline passes::ConstructionPlan smallPlan(Shape shape, std::array<double, 4> params, bool cull,
                                          uint32_t quantBits) {
  const Scene s = oneEditScene(shape, params);
  BuildOptions o;
  o.cull = cull;
  o.quantBits = quantBits;
  auto grid = makeGrid(s, o);
  EXPECT_TRUE(grid.ok()) << grid.error();
  auto plan = passes::planConstruction(*grid, o, gpuEdits(s, *grid), {5000, 50000},
                                       passes::PlanLimits{256, 1ull << 31});
  EXPECT_TRUE(plan.ok()) << plan.error();
  return std::move(*plan);
}

}  // namespace bl::testing_plan
