// trace_choice.h — which trace path the D3D12 backend takes (no D3D12 header: unit-tested on
// Linux, tests/test_d3d12_translation.cpp). Inline ray queries where the adapter has DXR 1.1,
// else the compute path (cell table + DDA, shader model 6.5 compute only); D3D12 has no
// ray-tracing-pipeline path here.
#pragma once
#include <string>

#include "core/gpu/trace_path.h"

namespace bl::d3d12 {

// What the adapter offers the choice.
struct TraceCaps {
  std::string name;       // the adapter's name, for the errors
  bool rayQuery = false;  // D3D12_RAYTRACING_TIER_1_1
  bool software = false;  // WARP (a CPU device: compute first, as on lavapipe)
};

// `requested` on this adapter (Auto: the fastest path measured per device class, as the Vulkan
// backend's choice), or the one-line error naming what it lacks.
Result<TracePath> chooseTracePath(const TraceCaps& caps, TracePath requested);

}  // namespace bl::d3d12
