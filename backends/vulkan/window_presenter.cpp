// window_presenter.cpp — see window_presenter.h.
#include "window_presenter.h"

#include <algorithm>
#include <cstring>
#include <optional>
#include <utility>

#include "buffer.h"
#include "commands.h"
#include "device.h"
#include "render.h"
#include "render_pipeline.h"
#include "swapchain.h"
#include "ui_pass.h"
#include "vulkan_backend.h"

namespace bl::vk {

namespace {

// Records: swapchain image UNDEFINED -> TRANSFER_DST, blit colour (w x h) -> the swapchain
// image's top-left corner (the viewer's viewport: the window less its panel; the rest is
// cleared first when the colour image is smaller), optionally the UI render pass over it
// (-> COLOR_ATTACHMENT), optionally -> TRANSFER_SRC and a copy of the whole dstW x dstH image
// into `shot` (the screenshot is what the window shows), -> PRESENT_SRC.
void recordPresentCopy(VkCommandBuffer cmd, VkImage color, uint32_t w, uint32_t h, VkImage dst,
                       uint32_t dstW, uint32_t dstH, VkBuffer shot, const UiPass* ui, int index) {
  auto barrier = [&](VkImageLayout from, VkImageLayout to, VkAccessFlags src, VkAccessFlags dstA,
                     VkPipelineStageFlags srcStage, VkPipelineStageFlags dstStage) {
    imageLayoutBarrier(cmd, dst, from, to, src, dstA, srcStage, dstStage);
  };
  barrier(VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0,
          VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT,
          VK_PIPELINE_STAGE_TRANSFER_BIT);
  if (w < dstW || h < dstH) {
    const VkClearColorValue grey{{0.1f, 0.1f, 0.1f, 1.0f}};
    const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdClearColorImage(cmd, dst, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &grey, 1, &all);
    // The clear's writes before the blit's (they overlap).
    memoryBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                  VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
  }
  w = std::min(w, dstW);
  h = std::min(h, dstH);
  // 1:1 (no scaling), which also swizzles RGBA -> BGRA.
  VkImageBlit blit{};
  blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.srcOffsets[1] = {int32_t(w), int32_t(h), 1};
  blit.dstOffsets[1] = {int32_t(w), int32_t(h), 1};
  vkCmdBlitImage(cmd, color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, dst,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_NEAREST);
  VkImageLayout layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  VkAccessFlags access = VK_ACCESS_TRANSFER_WRITE_BIT;
  VkPipelineStageFlags stage = VK_PIPELINE_STAGE_TRANSFER_BIT;
  if (ui) {
    ui->record(cmd, index);
    layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    access = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    stage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  }
  if (shot) {
    barrier(layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, access, VK_ACCESS_TRANSFER_READ_BIT,
            stage, VK_PIPELINE_STAGE_TRANSFER_BIT);
    VkBufferImageCopy ic{};
    ic.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    ic.imageExtent = {dstW, dstH, 1};
    vkCmdCopyImageToBuffer(cmd, dst, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, shot, 1, &ic);
    memoryBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                      VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT);
    layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    access = VK_ACCESS_TRANSFER_READ_BIT;
    stage = VK_PIPELINE_STAGE_TRANSFER_BIT;
  }
  barrier(layout, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, access, 0, stage,
          VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
}

class VulkanWindowPresenter final : public WindowPresenter {
 public:
  // Every Vulkan object before the device: destruction is validated too.
  ~VulkanWindowPresenter() override { shutdown(); }

  Status init(GLFWwindow* window, const PresenterOptions& o) {
    auto extensions = surfaceInstanceExtensions();
    if (!extensions) return extensions.failure();
    auto made = makeVulkanBackend({.deviceIndex = o.deviceIndex,
                                   .validation = o.validation,
                                   .memoryLimitBytes = o.memoryLimitBytes,
                                   .surfaceInstanceExtensions = *extensions,
                                   .swapchain = true});
    if (!made) return made.failure();
    m_backend = std::move(*made);
    m_vulkan = vulkanReplayer(*m_backend);
    auto swapchain = Swapchain::create(device(), window, o.vsync);
    if (!swapchain) return swapchain.failure();
    m_swapchain = std::move(*swapchain);
    auto ui = UiPass::create(device(), window, *m_swapchain);
    if (!ui) return ui.failure();
    m_ui = std::move(*ui);
    return Ok{};
  }

