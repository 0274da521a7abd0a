// image.h — the atlas: a 3D texture of a TYPELESS format (R8_TYPELESS / R16_TYPELESS) viewed
// two ways, SNORM for sampling (the render step) and SINT for the passes, which store the exact
// quantized integers (a float -> snorm conversion may round either way). The same split as the
// Vulkan atlas's mutable-format image (backends/vulkan/image.h).
#pragma once
#include <array>
#include <string>

#include "core/passes/resources.h"
#include "device.h"

namespace bl::d3d12 {

class Image3D {
 public:
  Image3D() = default;
  static Result<Image3D> create(const Device& device, const std::string& name,
                                std::array<uint32_t, 3> extent, passes::ImageFormat format);

  ID3D12Resource* handle() const { return m_resource.Get(); }
  std::array<uint32_t, 3> extent() const { return m_extent; }
  uint32_t texelBytes() const { return m_format == passes::ImageFormat::R16Snorm ? 2 : 1; }
  DXGI_FORMAT typelessFormat() const;
  D3D12_UNORDERED_ACCESS_VIEW_DESC storageViewDesc() const { return storageViewDesc(m_format); }
  D3D12_SHADER_RESOURCE_VIEW_DESC sampledViewDesc() const;
  // The integer view of either format (a null descriptor of the atlas slot needs one too).
  static D3D12_UNORDERED_ACCESS_VIEW_DESC storageViewDesc(passes::ImageFormat format);

 private:
  ComPtr<ID3D12Resource> m_resource;
  std::array<uint32_t, 3> m_extent{};
  passes::ImageFormat m_format = passes::ImageFormat::R8Snorm;
};

}  // namespace bl::d3d12
