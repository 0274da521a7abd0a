// debug.h — the D3D12 debug layer in one place: enabled (with GPU-based validation) in debug
// builds and with --validation, before the device exists; its messages are printed to stderr
// and errors counted (debugLayerErrorCount(), like the Vulkan validation layer's); and the
// command-list markers that name each pass in PIX / the debug layer (PIX's plain-text event
// encoding, no WinPixEventRuntime needed).
#pragma once
#include <cstdint>

#include "d3d_common.h"

namespace bl::d3d12 {

// Enables ID3D12Debug (+ SetEnableGPUBasedValidation) when `requested` (--validation), or in a
// debug build (NDEBUG undefined) whenever it is installed. Returns whether the layer is on; a
// missing layer (the Graphics Tools optional feature) is an error only when requested.
Result<bool> enableDebugLayer(bool requested);

// After the device exists: break-on-error off, messages of the info queue printed and counted
// (ID3D12InfoQueue1::RegisterMessageCallback where the runtime has it, else polled by
// drainMessages()).
void installMessageHandler(ID3D12Device* device);
void drainMessages(ID3D12Device* device);  // prints and counts what the queue holds
uint32_t debugLayerErrorCount();

void beginEvent(ID3D12GraphicsCommandList* list, const std::string& label);
void endEvent(ID3D12GraphicsCommandList* list);

}  // namespace bl::d3d12
