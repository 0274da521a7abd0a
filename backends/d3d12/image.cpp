// image.cpp — the atlas texture and its views (see image.h).
#include "image.h"

namespace bl::d3d12 {

using passes::ImageFormat;

Result<Image3D> Image3D::create(const Device& device, const std::string& name,
                                std::array<uint32_t, 3> extent, ImageFormat format) {
  Image3D im;
  im.m_extent = extent;
  im.m_format = format;
  if (extent[0] > D3D12_REQ_TEXTURE3D_U_V_OR_W_DIMENSION ||
      extent[1] > D3D12_REQ_TEXTURE3D_U_V_OR_W_DIMENSION ||
      extent[2] > D3D12_REQ_TEXTURE3D_U_V_OR_W_DIMENSION)
    return Error{"D3D12: the atlas (" + std::to_string(extent[0]) + " x " +
                 std::to_string(extent[1]) + " x " + std::to_string(extent[2]) +
                 ") exceeds 2048 texels per axis"};
  D3D12_HEAP_PROPERTIES heap{};
  heap.Type = D3D12_HEAP_TYPE_DEFAULT;
  D3D12_RESOURCE_DESC desc{};
  desc.Dimension = D3D12_RESOURCE_DIMENSION_TEXTURE3D;
  desc.Width = extent[0];
  desc.Height = extent[1];
  desc.DepthOrArraySize = UINT16(extent[2]);
  desc.MipLevels = 1;
  desc.Format = im.typelessFormat();
  desc.SampleDesc.Count = 1;
  desc.Layout = D3D12_TEXTURE_LAYOUT_UNKNOWN;
  desc.Flags = D3D12_RESOURCE_FLAG_ALLOW_UNORDERED_ACCESS;
  HRESULT hr = device.handle()->CreateCommittedResource(&heap, D3D12_HEAP_FLAG_NONE, &desc,
                                                        D3D12_RESOURCE_STATE_COMMON, nullptr,
                                                        IID_PPV_ARGS(&im.m_resource));
  if (FAILED(hr)) return Error{"D3D12: cannot create the " + name + " texture: " + hresultText(hr)};
  setName(im.m_resource.Get(), name);
  return im;
}

DXGI_FORMAT Image3D::typelessFormat() const {
  return m_format == ImageFormat::R16Snorm ? DXGI_FORMAT_R16_TYPELESS : DXGI_FORMAT_R8_TYPELESS;
}

D3D12_UNORDERED_ACCESS_VIEW_DESC Image3D::storageViewDesc(ImageFormat format) {
  D3D12_UNORDERED_ACCESS_VIEW_DESC d{};
  d.Format = format == ImageFormat::R16Snorm ? DXGI_FORMAT_R16_SINT : DXGI_FORMAT_R8_SINT;
  d.ViewDimension = D3D12_UAV_DIMENSION_TEXTURE3D;
  d.Texture3D.MipSlice = 0;
  d.Texture3D.FirstWSlice = 0;
  d.Texture3D.WSize = UINT(-1);
  return d;
}

D3D12_SHADER_RESOURCE_VIEW_DESC Image3D::sampledViewDesc() const {
  D3D12_SHADER_RESOURCE_VIEW_DESC d{};
  d.Format = m_format == ImageFormat::R16Snorm ? DXGI_FORMAT_R16_SNORM : DXGI_FORMAT_R8_SNORM;
  d.ViewDimension = D3D12_SRV_DIMENSION_TEXTURE3D;
  d.Shader4ComponentMapping = D3D12_DEFAULT_SHADER_4_COMPONENT_MAPPING;
  d.Texture3D.MostDetailedMip = 0;
  d.Texture3D.MipLevels = 1;
  return d;
}

}  // namespace bl::d3d12
