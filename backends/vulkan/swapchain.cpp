// swapchain.cpp — surface, swapchain, acquire and present (see swapchain.h).
#include "swapchain.h"

#include <algorithm>

#include "vk_common.h"  // volk first: GLFW then declares glfwCreateWindowSurface
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace bl::vk {

Result<std::vector<std::string>> surfaceInstanceExtensions() {
  if (!glfwVulkanSupported())
    return Error{"GLFW found no Vulkan loader (libvulkan.so.1) for window surfaces"};
  uint32_t n = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&n);
  if (!names)
    return Error{
        "no Vulkan driver can present to this display (GLFW found no window-surface "
        "instance extensions); 'bricklayer render' writes images without one"};
  return std::vector<std::string>(names, names + n);
}

Result<std::unique_ptr<Swapchain>> Swapchain::create(const Device& device, GLFWwindow* window,
                                                     bool vsync) {
  std::unique_ptr<Swapchain> s(new Swapchain());
  s->m_device = &device;
  s->m_window = window;
  s->m_vsync = vsync;
  BL_VK_TRY(glfwCreateWindowSurface(device.instance(), window, nullptr, &s->m_surface));
  VkBool32 presentable = VK_FALSE;
  BL_VK_TRY(vkGetPhysicalDeviceSurfaceSupportKHR(device.physical(), device.queueFamily(),
                                                 s->m_surface, &presentable));
  if (!presentable)
    return Error{"the Vulkan device " + device.info().name +
                 " cannot present to this window from its compute queue family"};
  uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(device.physical(), &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(device.physical(), &n, families.data());
  if (!(families[device.queueFamily()].queueFlags & VK_QUEUE_GRAPHICS_BIT))
    return Error{"the Vulkan device " + device.info().name +
                 "'s compute queue has no graphics capability (needed for vkCmdBlitImage)"};
  auto fi = vkStruct<VkFenceCreateInfo>(VK_STRUCTURE_TYPE_FENCE_CREATE_INFO);
  BL_VK_TRY(vkCreateFence(device.handle(), &fi, nullptr, &s->m_acquired));
  device.name(VK_OBJECT_TYPE_FENCE, s->m_acquired, "swapchain acquire fence");
  if (auto r = s->recreate(); !r) return r.failure();
  return s;
}

Swapchain::~Swapchain() {
  if (!m_device) return;
  VkDevice d = m_device->handle();
  vkDeviceWaitIdle(d);
  if (m_swapchain) vkDestroySwapchainKHR(d, m_swapchain, nullptr);
  if (m_acquired) vkDestroyFence(d, m_acquired, nullptr);
  if (m_surface) vkDestroySurfaceKHR(m_device->instance(), m_surface, nullptr);
}

const char* Swapchain::presentModeName() const {
  switch (m_mode) {
    case VK_PRESENT_MODE_FIFO_KHR:
      return "fifo";
    case VK_PRESENT_MODE_MAILBOX_KHR:
      return "mailbox";
    case VK_PRESENT_MODE_IMMEDIATE_KHR:
      return "immediate";
    default:
      return "other";
  }
}

Status Swapchain::recreate() {
  VkDevice d = m_device->handle();
  VkPhysicalDevice pd = m_device->physical();
  vkDeviceWaitIdle(d);
  VkSurfaceCapabilitiesKHR caps{};
  BL_VK_TRY(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(pd, m_surface, &caps));
  // Transfers: the blit in and screenshots out; colour attachment: the viewer's UI pass draws
  // over the blitted image.
  const VkImageUsageFlags usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                  VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                  VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  if ((caps.supportedUsageFlags & usage) != usage)
    return Error{
        "the window surface does not allow transfers and colour attachments on its images"};

  uint32_t n = 0;
  vkGetPhysicalDeviceSurfaceFormatsKHR(pd, m_surface, &n, nullptr);
  std::vector<VkSurfaceFormatKHR> formats(n);
  vkGetPhysicalDeviceSurfaceFormatsKHR(pd, m_surface, &n, formats.data());
  // UNORM: the render image already holds display-encoded bytes; an sRGB target would encode
  // them twice.
  VkSurfaceFormatKHR chosen{VK_FORMAT_UNDEFINED, VK_COLOR_SPACE_SRGB_NONLINEAR_KHR};
  for (const VkSurfaceFormatKHR& f : formats)
    if ((f.format == VK_FORMAT_B8G8R8A8_UNORM || f.format == VK_FORMAT_R8G8B8A8_UNORM) &&
        f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
      chosen = f;
      break;
    }
  if (chosen.format == VK_FORMAT_UNDEFINED)
    return Error{"the window surface offers neither B8G8R8A8_UNORM nor R8G8B8A8_UNORM"};

  vkGetPhysicalDeviceSurfacePresentModesKHR(pd, m_surface, &n, nullptr);
  std::vector<VkPresentModeKHR> modes(n);
  vkGetPhysicalDeviceSurfacePresentModesKHR(pd, m_surface, &n, modes.data());
  m_mode = VK_PRESENT_MODE_FIFO_KHR;  // always available
  if (!m_vsync)
    for (VkPresentModeKHR want : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR})
      if (std::find(modes.begin(), modes.end(), want) != modes.end()) {
        m_mode = want;
        break;
      }

  VkExtent2D extent = caps.currentExtent;
  if (extent.width == UINT32_MAX) {  // the window decides: its framebuffer size
    int w = 0, h = 0;
    glfwGetFramebufferSize(m_window, &w, &h);
    extent.width = std::clamp(uint32_t(w), caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height = std::clamp(uint32_t(h), caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  m_extent = extent;
  m_stale = false;
  if (extent.width == 0 || extent.height == 0) return Ok{};  // minimized: no swapchain now

  uint32_t count = caps.minImageCount + 1;
  if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount);
  auto ci = vkStruct<VkSwapchainCreateInfoKHR>(VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR);
  ci.surface = m_surface;
  ci.minImageCount = count;
  ci.imageFormat = chosen.format;
  ci.imageColorSpace = chosen.colorSpace;
  ci.imageExtent = extent;
  ci.imageArrayLayers = 1;
  ci.imageUsage = usage;
  ci.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ci.preTransform = caps.currentTransform;
  ci.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                          ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                          : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha &
                                                        -caps.supportedCompositeAlpha);
  ci.presentMode = m_mode;
  ci.clipped = VK_TRUE;
  ci.oldSwapchain = m_swapchain;
  VkSwapchainKHR fresh = VK_NULL_HANDLE;
  BL_VK_TRY(vkCreateSwapchainKHR(d, &ci, nullptr, &fresh));
  if (m_swapchain) vkDestroySwapchainKHR(d, m_swapchain, nullptr);
  m_swapchain = fresh;
  m_device->name(VK_OBJECT_TYPE_SWAPCHAIN_KHR, m_swapchain, "window swapchain");
  m_format = chosen.format;
  vkGetSwapchainImagesKHR(d, m_swapchain, &n, nullptr);
  m_images.resize(n);
  vkGetSwapchainImagesKHR(d, m_swapchain, &n, m_images.data());
  ++m_generation;
  return Ok{};
}

Result<int> Swapchain::acquire() {
  int w = 0, h = 0;
  glfwGetFramebufferSize(m_window, &w, &h);
  if (w == 0 || h == 0) return -1;
  if (m_stale || !m_swapchain || uint32_t(w) != m_extent.width || uint32_t(h) != m_extent.height)
    if (auto s = recreate(); !s) return s.failure();
  if (!m_swapchain) return -1;
  VkDevice d = m_device->handle();
  for (int attempt = 0; attempt < 2; ++attempt) {
    uint32_t index = 0;
    VkResult r =
        vkAcquireNextImageKHR(d, m_swapchain, UINT64_MAX, VK_NULL_HANDLE, m_acquired, &index);
    if (r == VK_ERROR_OUT_OF_DATE_KHR) {
      if (auto s = recreate(); !s) return s.failure();
      if (!m_swapchain) return -1;
      continue;
    }
    if (r != VK_SUCCESS && r != VK_SUBOPTIMAL_KHR) return vkError("vkAcquireNextImageKHR", r);
    if (r == VK_SUBOPTIMAL_KHR) m_stale = true;
    BL_VK_TRY(vkWaitForFences(d, 1, &m_acquired, VK_TRUE, UINT64_MAX));
    BL_VK_TRY(vkResetFences(d, 1, &m_acquired));
    return int(index);
  }
  return -1;
}

Status Swapchain::present(int index) {
  const uint32_t i = uint32_t(index);
  auto pi = vkStruct<VkPresentInfoKHR>(VK_STRUCTURE_TYPE_PRESENT_INFO_KHR);
  pi.swapchainCount = 1;
  pi.pSwapchains = &m_swapchain;
  pi.pImageIndices = &i;
  VkResult r = vkQueuePresentKHR(m_device->queue(), &pi);
  if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) {
    m_stale = true;
    return Ok{};
  }
  if (r != VK_SUCCESS) return vkError("vkQueuePresentKHR", r);
  return Ok{};
}

}  // namespace bl::vk
