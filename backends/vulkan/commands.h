// commands.h — recording and submitting: one command pool with one primary command buffer and
// a fence (construction records everything into one buffer and submits once), barriers, and
// the timestamp query pool.
#pragma once
#include <cstdint>
#include <vector>

#include "device.h"

namespace bl::vk {

class CommandContext {
 public:
  static Result<std::unique_ptr<CommandContext>> create(const Device& device);
  ~CommandContext();
  CommandContext(const CommandContext&) = delete;
  CommandContext& operator=(const CommandContext&) = delete;

  // Resets the command buffer and begins recording (one-time submit).
  Result<VkCommandBuffer> begin();
  // Ends, submits and waits until the GPU is done.
  Status submitAndWait();
  // The same in two halves, for CPU work while the GPU runs: submit(), then wait().
  Status submit();
  Status wait();

 private:
  CommandContext() = default;
  const Device* m_device = nullptr;
  VkCommandPool m_pool = VK_NULL_HANDLE;
  VkCommandBuffer m_cmd = VK_NULL_HANDLE;
  VkFence m_fence = VK_NULL_HANDLE;
};

// A global memory barrier between stages (construction's passes touch whole buffers).
void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags src, VkAccessFlags srcAccess,
                   VkPipelineStageFlags dst, VkAccessFlags dstAccess);
// A layout transition of a whole single-mip, single-layer colour image (from UNDEFINED: no source
// access, the contents are discarded); with `alsoMemory`, in the same barrier a global memory
// barrier of the same accesses (the buffers a pass wrote beside the image).
void imageLayoutBarrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to,
                        VkAccessFlags srcAccess, VkAccessFlags dstAccess,
                        VkPipelineStageFlags srcStage, VkPipelineStageFlags dstStage,
                        bool alsoMemory = false);

class TimestampQueries {
 public:
  static Result<std::unique_ptr<TimestampQueries>> create(const Device& device, uint32_t count);
  ~TimestampQueries();
  TimestampQueries(const TimestampQueries&) = delete;
  TimestampQueries& operator=(const TimestampQueries&) = delete;

  void reset(VkCommandBuffer cmd);
  void write(VkCommandBuffer cmd, uint32_t index);
  // The raw tick values (multiply by DeviceLimits::timestampPeriodNs), after the submit.
  Result<std::vector<uint64_t>> read() const;
  uint32_t count() const { return m_count; }

 private:
  TimestampQueries() = default;
  VkDevice m_device = VK_NULL_HANDLE;
  VkQueryPool m_pool = VK_NULL_HANDLE;
  uint32_t m_count = 0;
};

}  // namespace bl::vk
