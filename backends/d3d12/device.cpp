// device.cpp — device creation and the feature checks (see device.h).
#include "device.h"

#include "debug.h"

namespace bl::d3d12 {

Result<std::unique_ptr<Device>> Device::create(const DeviceOptions& options) {
  std::unique_ptr<Device> d(new Device());
  auto debug = enableDebugLayer(options.validation);
  if (!debug) return debug.failure();
  d->m_info.validation = *debug;
  BL_D3D_TRY(
      CreateDXGIFactory2(*debug ? DXGI_CREATE_FACTORY_DEBUG : 0, IID_PPV_ARGS(&d->m_factory)));
  auto adapter = pickAdapter(d->m_factory.Get(), options.adapter);
  if (!adapter) return adapter.failure();
  d->m_adapter = adapter->adapter;
  d->m_info.name = adapter->info.name;
  d->m_info.type = options.adapter.warp ? "warp" : adapter->info.software ? "software" : "hardware";
  d->m_info.dedicatedVideoMemory = adapter->info.dedicatedVideoMemory;

  ComPtr<ID3D12Device> base;
  BL_D3D_TRY(D3D12CreateDevice(d->m_adapter.Get(), D3D_FEATURE_LEVEL_12_0, IID_PPV_ARGS(&base)));
  if (FAILED(base.As(&d->m_device)))
    return Error{"D3D12: " + d->m_info.name +
                 " has no ID3D12Device5 (Windows 10 1809 or later is needed)"};
  setName(d->m_device.Get(), "bricklayer device");
  if (*debug) installMessageHandler(d->m_device.Get());

  // Shader model 6.5 (the generated HLSL's target). No doubles: the HLSL is FP32 only (the
  // correctly rounded sqrt is integer arithmetic, shaders/lib/sqrt_rn.h).
  D3D12_FEATURE_DATA_SHADER_MODEL sm{D3D_SHADER_MODEL_6_5};
  if (FAILED(d->m_device->CheckFeatureSupport(D3D12_FEATURE_SHADER_MODEL, &sm, sizeof sm)) ||
      sm.HighestShaderModel < D3D_SHADER_MODEL_6_5)
    return Error{"D3D12: " + d->m_info.name +
                 " does not support shader model 6.5 (update the driver)"};
  D3D12_FEATURE_DATA_D3D12_OPTIONS5 o5{};
  if (SUCCEEDED(d->m_device->CheckFeatureSupport(D3D12_FEATURE_D3D12_OPTIONS5, &o5, sizeof o5)))
    d->m_info.rayQuery = o5.RaytracingTier >= D3D12_RAYTRACING_TIER_1_1;

  D3D12_COMMAND_QUEUE_DESC qd{};
  qd.Type = D3D12_COMMAND_LIST_TYPE_DIRECT;
  BL_D3D_TRY(d->m_device->CreateCommandQueue(&qd, IID_PPV_ARGS(&d->m_queue)));
  setName(d->m_queue.Get(), "bricklayer queue");
  UINT64 frequency = 0;
  if (SUCCEEDED(d->m_queue->GetTimestampFrequency(&frequency))) d->m_timestampFrequency = frequency;
  return d;
}

Device::~Device() {
  if (m_device) bl::d3d12::drainMessages(m_device.Get());
}

void Device::drainMessages() const {
  bl::d3d12::drainMessages(m_device.Get());
}

}  // namespace bl::d3d12
