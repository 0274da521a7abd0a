// ui_pass.h — Dear ImGui over the viewer's swapchain: the GLFW and Vulkan backends of ImGui
// (libimgui-dev's sources), one render pass that loads the blitted image and draws the UI on
// top, and one image view + framebuffer per swapchain image (made again when the swapchain is).
#pragma once
#include <memory>
#include <vector>

#include "swapchain.h"

struct GLFWwindow;

namespace bl::vk {

class UiPass {
 public:
  // Installs ImGui's GLFW callbacks, chained to the ones the window already has (so install
  // the viewer's callbacks first). Creates the ImGui context.
  static Result<std::unique_ptr<UiPass>> create(const Device& device, GLFWwindow* window,
                                                const Swapchain& swapchain);
  ~UiPass();
  UiPass(const UiPass&) = delete;
  UiPass& operator=(const UiPass&) = delete;

  // Starts an ImGui frame (then build widgets, then ImGui::Render()).
  void newFrame();
  // Makes views and framebuffers for the swapchain's current images when they changed.
  Status prepare(const Swapchain& swapchain);
  // Records the render pass over swapchain image `index`: the image must be in
  // TRANSFER_DST_OPTIMAL with its transfer writes pending (the blit); it is left in
  // COLOR_ATTACHMENT_OPTIMAL, written by COLOR_ATTACHMENT_OUTPUT. Draws ImGui::GetDrawData().
  void record(VkCommandBuffer cmd, int index) const;

 private:
  UiPass() = default;
  void destroyFramebuffers();
  const Device* m_device = nullptr;
  VkRenderPass m_renderPass = VK_NULL_HANDLE;
  VkDescriptorPool m_pool = VK_NULL_HANDLE;
  VkFormat m_format = VK_FORMAT_UNDEFINED;
  std::vector<VkImageView> m_views;
  std::vector<VkFramebuffer> m_framebuffers;
  VkExtent2D m_extent{};
  uint64_t m_generation = ~0ull;
  bool m_glfwInit = false, m_vulkanInit = false;
};

}  // namespace bl::vk
