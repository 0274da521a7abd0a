// construct — the whole construction on the CPU, pass by pass, as the GPU runs it.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <numeric>
#include <thread>

#include "reference.h"

namespace bl::reference {

using namespace glsl;
using glsl::Edit;  // the evaluation form, not bl::Edit

namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::string budgetError(const char* what, uint32_t level, uint64_t need, uint64_t budget,
                        double voxelSize, const char* option) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "voxel_size %g needs %llu %s at level %u, more than the budget of %llu "
                "(raise %s or use a larger voxel size)",
                voxelSize, (unsigned long long)need, what, level, (unsigned long long)budget, option);
  return buf;
}
}  // namespace

Result<BuildOutput> construct(const Scene& scene, const BuildOptions& options,
                              const ProgressFn& progress) {
  auto gridResult = makeGrid(scene, options);
  if (!gridResult) return Error{gridResult.error()};
  BuildOutput out;
  out.grid = *gridResult;
  const Grid& grid = out.grid;
  BuildReport& report = out.report;
  unsigned threads = options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  report.backend = "cpu";
  report.device = "cpu: " + std::to_string(threads) + " threads";

  auto t0 = Clock::now();
  const std::vector<Edit> edits = gpuEdits(scene, grid);
  report.addTiming("upload_edits", msSince(t0));
  const uint32_t n = uint32_t(edits.size());

  // Level 0: the top brick with every edit. With --no-cull every level shares this list.
  LevelData level;
  level.lists.resize(n);
  std::iota(level.lists.begin(), level.lists.end(), 0u);
  level.bricks.push_back(Brick{uvec4(0, 0, 0, 0), uvec4(0, n, 0, 0)});
  report.bricksPerLevel.push_back(1);
  report.listEntriesPerLevel.push_back(n);
  uint64_t peakBytes = 0;

  for (uint32_t l = 0; l < grid.leafLevel; ++l) {
    const LevelConstants pc = grid.levelConstants(l);
    const LevelConstants cc = grid.levelConstants(l + 1);

    t0 = Clock::now();
    countChildren(pc, edits, level, threads);
    report.addTiming("count_children", msSince(t0));

    t0 = Clock::now();
    std::vector<uint32_t> childOffsets;
    uint64_t childTotal = exclusiveScan(childCounts(level), childOffsets);
    report.addTiming("scan", msSince(t0));
    if (childTotal > options.brickBudget)
      return Error{budgetError("bricks", l + 1, childTotal, options.brickBudget, grid.voxelSize,
                               "--brick-budget")};

    LevelData next;
    next.bricks.resize(childTotal);
    t0 = Clock::now();
    buildChildren(level, childOffsets, next.bricks, threads);
    report.addTiming("build_children", msSince(t0));

    if (options.cull) {
      t0 = Clock::now();
      std::vector<uint32_t> counts, offsets;
      cullEditsCount(cc, l + 1 == grid.leafLevel, edits, level, next.bricks, counts, threads);
      uint64_t listTotal = exclusiveScan(counts, offsets);
      if (listTotal > options.listBudget)
        return Error{budgetError("edit-list entries", l + 1, listTotal, options.listBudget,
                                 grid.voxelSize, "--list-budget")};
      for (size_t j = 0; j < next.bricks.size(); ++j) next.bricks[j].list.y = counts[j];
      next.lists.resize(listTotal);
      cullEditsWrite(cc, l + 1 == grid.leafLevel, edits, level, next, offsets, threads);
      report.addTiming("cull_edits", msSince(t0));
    } else {
      next.lists = level.lists;  // the identity list
      for (Brick& b : next.bricks) b.list = uvec4(0, n, 0, 0);
    }
    peakBytes = std::max<uint64_t>(peakBytes, (level.bricks.size() + next.bricks.size()) * sizeof(Brick) +
                                                  (level.lists.size() + next.lists.size()) * 4);
    level = std::move(next);
    report.bricksPerLevel.push_back(level.bricks.size());
    report.listEntriesPerLevel.push_back(options.cull ? level.lists.size() : uint64_t(n) * level.bricks.size());
    if (progress) progress(l + 1, grid.leafLevel, level.bricks.size());
  }

  BrickAtlas& atlas = out.atlas;
  atlas.voxelSize = grid.voxelSize;
  atlas.origin = grid.origin;
  atlas.leafLevel = grid.leafLevel;
  atlas.band = grid.band;
  atlas.quantBits = grid.quantBits;
  atlas.coords.resize(level.bricks.size());
  atlas.editCounts.resize(level.bricks.size());
  for (size_t b = 0; b < level.bricks.size(); ++b) {
    atlas.coords[b] = {level.bricks[b].coord.x, level.bricks[b].coord.y, level.bricks[b].coord.z};
    atlas.editCounts[b] = level.bricks[b].list.y;
  }
  atlas.samples.assign(level.bricks.size() * BL_BRICK_SAMPLE_COUNT * atlas.bytesPerSample(), 0);
  t0 = Clock::now();
  if (options.color) atlas.colors.assign(level.bricks.size() * BL_BRICK_SAMPLE_COUNT, 0);
  evaluateBricks(grid.levelConstants(grid.leafLevel), edits, level, options.color, atlas, threads);
  report.addTiming("evaluate_bricks", msSince(t0));
  if (options.mesh) {  // mesh_count, the scans and mesh_emit (core/mesh/extract_mesh.cpp)
    t0 = Clock::now();
    out.mesh = mesh::extractMeshSoup(atlas, threads);
    report.addTiming("mesh", msSince(t0));
  }

  EditsPerBrick& s = report.editsPerBrick;
  if (!level.bricks.empty()) {
    s.min = UINT32_MAX;
    for (const Brick& b : level.bricks) {
      s.min = std::min(s.min, b.list.y);
      s.max = std::max(s.max, b.list.y);
      s.total += b.list.y;
    }
    s.mean = double(s.total) / double(level.bricks.size());
  }
  report.memoryBytes = {{"edits", uint64_t(n) * sizeof(Edit)},
                        {"bricks_and_lists_peak", peakBytes},
                        {"atlas", atlas.samples.size()}};
  if (options.color) report.memoryBytes.emplace_back("colors", atlas.colors.size() * 4);
  return out;
}

}  // namespace bl::reference
