// root_layout.cpp — the root-signature and command-signature layouts (see root_layout.h).
#include "root_layout.h"

#include <algorithm>

#include "core/check.h"
#include "core/render/render_step.h"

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

RootLayout rootLayout(std::span<const SlotInfo> slots) {
  static_assert(sizeof(glsl::PassConstants) % 4 == 0);
  RootLayout layout;
  layout.parameters.push_back(
      RootParameter{.kind = RootParameterKind::Constants,
                    .baseRegister = 0,
                    .constantCount = uint32_t(sizeof(glsl::PassConstants) / 4),
                    .entries = {}});
  for (SlotClass cls : {SlotClass::Srv, SlotClass::Uav}) {
    uint32_t lo = UINT32_MAX, hi = 0;
    for (const SlotInfo& s : slots)
      if (s.slotClass() == cls) lo = std::min(lo, s.binding), hi = std::max(hi, s.binding);
    if (lo == UINT32_MAX) continue;  // no slot of this class: no table
    RootParameter table{
        .kind = cls == SlotClass::Srv ? RootParameterKind::SrvTable : RootParameterKind::UavTable,
        .baseRegister = lo,
        .entries = {},
        .heapOffset = layout.descriptorsPerPass};
    for (uint32_t b = lo; b <= hi; ++b) {
      auto it = std::find_if(slots.begin(), slots.end(),
                             [&](const SlotInfo& s) { return s.binding == b; });
      bool used = it != slots.end();
      // Only UAV slots may be images (RWTexture3D); an SRV image would need a different view.
      BL_CHECK(!used || it->type != SlotType::StorageImage || cls == SlotClass::Uav);
      table.entries.push_back(TableEntry{.binding = b,
                                         .view = used && it->type == SlotType::StorageImage
                                                     ? ViewKind::Texture3DSint
                                                     : ViewKind::RawBuffer,
                                         .used = used});
    }
    layout.descriptorsPerPass += uint32_t(table.entries.size());
    layout.parameters.push_back(std::move(table));
  }
  return layout;
}

CommandSignatureLayout dispatchCommandSignature() {
  static_assert(sizeof(glsl::DispatchArgs) == 16);
  return CommandSignatureLayout{.byteStride = sizeof(glsl::DispatchArgs),
                                .dispatchArgumentsOffset = 0,
                                .dispatchArgumentsBytes = 3 * sizeof(uint32_t),
                                .needsRootSignature = false};
}
uint32_t TraceRootLayout::parameterIndex(RootParameterKind kind) const {
  for (size_t i = 0; i < parameters.size(); ++i)
    if (parameters[i].kind == kind) return uint32_t(i);
  BL_CHECK(!"root parameter kind not in the trace layout");
  return 0;
}

uint32_t TraceRootLayout::descriptorIndex(uint32_t binding) const {
  for (const TraceRootParameter& p : parameters) {
    if (p.kind == RootParameterKind::Constants) continue;
    if (binding >= p.baseRegister && binding < p.baseRegister + p.entries.size()) {
      BL_CHECK(p.entries[binding - p.baseRegister].used);
      return p.heapOffset + (binding - p.baseRegister);
    }
  }
  BL_CHECK(!"binding is no slot of the trace root layout");
  return 0;
}

uint32_t TraceRootLayout::costInDwords() const {
  uint32_t cost = 0;
  for (const TraceRootParameter& p : parameters)
    cost += p.kind == RootParameterKind::Constants ? p.constantCount : 1;
  return cost;
}

TraceRootLayout traceRootLayout() {
  static_assert(sizeof(glsl::TraceConstants) % 4 == 0);
  using render::TraceSlotType;
  TraceRootLayout layout;
  layout.parameters.push_back(
      TraceRootParameter{.kind = RootParameterKind::Constants,
                         .baseRegister = 0,
                         .constantCount = uint32_t(sizeof(glsl::TraceConstants) / 4),
                         .entries = {}});
  const auto slots = render::traceSlots();
  auto isUav = [](TraceSlotType t) {
    return t == TraceSlotType::StorageImage2D || t == TraceSlotType::StorageBuffer;
  };
  // The bricks and albedo buffers are read-only in the shader (SRVs, t registers); the pixel
  // buffer is written.
  auto viewOf = [](const render::TraceSlot& s) {
    switch (s.type) {
      case TraceSlotType::AccelerationStructure:
        return TraceView::AccelerationStructure;
      case TraceSlotType::SampledImage3D:
        return TraceView::Texture3DSnorm;
      case TraceSlotType::StorageImage2D:
        return TraceView::Texture2DUnorm;
      case TraceSlotType::StorageBuffer:
        break;
    }
    return TraceView::RawBuffer;
  };
  auto classOf = [&](const render::TraceSlot& s) {
    return s.binding == BL_TRACE_BINDING_BRICKS || s.binding == BL_TRACE_BINDING_ALBEDO
               ? false
               : isUav(s.type);
  };
  for (bool uav : {false, true}) {
    uint32_t lo = UINT32_MAX, hi = 0;
    for (const render::TraceSlot& s : slots)
      if (classOf(s) == uav) lo = std::min(lo, s.binding), hi = std::max(hi, s.binding);
    if (lo == UINT32_MAX) continue;
    TraceRootParameter table{
        .kind = uav ? RootParameterKind::UavTable : RootParameterKind::SrvTable,
        .baseRegister = lo,
        .entries = {},
        .heapOffset = layout.descriptorsPerPass};
    for (uint32_t b = lo; b <= hi; ++b) {
      auto it = std::find_if(slots.begin(), slots.end(), [&](const render::TraceSlot& s) {
        return s.binding == b && classOf(s) == uav;
      });
      table.entries.push_back(
          TraceTableEntry{.binding = b,
                          .view = it != slots.end() ? viewOf(*it) : TraceView::RawBuffer,
                          .used = it != slots.end()});
    }
    layout.descriptorsPerPass += uint32_t(table.entries.size());
    layout.parameters.push_back(std::move(table));
  }
  for (const render::TraceSlot& s : slots)
    if (s.type == TraceSlotType::SampledImage3D) layout.staticSamplers.push_back(s.binding);
  return layout;
}
}  // namespace bl::d3d12
