// device.h — the D3D12 device: DXGI factory, the chosen adapter (adapter.h), an ID3D12Device5
// (DXR 1.1's interface; construction needs only ID3D12Device), one direct queue, and what the
// backend checks before it builds: shader model 6.5, and whether DXR 1.1 (inline ray queries)
// exists.
#pragma once
#include <memory>
#include <string>

#include "adapter.h"
#include "d3d_common.h"

namespace bl::d3d12 {

struct DeviceOptions {
  AdapterChoice adapter;
  bool validation = false;  // debug layer + GPU-based validation (always on in debug builds)
};

struct DeviceInfo {
  std::string name;  // the adapter's description
  std::string type;  // "hardware" | "warp" | "software"
  uint64_t dedicatedVideoMemory = 0;
  bool rayQuery = false;  // D3D12_RAYTRACING_TIER_1_1
  bool validation = false;
};

class Device {
 public:
  static Result<std::unique_ptr<Device>> create(const DeviceOptions& options);
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  ID3D12Device5* handle() const { return m_device.Get(); }
  ID3D12CommandQueue* queue() const { return m_queue.Get(); }
  IDXGIFactory4* factory() const { return m_factory.Get(); }  // swapchains (swapchain.h)
  const DeviceInfo& info() const { return m_info; }
  uint64_t timestampFrequency() const { return m_timestampFrequency; }  // ticks per second; 0: none
  // The info queue's messages so far, printed (errors counted, debug.h).
  void drainMessages() const;

 private:
  Device() = default;
  ComPtr<IDXGIFactory4> m_factory;
  ComPtr<IDXGIAdapter1> m_adapter;
  ComPtr<ID3D12Device5> m_device;
  ComPtr<ID3D12CommandQueue> m_queue;
  DeviceInfo m_info;
  uint64_t m_timestampFrequency = 0;
};

}  // namespace bl::d3d12
