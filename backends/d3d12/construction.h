// construction.h — replays a core/passes ConstructionPlan on a D3D12 device: creates its
// resources, uploads the edits, records every pass into one command list (the resource
// transitions and UAV barriers of layout.h's StatePlan, PIX markers, timestamps), dispatches
// indirect passes with ExecuteIndirect, submits once, and reads back only the counters at the
// end. GpuBuild keeps the resources alive for the render step. The D3D12 twin of
// backends/vulkan/construction.h.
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

namespace bl::d3d12 {

// The GPU resources of one build (the render step reads atlas, leaf bricks and AABBs).
struct GpuBuild : GpuBuildOf<Buffer, Image3D> {
  std::vector<uint32_t> states;  // per resource: its D3D12_RESOURCE_STATES after the last list

  ID3D12Resource* resource(passes::ResourceId id) const;
  // Records the transition of `id` to `state` (nothing when it is there already).
  void require(ID3D12GraphicsCommandList* list, passes::ResourceId id, uint32_t state);
};
using RunResult = RunResultOf<GpuBuild>;

class Construction {
 public:
  Construction(const Device& device, const PassPipelines& pipelines, CommandContext& commands)
      : m_device(device), m_pipelines(pipelines), m_commands(commands) {}

  // `readback` (what the caller reads next) is the Vulkan backend's hint for sizing its
  // readback buffer meanwhile; here the buffer grows when a readback needs more.
  Result<RunResult> run(const passes::ConstructionPlan& plan,
                        std::optional<AtlasReadback> readback = std::nullopt);

  // Leaf bricks (coordinates and lists) and the atlas's coordinates; with `samples` also the
  // samples of the leaf slots and `extraSlots` more after them (LOD's coarse bricks), in slot
  // order: the same BrickAtlas the Vulkan backend and the CPU reference produce. One
  // submission into one readback buffer, kept mapped between builds.
  Status readBack(GpuBuild& build, bool samples, uint32_t extraSlots,
                  std::vector<glsl::Brick>& leaves, BrickAtlas& atlas);
  Result<std::vector<uint8_t>> readBuffer(GpuBuild& build, passes::ResourceId id, uint64_t offset,
                                          uint64_t bytes);

 private:
  const Device& m_device;
  const PassPipelines& m_pipelines;
  CommandContext& m_commands;
  Buffer m_readback;  // grown when a readback needs more
};

}  // namespace bl::d3d12
