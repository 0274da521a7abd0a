// construction.h — replays a core/passes ConstructionPlan on a Vulkan device: creates its
// resources, uploads the edits, records every pass into one command buffer (barriers, debug
// labels, timestamps), submits once, and reads back only the counters at the end. GpuBuild
// keeps the resources alive for the render step.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "buffer.h"
#include "commands.h"
#include "core/atlas.h"
#include "core/backend.h"
#include "core/gpu/gpu_build.h"
#include "core/passes/capacity.h"
#include "core/passes/pass_list.h"
#include "image.h"
#include "pipeline.h"

namespace bl::vk {

// The GPU resources of one build (the render step reads atlas, leaf bricks and AABBs).
struct GpuBuild : GpuBuildOf<Buffer, Image3D> {
  VkBuffer leafBricks() const { return buffer(plan.leafBricks).handle(); }  // glsl::Brick[]
  VkBuffer colors() const { return buffer(plan.colors).handle(); }  // RGBA8 per sample
};
using RunResult = RunResultOf<GpuBuild>;

class Construction {
 public:
  Construction(const Device& device, const PassPipelines& pipelines, CommandContext& commands)
      : m_device(device), m_pipelines(pipelines), m_commands(commands) {}

  // With `readback` (what the caller will read back afterwards) the readback buffer is made
  // large enough for it while the GPU runs, so that allocating and mapping it costs no time.
  Result<RunResult> run(const passes::ConstructionPlan& plan,
                        std::optional<AtlasReadback> readback = std::nullopt);

  // The leaf bricks (coordinates and lists) and the atlas's coordinates; with `samples` also
  // the samples of the leaf slots and `extraSlots` more after them (LOD's coarse bricks), in
  // slot order (core/passes/atlas_readback.h). One submission copies the leaf bricks and the
  // used box of the atlas image into one persistently mapped buffer.
  Status readBack(const GpuBuild& build, bool samples, uint32_t extraSlots,
                  std::vector<glsl::Brick>& leaves, BrickAtlas& atlas);
  // Any buffer of the build, for tests and diagnostics.
  Result<std::vector<uint8_t>> readBuffer(const GpuBuild& build, passes::ResourceId id,
                                          uint64_t offset, uint64_t bytes);

 private:
  // The readback buffer, at least `bytes`: kept mapped between builds (allocating and mapping
  // hundreds of MB of host memory for each readback costs more than the copy).
  Status reserveReadback(uint64_t bytes);

  const Device& m_device;
  const PassPipelines& m_pipelines;
  CommandContext& m_commands;
  Buffer m_readback;
};

}  // namespace bl::vk
