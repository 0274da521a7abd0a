// gpu_fault.cpp — the one-line report of a GPU that stopped (see gpu_fault.h).
#include "gpu_fault.h"

#include <cstdio>

namespace bl {

namespace {

const char* dxgiName(uint32_t hr) {
  switch (hr) {
    case kDxgiInvalidCall:
      return "DXGI_ERROR_INVALID_CALL";
    case kDxgiDeviceRemoved:
      return "DXGI_ERROR_DEVICE_REMOVED";
    case kDxgiDeviceHung:
      return "DXGI_ERROR_DEVICE_HUNG";
    case kDxgiDeviceReset:
      return "DXGI_ERROR_DEVICE_RESET";
    case kDxgiDriverInternalError:
      return "DXGI_ERROR_DRIVER_INTERNAL_ERROR";
    default:
      return nullptr;
  }
}

std::string hresultName(uint32_t hr) {
  if (const char* name = dxgiName(hr)) return name;
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08x", hr);
  return buf;
}

// What a removal reason says happened.
const char* removalCause(uint32_t reason) {
  switch (reason) {
    case kDxgiDeviceHung:
      return "a command took too long and the driver's watchdog (TDR) reset the GPU";
    case kDxgiDeviceReset:
      return "the GPU was reset, most likely by the driver's watchdog (TDR) after a long "
             "dispatch";
    case kDxgiDriverInternalError:
      return "the GPU driver failed";
    case kDxgiInvalidCall:
      return "the GPU was given an invalid command (a bricklayer bug: please report it)";
    default:
      return "the GPU was removed, most likely by the driver's watchdog (TDR) after a long "
             "dispatch, or by a driver update";
  }
}

}  // namespace

Error gpuFaultError(const std::string& what, const char* cause) {
  return Error{"the GPU stopped during the command (" + what + "): " + cause +
                   "; try a larger --voxel-size, keep edit culling on (no --no-cull), or "
                   "--backend cpu",
               ErrorKind::Machine};
}

Error vulkanDeviceLostError(const char* call) {
  return gpuFaultError(std::string("VK_ERROR_DEVICE_LOST from ") + call,
                       "most likely the driver's watchdog (TDR) reset it during a long dispatch");
}

bool isD3d12DeviceRemoval(uint32_t hr) {
  return hr == kDxgiDeviceRemoved || hr == kDxgiDeviceHung || hr == kDxgiDeviceReset ||
         hr == kDxgiDriverInternalError;
}

Error d3d12DeviceRemovedError(const char* call, uint32_t hr, uint32_t reason) {
  std::string what = hresultName(hr) + " from " + call;
  if (reason != 0 && reason != hr) what += ", reason " + hresultName(reason);
  return gpuFaultError(what, removalCause(reason != 0 ? reason : hr));
}

}  // namespace bl
