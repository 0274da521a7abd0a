// build_memory.cpp — see build_memory.h. The sizes follow construct.cpp's vectors: a level
// transition holds the parents (bricks, lists, child counts and offsets) and the children
// (bricks, lists, and with culling their counts and offsets); the leaf level is alive while the
// atlas is filled; `build --out` encodes the file while the atlas is alive.
#include "build_memory.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "gpu_types.h"
#include "shaders/shared/bl_config.h"

namespace bl {

namespace {
// Double keeps absurd budgets (2^64 - 1 bricks) from overflowing; the estimate needs no more
// than 53 bits of precision.
double estimateBytes(const Grid& grid, uint32_t editCount, bool cull, bool lod, double brickBudget,
                     double listBudget, uint32_t sampleBytes, bool writesFile,
                     CpuBuildMemory* parts) {
  const double n = editCount, brick = sizeof(glsl::Brick), entry = sizeof(uint32_t);
  std::vector<double> bricks(grid.leafLevel + 1), lists(grid.leafLevel + 1);
  bricks[0] = 1;
  lists[0] = n;
  for (uint32_t l = 1; l <= grid.leafLevel; ++l) {
    bricks[l] = std::min(brickBudget, std::pow(64.0, double(l)));
    lists[l] = cull ? std::min(listBudget, bricks[l] * n) : n;
  }
  double levels = 0;
  for (uint32_t l = 0; l < grid.leafLevel; ++l) {
    const double parents = bricks[l] * (brick + 2 * entry) + lists[l] * entry;
    const double children = bricks[l + 1] * (brick + (cull ? 2 * entry : 0)) + lists[l + 1] * entry;
    levels = std::max(levels, parents + children);
  }
  const double leaves = bricks[grid.leafLevel];
  const double samples = leaves * BL_BRICK_SAMPLE_COUNT * sampleBytes;
  // With LOD the coarse level too: level leaf - 1's coordinates, edit counts and samples.
  const double coarse =
      lod ? bricks[grid.leafLevel - 1] * (3 * entry + entry + BL_BRICK_SAMPLE_COUNT * sampleBytes)
          : 0;
  const double atlas = leaves * (3 * entry + entry) + samples + coarse;
  const double leafLevel = leaves * brick + lists[grid.leafLevel] * entry;
  const double file = writesFile ? 72 + leaves * 16 + samples : 0;
  const double edits = n * sizeof(glsl::Edit);
  const double total = edits + std::max({levels, leafLevel + atlas, atlas + file});
  if (parts) {
    auto bytes = [](double x) { return x >= 1.8e19 ? UINT64_MAX : uint64_t(x); };
    *parts = {bytes(edits), bytes(levels), bytes(atlas), bytes(file), bytes(total)};
  }
  return total;
}
// Bytes stored per sample: the quantized distance, and the RGBA8 colour unless --no-color.
uint32_t sampleBytes(const BuildOptions& o) {
  return o.quantBits / 8 + (o.color ? 4 : 0);
}
}  // namespace

Result<CpuBuildMemory> estimateCpuBuildMemory(const Scene& scene, const BuildOptions& options,
                                              bool writesFile) {
  auto grid = makeGrid(scene, options);
  if (!grid) return Error{grid.error()};
  CpuBuildMemory m;
  estimateBytes(*grid, uint32_t(scene.edits.size()), options.cull, options.lod,
                double(options.brickBudget), double(options.listBudget), sampleBytes(options),
                writesFile, &m);
  return m;
}

Status checkCpuBuildMemory(const Scene& scene, const BuildOptions& options, bool writesFile,
                           const MemoryLimit& limit) {
  auto grid = makeGrid(scene, options);
  if (!grid) return Ok{};  // the build reports it, naming the cause
  const uint32_t n = uint32_t(scene.edits.size());
  const double bricks = double(options.brickBudget), lists = double(options.listBudget);
  auto need = [&](double scale) {
    return estimateBytes(
        *grid, n, options.cull, options.lod, std::max(1.0, std::floor(bricks * scale)),
        std::max(1.0, std::floor(lists * scale)), sampleBytes(options), writesFile, nullptr);
  };
  CpuBuildMemory m;
  const double total = estimateBytes(*grid, n, options.cull, options.lod, bricks, lists,
                                     sampleBytes(options), writesFile, &m);
  if (total <= double(limit.bytes)) return Ok{};

  std::string fits;
  if (need(0) > double(limit.bytes)) {
    fits = "no budget fits (even one brick a level needs " + bytesText(uint64_t(need(0))) + ")";
  } else {
    // The largest scale of both budgets that fits, by bisection in log space, in 98% of the
    // limit: what a process has in use differs a little from run to run (an address-space limit
    // counts it), and the suggestion must still fit when it is run.
    const double room = 0.98 * double(limit.bytes);
    double lo = -60, hi = 0;  // log2 of the scale; 2^-60 x any budget < 1 (need(0) fits)
    for (int i = 0; i < 80; ++i) {
      const double mid = (lo + hi) / 2;
      (need(std::exp2(mid)) <= room ? lo : hi) = mid;
    }
    const double s = std::exp2(lo);
    char buf[160];
    std::snprintf(buf, sizeof buf, "--brick-budget %.0f --list-budget %.0f would fit",
                  std::max(1.0, std::floor(bricks * s)), std::max(1.0, std::floor(lists * s)));
    fits = buf;
  }
  char head[200];
  std::snprintf(head, sizeof head,
                "a CPU build at voxel size %g with --brick-budget %llu and "
                "--list-budget %llu may take up to ",
                grid->voxelSize, (unsigned long long)options.brickBudget,
                (unsigned long long)options.listBudget);
  std::string upTo = bytesText(m.total);
  upTo.pop_back();  // "612.00 GB (612000001248 bytes; bricks and edit lists ..., atlas ...)"
  return Error{head + upTo + "; bricks and edit lists " + bytesText(m.levels, false) + ", atlas " +
               bytesText(m.atlas, false) +
               (writesFile ? ", .brk file " + bytesText(m.file, false) : std::string()) +
               "), more than the " + bytesText(limit.bytes) + " available (" + limit.source +
               "); " + fits + ", or a larger voxel size"};
}

}  // namespace bl
