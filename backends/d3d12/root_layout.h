// root_layout.h — the root signatures of the D3D12 backend (see layout.h), each made from a
// family of the one slot table (core/passes/slots.h, shaders/shared/bl_slots.h): the
// construction passes' (one root signature for every pass) and the render step's trace pass's;
// and the command-signature layout of ExecuteIndirect.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "core/passes/pass_list.h"
#include "core/render/render_step.h"

namespace bl::d3d12 {

// ---- Root signature ---------------------------------------------------------------------------
// Three root parameters at most, in this order:
//   0: root constants = cbuffer b0, space0 (glsl::PassConstants, 20 DWORDs; the trace's
//      glsl::TraceConstants, 32)
//   1: descriptor table of SRVs t<first>..t<last> of the SRV slots
//   2: descriptor table of UAVs u<first>..u<last> of the UAV slots
// A class without slots has no table. Tables, not root descriptors: the construction's atlas
// slot is a Texture3D UAV, which cannot be a root descriptor, and one table per class keeps a
// pass's descriptors one contiguous block of the shader-visible heap. Registers between two
// slots of a class are table entries too (unused: null descriptors of a raw buffer), so every
// table entry is always initialized; the passes' slots a pass does not bind get null
// descriptors of the slot's view kind. A slot that is a combined image sampler in the GLSL
// (sampler3D) also gets a static sampler at s<binding>, trilinear and clamped, as spirv-cross
// splits it.
enum class RootParameterKind : uint8_t { Constants, SrvTable, UavTable };
// The view of a table entry.
enum class ViewKind : uint8_t {
  RawBuffer,              // (RW)ByteAddressBuffer
  Texture3DSint,          // RWTexture3D<int>: the construction's atlas
  AccelerationStructure,  // RaytracingAccelerationStructure: the trace's TLAS
  Texture3DSnorm,         // Texture3D<float4> through the atlas's SNORM view: the trace's atlas
  Texture2DUnorm,         // RWTexture2D<float4> of R8G8B8A8_UNORM: the trace's colour image
};

// One binding as the root signature sees it: binding n = register n of its class.
struct RootSlot {
  uint32_t binding;
  RootParameterKind table;  // SrvTable or UavTable
  ViewKind view;
  bool staticSampler = false;  // also a static sampler at s<binding>
};

struct TableEntry {
  uint32_t binding;  // BL_SLOT_* (= Vulkan binding = HLSL register number)
  ViewKind view;
  bool used;  // a slot (false: a gap in the register range, always null)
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
  std::vector<uint32_t> staticSamplers;  // s registers of the trilinear clamp sampler

  const RootParameter& parameter(RootParameterKind kind) const;
  uint32_t parameterIndex(RootParameterKind kind) const;
  // The descriptor of `binding` within a pass's block (BL_CHECKs that it is a slot).
  uint32_t descriptorIndex(uint32_t binding) const;
  // Root-signature size in DWORDs (D3D12 allows 64): constants 1 each, tables 1 each.
  uint32_t costInDwords() const;
};

// The layout of `constantDwords` root constants and `slots`, as above.
RootLayout rootLayout(uint32_t constantDwords, std::span<const RootSlot> slots);

// Slots as RootSlots: SRV slots t, UAV slots u; buffers raw, the construction's atlas a
// RWTexture3D<int>, the picture a RWTexture2D<unorm float4>, the trace's atlas a
// Texture3D<float4> with a static sampler, the TLAS a RaytracingAccelerationStructure.
std::vector<RootSlot> rootSlots(std::span<const passes::SlotInfo> slots);

// The construction passes' layout (glsl::PassConstants) over `slots` (any slots of the scheme:
// tests give their own).
RootLayout rootLayout(std::span<const passes::SlotInfo> slots);
inline RootLayout constructionRootLayout() {
  return rootLayout(passes::familySlots(passes::kConstructionSlots));
}

// ---- Render step root signature ---------------------------------------------------------------
// The trace pass (shaders/trace_rayquery.comp.glsl: the ray-tracing family of the slot table) as
// spirv-cross writes it: constants b0 (glsl::TraceConstants), an SRV table (TLAS, atlas
// Texture3D<float4>, leaf bricks, colours), a UAV table (picture RWTexture2D, pixels); the
// atlas's trilinear clamp sampler is a static sampler at s<BL_SLOT_ATLAS_TEXTURE>.
RootLayout traceRootLayout();
// The layout of any family of the slot table with `constantDwords` root constants: the compute
// path's trace_compute (kTraceComputeSlots, glsl::TraceConstants) and trace_cells
// (kTraceCellSlots, glsl::TraceCellGrid).
RootLayout familyRootLayout(passes::SlotFamily family, uint32_t constantDwords);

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

}  // namespace bl::d3d12
