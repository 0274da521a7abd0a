// buffer.h — a committed ID3D12Resource buffer (move-only through ComPtr). Pools are
// default-heap buffers with unordered access; upload and readback buffers are mapped for their
// whole life.
#pragma once
#include <cstdint>
#include <string>

#include "device.h"

namespace bl::d3d12 {

enum class MemoryKind {
  DeviceLocal,  // D3D12_HEAP_TYPE_DEFAULT, UAV allowed, created in COMMON
  Upload,       // D3D12_HEAP_TYPE_UPLOAD, GENERIC_READ, mapped
  Readback,     // D3D12_HEAP_TYPE_READBACK, COPY_DEST, mapped
};

class Buffer {
 public:
  Buffer() = default;
  // `accelerationStructure`: DeviceLocal storage of a BLAS / TLAS (created in that state).
  static Result<Buffer> create(const Device& device, const std::string& name, uint64_t bytes,
                               MemoryKind kind, bool accelerationStructure = false);
  ~Buffer();
  Buffer(Buffer&& o) noexcept = default;
  Buffer& operator=(Buffer&& o) noexcept = default;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  ID3D12Resource* handle() const { return m_resource.Get(); }
  D3D12_GPU_VIRTUAL_ADDRESS address() const { return m_resource->GetGPUVirtualAddress(); }
  uint64_t size() const { return m_size; }
  void* mapped() const { return m_mapped; }  // Upload / Readback only

 private:
  ComPtr<ID3D12Resource> m_resource;
  uint64_t m_size = 0;
  void* m_mapped = nullptr;
};

// Raw (ByteAddressBuffer) views of a whole buffer, and their null forms.
D3D12_SHADER_RESOURCE_VIEW_DESC rawSrvDesc(uint64_t bytes);
D3D12_UNORDERED_ACCESS_VIEW_DESC rawUavDesc(uint64_t bytes);

}  // namespace bl::d3d12
