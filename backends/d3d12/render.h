// render.h — the render step on D3D12: replays a frame's job list (core/render/frame_jobs.h)
// over the resources of a GpuBuild (atlas texture, leaf bricks, AABBs, colours) on one of two
// paths — inline ray queries (DXR 1.1: the acceleration structures of accel.h, then
// trace_rayquery) or compute only (the cell table: its header and top grid uploaded, its pages
// filled by trace_cells, then trace_compute) — into an R8G8B8A8_UNORM texture and a per-pixel
// buffer (depth, brick, steps), both read back. Which jobs run, in which order and what each slot
// binds is core's; here: how each job is recorded and the state transitions between them. The
// HLSL is what spirv-cross generates from the same shaders the Vulkan backend runs, compiled by
// dxc.h; root signatures from the slot table's families (root_layout.h); the atlas is sampled
// through its SNORM view with a trilinear clamp static sampler. One submission, timestamps where
// the frame's phase changes. The D3D12 twin of backends/vulkan/render.h (built with MinGW here,
// never run: no Windows, no D3D12 device).
#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "accel.h"
#include "commands.h"
#include "construction.h"
#include "core/gpu/trace_path.h"
#include "core/render/frame_jobs.h"
#include "device.h"
#include "dxc.h"
#include "trace_choice.h"

namespace bl::d3d12 {

// GpuRenderResult: core/gpu/trace_path.h (one result type for every API).

class Swapchain;

// Where the colour image goes. The viewer skips the host readback and copies the image into a
// swapchain buffer on the GPU, in the same command list.
struct RenderTarget {
  bool readback = true;                // colour and per-pixel results to the host
  const Swapchain* present = nullptr;  // also copy the colour image into its back buffer
  std::function<void(ID3D12GraphicsCommandList*, D3D12_CPU_DESCRIPTOR_HANDLE)>
      overlay;  // and record this over it (the viewer's panel: Swapchain::recordCopy)
};

// One compute pass of the render step: its root layout (a family of the slot table), root
// signature and PSO.
struct TraceComputePass {
  RootLayout layout;
  ComPtr<ID3D12RootSignature> root;
  ComPtr<ID3D12PipelineState> pipeline;
};

// What `device` offers the trace path choice (trace_choice.h).
TraceCaps traceCaps(const Device& device);

class FrameReplayer {
 public:
  static Result<std::unique_ptr<FrameReplayer>> create(const Device& device, const Dxc& dxc);

  // Replays `frame` over `build`: its structure is rebuilt every frame (the brick set may have
  // changed). Fails with one line when the adapter lacks the frame's path (chooseTracePath:
  // ray queries need DXR 1.1; there is no ray-tracing-pipeline path) or a pass does not compile.
  Result<GpuRenderResult> render(GpuBuild& build, const render::RenderFrame& frame,
                                 const RenderTarget& target = {});

 private:
  FrameReplayer() = default;
  // The pass of `job`, created on its first use and kept.
  Result<const TraceComputePass*> pass(const render::FrameJob& job);

  const Device* m_device = nullptr;
  const Dxc* m_dxc = nullptr;
  std::unique_ptr<CommandContext> m_commands;
  std::map<std::string, TraceComputePass> m_passes;  // by shader name
};

}  // namespace bl::d3d12