  GpuBackend& backend() override { return *GpuBackend::of(*m_backend); }
  std::string deviceName() const override { return device().info().name; }
  bool hasRayQuery() const override { return device().rayQueryMissing().empty(); }
  bool hasPipeline() const override { return device().rayTracingPipelineMissing().empty(); }
  uint32_t width() const override { return m_swapchain->width(); }
  uint32_t height() const override { return m_swapchain->height(); }
  const char* presentModeName() const override { return m_swapchain->presentModeName(); }
  void setVsync(bool vsync) override { m_swapchain->setVsync(vsync); }
  uint32_t shutdown() override {
    m_ui.reset();
    m_swapchain.reset();
    m_vulkan = nullptr;
    m_backend.reset();
    return validationErrorCount();
  }

  Result<bool> acquire() override {
    auto acquired = m_swapchain->acquire();
    if (!acquired) return acquired.failure();
    m_image = *acquired;
    return m_image >= 0;
  }

  Status newUiFrame() override {
    if (auto s = m_ui->prepare(*m_swapchain); !s) return s;
    m_ui->newFrame();
    return Ok{};
  }

  Result<PresentedFrame> present(const render::RenderFrame& frame, bool ui,
                                 bool screenshot) override {
    if (m_image < 0) return Error{"internal: present without an acquired image"};
    const Swapchain& sc = *m_swapchain;
    const uint64_t shotBytes = uint64_t(sc.width()) * sc.height() * 4;
    std::optional<Buffer> shot;
    if (screenshot) {
      auto b = Buffer::create(device(), "screenshot", shotBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                              MemoryKind::Readback);
      if (!b) return b.failure();
      shot = std::move(*b);
    }
    RenderTarget target;
    target.readback = false;
    const VkImage dst = sc.image(m_image);
    const VkBuffer shotBuffer = shot ? shot->handle() : VK_NULL_HANDLE;
    const UiPass* uiPass = ui ? m_ui.get() : nullptr;
    const int image = m_image;
    target.recordCopy = [&](VkCommandBuffer cmd, VkImage color, uint32_t w, uint32_t h) {
      recordPresentCopy(cmd, color, w, h, dst, sc.width(), sc.height(), shotBuffer, uiPass,
                        image);
    };
    auto rendered = m_vulkan->renderTo(frame, target);
    if (!rendered) return rendered.failure();
    if (auto s = m_swapchain->present(m_image); !s) return s.failure();
    m_image = -1;
    PresentedFrame presented;
    presented.render = std::move(*rendered);
    presented.width = sc.width();
    presented.height = sc.height();
    if (shot) {
      presented.rgba.resize(shotBytes);
      std::memcpy(presented.rgba.data(), shot->mapped(), shotBytes);
      if (sc.bgra())
        for (size_t i = 0; i < presented.rgba.size(); i += 4)
          std::swap(presented.rgba[i], presented.rgba[i + 2]);
    }
    return presented;
  }

 private:
  const Device& device() const { return m_vulkan->device(); }

  // Destroyed in reverse order (and the destructor frees the UI and the swapchain first).
  std::unique_ptr<ConstructionBackend> m_backend;
  VulkanReplayer* m_vulkan = nullptr;
  std::unique_ptr<Swapchain> m_swapchain;
  std::unique_ptr<UiPass> m_ui;
  int m_image = -1;  // the acquired swapchain image
};

}  // namespace

Result<std::unique_ptr<WindowPresenter>> makeWindowPresenter(GLFWwindow* window,
                                                             const PresenterOptions& options) {
  auto p = std::make_unique<VulkanWindowPresenter>();
  if (auto s = p->init(window, options); !s) return s.failure();
  return std::unique_ptr<WindowPresenter>(std::move(p));
}

}  // namespace bl::vk
