// d3d12_backend.cpp — the D3D12 replayer: construction.cpp runs the plans core makes,
// render.cpp the render steps (inline ray queries, DXR 1.1, or compute only); core's GpuBackend
// (core/gpu/gpu_backend.h) drives both — the same driver as the Vulkan backend's.
#include "d3d12_backend.h"

#include <cstdio>

#include "construction.h"
#include "core/gpu/gpu_backend.h"
#include "core/gpu/keeping_replayer.h"
#include "debug.h"
#include "layout.h"
#include "render.h"

namespace bl::d3d12 {

namespace {

class D3d12ReplayerImpl final : public KeepingReplayer<D3d12Replayer, Construction, GpuBuild> {
 public:
  // The base's build and construction hold this device's resources: they go first.
  ~D3d12ReplayerImpl() override {
    m_last.reset();
    m_construction.reset();
  }
  std::string api() const override { return "d3d12"; }
  std::string deviceName() const override { return m_device->info().name; }
  std::string deviceLabel() const override {
    return m_device->info().name + " (" + m_device->info().type + ")";
  }
  uint32_t validationErrors() const override { return debugLayerErrorCount(); }
  const Device& device() const override { return *m_device; }

  Status init(const D3d12Options& options) {
    Status s = take(m_device, Device::create({.adapter = {.index = options.deviceIndex,
                                                          .warp = options.warp},
                                              .validation = options.validation}));
    if (s) s = take(m_dxc, Dxc::load());
    if (s) s = take(m_pipelines, PassPipelines::create(*m_device, *m_dxc));
    if (s) s = take(m_commands, CommandContext::create(*m_device));
    if (s) m_construction = std::make_unique<Construction>(*m_device, *m_pipelines, *m_commands);
    return s;
  }

  // D3D12 limits: 2048 texels per 3D-texture axis, and a buffer view addresses at most 2^27
  // elements (D3D12_REQ_BUFFER_RESOURCE_TEXEL_COUNT_2_TO_EXP), here 32-bit words of a raw view:
  // 512 MiB per pool buffer. The pools grow up to the adapter's dedicated video memory (its
  // size, not what is free; 0 for WARP: no limit but the allocations').
  passes::PlanLimits planLimits() override {
    passes::PlanLimits limits;
    limits.maxAtlasSlotsPerAxis = D3D12_REQ_TEXTURE3D_U_V_OR_W_DIMENSION / BL_BRICK_SAMPLES;
    limits.maxBufferBytes = (uint64_t(1) << D3D12_REQ_BUFFER_RESOURCE_TEXEL_COUNT_2_TO_EXP) * 4;
    limits.memoryBytes = m_device->info().dedicatedVideoMemory;
    char source[160];
    std::snprintf(source, sizeof source, "%s, dedicated video memory %.2f GB",
                  m_device->info().name.c_str(), double(limits.memoryBytes) / 1e9);
    limits.memorySource = source;
    return limits;
  }

  Result<TracePath> chooseTracePath(TracePath requested) const override {
    return d3d12::chooseTracePath(traceCaps(*m_device), requested);
  }
  Result<GpuRenderResult> render(const render::RenderFrame& frame) override {
    return renderTo(frame, RenderTarget{});
  }
  // `frame` replayed into `target` (the window presenter's swapchain).
  Result<GpuRenderResult> renderTo(const render::RenderFrame& frame,
                                   const RenderTarget& target) override {
    if (!m_last) return Error{"internal: no D3D12 build to render"};
    // Created on its first use and kept (root signatures, PSOs).
    if (!m_frames)
      if (Status s = take(m_frames, FrameReplayer::create(*m_device, *m_dxc)); !s)
        return s.failure();
    return m_frames->render(*m_last, frame, target);
  }

 private:
  // Destroyed in reverse order: the frame replayer before the device.
  std::unique_ptr<Device> m_device;
  std::unique_ptr<Dxc> m_dxc;
  std::unique_ptr<PassPipelines> m_pipelines;
  std::unique_ptr<CommandContext> m_commands;
  std::unique_ptr<FrameReplayer> m_frames;  // on first use
};

}  // namespace

D3d12Replayer* d3d12Replayer(ConstructionBackend& backend) {
  GpuBackend* gpu = GpuBackend::of(backend);
  return gpu ? dynamic_cast<D3d12Replayer*>(&gpu->replayer()) : nullptr;
}

uint32_t validationErrorCount() {
  return bl::d3d12::debugLayerErrorCount();
}

Result<std::unique_ptr<ConstructionBackend>> makeD3d12Backend(const D3d12Options& options) {
  auto replayer = std::make_unique<D3d12ReplayerImpl>();
  if (auto s = replayer->init(options); !s) return s.failure();
  return std::unique_ptr<ConstructionBackend>(
      std::make_unique<GpuBackend>(std::move(replayer), options.memoryLimitBytes));
}

}  // namespace bl::d3d12
