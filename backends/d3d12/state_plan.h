// state_plan.h — the resource state transitions the D3D12 backend derives from a pass list (see
// layout.h).
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/passes/pass_list.h"

namespace bl::d3d12 {

// Resource states: bits with the values of D3D12_RESOURCE_STATES (checked by a static_assert in
// the backend).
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

}  // namespace bl::d3d12
