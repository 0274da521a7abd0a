// vulkan_backend.cpp — the Vulkan replayer: construction.cpp runs the plans core makes, the
// frame replayer (render.h) the render step's frames; core's
// GpuBackend (core/gpu/gpu_backend.h) drives both.
#include "vulkan_backend.h"

#include "construction.h"
#include "core/gpu/gpu_backend.h"
#include "core/gpu/keeping_replayer.h"
#include "render.h"
#include "render_pipeline.h"

namespace bl::vk {

namespace {

class VulkanReplayerImpl final
    : public KeepingReplayer<VulkanReplayer, Construction, GpuBuild> {
 public:
  // The base's build and construction hold this device's resources: they go first.
  ~VulkanReplayerImpl() override {
    m_last.reset();
    m_construction.reset();
  }
  std::string api() const override { return "vulkan"; }
  std::string deviceName() const override { return m_device->info().name; }
  std::string deviceLabel() const override {
    return m_device->info().name + " (" + m_device->info().type + ")";
  }
  uint32_t validationErrors() const override { return validationErrorCount(); }
  const Device& device() const override { return *m_device; }
  const GpuBuild* lastBuild() const override { return m_last.get(); }

  Status init(const VulkanOptions& options) {
    Status s = take(m_device, Device::create(options));
    if (s) s = take(m_pipelines, PassPipelines::create(*m_device));
    if (s) s = take(m_commands, CommandContext::create(*m_device));
    if (s) m_construction = std::make_unique<Construction>(*m_device, *m_pipelines, *m_commands);
    return s;
  }

  passes::PlanLimits planLimits() override {
    const MemoryBudget memory = m_device->memoryBudget();
    passes::PlanLimits limits;
    limits.maxAtlasSlotsPerAxis = m_device->limits().maxImageDimension3D / BL_BRICK_SAMPLES;
    limits.maxBufferBytes = m_device->limits().maxStorageBufferRange;
    limits.memoryBytes = memory.available();
    limits.memorySource = m_device->info().name + ", " + memory.describe();
    return limits;
  }

  Result<TracePath> chooseTracePath(TracePath requested) const override {
    return vk::chooseTracePath(*m_device, requested);
  }
  Result<GpuRenderResult> render(const render::RenderFrame& frame) override {
    return renderTo(frame, RenderTarget{});
  }
  Result<GpuRenderResult> renderTo(const render::RenderFrame& frame,
                                   const RenderTarget& target) override {
    if (!m_last) return Error{"internal: no Vulkan build to render"};
    // Created on its first use and kept (pipelines, descriptor layouts).
    if (!m_frames)
      if (Status s = take(m_frames, FrameReplayer::create(*m_device)); !s) return s.failure();
    return m_frames->render(*m_last, frame, target);
  }

 private:
  // Destroyed in reverse order: the frame replayer before the device. (The destructor above
  // frees the build first.)
  std::unique_ptr<Device> m_device;
  std::unique_ptr<PassPipelines> m_pipelines;
  std::unique_ptr<CommandContext> m_commands;
  std::unique_ptr<FrameReplayer> m_frames;
};

}  // namespace

Result<std::unique_ptr<ConstructionBackend>> makeVulkanBackend(const VulkanOptions& options) {
  auto replayer = std::make_unique<VulkanReplayerImpl>();
  if (auto s = replayer->init(options); !s) return s.failure();
  return std::unique_ptr<ConstructionBackend>(
      std::make_unique<GpuBackend>(std::move(replayer), options.memoryLimitBytes));
}

VulkanReplayer* vulkanReplayer(ConstructionBackend& backend) {
  GpuBackend* gpu = GpuBackend::of(backend);
  return gpu ? dynamic_cast<VulkanReplayer*>(&gpu->replayer()) : nullptr;
}

}  // namespace bl::vk
