// swapchain.h — a window's Vulkan surface (glfwCreateWindowSurface) and swapchain, presented
// from the device's compute queue (its family must also do graphics, for vkCmdBlitImage, and
// present to the surface). The viewer blits the render step's colour image into the acquired
// image and draws its UI over it; nothing passes through the host except screenshots.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "device.h"

struct GLFWwindow;

namespace bl::vk {

// The instance extensions GLFW needs for a surface (VulkanOptions::surfaceInstanceExtensions),
// or why there are none (no Vulkan loader visible to GLFW).
Result<std::vector<std::string>> surfaceInstanceExtensions();

class Swapchain {
 public:
  // The device must have been created with VulkanOptions::swapchain. vsync: FIFO, else
  // MAILBOX or IMMEDIATE where the surface offers them (FIFO otherwise).
  static Result<std::unique_ptr<Swapchain>> create(const Device& device, GLFWwindow* window,
                                                   bool vsync);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  // Waits (on the host) until an image is free and returns its index; recreates the swapchain
  // first when the window size changed or the old one is out of date. nullopt-like -1: the
  // window has no area (minimized), try again later.
  Result<int> acquire();
  // Presents image `index`; its layout must be PRESENT_SRC_KHR and its writes complete (the
  // render step waits for its submission, so no semaphore is needed).
  Status present(int index);

  VkImage image(int index) const { return m_images[size_t(index)]; }
  uint32_t width() const { return m_extent.width; }
  uint32_t height() const { return m_extent.height; }
  VkFormat format() const { return m_format; }  // B8G8R8A8_UNORM or R8G8B8A8_UNORM
  bool bgra() const { return m_format == VK_FORMAT_B8G8R8A8_UNORM; }
  const char* presentModeName() const;
  // Switches vsync (FIFO) on or off (MAILBOX / IMMEDIATE where offered); the swapchain is made
  // again before the next acquire.
  void setVsync(bool vsync) {
    if (vsync != m_vsync) m_vsync = vsync, m_stale = true;
  }
  bool vsync() const { return m_vsync; }
  uint32_t imageCount() const { return uint32_t(m_images.size()); }
  // Changes whenever the images are replaced (resize, out of date): views and framebuffers
  // made for the old ones must be made again.
  uint64_t generation() const { return m_generation; }

 private:
  Swapchain() = default;
  Status recreate();
  const Device* m_device = nullptr;
  GLFWwindow* m_window = nullptr;
  VkSurfaceKHR m_surface = VK_NULL_HANDLE;
  VkSwapchainKHR m_swapchain = VK_NULL_HANDLE;
  VkFence m_acquired = VK_NULL_HANDLE;
  std::vector<VkImage> m_images;
  VkExtent2D m_extent{};
  VkFormat m_format = VK_FORMAT_UNDEFINED;
  VkPresentModeKHR m_mode = VK_PRESENT_MODE_FIFO_KHR;
  bool m_vsync = true;
  bool m_stale = false;
  uint64_t m_generation = 0;  // suboptimal / out of date: recreate before the next acquire
};

}  // namespace bl::vk
