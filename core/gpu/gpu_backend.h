// gpu_backend.h — the construction backend of every GPU API, written once: grid and edits,
// the pool sizes and grow-and-rebuild (passes/capacity.h), the report, the readback, and the
// render step's plan — all driving a GpuReplayer (replayer.h), which is all an API implements.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "../backend.h"
#include "../render/render_image.h"
#include "replayer.h"

namespace bl {

// The render step run `runs` times over the same build with one path.
struct GpuRenderRuns {
  TracePath path = TracePath::Auto;   // the path taken (never Auto)
  std::vector<GpuRenderResult> runs;  // one per run, in order; each rebuilds the AS / cells
};

class GpuBackend final : public ConstructionBackend {
 public:
  // `memoryLimitBytes`: --gpu-memory (0: what the device reports).
  GpuBackend(std::unique_ptr<GpuReplayer> replayer, uint64_t memoryLimitBytes);
  // The GPU backend of `backend`, or null (the CPU reference).
  static GpuBackend* of(ConstructionBackend& backend);

  std::string name() const override { return m_replayer->api(); }
  std::string deviceName() const { return m_replayer->deviceName(); }
  Result<BuildOutput> build(const Scene& scene, const BuildOptions& options,
                            const ProgressFn& progress) override;
  Result<BuildOutput> buildWithReadback(const Scene& scene, const BuildOptions& options,
                                        const ProgressFn& progress,
                                        AtlasReadback readback) override;

  // Puts a saved atlas (with its samples: a .brk file's) on the GPU as a build would have left
  // it (passes::planAtlasLoad), so that render() traces it; it replaces the last build.
  // `slotCapacity`: atlas slots (0: the atlas's bricks), see planAtlasLoad.
  Status load(const BrickAtlas& atlas, uint32_t slotCapacity = 0);

  // The trace path `requested` resolves to here, or why the device cannot trace.
  Result<TracePath> chooseTracePath(TracePath requested) const {
    return m_replayer->chooseTracePath(requested);
  }
  // The render step over the last build, whose BuildOutput::atlas is `atlas` (header and leaf
  // coordinates; its samples may have stayed on the GPU), as planned for `options` on `path`
  // (the compute path's cell table head only for Compute or Auto, planned once per build).
  Result<render::RenderStep> planRender(const BrickAtlas& atlas,
                                        const render::RenderOptions& options,
                                        TracePath path = TracePath::Auto) const;
  // The frame of that step on `path` (a chooseTracePath answer, not Auto): its job list
  // (core/render/frame_jobs.h), which render() and the viewer's presenters replay.
  Result<render::RenderFrame> planFrame(const BrickAtlas& atlas,
                                        const render::RenderOptions& options,
                                        TracePath path) const;
  // That step run `runs` times with one path: `path`, or for Auto the backend's choice
  // (chooseTracePath), ray tracing instead of compute where the leaves' box is past the compute
  // path's cell table (BL_TRACE_MAX_SUPERS superblocks) or too sparse for it
  // (render::autoKeepsCompute) and the device has ray tracing.
  Result<GpuRenderRuns> render(const BrickAtlas& atlas, const render::RenderOptions& options,
                               TracePath path, int runs = 1);

  // The last successful build (plan, counters), or nullopt; any of its buffers.
  std::optional<KeptBuild> lastBuild() const { return m_replayer->kept(); }
  Result<std::vector<uint8_t>> readBuildBuffer(passes::ResourceId id, uint64_t offset,
                                               uint64_t bytes) {
    return m_replayer->readBuffer(id, offset, bytes);
  }
  GpuReplayer& replayer() { return *m_replayer; }
  const GpuReplayer& replayer() const { return *m_replayer; }

 private:
  // The replayer's limits with --gpu-memory applied (the lower of the two memory figures).
  passes::PlanLimits planLimits();

  std::unique_ptr<GpuReplayer> m_replayer;
  uint64_t m_memoryLimit = 0;
  // The largest storage buffer of the device the kept build was planned for
  // (PlanLimits::maxBufferBytes): the compute path's cell table must fit it.
  uint64_t m_maxBufferBytes = 0;
  // The compute path's cell table planned for the kept build (KeptBuild::generation): planning
  // it is O(leaves + blocks) on the CPU (about 2 ms at 368K leaves, 5 ms near the top grid's
  // limit), once per build instead of once per frame.
  struct CellCache {
    uint64_t generation = 0;
    std::optional<render::CellBuildDesc> cells;
  };
  mutable CellCache m_cellCache;
};

}  // namespace bl
