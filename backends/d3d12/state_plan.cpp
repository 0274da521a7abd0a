// state_plan.cpp — the resource state transitions of a pass list (see state_plan.h).
#include "state_plan.h"

#include <map>

#include "core/check.h"

namespace bl::d3d12 {

using passes::Barrier;
using passes::ConstructionPlan;
using passes::InitialData;
using passes::ResourceId;
using passes::SlotClass;
using passes::SlotInfo;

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
}  // namespace bl::d3d12
