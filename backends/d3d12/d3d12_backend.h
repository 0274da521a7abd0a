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
#include "core/gpu/replayer.h"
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

class Device;
struct RenderTarget;

// The D3D12 replayer under a backend makeD3d12Backend() made (a GpuBackend, core/gpu), for the
// viewer's window presenter (window_presenter.h).
class D3d12Replayer : public GpuReplayer {
 public:
  virtual const Device& device() const = 0;
  // `frame` replayed over the last build into `target` (render.h).
  virtual Result<GpuRenderResult> renderTo(const render::RenderFrame& frame,
                                           const RenderTarget& target) = 0;
};
// `backend`'s D3D12 replayer, or null when it is not a D3D12 backend.
D3d12Replayer* d3d12Replayer(ConstructionBackend& backend);

}  // namespace bl::d3d12
