// The compute trace path's cell table (shaders/lib/trace_cells.h, CPU reference
// core/render/cell_table.h) on real leaf lists: it finds every leaf brick at its own index from
// its coordinate, and no brick where the atlas has none; the plan's grid covers the leaves.
#include <gtest/gtest.h>

#include <set>

#include "core/reference/reference.h"
#include "core/render/brick_index.h"
#include "core/render/cell_table.h"
#include "core/render/render_step.h"
#include "core/scene_json.h"
#include "shaders/lib/hierarchy.h"
#include "shaders/lib/trace_cells.h"

using namespace bl;
using namespace bl::render;

namespace {

// The cell grid the render step plans for `atlas`.
glsl::TraceCellGrid planGrid(const BrickAtlas& atlas) {
  RenderOptions ro;
  ro.width = 16;
  ro.height = 16;
  ro.camera = defaultCamera(atlas, 16, 16);
  passes::ConstructionPlan plan;
  plan.atlasSlots = {1, 1, 1};
  RenderStepInput in = renderStepInput(atlas, ro, plan, {8, 8, 8}, uint32_t(atlas.brickCount()));
  auto step = planRenderStep(in);
  EXPECT_TRUE(step.ok());
  EXPECT_EQ(step->cells.grid.leafBricks, atlas.brickCount());
  EXPECT_EQ(step->cells.bytes, 4 * (8 + 4 * step->cells.cellCount));
  return step->cells.grid;
}

void expectFindsEveryLeaf(const BrickAtlas& atlas) {
  ASSERT_GT(atlas.brickCount(), 0u);
  const glsl::TraceCellGrid grid = planGrid(atlas);
  const std::vector<uint32_t> table = buildCellTable(atlas.coords, grid);
  std::set<std::array<uint32_t, 3>> present(atlas.coords.begin(), atlas.coords.end());
  for (uint32_t b = 0; b < atlas.brickCount(); ++b)
    ASSERT_EQ(findInCellTable(table, atlas.coords[b]), b) << "brick " << b;
  // Every position of every cell: a leaf exactly where the atlas has one.
  size_t empty = 0;
  for (uint32_t z = 0; z < grid.dims.z * 4; ++z)
    for (uint32_t y = 0; y < grid.dims.y * 4; ++y)
      for (uint32_t x = 0; x < grid.dims.x * 4; ++x) {
        const std::array<uint32_t, 3> c{grid.lo.x * 4 + x, grid.lo.y * 4 + y, grid.lo.z * 4 + z};
        if (present.count(c)) continue;
        ++empty;
        ASSERT_EQ(findInCellTable(table, c), UINT32_MAX);
      }
  EXPECT_GT(empty, 0u);
  // The same index as the CPU tracer's lookup.
  const BrickIndex index(atlas);
  for (uint32_t b = 0; b < atlas.brickCount(); b += 7) {
    const auto& c = atlas.coords[b];
    EXPECT_EQ(index.find({int64_t(c[0]), int64_t(c[1]), int64_t(c[2])}), b);
  }
}

TEST(CellTable, FindsEveryLeafOfTheDefaultScene) {
  auto scene = loadScene(BL_SOURCE_DIR "/scenes/default.json");
  ASSERT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error());
  scene->voxelSize = 0.04;  // a quicker build; the leaf list is as Morton-ordered at any size
  auto out = reference::construct(*scene, BuildOptions{});
  ASSERT_TRUE(out.ok()) << out.error();
  expectFindsEveryLeaf(out->atlas);
}

TEST(CellTable, ChildSlotIsTheMortonIndexOfTheChildOffset) {
  for (uint32_t m = 0; m < 64; ++m) {
    const glsl::uvec3 o = glsl::childOffset(m);
    EXPECT_EQ(glsl::cellChildSlot(glsl::uvec3(o.x + 8, o.y + 4, o.z + 12)), m);
  }
}

// Every box of child offsets: the mask holds exactly the slots inside it.
TEST(CellTable, BoxMaskHoldsExactlyTheSlotsInTheBox) {
  for (uint32_t box = 0; box < 4096; ++box) {
    const uint32_t ax = box & 3, bx = (box >> 2) & 3, ay = (box >> 4) & 3, by = (box >> 6) & 3,
                   az = (box >> 8) & 3, bz = (box >> 10) & 3;
    if (ax > bx || ay > by || az > bz) continue;
    const glsl::uvec2 m = glsl::cellBoxMask(glsl::uvec3(ax, ay, az), glsl::uvec3(bx, by, bz));
    for (uint32_t slot = 0; slot < 64; ++slot) {
      const glsl::uvec3 o = glsl::childOffset(slot);
      const bool inside =
          o.x >= ax && o.x <= bx && o.y >= ay && o.y <= by && o.z >= az && o.z <= bz;
      EXPECT_EQ(glsl::cellHasSlot(m.x, m.y, slot), inside) << "box " << box << " slot " << slot;
    }
  }
}

}  // namespace
