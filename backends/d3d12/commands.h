// commands.h — recording and submitting: one allocator + graphics command list + fence
// (construction records everything into one list and submits once), barrier helpers, and the
// timestamp query heap.
#pragma once
#include <cstdint>
#include <vector>

#include "buffer.h"
#include "device.h"

namespace bl::d3d12 {

class CommandContext {
 public:
  static Result<std::unique_ptr<CommandContext>> create(const Device& device);
  ~CommandContext();
  CommandContext(const CommandContext&) = delete;
  CommandContext& operator=(const CommandContext&) = delete;

  // Resets the allocator and the list, returns the list ready to record.
  Result<ID3D12GraphicsCommandList4*> begin();
  // Closes, executes and waits for the GPU (fence + event); reports device removal.
  Status submitAndWait();

 private:
  CommandContext() = default;
  const Device* m_device = nullptr;
  ComPtr<ID3D12CommandAllocator> m_allocator;
  ComPtr<ID3D12GraphicsCommandList4> m_list;
  ComPtr<ID3D12Fence> m_fence;
  uint64_t m_fenceValue = 0;
  HANDLE m_event = nullptr;
};

void transition(ID3D12GraphicsCommandList* list, ID3D12Resource* resource,
                D3D12_RESOURCE_STATES before, D3D12_RESOURCE_STATES after);
void uavBarrier(ID3D12GraphicsCommandList* list,
                ID3D12Resource* resource = nullptr);  // null: every UAV

class TimestampQueries {
 public:
  static Result<std::unique_ptr<TimestampQueries>> create(const Device& device, uint32_t count);
  void write(ID3D12GraphicsCommandList* list, uint32_t index);
  void resolve(ID3D12GraphicsCommandList* list);  // after the last write, before the submit
  std::vector<uint64_t> read() const;             // ticks (Device::timestampFrequency per second)
  uint32_t count() const { return m_count; }

 private:
  TimestampQueries() = default;
  ComPtr<ID3D12QueryHeap> m_heap;
  Buffer m_readback;
  uint32_t m_count = 0;
};

}  // namespace bl::d3d12
