// commands.cpp — command list, fence, barriers, timestamps (see commands.h).
#include "commands.h"

#include <cstring>

namespace bl::d3d12 {

Result<std::unique_ptr<CommandContext>> CommandContext::create(const Device& device) {
  std::unique_ptr<CommandContext> c(new CommandContext());
  c->m_device = &device;
  ID3D12Device5* d = device.handle();
  BL_D3D_TRY(
      d->CreateCommandAllocator(D3D12_COMMAND_LIST_TYPE_DIRECT, IID_PPV_ARGS(&c->m_allocator)));
  setName(c->m_allocator.Get(), "bricklayer command allocator");
  BL_D3D_TRY(d->CreateCommandList1(0, D3D12_COMMAND_LIST_TYPE_DIRECT, D3D12_COMMAND_LIST_FLAG_NONE,
                                   IID_PPV_ARGS(&c->m_list)));  // created closed
  setName(c->m_list.Get(), "bricklayer command list");
  BL_D3D_TRY(d->CreateFence(0, D3D12_FENCE_FLAG_NONE, IID_PPV_ARGS(&c->m_fence)));
  setName(c->m_fence.Get(), "bricklayer fence");
  c->m_event = CreateEventW(nullptr, FALSE, FALSE, nullptr);
  if (!c->m_event)
    return Error{"CreateEvent failed (error " + std::to_string(GetLastError()) + ")"};
  return c;
}

CommandContext::~CommandContext() {
  if (m_event) CloseHandle(m_event);
}

Result<ID3D12GraphicsCommandList4*> CommandContext::begin() {
  BL_D3D_TRY(m_allocator->Reset());
  BL_D3D_TRY(m_list->Reset(m_allocator.Get(), nullptr));
  return m_list.Get();
}

Status CommandContext::submitAndWait() {
  BL_D3D_TRY(m_list->Close());
  ID3D12CommandList* lists[] = {m_list.Get()};
  m_device->queue()->ExecuteCommandLists(1, lists);
  BL_D3D_TRY(m_device->queue()->Signal(m_fence.Get(), ++m_fenceValue));
  if (m_fence->GetCompletedValue() < m_fenceValue) {
    BL_D3D_TRY(m_fence->SetEventOnCompletion(m_fenceValue, m_event));
    WaitForSingleObject(m_event, INFINITE);
  }
  m_device->drainMessages();
  // S_OK while the device works; else why it was removed (HUNG: the watchdog, TDR).
  HRESULT removed = m_device->handle()->GetDeviceRemovedReason();
  if (FAILED(removed))
    return d3d12DeviceRemovedError("ExecuteCommandLists", kDxgiDeviceRemoved, uint32_t(removed));
  return Ok{};
}

void transition(ID3D12GraphicsCommandList* list, ID3D12Resource* resource,
                D3D12_RESOURCE_STATES before, D3D12_RESOURCE_STATES after) {
  if (before == after) return;
  D3D12_RESOURCE_BARRIER b{};
  b.Type = D3D12_RESOURCE_BARRIER_TYPE_TRANSITION;
  b.Transition.pResource = resource;
  b.Transition.Subresource = D3D12_RESOURCE_BARRIER_ALL_SUBRESOURCES;
  b.Transition.StateBefore = before;
  b.Transition.StateAfter = after;
  list->ResourceBarrier(1, &b);
}

void uavBarrier(ID3D12GraphicsCommandList* list, ID3D12Resource* resource) {
  D3D12_RESOURCE_BARRIER b{};
  b.Type = D3D12_RESOURCE_BARRIER_TYPE_UAV;
  b.UAV.pResource = resource;
  list->ResourceBarrier(1, &b);
}

Result<std::unique_ptr<TimestampQueries>> TimestampQueries::create(const Device& device,
                                                                   uint32_t count) {
  std::unique_ptr<TimestampQueries> q(new TimestampQueries());
  q->m_count = count;
  D3D12_QUERY_HEAP_DESC hd{};
  hd.Type = D3D12_QUERY_HEAP_TYPE_TIMESTAMP;
  hd.Count = count;
  BL_D3D_TRY(device.handle()->CreateQueryHeap(&hd, IID_PPV_ARGS(&q->m_heap)));
  setName(q->m_heap.Get(), "timestamps");
  auto rb =
      Buffer::create(device, "timestamps readback", uint64_t(count) * 8, MemoryKind::Readback);
  if (!rb) return rb.failure();
  q->m_readback = std::move(*rb);
  return q;
}

void TimestampQueries::write(ID3D12GraphicsCommandList* list, uint32_t index) {
  list->EndQuery(m_heap.Get(), D3D12_QUERY_TYPE_TIMESTAMP, index);
}

void TimestampQueries::resolve(ID3D12GraphicsCommandList* list) {
  list->ResolveQueryData(m_heap.Get(), D3D12_QUERY_TYPE_TIMESTAMP, 0, m_count, m_readback.handle(),
                         0);
}

std::vector<uint64_t> TimestampQueries::read() const {
  std::vector<uint64_t> out(m_count);
  std::memcpy(out.data(), m_readback.mapped(), size_t(m_count) * 8);
  return out;
}

}  // namespace bl::d3d12
