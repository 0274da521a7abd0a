// layout.h — how the D3D12 backend maps core/passes onto D3D12 objects, with no D3D12 header:
// the root-signature layout derived from the binding scheme (shaders/shared/bl_passes.h), the
// command-signature layout of ExecuteIndirect, and the resource state transitions derived from
// a pass list. Compiled into bl_d3d12_layout, which builds on Linux too, so that
// tests/test_d3d12_translation.cpp checks it with the unit tests; backends/d3d12/*.cpp turn
// these descriptions into D3D12 structs one to one.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <string>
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

// ---- Resource states
// ----------------------------------------------------------------------------- Bits with the
// values of D3D12_RESOURCE_STATES (checked by a static_assert in the backend).
enum ResourceState : uint32_t {
  StateCommon = 0,
  StateUnorderedAccess = 0x8,
  StateNonPixelShaderResource = 0x40,
  StateIndirectArgument = 0x200,
  StateCopyDest = 0x400,
  StateCopySource = 0x800,
};
constexpr uint32_t kReadStates =
    StateNonPixelShaderResource | StateIndirectArgument | StateCopySource;
std::string stateName(uint32_t state);  // "UNORDERED_ACCESS|...", for tests and debug names

struct Transition {
  passes::ResourceId resource;
  uint32_t before, after;
};

// What the command list does before pass i: state transitions of the resources it uses, then a
// global UAV barrier when the pass list asks for one (Barrier::Compute / ComputeAndIndirect; a
// transition already orders accesses of the resource it changes, the UAV barrier orders
// UAV -> UAV use of the rest).
struct PassBarriers {
  std::vector<Transition> transitions;
  bool uavBarrier = false;
};

struct StatePlan {
  std::vector<uint32_t> initial;     // per resource: its state at creation (always COMMON)
  std::vector<Transition> upload;    // before the upload copies: uploaded buffers -> COPY_DEST
  std::vector<PassBarriers> passes;  // per pass
  std::vector<Transition> readback;  // after the last pass: readback resources -> COPY_SOURCE
  std::vector<uint32_t> final;       // per resource: the state after `readback`
};

// The state each binding of a pass needs: SRV slots NON_PIXEL_SHADER_RESOURCE, UAV slots
// UNORDERED_ACCESS, the indirect-argument buffer INDIRECT_ARGUMENT. A resource one pass needs
// both writable and readable is a planning error (D3D12 cannot be in both): Error.
Result<std::vector<std::pair<passes::ResourceId, uint32_t>>> passStates(const passes::Pass& pass);

// Every resource is created in COMMON (D3D12 ignores a buffer's creation state anyway);
// explicit transitions, never implicit promotion, so the debug layer checks each one.
Result<StatePlan> planStates(const passes::ConstructionPlan& plan);

// ---- Atlas readback
// ---------------------------------------------------------------------------------
// Construction::readBack copies the leaf bricks and the used box of the atlas texture into one
// readback buffer: the bricks at 0, the texture as a placed footprint at textureOffset
// (D3D12_TEXTURE_DATA_PLACEMENT_ALIGNMENT), rows rowPitch apart
// (D3D12_TEXTURE_DATA_PITCH_ALIGNMENT), slices rowPitch * height apart.
constexpr uint64_t kTexturePitchAlignment = 256;
constexpr uint64_t kTexturePlacementAlignment = 512;

struct AtlasReadbackLayout {
  uint32_t count = 0;               // leaf bricks
  std::array<uint32_t, 3> slots{};  // bricks per atlas axis (ConstructionPlan::atlasSlots)
  uint32_t texelBytes = 1;
  uint32_t width = 0, height = 0, depth = 0;  // texels of the copied box (slots in use, x 8)
  uint64_t brickBytes = 0;                    // count * sizeof(glsl::Brick)
  uint64_t rowPitch = 0, textureOffset = 0, totalBytes = 0;
};
AtlasReadbackLayout atlasReadbackLayout(uint32_t count, std::array<uint32_t, 3> slots,
                                        uint32_t texelBytes);
// The samples of every brick, in BrickAtlas::samples order, from a buffer laid out as above
// (core/passes/atlas_readback.h's unpackAtlasSlots, on every core).
void unpackAtlasSamples(const AtlasReadbackLayout& layout, const uint8_t* buffer, uint8_t* samples);

// ---- Render step root signature
// ------------------------------------------------------------------ The trace pass
// (shaders/trace_rayquery.comp.glsl, bindings of shared/bl_render.h) as spirv-cross writes it:
// binding n = register n of its class, the sampler of a combined image sampler at s<n>. Root
// parameters: constants b0 (glsl::TraceConstants, 32 DWORDs), an SRV table (TLAS, atlas
// Texture3D<float4>, bricks), a UAV table (colour RWTexture2D, pixels); the atlas's trilinear clamp
// sampler is a static sampler at s<BL_TRACE_BINDING_ATLAS>.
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

// ---- Adapter choice
// -------------------------------------------------------------------------------- What adapter.cpp
// learns of each DXGI adapter, in enumeration order.
struct AdapterCandidate {
  std::string name;
  uint64_t dedicatedVideoMemory = 0;  // bytes
  bool software = false;              // DXGI_ADAPTER_FLAG_SOFTWARE (WARP, Basic Render Driver)
  bool d3d12 = false;                 // D3D12CreateDevice at feature level 12_0 succeeds
};
// `requested` -1: the hardware D3D12 adapter with the most dedicated video memory (the first
// of equals); N: adapter N, which must support D3D12. `--device warp` never comes here (the
// backend asks DXGI for the WARP adapter directly).
Result<uint32_t> chooseAdapter(std::span<const AdapterCandidate> candidates, int requested);

}  // namespace bl::d3d12
