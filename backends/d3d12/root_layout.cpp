// root_layout.cpp — the root-signature and command-signature layouts (see root_layout.h).
#include "root_layout.h"

#include <algorithm>

#include "core/check.h"

namespace bl::d3d12 {

using passes::SlotClass;
using passes::SlotInfo;
using passes::SlotType;

const RootParameter& RootLayout::parameter(RootParameterKind kind) const {
  return parameters[parameterIndex(kind)];
}

uint32_t RootLayout::parameterIndex(RootParameterKind kind) const {
  for (size_t i = 0; i < parameters.size(); ++i)
    if (parameters[i].kind == kind) return uint32_t(i);
  BL_CHECK(!"root parameter kind not in the layout");
  return 0;
}

uint32_t RootLayout::descriptorIndex(uint32_t binding) const {
  for (const RootParameter& p : parameters) {
    if (p.kind == RootParameterKind::Constants) continue;
    if (binding >= p.baseRegister && binding < p.baseRegister + p.entries.size()) {
      BL_CHECK(p.entries[binding - p.baseRegister].used);
      return p.heapOffset + (binding - p.baseRegister);
    }
  }
  BL_CHECK(!"binding is no slot of the root layout");
  return 0;
}

uint32_t RootLayout::costInDwords() const {
  uint32_t cost = 0;
  for (const RootParameter& p : parameters)
    cost += p.kind == RootParameterKind::Constants ? p.constantCount : 1;
  return cost;
}

RootLayout rootLayout(uint32_t constantDwords, std::span<const RootSlot> slots) {
  RootLayout layout;
  layout.parameters.push_back(RootParameter{.kind = RootParameterKind::Constants,
                                            .baseRegister = 0,
                                            .constantCount = constantDwords,
                                            .entries = {}});
  for (RootParameterKind kind : {RootParameterKind::SrvTable, RootParameterKind::UavTable}) {
    uint32_t lo = UINT32_MAX, hi = 0;
    for (const RootSlot& s : slots)
      if (s.table == kind) lo = std::min(lo, s.binding), hi = std::max(hi, s.binding);
    if (lo == UINT32_MAX) continue;  // no slot of this class: no table
    RootParameter table{
        .kind = kind, .baseRegister = lo, .entries = {}, .heapOffset = layout.descriptorsPerPass};
    for (uint32_t b = lo; b <= hi; ++b) {
      auto it = std::find_if(slots.begin(), slots.end(),
                             [&](const RootSlot& s) { return s.binding == b && s.table == kind; });
      bool used = it != slots.end();
      table.entries.push_back(TableEntry{
          .binding = b, .view = used ? it->view : ViewKind::RawBuffer, .used = used});
    }
    layout.descriptorsPerPass += uint32_t(table.entries.size());
    layout.parameters.push_back(std::move(table));
  }
  for (const RootSlot& s : slots)
    if (s.staticSampler) layout.staticSamplers.push_back(s.binding);
  return layout;
}

std::vector<RootSlot> rootSlots(std::span<const SlotInfo> slots) {
  std::vector<RootSlot> out;
  for (const SlotInfo& s : slots) {
    // An image or TLAS in the other class would need a different view kind.
    BL_CHECK(s.classMatchesType());
    RootSlot r{.binding = s.binding,
               .table = s.slotClass() == SlotClass::Uav ? RootParameterKind::UavTable
                                                         : RootParameterKind::SrvTable,
               .view = ViewKind::RawBuffer};
    switch (s.type) {
      case SlotType::StorageBuffer:
        break;
      case SlotType::StorageImage3D:
        r.view = ViewKind::Texture3DSint;
        break;
      case SlotType::StorageImage2D:
        r.view = ViewKind::Texture2DUnorm;
        break;
      case SlotType::SampledImage3D:
        r.view = ViewKind::Texture3DSnorm;
        r.staticSampler = true;
        break;
      case SlotType::AccelerationStructure:
        r.view = ViewKind::AccelerationStructure;
        break;
    }
    out.push_back(r);
  }
  return out;
}

RootLayout rootLayout(std::span<const SlotInfo> slots) {
  static_assert(sizeof(glsl::PassConstants) % 4 == 0);
  return rootLayout(uint32_t(sizeof(glsl::PassConstants) / 4), rootSlots(slots));
}

RootLayout familyRootLayout(passes::SlotFamily family, uint32_t constantDwords) {
  return rootLayout(constantDwords, rootSlots(passes::familySlots(family)));
}

RootLayout traceRootLayout() {
  static_assert(sizeof(glsl::TraceConstants) % 4 == 0);
  return familyRootLayout(passes::kTraceRaySlots, uint32_t(sizeof(glsl::TraceConstants) / 4));
}

CommandSignatureLayout dispatchCommandSignature() {
  static_assert(sizeof(glsl::DispatchArgs) == 16);
  return CommandSignatureLayout{.byteStride = sizeof(glsl::DispatchArgs),
                                .dispatchArgumentsOffset = 0,
                                .dispatchArgumentsBytes = 3 * sizeof(uint32_t),
                                .needsRootSignature = false};
}

}  // namespace bl::d3d12
