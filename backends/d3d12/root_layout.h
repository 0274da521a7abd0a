// root_layout.h — the root signatures of the D3D12 backend (see layout.h): the passes', derived
// from the binding scheme (shaders/shared/bl_passes.h), the render step's trace pass's (bindings
// of shaders/shared/bl_render.h), and the command-signature layout of ExecuteIndirect.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "core/passes/pass_list.h"

namespace bl::d3d12 {

// ---- Root signature ---------------------------------------------------------------------------
// Three root parameters, the same for every pass (one root signature for all of them):
//   0: root constants = cbuffer b0, space0 (glsl::PassConstants, 20 DWORDs)
//   1: descriptor table of SRVs t<first>..t<last> of the scheme's SRV slots
//   2: descriptor table of UAVs u<first>..u<last> of the scheme's UAV slots
// Tables, not root descriptors: the atlas slot is a Texture3D UAV, which cannot be a root
// descriptor, and one table per class keeps each pass's descriptors one contiguous block of
// the shader-visible heap. Slots a pass does not bind get null descriptors of the slot's view
// kind, so every table entry is always initialized.
enum class RootParameterKind : uint8_t { Constants, SrvTable, UavTable };
enum class ViewKind : uint8_t { RawBuffer, Texture3DSint };  // ByteAddressBuffer / RWTexture3D<int>

struct TableEntry {
  uint32_t binding;  // BL_SLOT_* (= Vulkan binding = HLSL register number)
  ViewKind view;
  bool used;  // a slot of the scheme (false: a gap in the register range, always null)
};

struct RootParameter {
  RootParameterKind kind;
  uint32_t baseRegister;  // b / t / u register of the first entry
  uint32_t space = 0;
  uint32_t constantCount = 0;       // Constants: 32-bit values
  std::vector<TableEntry> entries;  // tables: one per register, baseRegister + i
  uint32_t heapOffset = 0;          // tables: first descriptor within a pass's block
};

struct RootLayout {
  std::vector<RootParameter> parameters;
  uint32_t descriptorsPerPass = 0;  // the size of one pass's block in the CBV/SRV/UAV heap

  const RootParameter& parameter(RootParameterKind kind) const;
  uint32_t parameterIndex(RootParameterKind kind) const;
  // The descriptor of `binding` within a pass's block (BL_CHECKs that it is a slot).
  uint32_t descriptorIndex(uint32_t binding) const;
  // Root-signature size in DWORDs (D3D12 allows 64): constants 1 each, tables 1 each.
  uint32_t costInDwords() const;
};

RootLayout rootLayout(std::span<const passes::SlotInfo> slots);
inline RootLayout constructionRootLayout() {
  return rootLayout(passes::bindingSlots());
}

// ---- Command signature (ExecuteIndirect) --------------------------------------------------------
// One D3D12_INDIRECT_ARGUMENT_TYPE_DISPATCH per command, read from a glsl::DispatchArgs: the
// first 12 bytes are D3D12_DISPATCH_ARGUMENTS, w (the item count) is padding to the stride.
// No root arguments change per command, so the signature needs no root signature.
struct CommandSignatureLayout {
  uint32_t byteStride = 0;
  uint32_t dispatchArgumentsOffset = 0;  // within one command
  uint32_t dispatchArgumentsBytes = 0;   // 3 UINTs
  bool needsRootSignature = false;
};
CommandSignatureLayout dispatchCommandSignature();

// ---- Render step root signature ---------------------------------------------------------------
// The trace pass (shaders/trace_rayquery.comp.glsl, bindings of shared/bl_render.h) as
// spirv-cross writes it: binding n = register n of its class, the sampler of a combined image
// sampler at s<n>. Root parameters: constants b0 (glsl::TraceConstants, 32 DWORDs), an SRV table
// (TLAS, atlas Texture3D<float4>, bricks), a UAV table (colour RWTexture2D, pixels); the atlas's
// trilinear clamp sampler is a static sampler at s<BL_TRACE_BINDING_ATLAS>.
enum class TraceView : uint8_t { AccelerationStructure, Texture3DSnorm, RawBuffer, Texture2DUnorm };
struct TraceTableEntry {
  uint32_t binding;
  TraceView view;
  bool used;
};
struct TraceRootParameter {
  RootParameterKind kind;
  uint32_t baseRegister;
  uint32_t constantCount = 0;
  std::vector<TraceTableEntry> entries;
  uint32_t heapOffset = 0;
};
struct TraceRootLayout {
  std::vector<TraceRootParameter> parameters;
  uint32_t descriptorsPerPass = 0;
  std::vector<uint32_t> staticSamplers;  // s registers of the linear clamp sampler
  uint32_t parameterIndex(RootParameterKind kind) const;
  uint32_t descriptorIndex(uint32_t binding) const;
  uint32_t costInDwords() const;
};
TraceRootLayout traceRootLayout();

}  // namespace bl::d3d12
