// image.cpp — the atlas image and its views (see image.h).
#include "image.h"

#include <utility>

#include "buffer.h"

namespace bl::vk {

Result<Image3D> Image3D::create(const Device& device, const std::string& name,
                                std::array<uint32_t, 3> extent, passes::ImageFormat format) {
  Image3D im;
  im.m_device = device.handle();
  im.m_extent = extent;
  const bool wide = format == passes::ImageFormat::R16Snorm;
  im.m_format = wide ? VK_FORMAT_R16_SNORM : VK_FORMAT_R8_SNORM;
  const VkFormat storageFormat = wide ? VK_FORMAT_R16_SINT : VK_FORMAT_R8_SINT;
  const VkFormat viewFormats[2] = {im.m_format, storageFormat};

  auto list = vkStruct<VkImageFormatListCreateInfo>(VK_STRUCTURE_TYPE_IMAGE_FORMAT_LIST_CREATE_INFO);
  list.viewFormatCount = 2;
  list.pViewFormats = viewFormats;
  auto ci = vkStruct<VkImageCreateInfo>(VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO);
  ci.pNext = &list;
  // EXTENDED_USAGE: storage is used only through the integer view.
  ci.flags = VK_IMAGE_CREATE_MUTABLE_FORMAT_BIT | VK_IMAGE_CREATE_EXTENDED_USAGE_BIT;
  ci.imageType = VK_IMAGE_TYPE_3D;
  ci.format = im.m_format;
  ci.extent = {extent[0], extent[1], extent[2]};
  ci.mipLevels = 1;
  ci.arrayLayers = 1;
  ci.samples = VK_SAMPLE_COUNT_1_BIT;
  ci.tiling = VK_IMAGE_TILING_OPTIMAL;
  ci.usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT |
             VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ci.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  BL_VK_TRY(vkCreateImage(im.m_device, &ci, nullptr, &im.m_image));
  device.name(VK_OBJECT_TYPE_IMAGE, im.m_image, name);

  VkMemoryRequirements req{};
  vkGetImageMemoryRequirements(im.m_device, im.m_image, &req);
  int type = findMemoryType(device, req.memoryTypeBits, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  if (type < 0) return Error{"no suitable Vulkan memory type for image " + name};
  auto ai = vkStruct<VkMemoryAllocateInfo>(VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO);
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = uint32_t(type);
  VkResult r = vkAllocateMemory(im.m_device, &ai, nullptr, &im.m_memory);
  if (r != VK_SUCCESS)
    return Error{"allocating " + std::to_string(req.size) + " bytes for image " + name +
                 " failed: " + resultName(r)};
  device.name(VK_OBJECT_TYPE_DEVICE_MEMORY, im.m_memory, name + " memory");
  BL_VK_TRY(vkBindImageMemory(im.m_device, im.m_image, im.m_memory, 0));

  for (int v = 0; v < 2; ++v) {
    auto usage = vkStruct<VkImageViewUsageCreateInfo>(VK_STRUCTURE_TYPE_IMAGE_VIEW_USAGE_CREATE_INFO);
    usage.usage = v == 0 ? VK_IMAGE_USAGE_SAMPLED_BIT : VK_IMAGE_USAGE_STORAGE_BIT;
    auto vi = vkStruct<VkImageViewCreateInfo>(VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO);
    vi.pNext = &usage;
    vi.image = im.m_image;
    vi.viewType = VK_IMAGE_VIEW_TYPE_3D;
    vi.format = viewFormats[v];
    vi.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView* out = v == 0 ? &im.m_sampledView : &im.m_storageView;
    BL_VK_TRY(vkCreateImageView(im.m_device, &vi, nullptr, out));
    device.name(VK_OBJECT_TYPE_IMAGE_VIEW, *out, name + (v == 0 ? " (snorm view)" : " (sint view)"));
  }
  return im;
}

Image3D& Image3D::operator=(Image3D&& o) noexcept {
  if (this != &o) {
    reset();
    m_device = std::exchange(o.m_device, VK_NULL_HANDLE);
    m_image = std::exchange(o.m_image, VK_NULL_HANDLE);
    m_memory = std::exchange(o.m_memory, VK_NULL_HANDLE);
    m_sampledView = std::exchange(o.m_sampledView, VK_NULL_HANDLE);
    m_storageView = std::exchange(o.m_storageView, VK_NULL_HANDLE);
    m_format = o.m_format;
    m_extent = o.m_extent;
  }
  return *this;
}

void Image3D::reset() {
  if (m_sampledView) vkDestroyImageView(m_device, m_sampledView, nullptr);
  if (m_storageView) vkDestroyImageView(m_device, m_storageView, nullptr);
  if (m_image) vkDestroyImage(m_device, m_image, nullptr);
  if (m_memory) vkFreeMemory(m_device, m_memory, nullptr);
  m_sampledView = m_storageView = VK_NULL_HANDLE;
  m_image = VK_NULL_HANDLE;
  m_memory = VK_NULL_HANDLE;
}

}  // namespace bl::vk
