// render.h — the render step on D3D12 with DXR 1.1 inline ray queries: replays a core/render
// RenderStep over the resources of a GpuBuild (atlas texture, leaf bricks, AABBs): the
// acceleration structures (accel.h), then the trace pass — the HLSL spirv-cross generates from
// shaders/trace_rayquery.comp.glsl, compiled by dxc.h — into an R8G8B8A8_UNORM texture and a
// per-pixel buffer (depth, brick, steps), both read back. Root signature from root_layout.h's
// traceRootLayout(); the atlas is sampled through its SNORM view with a trilinear clamp
// static sampler. One submission, timestamps around the AS build and the trace. The D3D12
// twin of backends/vulkan/render.h.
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

class RayQueryRenderer {
 public:
  // Fails with one line when the device has no DXR 1.1 or the shader does not compile.
  static Result<std::unique_ptr<RayQueryRenderer>> create(const Device& device, const Dxc& dxc);

  // Rebuilds the acceleration structures from `build` (always: the brick set may have changed)
  // and traces the image.
  Result<GpuRenderResult> render(GpuBuild& build, const render::RenderStep& step,
                                 const RenderTarget& target = {});

 private:
  RayQueryRenderer() = default;
  const Device* m_device = nullptr;
  std::unique_ptr<CommandContext> m_commands;
  RootLayout m_layout;
  ComPtr<ID3D12RootSignature> m_root;
  ComPtr<ID3D12PipelineState> m_pipeline;
};

}  // namespace bl::d3d12
