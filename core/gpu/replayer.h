// replayer.h — what a graphics API implements: a replayer of the jobs core plans. It creates
// the resources of a ConstructionPlan, runs its passes in one submission, reads resources back,
// and replays the render step's frames (core/render/frame_jobs.h) over the build it kept. It decides
// nothing: grid, edits, pool sizes, grow-and-rebuild, the report and the render step's plan are
// core's (gpu_backend.h). backends/vulkan and backends/d3d12 are the two replayers.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "../atlas.h"
#include "../backend.h"
#include "../passes/capacity.h"
#include "../passes/pass_list.h"
#include "../render/frame_jobs.h"
#include "../render/render_step.h"
#include "../result.h"
#include "trace_path.h"

namespace bl {

// One run of a construction plan.
struct ConstructionRun {
  std::optional<passes::Overflow> overflow;               // the first pool overflow, if any
  std::vector<std::pair<std::string, double>> timingsMs;  // GPU time per pass name
};

// What the replayer kept of its last run (the render step and readbacks work on it).
struct KeptBuild {
  const passes::ConstructionPlan* plan = nullptr;
  const std::vector<uint32_t>* counters = nullptr;  // BL_CTR_* as read back at the end
  uint32_t leafBrickCount = 0;
  std::array<uint32_t, 3> atlasExtent{};  // atlas texels per axis
  uint64_t generation = 0;  // 1, 2, ...: which run of this replayer made it (caches key on it)
};

class GpuReplayer {
 public:
  virtual ~GpuReplayer() = default;
  virtual std::string api() const = 0;          // "vulkan", "d3d12": BuildReport::backend
  virtual std::string deviceName() const = 0;   // the device's own name
  virtual std::string deviceLabel() const = 0;  // BuildReport::device: "name (type)"
  virtual uint32_t validationErrors() const = 0;  // validation / debug layer errors so far

  // The device's limits for a plan: image and buffer sizes, and the memory a build may take
  // with its source (for the error that names it), the kept build released first so that its
  // memory counts as free.
  virtual passes::PlanLimits planLimits() = 0;
  // Creates the plan's resources (the previous build's are released first), uploads the
  // edits, runs every pass in one submission and reads back the counters. `readback` is what
  // the caller reads next (the readback buffer is sized meanwhile). The build is kept.
  virtual Result<ConstructionRun> run(const passes::ConstructionPlan& plan,
                                      AtlasReadback readback) = 0;
  // The kept build, or nullopt; release() frees it (after a failed build: nothing is kept).
  virtual std::optional<KeptBuild> kept() const = 0;
  virtual void release() = 0;
  // From the kept build: the leaf bricks and the atlas's coordinates; with `samples` also the
  // samples of atlas slots 0 .. leaves + extraSlots - 1 in slot order (core/passes/
  // atlas_readback.h), one used box of the image: the leaf bricks', then `extraSlots` more (an
  // LOD build's coarse bricks, which follow the leaves: gpu_backend.cpp moves them into
  // BrickAtlas::coarser).
  virtual Status readBack(bool samples, uint32_t extraSlots, std::vector<glsl::Brick>& leaves,
                          BrickAtlas& atlas) = 0;
  // Bytes of one buffer of the kept build.
  virtual Result<std::vector<uint8_t>> readBuffer(passes::ResourceId id, uint64_t offset,
                                                  uint64_t bytes) = 0;

  // The trace path `requested` resolves to on this device (Auto: the device's best), or the
  // one-line error naming what the device lacks.
  virtual Result<TracePath> chooseTracePath(TracePath requested) const = 0;
  // One replay of `frame`'s jobs over the kept build (its path a chooseTracePath answer): the
  // acceleration structures (or the cell table) are rebuilt, the image traced and read back.
  virtual Result<GpuRenderResult> render(const render::RenderFrame& frame) = 0;
};

}  // namespace bl
