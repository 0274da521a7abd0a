// ui_pass.cpp — see ui_pass.h.
#include "ui_pass.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_dx12.h>
#include <imgui_impl_glfw.h>

namespace bl::d3d12 {

Result<std::unique_ptr<UiPass>> UiPass::create(const Device& device, GLFWwindow* window,
                                               int buffers) {
  std::unique_ptr<UiPass> u(new UiPass());
  D3D12_DESCRIPTOR_HEAP_DESC heap{};
  heap.Type = D3D12_DESCRIPTOR_HEAP_TYPE_CBV_SRV_UAV;
  heap.NumDescriptors = 1;
  heap.Flags = D3D12_DESCRIPTOR_HEAP_FLAG_SHADER_VISIBLE;
  BL_D3D_TRY(device.handle()->CreateDescriptorHeap(&heap, IID_PPV_ARGS(&u->m_heap)));
  setName(u->m_heap.Get(), "imgui font heap");

  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the working directory
  ImGui::StyleColorsDark();
  if (!ImGui_ImplGlfw_InitForOther(window, /*install_callbacks=*/true))
    return Error{"Dear ImGui's GLFW backend could not start"};
  u->m_glfwInit = true;
  if (!ImGui_ImplDX12_Init(device.handle(), buffers, DXGI_FORMAT_R8G8B8A8_UNORM, u->m_heap.Get(),
                           cpuHeapStart(u->m_heap.Get()),
                           gpuHeapStart(u->m_heap.Get())))
    return Error{"Dear ImGui's DX12 backend could not start"};
  u->m_dx12Init = true;
  return u;
}

UiPass::~UiPass() {
  if (m_dx12Init) ImGui_ImplDX12_Shutdown();
  if (m_glfwInit) ImGui_ImplGlfw_Shutdown();
  if (ImGui::GetCurrentContext()) ImGui::DestroyContext();
}

void UiPass::newFrame() {
  ImGui_ImplDX12_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void UiPass::record(ID3D12GraphicsCommandList* list, D3D12_CPU_DESCRIPTOR_HANDLE rtv) const {
  ImDrawData* draw = ImGui::GetDrawData();
  if (!draw) return;
  list->OMSetRenderTargets(1, &rtv, FALSE, nullptr);
  ID3D12DescriptorHeap* heaps[] = {m_heap.Get()};
  list->SetDescriptorHeaps(1, heaps);
  ImGui_ImplDX12_RenderDrawData(draw, list);
}

}  // namespace bl::d3d12
