// buffer.cpp — committed buffers and raw views (see buffer.h).
#include "buffer.h"

namespace bl::d3d12 {

Result<Buffer> Buffer::create(const Device& device, const std::string& name, uint64_t bytes,
                              MemoryKind kind, bool accelerationStructure) {
  Buffer b;
  b.m_size = bytes;
  D3D12_HEAP_PROPERTIES heap{};
  heap.Type = kind == MemoryKind::Upload     ? D3D12_HEAP_TYPE_UPLOAD
              : kind == MemoryKind::Readback ? D3D12_HEAP_TYPE_READBACK
                                             : D3D12_HEAP_TYPE_DEFAULT;
  D3D12_RESOURCE_DESC desc{};
  desc.Dimension = D3D12_RESOURCE_DIMENSION_BUFFER;
  desc.Width = bytes;
  desc.Height = 1;
  desc.DepthOrArraySize = 1;
  desc.MipLevels = 1;
  desc.Format = DXGI_FORMAT_UNKNOWN;
  desc.SampleDesc.Count = 1;
  desc.Layout = D3D12_TEXTURE_LAYOUT_ROW_MAJOR;
  desc.Flags = kind == MemoryKind::DeviceLocal ? D3D12_RESOURCE_FLAG_ALLOW_UNORDERED_ACCESS
                                               : D3D12_RESOURCE_FLAG_NONE;
  D3D12_RESOURCE_STATES state = kind == MemoryKind::Upload     ? D3D12_RESOURCE_STATE_GENERIC_READ
                                : kind == MemoryKind::Readback ? D3D12_RESOURCE_STATE_COPY_DEST
                                : accelerationStructure
                                    ? D3D12_RESOURCE_STATE_RAYTRACING_ACCELERATION_STRUCTURE
                                    : D3D12_RESOURCE_STATE_COMMON;
  HRESULT hr = device.handle()->CreateCommittedResource(&heap, D3D12_HEAP_FLAG_NONE, &desc, state,
                                                        nullptr, IID_PPV_ARGS(&b.m_resource));
  if (FAILED(hr))
    return Error{"D3D12: cannot create the " + name + " buffer (" + std::to_string(bytes) +
                 " bytes): " + hresultText(hr)};
  setName(b.m_resource.Get(), name);
  if (kind != MemoryKind::DeviceLocal) {
    D3D12_RANGE none{0, 0};  // upload: the CPU reads nothing; readback: mapped once, read later
    BL_D3D_TRY(b.m_resource->Map(0, kind == MemoryKind::Upload ? &none : nullptr, &b.m_mapped));
  }
  return b;
}

Buffer::~Buffer() {
  if (m_resource && m_mapped) m_resource->Unmap(0, nullptr);
}

D3D12_SHADER_RESOURCE_VIEW_DESC rawSrvDesc(uint64_t bytes) {
  D3D12_SHADER_RESOURCE_VIEW_DESC d{};
  d.Format = DXGI_FORMAT_R32_TYPELESS;
  d.ViewDimension = D3D12_SRV_DIMENSION_BUFFER;
  d.Shader4ComponentMapping = D3D12_DEFAULT_SHADER_4_COMPONENT_MAPPING;
  d.Buffer.FirstElement = 0;
  d.Buffer.NumElements = UINT(bytes / 4);
  d.Buffer.Flags = D3D12_BUFFER_SRV_FLAG_RAW;
  return d;
}

D3D12_UNORDERED_ACCESS_VIEW_DESC rawUavDesc(uint64_t bytes) {
  D3D12_UNORDERED_ACCESS_VIEW_DESC d{};
  d.Format = DXGI_FORMAT_R32_TYPELESS;
  d.ViewDimension = D3D12_UAV_DIMENSION_BUFFER;
  d.Buffer.FirstElement = 0;
  d.Buffer.NumElements = UINT(bytes / 4);
  d.Buffer.Flags = D3D12_BUFFER_UAV_FLAG_RAW;
  return d;
}

}  // namespace bl::d3d12
