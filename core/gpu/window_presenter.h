// window_presenter.h — what the viewer (app/viewer) asks of a graphics API to show frames in
// a GLFW window: a GPU backend to build and trace with, a swapchain on the window, a Dear ImGui
// renderer, and per frame the render step's image copied to the acquired swapchain image with
// the panel drawn over it and presented. backends/vulkan/window_presenter.cpp implements it; the
// viewer's loop (window, input, panel, reload, animation, camera) is written once above it.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "../backend.h"
#include "../render/frame_jobs.h"
#include "gpu_backend.h"
#include "trace_path.h"

struct GLFWwindow;

namespace bl {

struct PresentedFrame {
  GpuRenderResult render;       // GPU times and sizes (no host copy of the image)
  std::vector<uint8_t> rgba;    // the presented image as RGBA8, row 0 at the top (screenshot)
  uint32_t width = 0, height = 0;  // of `rgba`: the window (Vulkan) or the traced image (D3D12)
};

class WindowPresenter {
 public:
  virtual ~WindowPresenter() = default;
  // The backend that builds the scene and renders it (a GpuBackend).
  virtual GpuBackend& backend() = 0;
  virtual std::string deviceName() const = 0;
  virtual bool hasRayQuery() const = 0;
  virtual bool hasPipeline() const = 0;

  // The swapchain's size and present mode ("fifo", "mailbox", "immediate", ...).
  virtual uint32_t width() const = 0;
  virtual uint32_t height() const = 0;
  virtual const char* presentModeName() const = 0;
  virtual void setVsync(bool vsync) = 0;  // from the next acquire on

  // The next swapchain image (the swapchain follows the window's size); false while the
  // window has no area (minimized): no frame then.
  virtual Result<bool> acquire() = 0;
  // Starts a Dear ImGui frame for the acquired image (then build widgets, then ImGui::Render).
  virtual Status newUiFrame() = 0;
  // Replays `frame` over the backend's last build into the acquired image (the frame's
  // size may be smaller than the window's: the image goes to its top-left corner, the rest is
  // cleared; the viewer's panel is drawn there), draws
  // ImGui's draw data over it when `ui`, and presents; with `screenshot` also reads the
  // presented image back.
  virtual Result<PresentedFrame> present(const render::RenderFrame& frame, bool ui,
                                         bool screenshot) = 0;
  // Destroys every GPU object (destruction is validated too) and returns the validation layer
  // errors of the whole run; nothing else may be called afterwards.
  virtual uint32_t shutdown() = 0;
};

}  // namespace bl
