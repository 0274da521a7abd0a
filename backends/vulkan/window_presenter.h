// window_presenter.h — the Vulkan WindowPresenter (core/gpu/window_presenter.h) of the
// viewer: a Vulkan backend whose device presents (VK_KHR_swapchain), a swapchain on the GLFW
// window (swapchain.h), Dear ImGui's Vulkan renderer (ui_pass.h), and per frame the render step
// into the colour image, blitted to the swapchain image on the GPU with the panel over it.
#pragma once
#include <memory>

#include "core/gpu/window_presenter.h"

struct GLFWwindow;

namespace bl::vk {

struct PresenterOptions {
  int deviceIndex = -1;
  bool validation = false;
  uint64_t memoryLimitBytes = 0;  // --gpu-memory
  bool vsync = true;
};

// Call after the window's own GLFW callbacks are installed: ImGui chains its callbacks to them.
Result<std::unique_ptr<WindowPresenter>> makeWindowPresenter(GLFWwindow* window,
                                                             const PresenterOptions& options);

}  // namespace bl::vk
