// gpu_backend.cpp — the build and render drivers of every GPU backend (see gpu_backend.h).
#include "gpu_backend.h"

#include <chrono>

#include "../grid.h"
#include "../ms_since.h"
#include "../passes/gpu_report.h"
#include "../system_memory.h"

namespace bl {

namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

GpuBackend::GpuBackend(std::unique_ptr<GpuReplayer> replayer, uint64_t memoryLimitBytes)
    : m_replayer(std::move(replayer)), m_memoryLimit(memoryLimitBytes) {}

passes::PlanLimits GpuBackend::planLimits() {
  passes::PlanLimits limits = m_replayer->planLimits();
  if (m_memoryLimit && (limits.memoryBytes == 0 || m_memoryLimit < limits.memoryBytes)) {
    limits.memoryBytes = m_memoryLimit;
    limits.memorySource = "--gpu-memory; " + limits.memorySource;
  }
  return limits;
}

GpuBackend* GpuBackend::of(ConstructionBackend& backend) {
  return dynamic_cast<GpuBackend*>(&backend);
}

Result<BuildOutput> GpuBackend::build(const Scene& scene, const BuildOptions& options,
                                      const ProgressFn& progress) {
  return buildWithReadback(scene, options, progress, AtlasReadback::Samples);
}

Result<BuildOutput> GpuBackend::buildWithReadback(const Scene& scene, const BuildOptions& options,
                                                  const ProgressFn& progress,
                                                  AtlasReadback readback) {
  auto gridResult = makeGrid(scene, options);
  if (!gridResult) return gridResult.failure();
  BuildOutput out;
  out.grid = *gridResult;
  const Grid& grid = out.grid;
  if (grid.quantBits != 8 && grid.quantBits != 16)
    return Error{"quantization must be 8 or 16 bits"};

  auto t0 = Clock::now();
  const std::vector<glsl::Edit> edits = gpuEdits(scene, grid);
  const double convertMs = msSince(t0);

  GpuReplayer& gpu = *m_replayer;
  gpu.release();  // free the previous build before asking what is free
  const passes::PlanLimits limits = planLimits();
  m_maxBufferBytes = limits.maxBufferBytes;
  auto ran = passes::runGrowing<ConstructionRun>(
      grid, options, edits, limits,
      [&](const passes::ConstructionPlan& plan) { return gpu.run(plan, readback); });
  if (!ran) {
    gpu.release();
    return ran.failure();
  }
  const KeptBuild b = *gpu.kept();

  BuildReport& report = out.report;
  report.backend = gpu.api();
  report.device = gpu.deviceLabel();
  report.addTiming("upload_edits", convertMs);
  for (const auto& [pass, ms] : ran->timingsMs) report.addTiming(pass, ms);
  passes::reportCounters(report, grid, options, uint32_t(edits.size()), *b.counters, *b.plan);

  BrickAtlas& atlas = out.atlas;
  passes::setAtlasHeader(atlas, grid);
  std::vector<glsl::Brick> leaves;
  const bool samples = readback == AtlasReadback::Samples;
  t0 = Clock::now();
  // With LOD the coarse bricks' slots follow the leaves': one readback of both.
  const uint32_t coarse = b.plan->lod ? (*b.counters)[BL_CTR_BRICKS + grid.leafLevel - 1] : 0;
  if (auto s = gpu.readBack(samples, coarse, leaves, atlas); !s) return s.failure();
  auto read = [&](passes::ResourceId id, uint64_t offset, uint64_t bytes) {
    return gpu.readBuffer(id, offset, bytes);
  };
  if (auto s = passes::readCoarseLevel(*b.plan, grid, *b.counters, atlas, samples, read); !s)
    return s.failure();
  if (samples) {
    if (auto s = passes::readColors(*b.plan, b.leafBrickCount, atlas, read); !s) return s.failure();
  }
  if (auto s = passes::readMesh(*b.plan, *b.counters, b.leafBrickCount, out.mesh, read); !s)
    return s.failure();
  // Bytes delivered: the samples and colours (the coarse level's too), or the bricks.
  uint64_t samplesRead = atlas.samples.size() + atlas.colors.size() * 4;
  uint64_t bricksRead = leaves.size() * sizeof(glsl::Brick);
  for (const BrickAtlas& c : atlas.coarser) {
    samplesRead += c.samples.size() + c.colors.size() * 4;
    bricksRead += c.brickCount() * sizeof(glsl::Brick);
  }
  const Readback copied{samples ? samplesRead : bricksRead, msSince(t0)};
  (samples ? report.atlasReadback : report.leafReadback) = copied;

  report.editsPerBrick = passes::editsPerBrick(leaves);
  passes::reportCoarse(report, *b.plan, grid, *b.counters);
  passes::reportProgress(progress, report, grid);
  return out;
}

Status GpuBackend::load(const BrickAtlas& atlas, uint32_t slotCapacity) {
  GpuReplayer& gpu = *m_replayer;
  gpu.release();
  const passes::PlanLimits limits = planLimits();
  m_maxBufferBytes = limits.maxBufferBytes;
  auto plan = passes::planAtlasLoad(atlas, limits, slotCapacity);
  if (!plan) return plan.failure();
  if (const uint64_t need = passes::planBytes(*plan);
      limits.memoryBytes && need > limits.memoryBytes)
    return Error{"the atlas needs " + bytesText(need) + " of GPU memory to render, more than the " +
                 bytesText(limits.memoryBytes) + " available (" +
                 (limits.memorySource.empty() ? "device memory" : limits.memorySource) + ")"};
  auto ran = gpu.run(*plan, AtlasReadback::Bricks);
  if (!ran) {
    gpu.release();
    return ran.failure();
  }
  return Ok{};
}

Result<render::RenderStep> GpuBackend::planRender(const BrickAtlas& atlas,
                                                  const render::RenderOptions& options,
                                                  TracePath path) const {
  const std::optional<KeptBuild> b = m_replayer->kept();
  if (!b) return Error{"internal: the " + name() + " backend kept no build to render"};
  render::RenderStepInput in =
      render::renderStepInput(atlas, options, *b->plan, b->atlasExtent, b->leafBrickCount);
  in.cellTable = path == TracePath::Compute || path == TracePath::Auto;
  in.maxBufferBytes = m_maxBufferBytes;
  // Only tables with a head are kept, and the generation names the build they were planned for.
  const bool cached = m_cellCache.cells && m_cellCache.generation == b->generation;
  if (in.cellTable && cached) in.cells = m_cellCache.cells;
  auto step = render::planRenderStep(in);
  if (step && in.cellTable && !cached && step->cells.head)
    m_cellCache = CellCache{b->generation, step->cells};
  return step;
}

Result<render::RenderFrame> GpuBackend::planFrame(const BrickAtlas& atlas,
                                                 const render::RenderOptions& options,
                                                 TracePath path) const {
  auto step = planRender(atlas, options, path);
  if (!step) return step.failure();
  return render::planFrame(*step, path, *m_replayer->kept()->plan);
}

Result<GpuRenderRuns> GpuBackend::render(const BrickAtlas& atlas,
                                         const render::RenderOptions& options, TracePath path,
                                         int runs) {
  if (options.lod) {  // LOD: coarse bricks, which only the compute path samples
    auto lodPath = lodTracePath(path);
    if (!lodPath) return lodPath.failure();
    path = *lodPath;
    const std::optional<KeptBuild> b = m_replayer->kept();
    if (!b || !b->plan->lod)
      return Error{
          "--lod on needs a build with coarse bricks (a scene built with LOD; .brk "
          "files do not store them)"};
  }
  auto chosen = m_replayer->chooseTracePath(path);
  if (!chosen) return chosen.failure();
  auto step = planRender(atlas, options, *chosen);
  if (!step) return step.failure();
  // Auto takes no path that refuses the step, nor compute over a box so sparse that ray tracing
  // was faster (render::autoKeepsCompute): there it traces with ray tracing where the device has
  // it.
  if (path == TracePath::Auto && *chosen == TracePath::Compute &&
      !render::autoKeepsCompute(step->cells))
    for (TracePath rt : {TracePath::RayQuery, TracePath::Pipeline})
      if (auto p = m_replayer->chooseTracePath(rt)) {
        chosen = *p;
        break;
      }
  const std::optional<KeptBuild> b = m_replayer->kept();
  auto frame = render::planFrame(*step, *chosen, *b->plan);
  if (!frame) return frame.failure();
  GpuRenderRuns result;
  result.path = *chosen;
  for (int i = 0; i < runs; ++i) {
    auto img = m_replayer->render(*frame);
    if (!img) return img.failure();
    result.runs.push_back(std::move(*img));
  }
  return result;
}

const char* tracePathName(TracePath p) {
  switch (p) {
    case TracePath::Auto:
      return "auto";
    case TracePath::RayQuery:
      return "rayquery";
    case TracePath::Pipeline:
      return "pipeline";
    case TracePath::Compute:
      return "compute";
  }
  return "auto";
}

Result<TracePath> parseTracePath(const std::string& s) {
  if (s == "auto") return TracePath::Auto;
  if (s == "rayquery") return TracePath::RayQuery;
  if (s == "pipeline") return TracePath::Pipeline;
  if (s == "compute") return TracePath::Compute;
  return Error{"unknown trace path '" + s + "' (expected rayquery, pipeline, compute or auto)"};
}

Result<TracePath> lodTracePath(TracePath requested) {
  if (requested == TracePath::Auto || requested == TracePath::Compute) return TracePath::Compute;
  return Error{std::string("--lod on needs --trace compute (") + tracePathName(requested) +
               " traces the leaf bricks only)"};
}

}  // namespace bl
