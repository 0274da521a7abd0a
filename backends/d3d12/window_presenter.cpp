// window_presenter.cpp — see window_presenter.h.
#include "window_presenter.h"

#include <algorithm>

#define GLFW_INCLUDE_NONE
#define GLFW_EXPOSE_NATIVE_WIN32
#include <GLFW/glfw3.h>
#include <GLFW/glfw3native.h>

#include "d3d12_backend.h"
#include "debug.h"
#include "device.h"
#include "render.h"
#include "swapchain.h"
#include "ui_pass.h"

namespace bl::d3d12 {

namespace {

class D3d12WindowPresenter final : public WindowPresenter {
 public:
  ~D3d12WindowPresenter() override { shutdown(); }

  Status init(GLFWwindow* window, const PresenterOptions& o) {
    m_window = window;
    auto made = makeD3d12Backend({.deviceIndex = o.deviceIndex,
                                  .warp = o.warp,
                                  .validation = o.validation,
                                  .memoryLimitBytes = o.memoryLimitBytes});
    if (!made) return made.failure();
    m_backend = std::move(*made);
    m_replayer = d3d12Replayer(*m_backend);
    int w = 0, h = 0;
    glfwGetFramebufferSize(window, &w, &h);
    auto swapchain = Swapchain::create(m_replayer->device(), glfwGetWin32Window(window),
                                       uint32_t(std::max(w, 1)), uint32_t(std::max(h, 1)), o.vsync);
    if (!swapchain) return swapchain.failure();
    m_swapchain = std::move(*swapchain);
    auto ui = UiPass::create(m_replayer->device(), window, Swapchain::bufferCount());
    if (!ui) return ui.failure();
    m_ui = std::move(*ui);
    return Ok{};
  }

  GpuBackend& backend() override { return *GpuBackend::of(*m_backend); }
  std::string deviceName() const override { return m_replayer->deviceName(); }
  bool hasRayQuery() const override { return m_replayer->device().info().rayQuery; }
  bool hasPipeline() const override { return false; }
  uint32_t width() const override { return m_swapchain->width(); }
  uint32_t height() const override { return m_swapchain->height(); }
  const char* presentModeName() const override { return m_swapchain->presentModeName(); }
  void setVsync(bool vsync) override { m_swapchain->setVsync(vsync); }

  // The swapchain follows the window's framebuffer (the GPU is idle between frames: every
  // render waits for its submission).
  Result<bool> acquire() override {
    int w = 0, h = 0;
    glfwGetFramebufferSize(m_window, &w, &h);
    if (w < 1 || h < 1) return false;
    if (auto s = m_swapchain->resize(uint32_t(w), uint32_t(h)); !s) return s.failure();
    return true;
  }

  Status newUiFrame() override {
    m_ui->newFrame();
    return Ok{};
  }

  Result<PresentedFrame> present(const render::RenderFrame& frame, bool ui,
                                 bool screenshot) override {
    // A screenshot is the traced image (read back before the panel is drawn over it).
    RenderTarget target;
    target.readback = screenshot;
    target.present = m_swapchain.get();
    const UiPass* uiPass = ui ? m_ui.get() : nullptr;
    if (uiPass)
      target.overlay = [uiPass](ID3D12GraphicsCommandList* list, D3D12_CPU_DESCRIPTOR_HANDLE rtv) {
        uiPass->record(list, rtv);
      };
    auto rendered = m_replayer->renderTo(frame, target);
    if (!rendered) return rendered.failure();
    if (auto s = m_swapchain->present(); !s) return s.failure();
    PresentedFrame presented;
    presented.rgba = std::move(rendered->rgba);
    presented.width = uint32_t(rendered->width);
    presented.height = uint32_t(rendered->height);
    presented.render = std::move(*rendered);
    return presented;
  }

  uint32_t shutdown() override {
    m_ui.reset();
    m_swapchain.reset();
    m_replayer = nullptr;
    m_backend.reset();
    return validationErrorCount();
  }

 private:
  GLFWwindow* m_window = nullptr;
  std::unique_ptr<ConstructionBackend> m_backend;
  D3d12Replayer* m_replayer = nullptr;
  std::unique_ptr<Swapchain> m_swapchain;
  std::unique_ptr<UiPass> m_ui;
};

}  // namespace

Result<std::unique_ptr<WindowPresenter>> makeWindowPresenter(GLFWwindow* window,
                                                             const PresenterOptions& options) {
  auto p = std::make_unique<D3d12WindowPresenter>();
  if (auto s = p->init(window, options); !s) return s.failure();
  return std::unique_ptr<WindowPresenter>(std::move(p));
}

}  // namespace bl::d3d12
