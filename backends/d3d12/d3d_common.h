// d3d_common.h — what every file of the D3D12 backend includes: the DirectX headers
// (DirectX-Headers, or the Windows SDK's with MSVC), ComPtr, and HRESULT -> bl::Error.
// Windows only; nothing outside backends/d3d12 includes it (the CLI sees d3d12_backend.h).
#pragma once
#ifndef WIN32_LEAN_AND_MEAN
#define WIN32_LEAN_AND_MEAN
#endif
#ifndef NOMINMAX
#define NOMINMAX
#endif
// <windows.h> first, then the DirectX headers, then dxguids: the order matters.
// clang-format off
#include <windows.h>
#include <wrl/client.h>

#include <d3d12.h>
#include <dxgi1_6.h>
#ifdef BL_USE_DXGUIDS
// DirectX-Headers with MinGW: __uuidof for the d3d12.h interfaces.
#include <dxguids.h>
#endif
// clang-format on

#include <cstdint>
#include <string>

#include "core/check.h"
#include "core/gpu_fault.h"
#include "core/result.h"

namespace bl::d3d12 {

using Microsoft::WRL::ComPtr;

// "CreateCommittedResource failed: E_OUTOFMEMORY (0x8007000e)".
std::string hresultText(HRESULT hr);
// A removed device (DXGI_ERROR_DEVICE_REMOVED / HUNG / RESET, driver error) from any call: the
// one-line GPU fault of core/gpu_fault.h (exit 3); CommandContext::submitAndWait adds the
// reason GetDeviceRemovedReason gives.
inline Error hrError(const char* call, HRESULT hr) {
  if (isD3d12DeviceRemoval(uint32_t(hr))) return d3d12DeviceRemovedError(call, uint32_t(hr), 0);
  return Error{std::string("D3D12: ") + call + " failed: " + hresultText(hr)};
}

// Every object gets a debug name (ID3D12Object::SetName), UTF-8 in, UTF-16 to D3D12.
std::wstring widen(const std::string& s);
std::string narrow(const wchar_t* s);
void setName(ID3D12Object* object, const std::string& name);

// Methods returning a struct have a different C++ ABI with MinGW: DirectX-Headers declares
// them with an out parameter there (the MSVC ABI returns through a hidden pointer too).
inline D3D12_CPU_DESCRIPTOR_HANDLE cpuHeapStart(ID3D12DescriptorHeap* heap) {
#if defined(_MSC_VER) || !defined(_WIN32)
  return heap->GetCPUDescriptorHandleForHeapStart();
#else
  D3D12_CPU_DESCRIPTOR_HANDLE h;
  heap->GetCPUDescriptorHandleForHeapStart(&h);
  return h;
#endif
}
inline D3D12_GPU_DESCRIPTOR_HANDLE gpuHeapStart(ID3D12DescriptorHeap* heap) {
#if defined(_MSC_VER) || !defined(_WIN32)
  return heap->GetGPUDescriptorHandleForHeapStart();
#else
  D3D12_GPU_DESCRIPTOR_HANDLE h;
  heap->GetGPUDescriptorHandleForHeapStart(&h);
  return h;
#endif
}

}  // namespace bl::d3d12

// Returns the error from the enclosing function (Result<T> or Status) when `call` fails.
#define BL_D3D_TRY(call)                                            \
  do {                                                              \
    HRESULT bl_hr_ = (call);                                        \
    if (FAILED(bl_hr_)) return ::bl::d3d12::hrError(#call, bl_hr_); \
  } while (0)
