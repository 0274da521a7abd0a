// d3d12_backend.h — the D3D12 backend: `bricklayer build --backend d3d12`. A replayer
// (core/gpu/replayer.h) of core's jobs — the same job lists the Vulkan backend replays — on a
// D3D12 device with the HLSL generated from the same SPIR-V, driven by core's GpuBackend.
// Windows only (BL_WITH_D3D12). Nothing in this repository's CI can run it: it is compiled and
// linked with MinGW-w64 on Linux, and the translation logic it uses (layout.h) is unit-tested
// there.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/atlas.h"
#include "core/backend.h"
#include "core/gpu/trace_path.h"
#include "core/render/render_image.h"
#include "core/result.h"

namespace bl::d3d12 {

struct D3d12Options {
  int deviceIndex = -1;     // -1: the hardware adapter with the most dedicated video memory
  bool warp = false;        // the WARP software adapter (`--device warp`)
  bool validation = false;  // debug layer + GPU-based validation (always on in debug builds)
  uint64_t memoryLimitBytes = 0;  // the most a build's resources may take; 0: video memory
};

// A GpuBackend (core/gpu/gpu_backend.h) over the D3D12 replayer (d3d12_backend.cpp).
Result<std::unique_ptr<ConstructionBackend>> makeD3d12Backend(const D3d12Options& options);
uint32_t validationErrorCount();  // debug-layer errors reported so far in this process

// The window presenter of `bricklayer view --backend d3d12`: a DXGI flip-model swapchain on a
// Win32 window (swapchain.h); each frame is the render step over the backend's last build, its
// colour image copied into the back buffer on the GPU and presented.
class WindowPresenter {
 public:
  virtual ~WindowPresenter() = default;
  // options.width x height is the window's client size (the swapchain follows it). With
  // `readback` the frame is also read back (GpuRenderResult::rgba, for screenshots).
  virtual Result<GpuRenderResult> renderAndPresent(const BrickAtlas& atlas,
                                                   const render::RenderOptions& options,
                                                   bool readback) = 0;
};
// `backend`: one makeD3d12Backend() made; `window` is the HWND.
Result<std::unique_ptr<WindowPresenter>> makeWindowPresenter(ConstructionBackend& backend,
                                                             void* window, int width, int height,
                                                             bool vsync);

}  // namespace bl::d3d12
