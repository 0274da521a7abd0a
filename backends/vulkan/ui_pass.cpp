// ui_pass.cpp — see ui_pass.h.
#include "ui_pass.h"

#include "commands.h"
#include "vk_common.h"  // volk first; ImGui's header then includes vulkan.h
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>

namespace bl::vk {

namespace {
// ImGui's backend checks its own calls through this; it cannot return errors, so a failure is
// printed (once per call) and the frame goes on.
void checkImGuiVk(VkResult r) {
  if (r != VK_SUCCESS) std::fprintf(stderr, "bricklayer view: ImGui Vulkan call failed (%d)\n", r);
}
}  // namespace

Result<std::unique_ptr<UiPass>> UiPass::create(const Device& device, GLFWwindow* window,
                                               const Swapchain& swapchain) {
  std::unique_ptr<UiPass> u(new UiPass());
  u->m_device = &device;
  VkDevice d = device.handle();
  u->m_format = swapchain.format();

  VkAttachmentDescription color{};
  color.format = u->m_format;
  color.samples = VK_SAMPLE_COUNT_1_BIT;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;  // the traced image, blitted just before
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  color.initialLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  color.finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &ref;
  // The blit's writes -> the load and the blending.
  VkSubpassDependency dep{};
  dep.srcSubpass = VK_SUBPASS_EXTERNAL;
  dep.dstSubpass = 0;
  dep.srcStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  dep.dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  dep.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  dep.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  auto rpi = vkStruct<VkRenderPassCreateInfo>(VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO);
  rpi.attachmentCount = 1;
  rpi.pAttachments = &color;
  rpi.subpassCount = 1;
  rpi.pSubpasses = &subpass;
  rpi.dependencyCount = 1;
  rpi.pDependencies = &dep;
  BL_VK_TRY(vkCreateRenderPass(d, &rpi, nullptr, &u->m_renderPass));
  device.name(VK_OBJECT_TYPE_RENDER_PASS, u->m_renderPass, "ui render pass");

  // ImGui needs one combined image sampler (its font atlas).
  const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 4};
  auto dpi =
      vkStruct<VkDescriptorPoolCreateInfo>(VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO);
  dpi.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  dpi.maxSets = 4;
  dpi.poolSizeCount = 1;
  dpi.pPoolSizes = &size;
  BL_VK_TRY(vkCreateDescriptorPool(d, &dpi, nullptr, &u->m_pool));
  device.name(VK_OBJECT_TYPE_DESCRIPTOR_POOL, u->m_pool, "ui descriptor pool");

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the working directory
  ImGui::StyleColorsDark();
  if (!ImGui_ImplGlfw_InitForVulkan(window, /*install_callbacks=*/true))
    return Error{"ImGui could not attach to the GLFW window"};
  u->m_glfwInit = true;
  // volk loaded Vulkan; ImGui gets its functions from the same instance. (Its own objects —
  // pipeline, font image, buffers — have no debug names: the backend makes them internally.)
  VkInstance instance = device.instance();
  if (!ImGui_ImplVulkan_LoadFunctions(
          [](const char* name, void* user) {
            return vkGetInstanceProcAddr(*static_cast<VkInstance*>(user), name);
          },
          &instance))
    return Error{"ImGui could not load its Vulkan functions"};
  ImGui_ImplVulkan_InitInfo info{};
  info.Instance = instance;
  info.PhysicalDevice = device.physical();
  info.Device = d;
  info.QueueFamily = device.queueFamily();
  info.Queue = device.queue();
  info.DescriptorPool = u->m_pool;
  info.MinImageCount = 2;
  info.ImageCount = std::max(2u, swapchain.imageCount());
  info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  info.CheckVkResultFn = checkImGuiVk;
  if (!ImGui_ImplVulkan_Init(&info, u->m_renderPass))
    return Error{"ImGui could not initialise its Vulkan backend"};
  u->m_vulkanInit = true;

  auto commands = CommandContext::create(device);
  if (!commands) return commands.failure();
  auto cmd = (*commands)->begin();
  if (!cmd) return cmd.failure();
  ImGui_ImplVulkan_CreateFontsTexture(*cmd);
  if (auto s = (*commands)->submitAndWait(); !s) return s.failure();
  ImGui_ImplVulkan_DestroyFontUploadObjects();
  if (auto s = u->prepare(swapchain); !s) return s.failure();
  return u;
}

UiPass::~UiPass() {
  if (!m_device) return;
  VkDevice d = m_device->handle();
  vkDeviceWaitIdle(d);
  if (m_vulkanInit) ImGui_ImplVulkan_Shutdown();
  if (m_glfwInit) ImGui_ImplGlfw_Shutdown();
  if (ImGui::GetCurrentContext()) ImGui::DestroyContext();
  destroyFramebuffers();
  if (m_pool) vkDestroyDescriptorPool(d, m_pool, nullptr);
  if (m_renderPass) vkDestroyRenderPass(d, m_renderPass, nullptr);
}

void UiPass::destroyFramebuffers() {
  VkDevice d = m_device->handle();
  for (VkFramebuffer f : m_framebuffers) vkDestroyFramebuffer(d, f, nullptr);
  for (VkImageView v : m_views) vkDestroyImageView(d, v, nullptr);
  m_framebuffers.clear();
  m_views.clear();
}

void UiPass::newFrame() {
  ImGui_ImplVulkan_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

Status UiPass::prepare(const Swapchain& sc) {
  if (sc.generation() == m_generation) return Ok{};
  if (sc.format() != m_format)
    return Error{"the swapchain changed its format; the UI render pass was made for another"};
  VkDevice d = m_device->handle();
  vkDeviceWaitIdle(d);  // the old framebuffers may still be in use
  destroyFramebuffers();
  m_extent = {sc.width(), sc.height()};
  for (uint32_t i = 0; i < sc.imageCount(); ++i) {
    auto vi = vkStruct<VkImageViewCreateInfo>(VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO);
    vi.image = sc.image(int(i));
    vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vi.format = m_format;
    vi.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    BL_VK_TRY(vkCreateImageView(d, &vi, nullptr, &view));
    m_views.push_back(view);
    m_device->name(VK_OBJECT_TYPE_IMAGE_VIEW, view, "swapchain image view " + std::to_string(i));
    auto fi = vkStruct<VkFramebufferCreateInfo>(VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO);
    fi.renderPass = m_renderPass;
    fi.attachmentCount = 1;
    fi.pAttachments = &view;
    fi.width = m_extent.width;
    fi.height = m_extent.height;
    fi.layers = 1;
    VkFramebuffer fb = VK_NULL_HANDLE;
    BL_VK_TRY(vkCreateFramebuffer(d, &fi, nullptr, &fb));
    m_framebuffers.push_back(fb);
    m_device->name(VK_OBJECT_TYPE_FRAMEBUFFER, fb, "ui framebuffer " + std::to_string(i));
  }
  m_generation = sc.generation();
  return Ok{};
}

void UiPass::record(VkCommandBuffer cmd, int index) const {
  auto bi = vkStruct<VkRenderPassBeginInfo>(VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO);
  bi.renderPass = m_renderPass;
  bi.framebuffer = m_framebuffers[size_t(index)];
  bi.renderArea = {{0, 0}, m_extent};
  vkCmdBeginRenderPass(cmd, &bi, VK_SUBPASS_CONTENTS_INLINE);
  if (ImDrawData* draw = ImGui::GetDrawData()) ImGui_ImplVulkan_RenderDrawData(draw, cmd);
  vkCmdEndRenderPass(cmd);
}

}  // namespace bl::vk
