// adapter.cpp — DXGI adapter enumeration and choice (see adapter.h).
#include "adapter.h"

namespace bl::d3d12 {

namespace {
AdapterCandidate describe(IDXGIAdapter1* adapter) {
  DXGI_ADAPTER_DESC1 desc{};
  adapter->GetDesc1(&desc);
  AdapterCandidate c;
  c.name = narrow(desc.Description);
  c.dedicatedVideoMemory = uint64_t(desc.DedicatedVideoMemory);
  c.software = (desc.Flags & DXGI_ADAPTER_FLAG_SOFTWARE) != 0;
  // nullptr device: only asks whether a device could be created.
  c.d3d12 = SUCCEEDED(
      D3D12CreateDevice(adapter, D3D_FEATURE_LEVEL_12_0, __uuidof(ID3D12Device), nullptr));
  return c;
}
}  // namespace

Result<std::vector<AdapterCandidate>> listAdapters(IDXGIFactory4* factory) {
  std::vector<AdapterCandidate> out;
  for (UINT i = 0;; ++i) {
    ComPtr<IDXGIAdapter1> adapter;
    HRESULT hr = factory->EnumAdapters1(i, &adapter);
    if (hr == DXGI_ERROR_NOT_FOUND) break;
    if (FAILED(hr)) return hrError("IDXGIFactory1::EnumAdapters1", hr);
    out.push_back(describe(adapter.Get()));
  }
  return out;
}

Result<std::vector<AdapterCandidate>> listAdapters() {
  ComPtr<IDXGIFactory4> factory;
  BL_D3D_TRY(CreateDXGIFactory2(0, IID_PPV_ARGS(&factory)));
  return listAdapters(factory.Get());
}

Result<Adapter> pickAdapter(IDXGIFactory4* factory, const AdapterChoice& choice) {
  Adapter a;
  if (choice.warp) {
    BL_D3D_TRY(factory->EnumWarpAdapter(IID_PPV_ARGS(&a.adapter)));
    a.info = describe(a.adapter.Get());
    if (!a.info.d3d12) return Error{"the WARP adapter cannot create a D3D12 device"};
    return a;
  }
  auto list = listAdapters(factory);
  if (!list) return list.failure();
  auto index = chooseAdapter(*list, choice.index);
  if (!index) return index.failure();
  BL_D3D_TRY(factory->EnumAdapters1(*index, &a.adapter));
  a.info = (*list)[*index];
  a.index = int(*index);
  return a;
}

}  // namespace bl::d3d12
