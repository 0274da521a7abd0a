// layout.cpp — root-signature, command-signature and resource-state layouts (see layout.h).
#include "layout.h"

#include <algorithm>
#include <cstring>
#include <map>

#include "core/check.h"
#include "core/passes/atlas_readback.h"
#include "core/render/render_step.h"

namespace bl::d3d12 {

using passes::Barrier;
using passes::ConstructionPlan;
using passes::InitialData;
using passes::ResourceId;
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

std::string stateName(uint32_t state) {
  if (state == StateCommon) return "COMMON";
  static const std::pair<uint32_t, const char*> kNames[] = {
      {StateUnorderedAccess, "UNORDERED_ACCESS"},
      {StateNonPixelShaderResource, "NON_PIXEL_SHADER_RESOURCE"},
      {StateIndirectArgument, "INDIRECT_ARGUMENT"},
      {StateCopyDest, "COPY_DEST"},
      {StateCopySource, "COPY_SOURCE"}};
  std::string out;
  for (auto [bit, name] : kNames)
    if (state & bit) {
      if (!out.empty()) out += '|';
      out += name;
    }
  if (state & ~(StateUnorderedAccess | kReadStates | StateCopyDest))
    out += out.empty() ? "?" : "|?";
  return out;
}

Result<std::vector<std::pair<ResourceId, uint32_t>>> passStates(const passes::Pass& pass) {
  std::map<uint32_t, uint32_t> need;  // resource index -> state bits
  for (const passes::Binding& b : pass.bindings) {
    const SlotInfo* slot = passes::findSlot(b.slot);
    BL_CHECK(slot != nullptr);
    need[b.resource.index] |=
        slot->slotClass() == SlotClass::Srv ? StateNonPixelShaderResource : StateUnorderedAccess;
  }
  if (pass.dispatch.indirect()) need[pass.dispatch.argsBuffer.index] |= StateIndirectArgument;
  std::vector<std::pair<ResourceId, uint32_t>> out;
  for (auto [index, state] : need) {
    if ((state & StateUnorderedAccess) && state != StateUnorderedAccess)
      return Error{"pass " + pass.label + " needs resource " + std::to_string(index) +
                   " both writable and readable (" + stateName(state) + "), which D3D12 cannot do"};
    out.emplace_back(ResourceId{index}, state);
  }
  return out;
}

Result<StatePlan> planStates(const ConstructionPlan& plan) {
  StatePlan sp;
  sp.initial.assign(plan.resources.size(), StateCommon);
  std::vector<uint32_t> current = sp.initial;
  auto to = [&](std::vector<Transition>& list, ResourceId id, uint32_t state) {
    if (current[id.index] == state) return;
    list.push_back({id, current[id.index], state});
    current[id.index] = state;
  };
  for (size_t i = 0; i < plan.resources.size(); ++i)
    if (plan.resources[i].initial == InitialData::Upload && !plan.resources[i].data.empty())
      to(sp.upload, ResourceId{uint32_t(i)}, StateCopyDest);
  for (const passes::Pass& p : plan.passes) {
    auto states = passStates(p);
    if (!states) return states.failure();
    PassBarriers pb;
    for (auto [id, state] : *states) to(pb.transitions, id, state);
    pb.uavBarrier = p.barrier != Barrier::None;
    sp.passes.push_back(std::move(pb));
  }
  for (size_t i = 0; i < plan.resources.size(); ++i)
    if (plan.resources[i].readback) to(sp.readback, ResourceId{uint32_t(i)}, StateCopySource);
  // The leaf bricks are read back too (Construction::readAtlas copies them with the atlas).
  if (plan.leafBricks.valid()) to(sp.readback, plan.leafBricks, StateCopySource);
  sp.final = current;
  return sp;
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

Result<uint32_t> chooseAdapter(std::span<const AdapterCandidate> candidates, int requested) {
  if (requested >= 0) {
    if (size_t(requested) >= candidates.size())
      return Error{"--device " + std::to_string(requested) + ": there are " +
                   std::to_string(candidates.size()) + " DXGI adapters (0.." +
                   std::to_string(int(candidates.size()) - 1) + "; or --device warp)"};
    const AdapterCandidate& c = candidates[size_t(requested)];
    if (!c.d3d12)
      return Error{"--device " + std::to_string(requested) + " (" + c.name +
                   ") does not support D3D12 at feature level 12_0"};
    return uint32_t(requested);
  }
  int best = -1;
  for (size_t i = 0; i < candidates.size(); ++i) {
    const AdapterCandidate& c = candidates[i];
    if (c.software || !c.d3d12) continue;
    if (best < 0 || c.dedicatedVideoMemory > candidates[size_t(best)].dedicatedVideoMemory)
      best = int(i);
  }
  if (best < 0)
    return Error{"no hardware D3D12 adapter (use --device warp for the WARP software adapter)"};
  return uint32_t(best);
}

namespace {
uint64_t alignUp(uint64_t v, uint64_t a) {
  return (v + a - 1) / a * a;
}
}  // namespace

AtlasReadbackLayout atlasReadbackLayout(uint32_t count, std::array<uint32_t, 3> slots,
                                        uint32_t texelBytes) {
  AtlasReadbackLayout l;
  l.count = count;
  l.slots = slots;
  l.texelBytes = texelBytes;
  l.brickBytes = uint64_t(count) * sizeof(glsl::Brick);
  if (count == 0) return l;
  const passes::AtlasBox box = passes::usedAtlasBox(count, slots);
  l.width = box.width;
  l.height = box.height;
  l.depth = box.depth;
  l.rowPitch = alignUp(uint64_t(l.width) * texelBytes, kTexturePitchAlignment);
  l.textureOffset = alignUp(l.brickBytes, kTexturePlacementAlignment);
  l.totalBytes = l.textureOffset + l.rowPitch * l.height * l.depth;
  return l;
}

void unpackAtlasSamples(const AtlasReadbackLayout& l, const uint8_t* buffer, uint8_t* samples) {
  passes::unpackAtlasSlots({.texels = buffer + l.textureOffset,
                            .rowPitch = l.rowPitch,
                            .slicePitch = l.rowPitch * l.height,
                            .texelBytes = l.texelBytes},
                           l.count, l.slots, samples);
}

}  // namespace bl::d3d12
