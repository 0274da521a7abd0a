// d3d12_backend.h — the D3D12 construction backend: `bricklayer build --backend d3d12`.
// Replays core/passes' pass list (the same list the Vulkan backend replays) on a D3D12 device
// with the HLSL generated from the same SPIR-V. Windows only (BL_WITH_D3D12). Nothing in this
// repository's CI can run it: it is compiled and linked with MinGW-w64 on Linux, and the
// translation logic it uses (layout.h) is unit-tested there.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/atlas.h"
#include "core/backend.h"
#include "core/passes/resources.h"
#include "core/render/render_image.h"
#include "core/result.h"

namespace bl::d3d12 {

struct D3d12Options {
  int deviceIndex = -1;     // -1: the hardware adapter with the most dedicated video memory
  bool warp = false;        // the WARP software adapter (`--device warp`)
  bool validation = false;  // debug layer + GPU-based validation (always on in debug builds)
  uint64_t memoryLimitBytes = 0;  // the most a build's resources may take; 0: video memory
};

Result<std::unique_ptr<ConstructionBackend>> makeD3d12Backend(const D3d12Options& options);
uint32_t validationErrorCount();  // debug-layer errors reported so far in this process

class Device;
struct GpuBuild;
class Dxc;
struct RenderTarget;

// The render step's result, without D3D12 types (the CLI includes only this header).
struct RenderOutput {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4, row 0 at the top
  uint64_t hitPixels = 0, rays = 0;
  double asBuildMs = 0, traceMs = 0;  // GPU timestamps
  uint64_t blasBytes = 0, tlasBytes = 0, scratchBytes = 0;
};

// The concrete backend, for the render step (makeD3d12Backend() returns one of these).
class D3d12Backend : public ConstructionBackend {
 public:
  virtual const Device& device() const = 0;
  virtual const Dxc& dxc() const = 0;
  virtual std::string deviceName() const = 0;
  virtual GpuBuild* lastBuild() = 0;  // the last successful build's resources, or null
  virtual Result<std::vector<uint8_t>> readBuildBuffer(passes::ResourceId id, uint64_t offset,
                                                       uint64_t bytes) = 0;
  // The render step (backends/d3d12/render.h) over the last build, whose BuildOutput::atlas
  // is `atlas` (header and leaf coordinates; its samples may have stayed on the GPU): DXR 1.1 AABB
  // BLAS + TLAS, inline ray-query trace. Fails with one line without DXR 1.1 or without a build.
  // `target` (render.h; null: read everything back) may also present the image to a window.
  virtual Result<RenderOutput> renderLastBuild(const BrickAtlas& atlas,
                                               const render::RenderOptions& options,
                                               const RenderTarget* target = nullptr) = 0;
};

// The D3D12 viewer's presentation (`bricklayer view --backend d3d12`): a DXGI flip-model
// swapchain on a Win32 window (swapchain.h); each frame is the render step over the backend's
// last build, its colour image copied into the back buffer on the GPU and presented.
class WindowPresenter {
 public:
  virtual ~WindowPresenter() = default;
  // options.width x height is the window's client size (the swapchain follows it). With
  // `readback` the frame is also read back (RenderOutput::rgba, for screenshots).
  virtual Result<RenderOutput> renderAndPresent(const BrickAtlas& atlas,
                                                const render::RenderOptions& options,
                                                bool readback) = 0;
};
// `window` is the HWND.
Result<std::unique_ptr<WindowPresenter>> makeWindowPresenter(D3d12Backend& backend, void* window,
                                                             int width, int height, bool vsync);

}  // namespace bl::d3d12
