// swapchain.h — a window's DXGI flip-model swapchain (FLIP_DISCARD, two R8G8B8A8_UNORM
// buffers) on the device's queue, for the D3D12 viewer (`bricklayer view --backend d3d12`).
// The render step's colour image is copied into the current back buffer on the GPU, in the
// render's own command list (render.h: RenderTarget::present); nothing passes through the host
// except screenshots; the viewer's panel (ui_pass.h) is drawn over it in the same list. The
// D3D12 twin of backends/vulkan/swapchain.h (the HWND is the GLFW window's,
// glfwGetWin32Window).
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "device.h"

namespace bl::d3d12 {

class Swapchain {
 public:
  // vsync off presents with DXGI_PRESENT_ALLOW_TEARING where the display supports it.
  static Result<std::unique_ptr<Swapchain>> create(const Device& device, HWND window,
                                                   uint32_t width, uint32_t height, bool vsync);
  // The buffers are resized (the window's client area changed); the GPU must be idle.
  Status resize(uint32_t width, uint32_t height);
  // Records the copy of `color` (w x h R8G8B8A8_UNORM, in COPY_SOURCE) into the current back
  // buffer: PRESENT -> COPY_DEST, CopyResource (or, when `color` is smaller than the buffer:
  // the viewer's viewport, the window less its panel, a clear and a copy into the top-left
  // corner), then with an `overlay` -> RENDER_TARGET and the overlay (the viewer's panel,
  // ui_pass.h) recorded onto that buffer's view, -> PRESENT.
  using Overlay = std::function<void(ID3D12GraphicsCommandList*, D3D12_CPU_DESCRIPTOR_HANDLE)>;
  void recordCopy(ID3D12GraphicsCommandList* list, ID3D12Resource* color, uint32_t w, uint32_t h,
                  const Overlay& overlay = {}) const;
  Status present();

  uint32_t width() const { return m_width; }
  uint32_t height() const { return m_height; }
  static constexpr int bufferCount() { return 2; }
  bool vsync() const { return m_vsync; }
  void setVsync(bool vsync) { m_vsync = vsync; }  // the next present
  const char* presentModeName() const { return m_vsync ? "fifo" : m_tearing ? "immediate" : "flip"; }

 private:
  Swapchain() = default;
  Status getBuffers();
  ComPtr<IDXGISwapChain3> m_swapchain;
  std::vector<ComPtr<ID3D12Resource>> m_buffers;
  ComPtr<ID3D12DescriptorHeap> m_rtvHeap;  // one render target view per buffer (the panel)
  uint32_t m_rtvSize = 0;
  const Device* m_device = nullptr;
  uint32_t m_width = 0, m_height = 0;
  bool m_vsync = true, m_tearing = false;
};

}  // namespace bl::d3d12
