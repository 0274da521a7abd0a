// slots.h — every binding slot of every GPU pass, construction and render step alike (the
// scheme: shaders/shared/bl_slots.h), with its type and the pass families that declare it. One
// table: the Vulkan set layouts and the D3D12 root signatures are both made from it.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "../../shaders/shared/bl_slots.h"

namespace bl::passes {

enum class SlotClass : uint8_t { Srv, Uav };  // HLSL t / u registers
enum class SlotType : uint8_t {
  StorageBuffer,          // (readonly) buffer; HLSL (RW)ByteAddressBuffer
  StorageImage3D,         // the construction's atlas, integer view; RWTexture3D<int>
  StorageImage2D,         // the render step's picture, rgba8; RWTexture2D<unorm float4>
  SampledImage3D,         // the atlas, snorm view, with its trilinear sampler; Texture3D<float4>
  AccelerationStructure,  // the brick TLAS; RaytracingAccelerationStructure
};

// The passes that share one set layout / root signature, as a bit mask.
enum SlotFamily : uint8_t {
  kConstructionSlots = 1,  // every construction pass (core/passes/pass_list.h)
  kTraceRaySlots = 2,      // trace_rayquery and the trace_pipeline stages
  kTraceComputeSlots = 4,  // trace_compute
  kTraceCellSlots = 8,     // trace_cells
};

struct SlotInfo {
  uint32_t binding;  // Vulkan binding in set 0 = HLSL register number in space0
  const char* role;  // "edits", "src_bricks", ...
  SlotType type;
  uint8_t families = kConstructionSlots;  // SlotFamily bits
  constexpr SlotClass slotClass() const { return binding < 16 ? SlotClass::Srv : SlotClass::Uav; }
  // Images and the TLAS have one class: storage images are UAVs, the sampled atlas and the TLAS
  // SRVs (buffers may be either).
  constexpr bool classMatchesType() const {
    const bool uav = slotClass() == SlotClass::Uav;
    switch (type) {
      case SlotType::StorageImage3D:
      case SlotType::StorageImage2D:
        return uav;
      case SlotType::SampledImage3D:
      case SlotType::AccelerationStructure:
        return !uav;
      case SlotType::StorageBuffer:
        break;
    }
    return true;
  }
};

std::span<const SlotInfo> bindingSlots();  // every slot, in binding order
const SlotInfo* findSlot(uint32_t binding);
// The slots one family declares, in binding order.
std::vector<SlotInfo> familySlots(SlotFamily family);

}  // namespace bl::passes
