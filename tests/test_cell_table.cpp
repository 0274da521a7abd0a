// The compute trace path's cell table (shaders/lib/trace_cells.h, CPU reference
// core/render/cell_table.h) on real leaf lists: it finds every leaf brick at its own index from
// its coordinate, and no brick where the atlas has none; the plan's top grid covers the leaves,
// with a page for each block that holds one; a leaf box far beyond a dense cell grid's size
// costs one word per empty superblock.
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
CellBuildDesc planCells(const BrickAtlas& atlas) {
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
  const glsl::TraceCellGrid& g = step->cells.grid;
  const glsl::uvec3 supers = glsl::traceSuperDims(g.dims);
  EXPECT_EQ(step->cells.superCount, uint64_t(supers.x) * supers.y * supers.z);
  EXPECT_EQ(step->cells.bytes, 4 * (8 + step->cells.superCount + uint64_t(g.blockPages) * 64 +
                                    uint64_t(step->cells.pageCount) * 256));
  EXPECT_NE(step->cells.head, nullptr);
  if (step->cells.head) {
    EXPECT_EQ(*step->cells.head, cellTableHead(atlas.coords, step->cells.grid).words);
  }
  // Planned for a ray-tracing path: the same grid and superblock count, no head, and the compute
  // path refuses that step rather than trace an empty table.
  in.cellTable = false;
  auto rays = planRenderStep(in);
  EXPECT_TRUE(rays.ok());
  EXPECT_EQ(rays->cells.head, nullptr);
  EXPECT_EQ(rays->cells.superCount, step->cells.superCount);
  EXPECT_EQ(rays->cells.grid.dims, step->cells.grid.dims);
  EXPECT_EQ(rays->cells.grid.lo, step->cells.grid.lo);
  EXPECT_EQ(rays->trace.constants.width, step->trace.constants.width);
  EXPECT_TRUE(computeTraceFits(step->cells).ok());
  const Status refused = computeTraceFits(rays->cells);
  EXPECT_FALSE(refused.ok());
  EXPECT_NE(refused.error().find("without the compute path's cell table"), std::string::npos);
  return step->cells;
}

// Blocks (side `leaves` leaf positions) that hold a leaf, counted from the coordinates
// themselves, blocks aligned to the grid's first block `lo` (leaf coordinate / 16).
size_t occupiedBlocks(const BrickAtlas& atlas, uint32_t leaves = 16, glsl::uvec3 lo = {0, 0, 0}) {
  std::set<std::array<uint32_t, 3>> blocks;
  for (const auto& c : atlas.coords)
    blocks.insert({(c[0] - lo.x * 16) / leaves, (c[1] - lo.y * 16) / leaves,
                   (c[2] - lo.z * 16) / leaves});
  return blocks.size();
}

