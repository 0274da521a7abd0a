// construct — the CPU backend's build: the construction plan of core/passes (the one the GPU
// backends replay), replayed on the host (replay.h), its pools grown and the plan replayed
// again after an overflow (passes::runGrowing, as on a GPU, so a total above a budget is the
// same error); then the atlas, colours, mesh and report from host memory.
#include <algorithm>
#include <chrono>
#include <cstring>
#include <optional>
#include <thread>

#include "../ms_since.h"
#include "../passes/atlas_readback.h"
#include "../passes/capacity.h"
#include "../passes/gpu_report.h"
#include "../plural.h"
#include "reference.h"
#include "replay.h"

namespace bl::reference {

using namespace glsl;
using glsl::Edit;  // the evaluation form, not bl::Edit

namespace {
using Clock = std::chrono::steady_clock;
// One replay of a plan and what runGrowing asks of it.
struct Replayed {
  passes::ConstructionPlan plan;
  HostMemory memory;
  std::vector<std::pair<std::string, double>> timingsMs;
  std::optional<passes::Overflow> overflow;
};
}  // namespace

Result<BuildOutput> construct(const Scene& scene, const BuildOptions& options,
                              const ProgressFn& progress) {
  auto gridResult = makeGrid(scene, options);
  if (!gridResult) return Error{gridResult.error()};
  BuildOutput out;
  out.grid = *gridResult;
  const Grid& grid = out.grid;
  BuildReport& report = out.report;
  unsigned threads =
      options.threads ? options.threads : std::max(1u, std::thread::hardware_concurrency());
  report.backend = "cpu";
  report.device = "cpu: " + plural(threads, "thread");

  auto t0 = Clock::now();
  const std::vector<Edit> edits = gpuEdits(scene, grid);
  report.addTiming("upload_edits", msSince(t0));
  const uint32_t n = uint32_t(edits.size());

  // Host memory: no device limits on a buffer or the atlas (4096 slots a side hold any
  // capacity), and only the budgets bound the pools.
  passes::PlanLimits limits;
  limits.maxAtlasSlotsPerAxis = 4096;
  limits.maxBufferBytes = UINT64_MAX;
  auto ran = passes::runGrowing<Replayed>(
      grid, options, edits, limits, [&](const passes::ConstructionPlan& plan) -> Result<Replayed> {
        Replayed r{plan, HostMemory(plan), {}, std::nullopt};
        replayPlan(r.plan, r.memory, threads,
                   [&](const char* pass, double ms) { addTiming(r.timingsMs, pass, ms); });
        const uint32_t* counters = r.memory.as<uint32_t>(r.plan.counters);
        if (counters[BL_CTR_OVERFLOW_KIND] != 0)
          r.overflow =
              passes::Overflow{counters[BL_CTR_OVERFLOW_KIND], counters[BL_CTR_OVERFLOW_LEVEL],
                               counters[BL_CTR_OVERFLOW_NEED]};
        return r;
      });
  if (!ran) return ran.failure();
  Replayed& r = *ran;
  const passes::ConstructionPlan& plan = r.plan;
  for (const auto& [pass, ms] : r.timingsMs) report.addTiming(pass, ms);

  const uint32_t* counterWords = r.memory.as<uint32_t>(plan.counters);
  const std::vector<uint32_t> counters(counterWords, counterWords + BL_CTR_COUNT);
  const uint32_t leaf = grid.leafLevel;
  const uint32_t leafBricks = counters[BL_CTR_BRICKS + leaf];
  // Per level: bricks, and the edit list entries it holds (unculled: every brick shares the
  // identity list of every edit).
  uint64_t peakBytes = 0;
  for (uint32_t l = 0; l <= leaf; ++l) {
    const uint64_t bricks = counters[BL_CTR_BRICKS + l];
    report.bricksPerLevel.push_back(bricks);
    report.listEntriesPerLevel.push_back(options.cull ? counters[BL_CTR_LISTS + l] : n * bricks);
    if (l == leaf) break;
    const uint64_t lists =
        options.cull ? uint64_t(counters[BL_CTR_LISTS + l]) + counters[BL_CTR_LISTS + l + 1]
                     : 2ull * n;
    peakBytes =
        std::max(peakBytes, (bricks + counters[BL_CTR_BRICKS + l + 1]) * sizeof(Brick) + lists * 4);
  }

  BrickAtlas& atlas = out.atlas;
  passes::setAtlasHeader(atlas, grid);
  const Brick* leaves = r.memory.as<Brick>(plan.leafBricks);
  atlas.coords.resize(leafBricks);
  atlas.editCounts.resize(leafBricks);
  for (uint32_t b = 0; b < leafBricks; ++b) {
    atlas.coords[b] = {leaves[b].coord.x, leaves[b].coord.y, leaves[b].coord.z};
    atlas.editCounts[b] = leaves[b].list.y;
  }
  const passes::ResourceDesc& image = plan.resource(plan.atlas);
  const uint32_t texelBytes = image.format == passes::ImageFormat::R16Snorm ? 2 : 1;
  // The leaf slots, and with LOD the coarse slots after them (readCoarseLevel takes those).
  const uint32_t coarseBricks = plan.lod ? counters[BL_CTR_BRICKS + leaf - 1] : 0;
  const uint32_t slots = leafBricks + coarseBricks;
  atlas.samples.resize(size_t(slots) * BL_BRICK_SAMPLE_COUNT * texelBytes);
  const uint64_t row = uint64_t(image.extent[0]) * texelBytes;
  passes::unpackAtlasSlots({.texels = r.memory.bytes(plan.atlas),
                            .rowPitch = row,
                            .slicePitch = row * image.extent[1],
                            .texelBytes = texelBytes},
                           slots, plan.atlasSlots, atlas.samples.data(), threads);
  auto read = [&](passes::ResourceId id, uint64_t offset,
                  uint64_t bytes) -> Result<std::vector<uint8_t>> {
    const uint8_t* from = r.memory.bytes(id) + offset;
    return std::vector<uint8_t>(from, from + bytes);
  };
  if (auto s = passes::readCoarseLevel(plan, grid, counters, atlas, true, read); !s)
    return s.failure();
  if (auto s = passes::readColors(plan, leafBricks, atlas, read); !s) return s.failure();
  if (auto s = passes::readMesh(plan, counters, leafBricks, out.mesh, read); !s) return s.failure();
  if (options.mesh) out.mesh.colors = atlas.hasColors();

  report.editsPerBrick = passes::editsPerBrick({leaves, leafBricks});
  report.memoryBytes = {{"edits", uint64_t(n) * sizeof(Edit)},
                        {"bricks_and_lists_peak", peakBytes},
                        {"atlas", atlas.samples.size()}};
  if (options.color) report.memoryBytes.emplace_back("colors", atlas.colors.size() * 4);
  if (plan.lod) {
    const BrickAtlas& coarse = atlas.coarser[0];
    report.memoryBytes.emplace_back("coarse_atlas", coarse.samples.size());
    if (options.color) report.memoryBytes.emplace_back("coarse_colors", coarse.colors.size() * 4);
  }
  passes::reportCoarse(report, plan, grid, counters);
  passes::reportProgress(progress, report, grid);
  return out;
}

}  // namespace bl::reference
