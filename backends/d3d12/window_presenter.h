// window_presenter.h — the D3D12 WindowPresenter (core/gpu/window_presenter.h) of the viewer:
// a D3D12 backend, a DXGI flip-model swapchain on the GLFW window's HWND (swapchain.h), Dear
// ImGui's DX12 renderer (ui_pass.h), and per frame the ray-query render step copied into the
// back buffer with the panel drawn over it. The D3D12 twin of backends/vulkan/window_presenter.h.
// Compiled (MinGW check build) but not linked here: Debian has no GLFW for Windows; the MSVC
// workflow (ci/windows.yml) links it. It has never run.
#pragma once
#include <memory>

#include "core/gpu/window_presenter.h"

struct GLFWwindow;

namespace bl::d3d12 {

struct PresenterOptions {
  int deviceIndex = -1;
  bool warp = false;
  bool validation = false;
  uint64_t memoryLimitBytes = 0;  // --gpu-memory
  bool vsync = true;
};

// Call after the window's own GLFW callbacks are installed: ImGui chains its callbacks to them.
Result<std::unique_ptr<WindowPresenter>> makeWindowPresenter(GLFWwindow* window,
                                                             const PresenterOptions& options);

}  // namespace bl::d3d12
