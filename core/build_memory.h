// build_memory.h — the memory a CPU reference build (core/reference/construct.cpp) may take,
// estimated from the grid and the budgets before any of it is allocated, and the check of that
// estimate against a limit (core/system_memory.h, `build --max-memory`).
#pragma once
#include <cstdint>

#include "grid.h"
#include "result.h"
#include "scene.h"
#include "system_memory.h"

namespace bl {

// Upper bounds in bytes (a sample: its distance and, unless --no-color, its RGBA8 colour).
// Bricks per level <= min(brick budget, 64^level) (the whole level), edit list entries per level
// <= min(list budget, bricks x edits); without culling every level shares the n-edit list.
struct CpuBuildMemory {
  uint64_t edits = 0;   // the edits in evaluation form
  uint64_t levels = 0;  // the largest refinement step: parent and child bricks, lists, scans
  uint64_t atlas = 0;   // leaf coordinates, edit counts and samples (LOD: the coarse level's too)
  uint64_t file = 0;    // the encoded .brk next to the atlas (build --out); 0 without
  uint64_t total = 0;   // edits + the largest of: levels, leaf level + atlas, atlas + file
};

// Error: makeGrid's (then the build itself reports it).
Result<CpuBuildMemory> estimateCpuBuildMemory(const Scene& scene, const BuildOptions& options,
                                              bool writesFile);

// Ok if the estimate fits in `limit`. Else one line: the estimate and its parts, the budgets it
// assumed, the limit and what sets it, and the largest budgets (scaled together) that fit, e.g.
// "a CPU build at voxel size 0.0001 may take up to 560.00 GB (...) with --brick-budget
// 1000000000 and --list-budget 100000000000, more than the 3.95 GB (...) available
// (address-space limit (ulimit -v) ...); --brick-budget 6871947 --list-budget 687194767 would
// fit, or a larger voxel size".
Status checkCpuBuildMemory(const Scene& scene, const BuildOptions& options, bool writesFile,
                           const MemoryLimit& limit);

}  // namespace bl
