// gpu_fault.h — a GPU that stops during a command: Vulkan's VK_ERROR_DEVICE_LOST, D3D12's device
// removal (DXGI_ERROR_DEVICE_REMOVED / HUNG / RESET, with the reason GetDeviceRemovedReason
// gives). The usual cause is the driver's watchdog (TDR on Windows: about 2 s) resetting a
// dispatch that ran too long. Every backend turns such a result into the one line below, of
// kind ErrorKind::Machine (exit 3, "the machine cannot run this"), never an abort.
// Backend-neutral: the DXGI codes are spelled out here so that the mapping is tested on Linux.
#pragma once
#include <cstdint>
#include <string>

#include "result.h"

namespace bl {

// DXGI_ERROR_* (winerror.h), as unsigned HRESULT bits.
constexpr uint32_t kDxgiInvalidCall = 0x887A0001u;
constexpr uint32_t kDxgiDeviceRemoved = 0x887A0005u;
constexpr uint32_t kDxgiDeviceHung = 0x887A0006u;
constexpr uint32_t kDxgiDeviceReset = 0x887A0007u;
constexpr uint32_t kDxgiDriverInternalError = 0x887A0020u;

// "the GPU stopped during the command (<what>): <cause>; try a larger --voxel-size, keep edit
// culling on (no --no-cull), or --backend cpu". `what` names the code and the call
// ("VK_ERROR_DEVICE_LOST from vkWaitForFences"); `cause` is what most likely happened.
Error gpuFaultError(const std::string& what, const char* cause);

// Vulkan: VK_ERROR_DEVICE_LOST from `call` (which says nothing of the cause).
Error vulkanDeviceLostError(const char* call);

// D3D12: whether an HRESULT says the device is gone (removed, hung, reset, driver error).
bool isD3d12DeviceRemoval(uint32_t hr);
// D3D12: the error of `call` returning `hr` once the device is gone; `reason` is what
// GetDeviceRemovedReason returned (the HUNG / RESET / ... code that says why).
Error d3d12DeviceRemovedError(const char* call, uint32_t hr, uint32_t reason);

}  // namespace bl
