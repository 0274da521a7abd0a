// ui_pass.h — Dear ImGui over the D3D12 viewer's swapchain: ImGui's GLFW and DX12 backends
// (libimgui-dev's sources), the shader-visible heap holding ImGui's font texture, and the draw
// of ImGui::GetDrawData() into a back buffer the caller has made the render target. The D3D12
// twin of backends/vulkan/ui_pass.h. Compiled by the MinGW check build, never run here.
#pragma once
#include <memory>

#include "device.h"

struct GLFWwindow;

namespace bl::d3d12 {

class UiPass {
 public:
  // Installs ImGui's GLFW callbacks, chained to the ones the window already has. Creates the
  // ImGui context. `buffers`: the swapchain's back buffers (frames in flight).
  static Result<std::unique_ptr<UiPass>> create(const Device& device, GLFWwindow* window,
                                                int buffers);
  ~UiPass();
  UiPass(const UiPass&) = delete;
  UiPass& operator=(const UiPass&) = delete;

  // Starts an ImGui frame (then build widgets, then ImGui::Render()).
  void newFrame();
  // Draws ImGui::GetDrawData() into `rtv` (a back buffer in RENDER_TARGET state).
  void record(ID3D12GraphicsCommandList* list, D3D12_CPU_DESCRIPTOR_HANDLE rtv) const;

 private:
  UiPass() = default;
  ComPtr<ID3D12DescriptorHeap> m_heap;  // ImGui's font SRV
  bool m_glfwInit = false, m_dx12Init = false;
};

}  // namespace bl::d3d12
