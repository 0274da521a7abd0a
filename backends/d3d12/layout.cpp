// layout.cpp — root-signature, command-signature and resource-state layouts (see layout.h).
#include "layout.h"

#include <algorithm>
#include <map>

#include "core/check.h"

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
  for (const RootParameter& p : parameters) cost += p.kind == RootParameterKind::Constants ? p.constantCount : 1;
  return cost;
}

RootLayout rootLayout(std::span<const SlotInfo> slots) {
  static_assert(sizeof(glsl::PassConstants) % 4 == 0);
  RootLayout layout;
  layout.parameters.push_back(RootParameter{.kind = RootParameterKind::Constants,
                                            .baseRegister = 0,
                                            .constantCount = uint32_t(sizeof(glsl::PassConstants) / 4),
                                            .entries = {}});
  for (SlotClass cls : {SlotClass::Srv, SlotClass::Uav}) {
    uint32_t lo = UINT32_MAX, hi = 0;
    for (const SlotInfo& s : slots)
      if (s.slotClass() == cls) lo = std::min(lo, s.binding), hi = std::max(hi, s.binding);
    if (lo == UINT32_MAX) continue;  // no slot of this class: no table
    RootParameter table{.kind = cls == SlotClass::Srv ? RootParameterKind::SrvTable : RootParameterKind::UavTable,
                        .baseRegister = lo,
                        .entries = {},
                        .heapOffset = layout.descriptorsPerPass};
    for (uint32_t b = lo; b <= hi; ++b) {
      auto it = std::find_if(slots.begin(), slots.end(), [&](const SlotInfo& s) { return s.binding == b; });
      bool used = it != slots.end();
      // Only UAV slots may be images (RWTexture3D); an SRV image would need a different view.
      BL_CHECK(!used || it->type != SlotType::StorageImage || cls == SlotClass::Uav);
      table.entries.push_back(TableEntry{
          .binding = b,
          .view = used && it->type == SlotType::StorageImage ? ViewKind::Texture3DSint : ViewKind::RawBuffer,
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
  if (state & ~(StateUnorderedAccess | kReadStates | StateCopyDest)) out += out.empty() ? "?" : "|?";
  return out;
}

Result<std::vector<std::pair<ResourceId, uint32_t>>> passStates(const passes::Pass& pass) {
  std::map<uint32_t, uint32_t> need;  // resource index -> state bits
  for (const passes::Binding& b : pass.bindings) {
    const SlotInfo* slot = passes::findSlot(b.slot);
    BL_CHECK(slot != nullptr);
    need[b.resource.index] |= slot->slotClass() == SlotClass::Srv ? StateNonPixelShaderResource : StateUnorderedAccess;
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
    if (!states) return Error{states.error()};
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

}  // namespace bl::d3d12