void expectFindsEveryLeaf(const BrickAtlas& atlas) {
  ASSERT_GT(atlas.brickCount(), 0u);
  const CellBuildDesc cells = planCells(atlas);
  const glsl::TraceCellGrid grid = cells.grid;
  EXPECT_EQ(cells.pageCount, occupiedBlocks(atlas));
  EXPECT_EQ(grid.blockPages, occupiedBlocks(atlas, 64, grid.lo)) << "a block page a superblock";
  const std::vector<uint32_t> table = buildCellTable(atlas.coords, grid);
  EXPECT_EQ(4 * table.size(), cells.bytes);
  std::set<std::array<uint32_t, 3>> present(atlas.coords.begin(), atlas.coords.end());
  for (uint32_t b = 0; b < atlas.brickCount(); ++b)
    ASSERT_EQ(findInCellTable(table, atlas.coords[b]), b) << "brick " << b;
  // Every position of every block: a leaf exactly where the atlas has one.
  size_t empty = 0;
  for (uint32_t z = 0; z < grid.dims.z * 16; ++z)
    for (uint32_t y = 0; y < grid.dims.y * 16; ++y)
      for (uint32_t x = 0; x < grid.dims.x * 16; ++x) {
        const std::array<uint32_t, 3> c{grid.lo.x * 16 + x, grid.lo.y * 16 + y,
                                        grid.lo.z * 16 + z};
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

// Leaves at opposite corners of a box of 2,001 leaf positions per axis: a dense grid of cells
// would have 501^3 = 1.26e8 cells (2 GiB), a dense grid of blocks 126^3 = 2.0e6 words (8 MB); the
// top grid has 32^3 superblock words (128 KiB), two of them with a block page and two blocks with
// a page. Past BL_TRACE_MAX_SUPERS superblocks the plan keeps no head (the compute path refuses).
TEST(CellTable, HugeEmptyBoxCostsAWordPerSuperblock) {
  BrickAtlas atlas;
  atlas.voxelSize = 0.01;
  atlas.coords = {{0, 0, 0}, {1, 0, 0}, {3, 5, 2}, {2000, 2000, 2000}};  // Morton order
  const CellBuildDesc cells = planCells(atlas);
  EXPECT_EQ(cells.blockCount, 126ull * 126 * 126);
  EXPECT_EQ(cells.superCount, 32ull * 32 * 32);
  EXPECT_EQ(cells.grid.blockPages, 2u);
  EXPECT_EQ(cells.pageCount, 2u);
  EXPECT_EQ(cells.bytes, 4u * (8 + 32 * 32 * 32 + 2 * 64 + 2 * 256));
  const std::vector<uint32_t> table = buildCellTable(atlas.coords, cells.grid);
  for (uint32_t b = 0; b < atlas.brickCount(); ++b)
    EXPECT_EQ(findInCellTable(table, atlas.coords[b]), b);
  // Two superblocks marked, in leaf order: those of blocks (0,0,0) and (125,125,125), and in
  // their block pages the words of those blocks.
  const uint32_t s0 = glsl::superWordsBase();
  const uint32_t b0 = glsl::blockPagesBase(cells.grid.dims);
  EXPECT_EQ(b0 - s0, 32u * 32 * 32);
  size_t marked = 0;
  for (uint32_t i = s0; i < b0; ++i) marked += table[i] != 0;
  EXPECT_EQ(marked, 2u);
  EXPECT_EQ(table[s0], 1u);
  EXPECT_EQ(table[s0 + 31 + 32 * (31 + 32 * 31)], 2u);
  EXPECT_EQ(table[b0 + 0], 1u) << "block (0,0,0): page 1";
  EXPECT_EQ(table[b0 + 64 + glsl::superBlockSlot(glsl::uvec3(125, 125, 125))], 2u);
  size_t blocks = 0;
  for (uint32_t i = b0; i < glsl::pagesBase(2, cells.grid.dims); ++i) blocks += table[i] != 0;
  EXPECT_EQ(blocks, 2u);
  for (const std::array<uint32_t, 3>& c : std::vector<std::array<uint32_t, 3>>{
           {2, 0, 0}, {0, 0, 1}, {1999, 2000, 2000}, {16, 0, 0}, {1000, 1000, 1000}})
    EXPECT_EQ(findInCellTable(table, c), UINT32_MAX);

  // 4 x 10^5 leaf positions per axis: 6,250^3 = 2.4e11 superblocks, past the limit.
  atlas.coords.back() = {400000, 400000, 400000};
  RenderOptions ro;
  ro.width = ro.height = 16;
  ro.camera = defaultCamera(atlas, 16, 16);
  passes::ConstructionPlan plan;
  plan.atlasSlots = {1, 1, 1};
  auto step = planRenderStep(renderStepInput(atlas, ro, plan, {8, 8, 8}, 4));
  ASSERT_TRUE(step.ok());
  EXPECT_GT(step->cells.superCount, uint64_t(BL_TRACE_MAX_SUPERS));
  EXPECT_EQ(step->cells.head, nullptr);
  const Status refused = computeTraceFits(step->cells);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().find("superblocks (at most 4194304)"), std::string::npos)
      << refused.error();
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

// A table larger than the device's largest storage buffer is refused in one line (naming both
// sizes) before anything is allocated; the same leaves fit a device with a larger one.
TEST(CellTable, LargerThanTheDevicesStorageBufferIsRefused) {
  BrickAtlas atlas;
  atlas.voxelSize = 0.01;
  atlas.coords = {{0, 0, 0}, {1, 0, 0}, {3, 5, 2}, {2000, 2000, 2000}};  // Morton order
  RenderOptions ro;
  ro.width = ro.height = 16;
  ro.camera = defaultCamera(atlas, 16, 16);
  passes::ConstructionPlan plan;
  plan.atlasSlots = {1, 1, 1};
  RenderStepInput in = renderStepInput(atlas, ro, plan, {8, 8, 8}, 4);
  in.maxBufferBytes = 100'000;  // the table takes 4 * (8 + 32^3 + 2 * 64 + 2 * 256) bytes
  auto small = planRenderStep(in);
  ASSERT_TRUE(small.ok());
  const Status refused = computeTraceFits(small->cells);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().find("would take 133664 bytes, more than the device allows in one "
                                 "storage buffer (100000)"),
            std::string::npos)
      << refused.error();
  in.maxBufferBytes = 1 << 27;
  auto large = planRenderStep(in);
  ASSERT_TRUE(large.ok());
  EXPECT_TRUE(computeTraceFits(large->cells).ok());
}
