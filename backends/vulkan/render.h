// render.h — the render step on Vulkan: replays a frame's job list (core/render/frame_jobs.h)
// over the resources of a GpuBuild (atlas image, leaf bricks, AABBs, colours) in one submission:
// the structure the path walks (the acceleration structures of accel.h, or the cell table's
// head upload and trace_cells), the trace (trace_rayquery or trace_compute dispatched,
// trace_pipeline's rays traced: render_pipeline.h) into an RGBA8 storage image and a per-pixel
// buffer (depth, brick, steps), then their readback or the target's copy, with GPU timestamps
// where the frame's phase changes. What each job binds and in which order the jobs run is core's;
// here: how each job is recorded and the barriers between one job's writes and the next's reads.
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "commands.h"
#include "construction.h"
#include "core/gpu/trace_path.h"
#include "core/render/frame_jobs.h"
#include "device.h"

namespace bl::vk {

// GpuRenderResult: core/gpu/trace_path.h (one result type for every API).

// Where the colour image goes. The viewer skips the host readback and copies the image to a
// swapchain image on the GPU, in the same command buffer.
struct RenderTarget {
  bool readback = true;  // copy colour and per-pixel results to the host (rgba, pixels, hits)
  // Recorded after the trace with the colour image (w x h, R8G8B8A8_UNORM) in
  // TRANSFER_SRC_OPTIMAL, its shader writes made visible to transfers.
  std::function<void(VkCommandBuffer cmd, VkImage color, uint32_t w, uint32_t h)> recordCopy;
};

class TraceLayout;
class RtPipeline;

class FrameReplayer {
 public:
  static Result<std::unique_ptr<FrameReplayer>> create(const Device& device);
  ~FrameReplayer();
  FrameReplayer(const FrameReplayer&) = delete;
  FrameReplayer& operator=(const FrameReplayer&) = delete;

  // Replays `frame` over `build`: its structure is rebuilt every frame (the brick set may have
  // changed). Fails with one line when the device lacks the frame's path (chooseTracePath).
  Result<GpuRenderResult> render(const GpuBuild& build, const render::RenderFrame& frame,
                                 const RenderTarget& target = {});

 private:
  // A pass's layout and pipeline, created on its first use and kept.
  struct PassObjects {
    std::unique_ptr<TraceLayout> layout;
    VkPipeline compute = VK_NULL_HANDLE;  // Dispatch
    std::unique_ptr<RtPipeline> rays;     // TraceRays
  };
  FrameReplayer() = default;
  Result<const PassObjects*> pass(const render::FrameJob& job);

  const Device* m_device = nullptr;
  std::unique_ptr<CommandContext> m_commands;
  std::map<std::string, PassObjects> m_passes;  // by shader name
};

}  // namespace bl::vk
