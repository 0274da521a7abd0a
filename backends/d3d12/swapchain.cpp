// swapchain.cpp — DXGI flip-model swapchain (see swapchain.h).
#include "swapchain.h"

#include <algorithm>

#include "commands.h"

namespace bl::d3d12 {

namespace {
constexpr UINT kBufferCount = UINT(Swapchain::bufferCount());
}

Result<std::unique_ptr<Swapchain>> Swapchain::create(const Device& device, HWND window,
                                                     uint32_t width, uint32_t height, bool vsync) {
  std::unique_ptr<Swapchain> s(new Swapchain());
  s->m_device = &device;
  D3D12_DESCRIPTOR_HEAP_DESC rtv{};
  rtv.Type = D3D12_DESCRIPTOR_HEAP_TYPE_RTV;
  rtv.NumDescriptors = kBufferCount;
  BL_D3D_TRY(device.handle()->CreateDescriptorHeap(&rtv, IID_PPV_ARGS(&s->m_rtvHeap)));
  s->m_rtvSize = device.handle()->GetDescriptorHandleIncrementSize(D3D12_DESCRIPTOR_HEAP_TYPE_RTV);
  s->m_width = width;
  s->m_height = height;
  s->m_vsync = vsync;
  ComPtr<IDXGIFactory5> factory5;
  if (SUCCEEDED(device.factory()->QueryInterface(IID_PPV_ARGS(&factory5)))) {
    BOOL tearing = FALSE;
    if (SUCCEEDED(factory5->CheckFeatureSupport(DXGI_FEATURE_PRESENT_ALLOW_TEARING, &tearing,
                                                sizeof tearing)))
      s->m_tearing = tearing == TRUE;
  }
  DXGI_SWAP_CHAIN_DESC1 desc{};
  desc.Width = width;
  desc.Height = height;
  desc.Format = DXGI_FORMAT_R8G8B8A8_UNORM;  // the trace writes sRGB-encoded bytes already
  desc.SampleDesc.Count = 1;
  desc.BufferUsage = DXGI_USAGE_RENDER_TARGET_OUTPUT;
  desc.BufferCount = kBufferCount;
  desc.Scaling = DXGI_SCALING_STRETCH;
  desc.SwapEffect = DXGI_SWAP_EFFECT_FLIP_DISCARD;
  desc.AlphaMode = DXGI_ALPHA_MODE_UNSPECIFIED;
  desc.Flags = s->m_tearing ? DXGI_SWAP_CHAIN_FLAG_ALLOW_TEARING : 0;
  ComPtr<IDXGISwapChain1> sc1;
  BL_D3D_TRY(device.factory()->CreateSwapChainForHwnd(device.queue(), window, &desc, nullptr,
                                                      nullptr, &sc1));
  BL_D3D_TRY(sc1.As(&s->m_swapchain));
  device.factory()->MakeWindowAssociation(window, DXGI_MWA_NO_ALT_ENTER);
  if (auto g = s->getBuffers(); !g) return g.failure();
  return s;
}

Status Swapchain::getBuffers() {
  m_buffers.assign(kBufferCount, nullptr);
  for (UINT i = 0; i < kBufferCount; ++i) {
    BL_D3D_TRY(m_swapchain->GetBuffer(i, IID_PPV_ARGS(&m_buffers[i])));
    setName(m_buffers[i].Get(), "swapchain buffer " + std::to_string(i));
    D3D12_CPU_DESCRIPTOR_HANDLE rtv = cpuHeapStart(m_rtvHeap.Get());
    rtv.ptr += size_t(i) * m_rtvSize;
    m_device->handle()->CreateRenderTargetView(m_buffers[i].Get(), nullptr, rtv);
  }
  return Ok{};
}

Status Swapchain::resize(uint32_t width, uint32_t height) {
  if (width == m_width && height == m_height) return Ok{};
  m_buffers.clear();
  BL_D3D_TRY(m_swapchain->ResizeBuffers(kBufferCount, width, height, DXGI_FORMAT_R8G8B8A8_UNORM,
                                        m_tearing ? DXGI_SWAP_CHAIN_FLAG_ALLOW_TEARING : 0));
  m_width = width;
  m_height = height;
  return getBuffers();
}

void Swapchain::recordCopy(ID3D12GraphicsCommandList* list, ID3D12Resource* color, uint32_t w,
                           uint32_t h, const Overlay& overlay) const {
  const UINT index = m_swapchain->GetCurrentBackBufferIndex();
  ID3D12Resource* back = m_buffers[index].Get();
  D3D12_CPU_DESCRIPTOR_HANDLE rtv = cpuHeapStart(m_rtvHeap.Get());
  rtv.ptr += size_t(index) * m_rtvSize;
  if (w == m_width && h == m_height) {
    transition(list, back, D3D12_RESOURCE_STATE_PRESENT, D3D12_RESOURCE_STATE_COPY_DEST);
    list->CopyResource(back, color);
  } else {
    // The viewer's viewport (the window less its panel): clear the back buffer, then copy the
    // traced image into its top-left corner.
    transition(list, back, D3D12_RESOURCE_STATE_PRESENT, D3D12_RESOURCE_STATE_RENDER_TARGET);
    const float clear[4] = {0.1f, 0.1f, 0.1f, 1.0f};
    list->ClearRenderTargetView(rtv, clear, 0, nullptr);
    transition(list, back, D3D12_RESOURCE_STATE_RENDER_TARGET, D3D12_RESOURCE_STATE_COPY_DEST);
    D3D12_TEXTURE_COPY_LOCATION src{};
    src.pResource = color;
    src.Type = D3D12_TEXTURE_COPY_TYPE_SUBRESOURCE_INDEX;
    D3D12_TEXTURE_COPY_LOCATION dst{};
    dst.pResource = back;
    dst.Type = D3D12_TEXTURE_COPY_TYPE_SUBRESOURCE_INDEX;
    const D3D12_BOX box{0, 0, 0, std::min(w, m_width), std::min(h, m_height), 1};
    list->CopyTextureRegion(&dst, 0, 0, 0, &src, &box);
  }
  if (!overlay) {
    transition(list, back, D3D12_RESOURCE_STATE_COPY_DEST, D3D12_RESOURCE_STATE_PRESENT);
    return;
  }
  transition(list, back, D3D12_RESOURCE_STATE_COPY_DEST, D3D12_RESOURCE_STATE_RENDER_TARGET);
  overlay(list, rtv);
  transition(list, back, D3D12_RESOURCE_STATE_RENDER_TARGET, D3D12_RESOURCE_STATE_PRESENT);
}

Status Swapchain::present() {
  const UINT flags = !m_vsync && m_tearing ? DXGI_PRESENT_ALLOW_TEARING : 0;
  BL_D3D_TRY(m_swapchain->Present(m_vsync ? 1 : 0, flags));
  return Ok{};
}

}  // namespace bl::d3d12
