// image.h — the atlas: a 3D signed-normalized image (R8_SNORM / R16_SNORM) with two views,
// the snorm one for sampling and an integer one (R8_SINT / R16_SINT, same format class,
// VK_IMAGE_CREATE_MUTABLE_FORMAT_BIT) that passes store exact quantized values through.
#pragma once
#include <array>
#include <string>

#include "core/passes/resources.h"
#include "device.h"

namespace bl::vk {

class Image3D {
 public:
  Image3D() = default;
  static Result<Image3D> create(const Device& device, const std::string& name,
                                std::array<uint32_t, 3> extent, passes::ImageFormat format);
  ~Image3D() { reset(); }
  Image3D(Image3D&& o) noexcept { *this = std::move(o); }
  Image3D& operator=(Image3D&& o) noexcept;
  Image3D(const Image3D&) = delete;
  Image3D& operator=(const Image3D&) = delete;

  VkImage handle() const { return m_image; }
  VkImageView sampledView() const { return m_sampledView; }  // R8_SNORM / R16_SNORM
  VkImageView storageView() const { return m_storageView; }  // R8_SINT / R16_SINT
  VkFormat format() const { return m_format; }
  std::array<uint32_t, 3> extent() const { return m_extent; }
  uint32_t texelBytes() const { return m_format == VK_FORMAT_R16_SNORM ? 2 : 1; }

 private:
  void reset();
  VkDevice m_device = VK_NULL_HANDLE;
  VkImage m_image = VK_NULL_HANDLE;
  VkDeviceMemory m_memory = VK_NULL_HANDLE;
  VkImageView m_sampledView = VK_NULL_HANDLE, m_storageView = VK_NULL_HANDLE;
  VkFormat m_format = VK_FORMAT_UNDEFINED;
  std::array<uint32_t, 3> m_extent{};
};

}  // namespace bl::vk
