// adapter_choice.cpp — which DXGI adapter a run takes (see adapter_choice.h).
#include "adapter_choice.h"

namespace bl::d3d12 {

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
}  // namespace bl::d3d12
