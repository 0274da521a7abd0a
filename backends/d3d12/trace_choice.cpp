// trace_choice.cpp — see trace_choice.h.
#include "trace_choice.h"

namespace bl::d3d12 {

Result<TracePath> chooseTracePath(const TraceCaps& caps, TracePath requested) {
  switch (requested) {
    case TracePath::RayQuery:
      if (!caps.rayQuery)
        return Error{"the D3D12 adapter " + caps.name +
                     " has no DXR 1.1 (D3D12_RAYTRACING_TIER_1_1: inline ray queries); try "
                     "--trace compute"};
      return TracePath::RayQuery;
    case TracePath::Pipeline:
      return Error{
          "--trace pipeline: the D3D12 backend traces with inline ray queries (DXR 1.1) or "
          "compute only; try --trace rayquery or --trace compute"};
    case TracePath::Compute:
      return TracePath::Compute;  // every shader model 6.5 device
    case TracePath::Auto:
      break;
  }
  if (caps.software || !caps.rayQuery) return TracePath::Compute;
  return TracePath::RayQuery;
}

}  // namespace bl::d3d12
