// commands.cpp — command buffer, submission, barriers, timestamps (see commands.h).
#include "commands.h"

#include <cstdint>
#include <cstdlib>

namespace bl::vk {

Result<std::unique_ptr<CommandContext>> CommandContext::create(const Device& device) {
  std::unique_ptr<CommandContext> c(new CommandContext());
  c->m_device = &device;
  auto pci = vkStruct<VkCommandPoolCreateInfo>(VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO);
  pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pci.queueFamilyIndex = device.queueFamily();
  BL_VK_TRY(vkCreateCommandPool(device.handle(), &pci, nullptr, &c->m_pool));
  device.name(VK_OBJECT_TYPE_COMMAND_POOL, c->m_pool, "construction command pool");
  auto ai = vkStruct<VkCommandBufferAllocateInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO);
  ai.commandPool = c->m_pool;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  BL_VK_TRY(vkAllocateCommandBuffers(device.handle(), &ai, &c->m_cmd));
  device.name(VK_OBJECT_TYPE_COMMAND_BUFFER, c->m_cmd, "construction commands");
  auto fci = vkStruct<VkFenceCreateInfo>(VK_STRUCTURE_TYPE_FENCE_CREATE_INFO);
  BL_VK_TRY(vkCreateFence(device.handle(), &fci, nullptr, &c->m_fence));
  device.name(VK_OBJECT_TYPE_FENCE, c->m_fence, "construction fence");
  return c;
}

CommandContext::~CommandContext() {
  VkDevice d = m_device->handle();
  if (m_fence) vkDestroyFence(d, m_fence, nullptr);
  if (m_pool) vkDestroyCommandPool(d, m_pool, nullptr);
}

Result<VkCommandBuffer> CommandContext::begin() {
  BL_VK_TRY(vkResetCommandBuffer(m_cmd, 0));
  auto bi = vkStruct<VkCommandBufferBeginInfo>(VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO);
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  BL_VK_TRY(vkBeginCommandBuffer(m_cmd, &bi));
  return m_cmd;
}

Status CommandContext::submit() {
  BL_VK_TRY(vkEndCommandBuffer(m_cmd));
  auto si = vkStruct<VkSubmitInfo>(VK_STRUCTURE_TYPE_SUBMIT_INFO);
  si.commandBufferCount = 1;
  si.pCommandBuffers = &m_cmd;
  BL_VK_TRY(vkResetFences(m_device->handle(), 1, &m_fence));
  BL_VK_TRY(vkQueueSubmit(m_device->queue(), 1, &si, m_fence));
  return Ok{};
}

Status CommandContext::wait() {
  VkResult r = vkWaitForFences(m_device->handle(), 1, &m_fence, VK_TRUE, UINT64_MAX);
  // Tests only (docs/TESTING.md): BL_TEST_DEVICE_LOST=1 makes every wait report a lost device,
  // the watchdog reset no CI device can produce, to check what reaches the user.
  if (r == VK_SUCCESS && std::getenv("BL_TEST_DEVICE_LOST")) r = VK_ERROR_DEVICE_LOST;
  if (r != VK_SUCCESS) return vkError("vkWaitForFences", r);
  return Ok{};
}

Status CommandContext::submitAndWait() {
  if (auto s = submit(); !s) return s;
  return wait();
}

void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags src, VkAccessFlags srcAccess,
                   VkPipelineStageFlags dst, VkAccessFlags dstAccess) {
  auto b = vkStruct<VkMemoryBarrier>(VK_STRUCTURE_TYPE_MEMORY_BARRIER);
  b.srcAccessMask = srcAccess;
  b.dstAccessMask = dstAccess;
  vkCmdPipelineBarrier(cmd, src, dst, 0, 1, &b, 0, nullptr, 0, nullptr);
}

void imageLayoutBarrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to,
                        VkAccessFlags srcAccess, VkAccessFlags dstAccess,
                        VkPipelineStageFlags srcStage, VkPipelineStageFlags dstStage,
                        bool alsoMemory) {
  auto ib = vkStruct<VkImageMemoryBarrier>(VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER);
  ib.srcAccessMask = from == VK_IMAGE_LAYOUT_UNDEFINED ? 0 : srcAccess;
  ib.dstAccessMask = dstAccess;
  ib.oldLayout = from;
  ib.newLayout = to;
  ib.srcQueueFamilyIndex = ib.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  ib.image = image;
  ib.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  auto mb = vkStruct<VkMemoryBarrier>(VK_STRUCTURE_TYPE_MEMORY_BARRIER);
  mb.srcAccessMask = srcAccess;
  mb.dstAccessMask = dstAccess;
  vkCmdPipelineBarrier(cmd, srcStage, dstStage, 0, alsoMemory ? 1 : 0, alsoMemory ? &mb : nullptr,
                       0, nullptr, 1, &ib);
}

Result<std::unique_ptr<TimestampQueries>> TimestampQueries::create(const Device& device,
                                                                   uint32_t count) {
  std::unique_ptr<TimestampQueries> t(new TimestampQueries());
  t->m_device = device.handle();
  t->m_count = count;
  auto ci = vkStruct<VkQueryPoolCreateInfo>(VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO);
  ci.queryType = VK_QUERY_TYPE_TIMESTAMP;
  ci.queryCount = count;
  BL_VK_TRY(vkCreateQueryPool(t->m_device, &ci, nullptr, &t->m_pool));
  device.name(VK_OBJECT_TYPE_QUERY_POOL, t->m_pool, "pass timestamps");
  return t;
}

TimestampQueries::~TimestampQueries() {
  if (m_pool) vkDestroyQueryPool(m_device, m_pool, nullptr);
}

void TimestampQueries::reset(VkCommandBuffer cmd) { vkCmdResetQueryPool(cmd, m_pool, 0, m_count); }

void TimestampQueries::write(VkCommandBuffer cmd, uint32_t index) {
  // BOTTOM_OF_PIPE: written once all earlier commands have finished.
  vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, m_pool, index);
}

Result<std::vector<uint64_t>> TimestampQueries::read() const {
  std::vector<uint64_t> ticks(m_count);
  BL_VK_TRY(vkGetQueryPoolResults(m_device, m_pool, 0, m_count, ticks.size() * 8, ticks.data(), 8,
                                  VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
  return ticks;
}

}  // namespace bl::vk
