// render.h — the render step on D3D12: replays a core/render RenderStep over the resources of a
// GpuBuild (atlas texture, leaf bricks, AABBs, colours) on one of two paths — inline ray queries
// (DXR 1.1: the acceleration structures of accel.h, then trace_rayquery) or compute only (the
// cell table: its header and top grid uploaded, its pages filled by trace_cells, then
// trace_compute) — into an R8G8B8A8_UNORM texture and a per-pixel buffer (depth, brick, steps),
// both read back. The HLSL is what spirv-cross generates from the same shaders the Vulkan
// backend runs, compiled by dxc.h; root signatures from the slot table's families
// (root_layout.h); the atlas is sampled through its SNORM view with a trilinear clamp static
// sampler. One submission, timestamps around the structure's build and the trace. The D3D12
// twin of backends/vulkan/render.h and render_compute.h (built with MinGW here, never run: no
// Windows, no D3D12 device).
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "accel.h"
#include "commands.h"
#include "construction.h"
#include "core/gpu/trace_path.h"
#include "core/render/render_step.h"
#include "device.h"
#include "dxc.h"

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

class TraceRenderer {
 public:
  // `path`: RayQuery (fails with one line when the device has no DXR 1.1) or Compute; either
  // fails when its shaders do not compile.
  static Result<std::unique_ptr<TraceRenderer>> create(const Device& device, const Dxc& dxc,
                                                       TracePath path);

  // Rebuilds the path's structure from `build` (always: the brick set may have changed) and
  // traces the image.
  Result<GpuRenderResult> render(GpuBuild& build, const render::RenderStep& step,
                                 const RenderTarget& target = {});

 private:
  TraceRenderer() = default;
  const Device* m_device = nullptr;
  TracePath m_path = TracePath::RayQuery;
  std::unique_ptr<CommandContext> m_commands;
  TraceComputePass m_trace;  // trace_rayquery or trace_compute
  TraceComputePass m_cells;  // trace_cells (the compute path only)
};

}  // namespace bl::d3d12
